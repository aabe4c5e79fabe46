// libFuzzer entry point for the JSON inputs beside the dive log: params.json and project files
// (issue 12). The first byte chooses the reader (even: params.json, odd: project file); the rest
// is the file's text. Any auvmag::Error is an accepted outcome; anything else (a crash, a
// sanitizer report, another exception) is a bug.
#include <cstddef>
#include <cstdint>
#include <string>

#include "calibration/params_json.hpp"
#include "common/error.hpp"
#include "project/project.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* bytes, std::size_t size) {
  if (size == 0) return 0;
  const std::string text(reinterpret_cast<const char*>(bytes) + 1, size - 1);
  try {
    if (bytes[0] % 2 == 0) {
      auvmag::calibration::parseParamsJson(text, "fuzz/params.json");
    } else {
      auvmag::project::parseProject(text, "/fuzz/project.json");
    }
  } catch (const auvmag::Error&) {
  }
  return 0;
}
