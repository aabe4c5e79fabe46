#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <string>

#include "common/error.hpp"
#include "common/sha256.hpp"
#include "test_output.hpp"

namespace fs = std::filesystem;

// FIPS 180-2 appendix B (and NIST's example values): the empty message, "abc", the two-block
// 448-bit message and a million 'a'.
TEST_CASE("sha256Hex: the FIPS 180-2 test vectors") {
  REQUIRE(auvmag::sha256Hex("") ==
          "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  REQUIRE(auvmag::sha256Hex("abc") ==
          "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  REQUIRE(auvmag::sha256Hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq") ==
          "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
}

TEST_CASE("sha256FileHex: a million 'a', and a file longer than one read") {
  const fs::path dir = auvmag::testing::freshOutputDir("sha256");
  std::ofstream(dir / "a.txt", std::ios::binary) << std::string(1000000, 'a');
  REQUIRE(auvmag::sha256FileHex((dir / "a.txt").string()) ==
          "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
  std::string long_text;
  for (int i = 0; long_text.size() < 3'500'000; ++i) long_text += std::to_string(i) + "\n";
  std::ofstream(dir / "long.txt", std::ios::binary) << long_text;
  REQUIRE(auvmag::sha256FileHex((dir / "long.txt").string()) == auvmag::sha256Hex(long_text));
}

TEST_CASE("sha256FileHex: a missing file is an Error naming it") {
  REQUIRE_THROWS_WITH(auvmag::sha256FileHex("/no/such/file.csv"),
                      Catch::Contains("/no/such/file.csv"));
}
