#include "io/csv_tokenizer.hpp"

#include <fast_float/fast_float.h>

#include <cstring>
#include <system_error>

#include "common/error.hpp"

namespace auvmag::io {

bool parseWholeNumber(std::string_view text, double& out) {
  const char* first = text.data();
  const char* last = first + text.size();
  // fast_float, like from_chars, refuses a leading '+'.
  if (first < last && *first == '+') ++first;
  if (first == last) return false;
  const auto r = fast_float::from_chars(first, last, out);
  return r.ec == std::errc() && r.ptr == last;
}

namespace {

// Holds several lines of the longest allowed length, so that refills are rare and any accepted
// line fits in one block.
constexpr std::size_t kBlockBytes = 4 * kMaxLineBytes;

}  // namespace

LineReader::LineReader(std::string_view buffer) : data_(buffer) {}

LineReader::LineReader(std::FILE* file, std::string name)
    : file_(file), name_(std::move(name)), block_(new char[kBlockBytes]), eof_(false) {
  refill();
}

bool LineReader::refill() {
  if (eof_) return false;
  const std::size_t kept = data_.size() - pos_;
  std::memmove(block_.get(), data_.data() + pos_, kept);
  dropped_ += pos_;
  pos_ = 0;
  std::size_t size = kept;
  while (size < kBlockBytes) {
    const std::size_t got = std::fread(block_.get() + size, 1, kBlockBytes - size, file_);
    size += got;
    if (got == 0) {
      if (std::ferror(file_)) throw InputError(name_, line_ + 1, 0, "cannot read: I/O error");
      eof_ = true;
      break;
    }
  }
  data_ = std::string_view(block_.get(), size);
  return size > kept;
}

std::optional<TextLine> LineReader::next() {
  if (!started_) {
    started_ = true;
    while (data_.size() < 3 && refill()) {
    }
    if (data_.size() >= 3 && data_.compare(0, 3, "\xEF\xBB\xBF") == 0) pos_ = 3;
  }
  while (true) {
    const char* begin = data_.data() + pos_;
    const std::size_t remaining = data_.size() - pos_;
    const void* nl = remaining ? std::memchr(begin, '\n', remaining) : nullptr;
    TextLine line;
    std::size_t length = 0;
    if (nl) {
      length = static_cast<std::size_t>(static_cast<const char*>(nl) - begin);
      line.has_newline = true;
    } else if (remaining > kMaxLineBytes + 1) {
      length = remaining;  // no end in sight: refused below, without reading further
    } else if (!eof_) {
      refill();
      continue;
    } else if (remaining == 0) {
      return std::nullopt;
    } else {
      length = remaining;
    }
    line.number = ++line_;
    pos_ += length + (line.has_newline ? 1 : 0);
    if (length > 0 && begin[length - 1] == '\r') --length;
    if (length > kMaxLineBytes) {
      line.too_long = true;
      length = kMaxLineBytes;
    }
    line.text = std::string_view(begin, length);
    return line;
  }
}

namespace {

bool isBlank(char c) { return c == ' ' || c == '\t'; }

}  // namespace

std::string_view trim(std::string_view text) {
  std::size_t b = 0, e = text.size();
  while (b < e && isBlank(text[b])) ++b;
  while (e > b && isBlank(text[e - 1])) --e;
  return text.substr(b, e - b);
}

std::string toLower(std::string_view text) {
  std::string s(text);
  for (char& c : s)
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  return s;
}

void splitFields(std::string_view line, char delimiter, std::vector<Field>& fields) {
  fields.clear();
  const char* p = line.data();
  const char* const end = p + line.size();
  // A tab delimiter must not be eaten as surrounding whitespace.
  const bool tab_is_blank = delimiter != '\t';
  auto blank = [tab_is_blank](char c) { return c == ' ' || (tab_is_blank && c == '\t'); };
  while (true) {
    while (p < end && blank(*p)) ++p;
    Field field;
    if (p < end && *p == '"') {
      const char* q = ++p;
      while (q < end) {
        if (*q == '"') {
          if (q + 1 < end && q[1] == '"') {
            field.has_escaped_quote = true;
            q += 2;
            continue;
          }
          break;
        }
        ++q;
      }
      field.text = std::string_view(p, static_cast<std::size_t>(q - p));
      field.quoted = true;
      p = q < end ? q + 1 : q;
      // Anything between the closing quote and the delimiter is kept out of the value.
      while (p < end && *p != delimiter) ++p;
    } else {
      const char* q = p;
      while (q < end && *q != delimiter) ++q;
      const char* e = q;
      while (e > p && blank(e[-1])) --e;
      field.text = std::string_view(p, static_cast<std::size_t>(e - p));
      p = q;
    }
    fields.push_back(field);
    if (p >= end) break;
    ++p;  // the delimiter
  }
}

std::string csvCell(const std::string& text) {
  if (text.find_first_of(",\"\r\n") == std::string::npos) return text;
  std::string q = "\"";
  for (char c : text) {
    if (c == '"') q += '"';
    q += c;
  }
  return q + '"';
}

std::string unquote(const Field& field) {
  if (!field.has_escaped_quote) return std::string(field.text);
  std::string s;
  s.reserve(field.text.size());
  for (std::size_t i = 0; i < field.text.size(); ++i) {
    s += field.text[i];
    if (field.text[i] == '"' && i + 1 < field.text.size() && field.text[i + 1] == '"') ++i;
  }
  return s;
}

char detectDelimiter(std::string_view header_line) {
  std::size_t comma = 0, semicolon = 0, tab = 0;
  bool in_quotes = false;
  for (char c : header_line) {
    if (c == '"') in_quotes = !in_quotes;
    if (in_quotes) continue;
    comma += c == ',';
    semicolon += c == ';';
    tab += c == '\t';
  }
  if (comma >= semicolon && comma >= tab) return ',';
  return semicolon >= tab ? ';' : '\t';
}

std::optional<std::size_t> findInvalidText(std::string_view text) {
  const auto* s = reinterpret_cast<const unsigned char*>(text.data());
  const std::size_t n = text.size();
  std::size_t i = 0;
  while (i < n) {
    const unsigned char c = s[i];
    if (c == 0) return i;
    if (c < 0x80) {
      ++i;
      continue;
    }
    std::size_t len = 0;
    unsigned min = 0;
    if ((c & 0xE0) == 0xC0) {
      len = 2;
      min = 0x80;
    } else if ((c & 0xF0) == 0xE0) {
      len = 3;
      min = 0x800;
    } else if ((c & 0xF8) == 0xF0) {
      len = 4;
      min = 0x10000;
    } else {
      return i;
    }
    if (i + len > n) return i;
    unsigned code = c & (0x7F >> len);
    for (std::size_t k = 1; k < len; ++k) {
      if ((s[i + k] & 0xC0) != 0x80) return i;
      code = (code << 6) | (s[i + k] & 0x3F);
    }
    if (code < min || code > 0x10FFFF || (code >= 0xD800 && code <= 0xDFFF)) return i;
    i += len;
  }
  return std::nullopt;
}

}  // namespace auvmag::io
