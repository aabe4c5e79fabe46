// libFuzzer entry point for the dive-log reader. The input is split at lines "====" into
// parts: with two or more parts the first is a format file (JSON) and the others are CSV
// files; with one part it is one CSV file in the docs/spec.md §1 layout. A first line "!strict"
// turns on strict mode. Any auvmag::Error is an accepted outcome; anything else (a crash, a
// sanitizer report, another exception) is a bug.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "common/error.hpp"
#include "io/dive_log.hpp"

namespace {

std::vector<std::string_view> splitParts(std::string_view data) {
  constexpr std::string_view kMarker = "\n====\n";
  std::vector<std::string_view> parts;
  std::size_t from = 0;
  while (true) {
    const std::size_t at = data.find(kMarker, from);
    if (at == std::string_view::npos) break;
    parts.push_back(data.substr(from, at - from));
    from = at + kMarker.size();
  }
  parts.push_back(data.substr(from));
  return parts;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* bytes, std::size_t size) {
  std::string_view data(reinterpret_cast<const char*>(bytes), size);
  auvmag::io::ReadOptions options;
  constexpr std::string_view kStrict = "!strict\n";
  if (data.substr(0, kStrict.size()) == kStrict) {
    options.strict = true;
    data.remove_prefix(kStrict.size());
  }
  const std::vector<std::string_view> parts = splitParts(data);
  std::vector<auvmag::io::TextInput> files;
  const bool with_format = parts.size() >= 2;
  for (std::size_t i = with_format ? 1 : 0; i < parts.size(); ++i)
    files.push_back({"part" + std::to_string(i) + ".csv", parts[i]});
  const auvmag::io::TextInput format{"layout.json", parts[0]};
  try {
    const auvmag::io::DiveLog log = auvmag::io::readDiveLogFromBuffers(
        files, options, nullptr, with_format ? &format : nullptr);
    // The invariants every successful read promises.
    if (log.report.rows_skipped > log.report.rows_read) __builtin_trap();
    for (std::size_t i = 1; i < log.size(); ++i)
      if (!(log.time_s[i] > log.time_s[i - 1])) __builtin_trap();
    if (log.mag_x_nT.size() != log.size()) __builtin_trap();
    for (double h : log.heading_deg)
      if (h < 0 || h >= 360) __builtin_trap();
    (void)auvmag::io::summarize(log);
  } catch (const auvmag::Error&) {
  }
  return 0;
}
