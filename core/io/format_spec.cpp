#include "io/format_spec.hpp"

#include <nlohmann/json.hpp>

#include "common/error.hpp"
#include "common/text_position.hpp"
#include "io/csv_tokenizer.hpp"

namespace auvmag::io {
namespace {

constexpr std::array<std::string_view, kChannelCount> kNames = {
    "time", "lat",   "lon",   "depth", "altitude", "heading", "pitch",
    "roll", "mag_x", "mag_y", "mag_z", "line",     "temp",    "f_ref"};

using json = nlohmann::json;

// The DOM has no positions, so a bad key is located by its first quoted occurrence after the
// enclosing key (good enough for hand-written layout files).
class Locator {
 public:
  Locator(std::string_view text, const std::string& source) : text_(text), source_(source) {}

  [[noreturn]] void fail(const std::string& key, std::string_view after,
                         const std::string& what) const {
    std::size_t from = 0;
    if (!after.empty()) {
      const std::size_t a = text_.find("\"" + std::string(after) + "\"");
      if (a != std::string_view::npos) from = a;
    }
    std::size_t at = text_.find("\"" + key + "\"", from);
    if (at == std::string_view::npos) at = text_.find("\"" + key + "\"");
    std::size_t line = 0, col = 0;
    if (at != std::string_view::npos) lineColumnAt(text_, at, line, col);
    throw InputError(source_, line, col, "format file: key \"" + key + "\": " + what);
  }

 private:
  std::string_view text_;
  const std::string& source_;
};

char singleChar(const json& value, const std::string& key, const Locator& where,
                const std::string& allowed) {
  if (!value.is_string()) where.fail(key, "", "expected a one-character string");
  std::string s = value.get<std::string>();
  if (s == "tab" || s == "\\t") s = "\t";
  if (s.size() != 1 || allowed.find(s[0]) == std::string::npos)
    where.fail(key, "",
               "expected one of " + allowed + ", got \"" + value.get<std::string>() + "\"");
  return s[0];
}

double number(const json& value, const std::string& key, std::string_view parent,
              const Locator& where) {
  if (!value.is_number()) where.fail(key, parent, "expected a number");
  return value.get<double>();
}

void parseColumn(const json& value, const std::string& key, ColumnSpec& out, const Locator& where) {
  if (value.is_string()) {
    out.name = toLower(trim(value.get<std::string>()));
    if (out.name.empty()) where.fail(key, "columns", "empty column name");
    return;
  }
  if (!value.is_object())
    where.fail(key, "columns",
               "expected a column name or {\"name\": …, \"scale\": …, \"offset\": …}");
  bool has_name = false;
  for (const auto& [k, v] : value.items()) {
    if (k == "name") {
      if (!v.is_string()) where.fail(k, key, "expected a string");
      out.name = toLower(trim(v.get<std::string>()));
      has_name = !out.name.empty();
    } else if (k == "scale") {
      out.scale = number(v, k, key, where);
    } else if (k == "offset") {
      out.offset = number(v, k, key, where);
    } else if (k != "format" || key != "time") {
      where.fail(k, key, "unknown key (expected name, scale, offset)");
    }
  }
  if (!has_name) where.fail(key, "columns", "missing \"name\"");
}

TimeFormat timeFormat(const json& value, const Locator& where) {
  if (!value.is_string()) where.fail("format", "time", "expected \"unix\" or \"iso\"");
  const std::string s = toLower(value.get<std::string>());
  if (s == "unix") return TimeFormat::unix_seconds;
  if (s == "iso") return TimeFormat::iso8601;
  if (s == "auto") return TimeFormat::automatic;
  where.fail("format", "time", "expected \"unix\", \"iso\" or \"auto\", got \"" + s + "\"");
}

json parseJson(std::string_view text, const std::string& source) {
  try {
    return json::parse(text.begin(), text.end());
  } catch (const json::parse_error& e) {
    std::size_t line = 0, col = 0;
    lineColumnAt(text, e.byte > 0 ? e.byte - 1 : 0, line, col);
    std::string what = e.what();
    // Drop nlohmann's "[json.exception.parse_error.101] parse error at line 1, column 2: ".
    const std::size_t colon = what.find(": ");
    if (colon != std::string::npos) what = what.substr(colon + 2);
    throw InputError(source, line, col, "format file is not valid JSON: " + what);
  } catch (const json::exception& e) {
    // Raised while parsing (a number too large for a double): no byte position, but the
    // message quotes the literal, which locates it.
    std::string what = e.what();
    std::size_t line = 0, col = 0;
    const std::size_t open = what.find('\'');
    const std::size_t close = what.rfind('\'');
    if (open != std::string::npos && close > open) {
      const std::size_t at = text.find(what.substr(open + 1, close - open - 1));
      if (at != std::string_view::npos) lineColumnAt(text, at, line, col);
    }
    const std::size_t colon = what.find("] ");
    if (colon != std::string::npos) what = what.substr(colon + 2);
    throw InputError(source, line, col, "format file: " + what);
  }
}

// `named` marks the channels whose column the format file names.
using Named = std::array<bool, kChannelCount>;

void parseColumns(const json& value, const std::string& key, const Locator& where, FormatSpec& f,
                  Named& named) {
  if (!value.is_object()) where.fail(key, "", "expected an object of channel: column");
  for (const auto& [ckey, cvalue] : value.items()) {
    const auto channel = channelFromName(toLower(ckey));
    if (!channel)
      where.fail(ckey, "columns",
                 "not a docs/spec.md §1 channel (time, lat, lon, depth, "
                 "altitude, heading, pitch, roll, mag_x, mag_y, mag_z, line, temp, f_ref)");
    const auto i = static_cast<std::size_t>(*channel);
    ColumnSpec spec;
    parseColumn(cvalue, ckey, spec, where);
    f.columns[i] = spec;
    named[i] = true;
  }
}

void parseTime(const json& value, const std::string& key, const Locator& where, FormatSpec& f,
               Named& named) {
  auto& tc = f.columns[static_cast<std::size_t>(Channel::time)];
  if (value.is_object() && value.contains("format"))
    f.time_format = timeFormat(value["format"], where);
  if (value.is_string() || (value.is_object() && value.contains("name"))) {
    parseColumn(value, key, tc, where);
    named[0] = true;
  } else if (value.is_object()) {
    for (const auto& [k, v] : value.items()) {
      if (k == "scale")
        tc.scale = number(v, k, key, where);
      else if (k == "offset")
        tc.offset = number(v, k, key, where);
      else if (k != "format")
        where.fail(k, key, "unknown key (expected name, format, scale, offset)");
    }
  } else {
    where.fail(key, "", "expected a column name or {\"name\": …, \"format\": \"unix\"|\"iso\"}");
  }
}

// A channel renamed by the format file no longer answers to its docs/spec.md §1 name, and a
// custom name takes precedence over the docs/spec.md §1 name of another channel.
void resolveColumnNames(FormatSpec& f, const Named& named, const Locator& where) {
  for (std::size_t i = 0; i < kChannelCount; ++i) {
    if (!named[i]) continue;
    for (std::size_t j = 0; j < kChannelCount; ++j)
      if (j != i && !named[j] && f.columns[j].name == f.columns[i].name) f.columns[j].name.clear();
  }
  for (std::size_t i = 0; i < kChannelCount; ++i)
    for (std::size_t j = i + 1; j < kChannelCount; ++j)
      if (named[i] && named[j] && f.columns[i].name == f.columns[j].name)
        where.fail(
            std::string(kNames[j]), "columns",
            "column \"" + f.columns[j].name + "\" is already mapped to " + std::string(kNames[i]));
}

}  // namespace

std::string_view channelName(Channel channel) { return kNames[static_cast<std::size_t>(channel)]; }

std::optional<Channel> channelFromName(std::string_view name) {
  for (std::size_t i = 0; i < kChannelCount; ++i)
    if (kNames[i] == name) return static_cast<Channel>(i);
  return std::nullopt;
}

FormatSpec FormatSpec::spec() {
  FormatSpec f;
  for (std::size_t i = 0; i < kChannelCount; ++i) f.columns[i].name = std::string(kNames[i]);
  return f;
}

std::optional<Channel> FormatSpec::channelForColumn(std::string_view name) const {
  for (std::size_t i = 0; i < kChannelCount; ++i)
    if (columns[i].name == name) return static_cast<Channel>(i);
  return std::nullopt;
}

FormatSpec parseFormatSpec(std::string_view text, const std::string& source) {
  const json root = parseJson(text, source);
  const Locator where(text, source);
  if (!root.is_object()) throw InputError(source, 1, 1, "format file: expected a JSON object");

  FormatSpec f = FormatSpec::spec();
  f.source = source;
  Named named{};
  for (const auto& [key, value] : root.items()) {
    if (key == "columns") {
      parseColumns(value, key, where, f, named);
    } else if (key == "delimiter") {
      f.delimiter = singleChar(value, key, where, ",;\t| ");
    } else if (key == "decimal") {
      f.decimal = singleChar(value, key, where, ".,");
    } else if (key == "time") {
      parseTime(value, key, where, f, named);
    } else {
      where.fail(key, "", "unknown key (expected columns, delimiter, decimal, time)");
    }
  }
  if (f.delimiter != 0 && f.delimiter == f.decimal)
    where.fail("decimal", "",
               std::string("the decimal mark cannot be the delimiter '") + f.delimiter + "'");
  if (f.decimal == ',' && f.delimiter == 0) f.delimiter = ';';
  resolveColumnNames(f, named, where);
  return f;
}

}  // namespace auvmag::io
