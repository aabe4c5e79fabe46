#include "common/path_guard.hpp"

#include <filesystem>
#include <system_error>

#include "common/error.hpp"

namespace fs = std::filesystem;

namespace auvmag {

bool sameFile(const std::string& a, const std::string& b) {
  std::error_code ec_a, ec_b;
  if (fs::exists(a, ec_a) && fs::exists(b, ec_b)) {
    std::error_code ec;
    const bool same = fs::equivalent(a, b, ec);
    if (!ec) return same;
  }
  std::error_code ec;
  const fs::path ca = fs::weakly_canonical(fs::absolute(a, ec), ec);
  const fs::path cb = fs::weakly_canonical(fs::absolute(b, ec), ec);
  return ca == cb;
}

void requireDistinctPaths(const std::vector<NamedPath>& inputs,
                          const std::vector<NamedPath>& outputs) {
  const auto quoted = [](const NamedPath& p) { return p.role + " '" + p.path + "'"; };
  for (std::size_t i = 0; i < outputs.size(); ++i) {
    const NamedPath& out = outputs[i];
    if (out.path.empty()) continue;
    for (const NamedPath& in : inputs) {
      if (in.path.empty() || !sameFile(out.path, in.path)) continue;
      throw UsageError(quoted(out) + " is the same file as the input " + quoted(in) +
                       ": writing it would destroy the input; name another output");
    }
    for (std::size_t j = 0; j < i; ++j) {
      if (outputs[j].path.empty() || !sameFile(out.path, outputs[j].path)) continue;
      throw UsageError(quoted(outputs[j]) + " and " + quoted(out) +
                       " name the same file: one product would replace the other; give each "
                       "its own name");
    }
  }
}

}  // namespace auvmag
