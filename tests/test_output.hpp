#pragma once
// A folder of its own under the build's test-output for one test, emptied first so that a
// test never reads what an earlier run left there; and a file's whole text, for the tests that
// compare what was written.

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace auvmag::testing {

inline std::filesystem::path freshOutputDir(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::path(AUVMAG_TEST_OUTPUT_DIR) / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

/// The file's bytes as a string (empty when it cannot be opened).
inline std::string fileText(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

}  // namespace auvmag::testing
