#include <algorithm>
#include <catch2/catch.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/parallel.hpp"

using auvmag::parallelPieces;

TEST_CASE("parallelPieces covers every index once, in pieces of the size asked") {
  for (const std::size_t n : {0u, 1u, 7u, 100u, 1001u}) {
    std::vector<int> seen(n, 0);
    std::vector<std::size_t> lengths(n + 1, 0);
    parallelPieces(n, 10, [&](std::size_t begin, std::size_t end) {
      // Each piece writes only its own elements: no two threads touch the same one.
      for (std::size_t i = begin; i < end; ++i) ++seen[i];
      lengths[begin] = end - begin;
    });
    INFO("n = " << n);
    CHECK(std::count(seen.begin(), seen.end(), 1) == static_cast<long>(n));
    for (std::size_t begin = 0; begin < n; begin += 10)
      CHECK(lengths[begin] == std::min<std::size_t>(10, n - begin));
  }
}

TEST_CASE("parallelPieces rethrows the exception of the lowest piece that threw") {
  // Pieces 3 and 7 throw; a sequential loop meets piece 3 first, and every piece below it ran.
  std::vector<int> ran(10, 0);
  try {
    parallelPieces(100, 10, [&](std::size_t begin, std::size_t) {
      ran[begin / 10] = 1;
      if (begin == 30 || begin == 70) throw std::runtime_error("piece " + std::to_string(begin));
    });
    FAIL("no exception");
  } catch (const std::runtime_error& e) {
    CHECK(std::string(e.what()) == "piece 30");
  }
  CHECK(ran[0] + ran[1] + ran[2] + ran[3] == 4);
}
