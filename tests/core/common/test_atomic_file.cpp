#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "common/atomic_file.hpp"
#include "common/error.hpp"
#include "test_output.hpp"

namespace fs = std::filesystem;

namespace {
std::size_t entries(const fs::path& dir) {
  return static_cast<std::size_t>(std::distance(fs::directory_iterator(dir), {}));
}
}  // namespace

TEST_CASE("a completed write replaces the file") {
  const fs::path dir = auvmag::testing::freshOutputDir("atomic_ok");
  const fs::path target = dir / "out.txt";
  { std::ofstream(target) << "old"; }
  auvmag::writeFileAtomically(target.string(), [](std::ostream& out) { out << "new content\n"; });
  REQUIRE(auvmag::testing::fileText(target) == "new content\n");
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
  REQUIRE(auvmag::testing::fileText(target) == "old");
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

namespace {
// A pid that ran and has ended: a child that exits at once, reaped.
pid_t deadPid() {
  const pid_t child = fork();
  if (child == 0) _exit(0);
  waitpid(child, nullptr, 0);
  return child;
}

bool folderMakesUnnamedFiles(const fs::path& dir) {
  const int fd = open(dir.c_str(), O_TMPFILE | O_WRONLY, 0600);
  if (fd < 0) return false;
  close(fd);
  return true;
}
}  // namespace

TEST_CASE("while the content is written the folder holds no temporary name") {
  const fs::path dir = auvmag::testing::freshOutputDir("atomic_unnamed");
  if (!folderMakesUnnamedFiles(dir)) {
    WARN("this file system has no O_TMPFILE: nothing to check");
    return;
  }
  const fs::path target = dir / "out.txt";
  { std::ofstream(target) << "old"; }
  std::size_t entries_while_writing = 0;
  auvmag::writeFileAtomically(target.string(), [&](std::ostream& out) {
    out << std::string(200000, 'x');
    out.flush();
    entries_while_writing = entries(dir);
  });
  // Only the old file: a kill -9 at this point would leave nothing behind.
  REQUIRE(entries_while_writing == 1);
  REQUIRE(auvmag::testing::fileText(target) == std::string(200000, 'x'));
  REQUIRE(entries(dir) == 1);
}

TEST_CASE("a new file is written with nothing beside it") {
  const fs::path dir = auvmag::testing::freshOutputDir("atomic_new");
  auvmag::writeFileAtomically((dir / "new.txt").string(), [](std::ostream& out) { out << "a\n"; });
  REQUIRE(auvmag::testing::fileText(dir / "new.txt") == "a\n");
  REQUIRE(entries(dir) == 1);
}

TEST_CASE("the next write removes the temporaries of killed writers, and only theirs") {
  const fs::path dir = auvmag::testing::freshOutputDir("atomic_stale");
  const std::string dead = std::to_string(deadPid());
  const std::string alive = std::to_string(getpid());
  const std::vector<std::string> stale = {".out.txt.tmp-" + dead + "-42",
                                          ".out.txt.tmp-" + dead + ".tif.aux.xml"};
  const std::vector<std::string> kept = {".out.txt.tmp-" + alive + "-7", ".other.txt.tmp-" + dead,
                                         ".out.txt.tmp-abc", ".out.txt.tmp-" + dead + "0000000000"};
  for (const auto& name : stale) std::ofstream(dir / name) << "half";
  for (const auto& name : kept) std::ofstream(dir / name) << "half";
  auvmag::writeFileAtomically((dir / "out.txt").string(), [](std::ostream& out) { out << "b"; });
  for (const auto& name : stale) CHECK_FALSE(fs::exists(dir / name));
  for (const auto& name : kept) CHECK(fs::exists(dir / name));
  REQUIRE(entries(dir) == 1 + kept.size());
}
