#pragma once
// A folder of its own under the build's test-output for one test, emptied first so that a
// test never reads what an earlier run left there.

#include <filesystem>
#include <string>

namespace auvmag::testing {

inline std::filesystem::path freshOutputDir(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::path(AUVMAG_TEST_OUTPUT_DIR) / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace auvmag::testing
