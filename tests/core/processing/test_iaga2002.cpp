// IAGA-2002 base-station records (tests/data/processing/base_linear.iaga, hand-written after
// the INTERMAGNET format description) and the external-field correction they give: a known
// linear drift of 0.5 nT/min is removed exactly.
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "common/error.hpp"
#include "common/time.hpp"
#include "processing/iaga2002.hpp"

using namespace auvmag::processing;

namespace {
const std::string kFile = std::string(AUVMAG_TEST_DATA_DIR) + "/processing/base_linear.iaga";
const double kStart = *auvmag::parseIsoTime("2024-05-01T09:00:00Z");
}  // namespace

TEST_CASE("iaga2002: the header, the elements and the missing values") {
  const BaseStationSeries s = readIaga2002(kFile);
  CHECK(s.station == "TST");
  CHECK(s.components == "XYZF");
  REQUIRE(s.time_s.size() == 11);
  CHECK(s.time_s[0] == kStart);
  CHECK(s.time_s[10] == kStart + 600);
  for (std::size_t k = 0; k < 11; ++k) {
    INFO("record " << k);
    // 09:04 has F = 99999 (missing): F comes from |XYZ| (Z rounded to 0.01 nT: ±0.01 nT).
    CHECK(s.total_nT[k] ==
          Approx(47000.0 + 0.5 * static_cast<double>(k)).margin(k == 4 ? 0.01 : 1e-9));
  }
}

TEST_CASE("iaga2002: a linear drift is removed exactly, outside the span is NaN") {
  const BaseStationSeries s = readIaga2002(kFile);
  // Survey samples every 7.3 s from 09:01 to 09:09, plus two outside the records.
  std::vector<double> t;
  for (double x = 60; x <= 540; x += 7.3) t.push_back(kStart + x);
  t.push_back(kStart - 10);
  t.push_back(kStart + 700);
  const ExternalCorrection c = externalCorrection(s, t);
  // Mean over the records within the survey span (09:01..09:08, F 47000.5..47004.0).
  CHECK(c.mean_nT == Approx(47002.25).margin(0.002));
  for (std::size_t i = 0; i + 2 < t.size(); ++i) {
    const double drift = 0.5 * (t[i] - kStart) / 60.0;
    INFO("t = " << t[i] - kStart << " s");
    // A survey whose field is 48000 + drift is left at a constant once the variation is off.
    const double corrected = (48000.0 + drift) - c.variation_nT[i];
    CHECK(corrected == Approx(48000.0 + (c.mean_nT - 47000.0)).margin(0.003));
  }
  CHECK(std::isnan(c.variation_nT[t.size() - 2]));
  CHECK(std::isnan(c.variation_nT[t.size() - 1]));
  CHECK(c.outside == 2);
  CHECK(c.warnings.size() == 1);
}

TEST_CASE("iaga2002: malformed files are refused with file, line and column") {
  const std::string head =
      " Format                 IAGA-2002                                    |\n"
      "DATE       TIME         DOY     TSTX      TSTY      TSTZ      TSTF   |\n";
  auto fails = [](const std::string& text, std::size_t line, std::size_t column) {
    try {
      parseIaga2002(text, "b.iaga");
    } catch (const auvmag::InputError& e) {
      INFO(e.what());
      CHECK(e.file() == "b.iaga");
      CHECK(e.line() == line);
      CHECK(e.column() == column);
      return;
    }
    FAIL("no InputError for:\n" << text);
  };
  fails(head + "2024-05-01 09:00:00.000 122  23000.00    800.00  40980.00\n", 3, 50);
  fails(head + "2024-05-01 09:00:00.000 122  23000.00    8x0.00  40980.00  47000.00\n", 3, 42);
  fails(head + "2024-05-01 25:00:00.000 122  23000.00    800.00  40980.00  47000.00\n", 3, 1);
  fails(head + "2024-05-01 09:01:00.000 122  1 2 3 4\n2024-05-01 09:00:00.000 122  1 2 3 4\n", 4,
        1);
  fails("2024-05-01 09:00:00.000 122  1 2 3 4\n", 1, 1);
  fails(" Format IAGA-2002 |\nDATE       TIME         DOY     TSTD      TSTI   |\n", 2, 33);
  CHECK_THROWS_AS(parseIaga2002(head, "b.iaga"), auvmag::InputError);
}
