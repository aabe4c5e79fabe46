// The igrfNNcoeffs.txt parser: the compiled-in table, a file on disk, and malformed tables
// that must be refused with the line and column of the fault.
#include <catch2/catch.hpp>
#include <fstream>
#include <sstream>
#include <string>

#include "common/error.hpp"
#include "geomag/coefficients.hpp"
#include "geomag/igrf.hpp"

using auvmag::InputError;
using auvmag::geomag::coefficientIndex;
using auvmag::geomag::Igrf;
using auvmag::geomag::parseCoefficientTable;

namespace {

// A degree-2 table in the release layout (values from igrf14coeffs.txt, 2020 and 2025).
const std::string kSmall =
    "# test table\n"
    "c/s deg ord DGRF IGRF SV\n"
    "g/h n m 2020.0 2025.0 2025-30\n"
    "g  1  0 -29403.41 -29350.0 12.6\n"
    "g  1  1  -1451.37  -1410.3 10.0\n"
    "h  1  1   4653.35   4545.5 -21.5\n"
    "g  2  0  -2499.78  -2556.2 -11.2\n"
    "g  2  1   2981.96   2950.9 -5.3\n"
    "h  2  1  -2991.72  -3133.6 -27.3\n"
    "g  2  2   1676.85   1648.7 8.3\n"
    "h  2  2   -734.62   -814.2 -11.1\n";

// Replaces line `line_no` (1-based) of kSmall.
std::string withLine(int line_no, const std::string& replacement) {
  std::istringstream in(kSmall);
  std::string out, line;
  for (int i = 1; std::getline(in, line); ++i) out += (i == line_no ? replacement : line) + "\n";
  return out;
}

void expectInputError(const std::string& text, std::size_t line, std::size_t column,
                      const std::string& reason_part) {
  try {
    parseCoefficientTable(text, "bad.txt");
    FAIL("accepted a malformed table");
  } catch (const InputError& e) {
    INFO(e.what());
    CHECK(e.file() == "bad.txt");
    CHECK(e.line() == line);
    CHECK(e.column() == column);
    CHECK_THAT(e.reason(), Catch::Matchers::Contains(reason_part));
  }
}

}  // namespace

TEST_CASE("the compiled-in IGRF-14 table is the release file") {
  const auto table = parseCoefficientTable(auvmag::geomag::igrf14TableText(), "IGRF-14");
  REQUIRE(table.epochs_yr.size() == 26);
  CHECK(table.epochs_yr.front() == 1900.0);
  CHECK(table.epochs_yr.back() == 2025.0);
  CHECK(table.sv_end_yr == 2030.0);
  CHECK(table.degree == 13);
  // First and last rows of igrf14coeffs.txt.
  CHECK(table.g_nT[0][coefficientIndex(1, 0)] == -31543.0);
  CHECK(table.g_nT[25][coefficientIndex(1, 0)] == -29350.0);
  CHECK(table.g_sv_nT_per_yr[coefficientIndex(1, 0)] == 12.6);
  CHECK(table.h_nT[20][coefficientIndex(13, 13)] == -0.9);
  CHECK(table.h_nT[25][coefficientIndex(13, 13)] == -0.5);
  // Equal to the copy that is installed next to the binaries.
  std::ifstream in(AUVMAG_TEST_DATA_DIR "/../../resources/igrf14coeffs.txt", std::ios::binary);
  REQUIRE(in.good());
  std::ostringstream file;
  file << in.rdbuf();
  CHECK(file.str() == std::string(auvmag::geomag::igrf14TableText()));
  CHECK(file.str().size() == 42411);
}

TEST_CASE("fromFile reads a table and fromText evaluates it like the compiled-in one") {
  const Igrf from_file = Igrf::fromFile(AUVMAG_TEST_DATA_DIR "/../../resources/igrf14coeffs.txt");
  const auto a = from_file.field({43.0, 6.0, -100.0}, 2024.5);
  const auto b = Igrf::igrf14().field({43.0, 6.0, -100.0}, 2024.5);
  CHECK(a.total_nT == b.total_nT);
  CHECK_THROWS_AS(Igrf::fromFile("/nonexistent/igrf.txt"), auvmag::Error);

  // A degree-2 model: 2030 is the end of the SV column, and its coefficients are 2025 + 5·SV.
  const Igrf small = Igrf::fromText(kSmall, "small.txt");
  CHECK(small.firstYear() == 2020.0);
  CHECK(small.lastYear() == 2030.0);
  CHECK(small.coefficients(2030.0).g_nT[coefficientIndex(2, 2)] == Approx(1648.7 + 5 * 8.3));
  CHECK(small.coefficients(2030.0).degree == 2);
  CHECK_THROWS_WITH(
      small.field({0, 0, 0}, 2019.0),
      Catch::Matchers::EndsWith("small.txt, valid from 2020-01-01T00:00:00.000Z to "
                                "2030-01-01T00:00:00.000Z (decimal years 2020.0 to 2030.0)"));
}

TEST_CASE("malformed tables name line and column") {
  expectInputError(withLine(5, "g  1  1  -1451.37  -14x0.3 10.0"), 5, 20,
                   "not a number: '-14x0.3'");
  expectInputError(withLine(5, "g  1  1  -1451.37  -1410.3"), 5, 27, "expected 3 values, found 2");
  expectInputError(withLine(5, "g  1  1  -1451.37  -1410.3 10.0 7"), 5, 33,
                   "expected 3 values, found 4");
  expectInputError(withLine(5, "g 14  1  -1451.37  -1410.3 10.0"), 5, 3, "degree");
  expectInputError(withLine(5, "g  1  2  -1451.37  -1410.3 10.0"), 5, 7, "order");
  expectInputError(withLine(6, "h  1  0   4653.35   4545.5 -21.5"), 6, 7, "order");
  expectInputError(withLine(6, "x  1  1   4653.35   4545.5 -21.5"), 6, 1, "found 'x'");
  expectInputError(withLine(6, "g  1  0   4653.35   4545.5 -21.5"), 6, 1,
                   "duplicate coefficient g(1,0) (first on line 4)");
  expectInputError(withLine(3, "g/h n m 2020.0 2020.0 2025-30"), 3, 16, "epochs must increase");
  expectInputError(withLine(3, "g/h n m 2020.0 2025.0 2020-25"), 3, 23,
                   "does not start at the last epoch");
  expectInputError(withLine(3, "g/h n m 2020.0 abc 2025-30"), 3, 16, "found 'abc'");
  expectInputError(withLine(3, "# no header"), 4, 1, "before the 'g/h n m' header");
  expectInputError(withLine(9, "# h(2,1) dropped"), 0, 0, "missing coefficient h(2,1)");
  expectInputError("# only comments\n", 1, 0, "no 'g/h n m' header");
  expectInputError("g/h n m 2020.0\n", 1, 0, "no coefficient rows");
  // Igrf::fromText reports the same error.
  CHECK_THROWS_AS(Igrf::fromText(withLine(7, "g  2  0  -2499.78  nan -11.2"), "bad.txt"),
                  InputError);
}
