#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "common/atomic_file.hpp"
#include "common/error.hpp"
#include "test_output.hpp"

namespace fs = std::filesystem;

namespace {
std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::size_t entries(const fs::path& dir) {
  return static_cast<std::size_t>(std::distance(fs::directory_iterator(dir), {}));
}
}  // namespace

TEST_CASE("a completed write replaces the file") {
  const fs::path dir = auvmag::testing::freshOutputDir("atomic_ok");
  const fs::path target = dir / "out.txt";
  { std::ofstream(target) << "old"; }
  auvmag::writeFileAtomically(target.string(), [](std::ostream& out) { out << "new content\n"; });
  REQUIRE(slurp(target) == "new content\n");
  REQUIRE(entries(dir) == 1);
}

TEST_CASE("a write that throws leaves the old file and no temporary behind") {
  const fs::path dir = auvmag::testing::freshOutputDir("atomic_fail");
  const fs::path target = dir / "out.txt";
  { std::ofstream(target) << "old"; }
  REQUIRE_THROWS_AS(auvmag::writeFileAtomically(target.string(),
                                                [](std::ostream& out) {
                                                  out << "half";
                                                  throw auvmag::Cancelled();
                                                }),
                    auvmag::Cancelled);
  REQUIRE(slurp(target) == "old");
  REQUIRE(entries(dir) == 1);
}

TEST_CASE("an unwritable destination is an Error naming the path") {
  const std::string target = (fs::path(AUVMAG_TEST_OUTPUT_DIR) / "no/such/dir/out.txt").string();
  try {
    auvmag::writeFileAtomically(target, [](std::ostream& out) { out << "x"; });
    FAIL("expected an Error");
  } catch (const auvmag::Error& e) {
    REQUIRE(std::string(e.what()).find(target) != std::string::npos);
  }
}
