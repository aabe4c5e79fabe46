// Outputs are never written over inputs or over each other (issue 12 cases 1 and 2): the
// same file is recognised through "./", "..", symbolic and hard links.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>

#include "common/error.hpp"
#include "common/path_guard.hpp"
#include "test_output.hpp"

namespace fs = std::filesystem;
using auvmag::requireDistinctPaths;
using auvmag::sameFile;
using Catch::Matchers::Contains;

TEST_CASE("sameFile sees one file through relative spellings and links") {
  const fs::path dir = auvmag::testing::freshOutputDir("path_guard");
  const fs::path log = dir / "v.csv";
  std::ofstream(log) << "time,mag_x,mag_y,mag_z\n";
  fs::create_directories(dir / "sub");
  fs::create_symlink(log, dir / "link.csv");
  fs::create_hard_link(log, dir / "hard.csv");
  CHECK(sameFile(log.string(), (dir / "sub" / ".." / "v.csv").string()));
  CHECK(sameFile(log.string(), (dir / "." / "v.csv").string()));
  CHECK(sameFile(log.string(), (dir / "link.csv").string()));
  CHECK(sameFile(log.string(), (dir / "hard.csv").string()));
  CHECK_FALSE(sameFile(log.string(), (dir / "other.csv").string()));
  // Two outputs not written yet are compared by their resolved path.
  CHECK(sameFile((dir / "new.tif").string(), (dir / "sub" / ".." / "new.tif").string()));
  CHECK_FALSE(sameFile((dir / "new.tif").string(), (dir / "new.gpkg").string()));
}

TEST_CASE("requireDistinctPaths names both files and refuses as a usage error") {
  const fs::path dir = auvmag::testing::freshOutputDir("path_guard_require");
  const std::string log = (dir / "v.csv").string();
  std::ofstream(log) << "x\n";
  CHECK_NOTHROW(requireDistinctPaths({{log, "LOG"}, {"", "--format"}},
                                     {{(dir / "p.csv").string(), "--out"}, {"", "--json"}}));
  CHECK_THROWS_AS(requireDistinctPaths({{log, "LOG"}}, {{log, "--out"}}), auvmag::UsageError);
  CHECK_THROWS_WITH(
      requireDistinctPaths({{log, "LOG"}}, {{(dir / "." / "v.csv").string(), "--out"}}),
      Contains("is the same file as the input LOG '" + log + "'"));
  const std::string tif = (dir / "g.tif").string();
  CHECK_THROWS_WITH(requireDistinctPaths({}, {{tif, "--out"}, {tif, "--gpkg"}}),
                    "--out '" + tif + "' and --gpkg '" + tif +
                        "' name the same file: one product would replace the other; give each "
                        "its own name");
}
