#include <set>
#include <string>
#include <vector>

#include "common/json_text.hpp"

namespace auvmag {

// On text a JSON parser accepted, so the structure is known good: only strings, brackets and
// commas matter. Keys are compared as written (an escaped and a plain spelling of one name
// differ), which is how every duplicate made by hand or by a careless writer looks.
std::size_t duplicateKeyAt(std::string_view text, std::string& key) {
  struct Frame {
    bool object = false;
    bool expect_key = false;
    std::set<std::string_view> keys;
  };
  std::vector<Frame> stack;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '"') {
      std::size_t j = i + 1;
      while (j < text.size() && text[j] != '"') j += text[j] == '\\' ? 2 : 1;
      if (!stack.empty() && stack.back().object && stack.back().expect_key) {
        const std::string_view name = text.substr(i + 1, j - i - 1);
        if (!stack.back().keys.insert(name).second) {
          key = std::string(name);
          return i;
        }
        stack.back().expect_key = false;
      }
      i = j;
    } else if (c == '{' || c == '[') {
      stack.push_back({c == '{', c == '{', {}});
    } else if ((c == '}' || c == ']') && !stack.empty()) {
      stack.pop_back();
    } else if (c == ',' && !stack.empty() && stack.back().object) {
      stack.back().expect_key = true;
    }
  }
  return std::string_view::npos;
}

}  // namespace auvmag
