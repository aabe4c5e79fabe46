// Line and field splitting: quotes, whitespace, CRLF, BOM, UTF-8 checks, block refills.
#include <catch2/catch.hpp>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "io/csv_tokenizer.hpp"
#include "test_output.hpp"

using namespace auvmag::io;

namespace {

std::vector<std::string> texts(std::string_view line, char delimiter) {
  std::vector<Field> fields;
  splitFields(line, delimiter, fields);
  std::vector<std::string> out;
  for (const Field& f : fields) out.push_back(unquote(f));
  return out;
}

}  // namespace

TEST_CASE("splitFields trims, unquotes and keeps quoted delimiters") {
  CHECK(texts(" a , b,c ", ',') == std::vector<std::string>{"a", "b", "c"});
  CHECK(texts("\"x, y\",\"say \"\"hi\"\"\", z", ',') ==
        std::vector<std::string>{"x, y", "say \"hi\"", "z"});
  CHECK(texts("1,,3,", ',') == std::vector<std::string>{"1", "", "3", ""});
  CHECK(texts("a\t b\t\tc", '\t') == std::vector<std::string>{"a", "b", "", "c"});
  CHECK(texts("", ',') == std::vector<std::string>{""});
}

TEST_CASE("detectDelimiter and findInvalidText") {
  CHECK(detectDelimiter("time,mag_x") == ',');
  CHECK(detectDelimiter("time;mag_x;mag_y") == ';');
  CHECK(detectDelimiter("time\tmag_x") == '\t');
  CHECK(detectDelimiter("\"a;b\",c") == ',');
  CHECK(detectDelimiter("time") == ',');
  CHECK(!findInvalidText("plain ASCII, Ørsted, 45°"));
  CHECK(findInvalidText("ab\xff").value() == 2);
  CHECK(findInvalidText(std::string_view("a\0b", 3)).value() == 1);
  CHECK(findInvalidText("\xC0\xAF").value() == 0);       // overlong '/'
  CHECK(findInvalidText("x\xED\xA0\x80").value() == 1);  // UTF-16 surrogate
  CHECK(findInvalidText("\xE2\x82").value() == 0);       // cut short
}

TEST_CASE("LineReader: BOM, CRLF, last line without newline") {
  LineReader r("\xEF\xBB\xBFh1\r\n\r\nlast");
  auto a = r.next();
  REQUIRE(a);
  CHECK(a->text == "h1");
  CHECK(a->number == 1);
  auto b = r.next();
  CHECK(b->text.empty());
  CHECK(b->has_newline);
  auto c = r.next();
  CHECK(c->text == "last");
  CHECK(c->number == 3);
  CHECK(!c->has_newline);
  CHECK(!r.next());
  CHECK(r.position() == 13);
}

TEST_CASE("LineReader streaming a file gives the same lines across block boundaries") {
  const std::string path = (auvmag::testing::freshOutputDir("io_blocks") / "blocks.txt").string();
  std::string text;
  for (int i = 0; text.size() < 9'500'000; ++i)
    text += std::string(static_cast<std::size_t>(i % 997), 'a' + i % 26) + (i % 3 ? "\r\n" : "\n");
  text += std::string(1000, 'z');
  {
    std::FILE* f = std::fopen(path.c_str(), "wb");
    REQUIRE(f);
    std::fwrite(text.data(), 1, text.size(), f);
    std::fclose(f);
  }
  std::FILE* f = std::fopen(path.c_str(), "rb");
  REQUIRE(f);
  LineReader streamed(f, path);
  LineReader memory(text);
  std::size_t lines = 0;
  while (true) {
    auto s = streamed.next();
    auto m = memory.next();
    REQUIRE(s.has_value() == m.has_value());
    if (!s) break;
    ++lines;
    REQUIRE(s->text == m->text);
    REQUIRE(s->number == m->number);
    REQUIRE(s->has_newline == m->has_newline);
  }
  std::fclose(f);
  CHECK(lines > 18'000);
  CHECK(streamed.position() == text.size());
  std::filesystem::remove(path);
}
