#pragma once
// The reader of project.json's structured sections (cleaning, target_detection): typed values
// with range checks, each error an InputError at the key's line and column naming its path.

#include <cstddef>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "common/error.hpp"
#include "common/text_position.hpp"

namespace auvmag::project {

/// Reads one object of a project's section, naming keys by their path
/// ("cleaning.masks[1].end_s", "target_detection.reviews[0].review") with the file's line and
/// column.
class KeyReader {
 public:
  /// `text` and `file` are the whole file's; `section` is the top-level key the object is
  /// the value of, where the search for a key's place starts.
  KeyReader(const std::string& text, const std::string& file, const std::string& section)
      : text_(text), file_(file), section_(section) {}

  [[noreturn]] void bad(const std::string& key, const std::string& what) const {
    std::size_t line = 0, column = 0;
    place(key, line, column);
    throw InputError(file_, line, column, "key \"" + key + "\": " + what);
  }

  void onlyKeys(const nlohmann::json& o, const std::string& key,
                const std::set<std::string>& ok) const {
    if (!o.is_object()) bad(key, "expected an object");
    for (const auto& item : o.items()) {
      if (ok.count(item.key())) continue;
      std::string list;
      for (const auto& a : ok) list += (list.empty() ? "" : ", ") + a;
      bad(join(key, item.key()), "unknown key (expected one of: " + list + ")");
    }
  }

  double number(const nlohmann::json& o, const std::string& key, const char* name, double fallback,
                double min, double max) const {
    if (!o.contains(name)) return fallback;
    if (!o[name].is_number()) bad(join(key, name), "expected a number");
    const double v = o[name].get<double>();
    if (!(v >= min && v <= max)) {
      std::ostringstream s;
      s << "must be between " << min << " and " << max;
      bad(join(key, name), s.str());
    }
    return v;
  }

  /// A whole number in [min, max].
  std::size_t count(const nlohmann::json& o, const std::string& key, const char* name,
                    std::size_t fallback, std::size_t min, std::size_t max) const {
    const double v = number(o, key, name, static_cast<double>(fallback), static_cast<double>(min),
                            static_cast<double>(max));
    if (v != static_cast<double>(static_cast<std::size_t>(v)))
      bad(join(key, name), "expected a whole number");
    return static_cast<std::size_t>(v);
  }

  bool boolean(const nlohmann::json& o, const std::string& key, const char* name,
               bool fallback) const {
    if (!o.contains(name)) return fallback;
    if (!o[name].is_boolean()) bad(join(key, name), "expected true or false");
    return o[name].get<bool>();
  }

  /// A range end: null or absent is unbounded.
  double end(const nlohmann::json& o, const std::string& key, const char* name,
             double unbounded) const {
    if (!o.contains(name) || o[name].is_null()) return unbounded;
    return number(o, key, name, unbounded, -1e300, 1e300);
  }

  std::string string(const nlohmann::json& o, const std::string& key, const char* name,
                     const std::string& fallback) const {
    if (!o.contains(name)) return fallback;
    if (!o[name].is_string()) bad(join(key, name), "expected a string");
    return o[name].get<std::string>();
  }

  template <class Enum>
  Enum choice(const nlohmann::json& o, const std::string& key, const char* name, Enum fallback,
              std::initializer_list<std::pair<const char*, Enum>> names) const {
    if (!o.contains(name)) return fallback;
    const std::string v = string(o, key, name, "");
    std::string list;
    for (const auto& [text, value] : names) {
      if (v == text) return value;
      list += std::string(list.empty() ? "\"" : " | \"") + text + "\"";
    }
    bad(join(key, name), "expected " + list + ", not \"" + v + "\"");
  }

  std::vector<double> times(const nlohmann::json& o, const std::string& key,
                            const char* name) const {
    std::vector<double> out;
    if (!o.contains(name)) return out;
    if (!o[name].is_array()) bad(join(key, name), "expected a list of Unix times (s)");
    for (const auto& v : o[name]) {
      if (!v.is_number()) bad(join(key, name), "expected a list of Unix times (s)");
      out.push_back(v.get<double>());
    }
    return out;
  }

  static std::string join(const std::string& parent, const std::string& key) {
    return parent.empty() ? key : parent + "." + key;
  }

 private:
  // The key's place in the text: after the section's own key, the (index + 1)-th
  // occurrence of its last name when the path goes through a list element ("masks[2].end_s"
  // is the third "end_s" when every mask has one), else the first. The DOM keeps no
  // positions; this finds the key in every file a person or the workstation writes.
  void place(const std::string& key, std::size_t& line, std::size_t& column) const {
    std::size_t from = text_.find("\"" + section_ + "\"");
    if (from == std::string::npos) from = 0;
    const std::size_t dot = key.rfind('.');
    const std::string leaf = key.substr(dot == std::string::npos ? 0 : dot + 1);
    const std::string name = "\"" + leaf.substr(0, leaf.find('[')) + "\"";
    std::size_t skip = 0;
    const std::size_t open = key.rfind('[', dot == std::string::npos ? std::string::npos : dot);
    if (open != std::string::npos) skip = std::stoul(key.substr(open + 1));
    std::size_t at = text_.find(name, from), first = at;
    for (std::size_t k = 0; k < skip && at != std::string::npos; ++k) at = text_.find(name, at + 1);
    if (at == std::string::npos) at = first;
    if (at != std::string::npos) lineColumnAt(text_, at, line, column);
  }

  const std::string& text_;
  const std::string& file_;
  std::string section_;
};

}  // namespace auvmag::project
