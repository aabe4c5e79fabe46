// FitSampler: a pick's fitted samples and, with the low-pass, the run-in the filter needs on
// either side, cut at the survey's time gaps as lowPassSegments cuts the log.
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "common/error.hpp"
#include "targets/fit_samples.hpp"

using auvmag::processing::FilterOptions;
using auvmag::processing::ProcessedSurvey;
using auvmag::targets::FitSampler;

namespace {

/// 400 samples at 10 Hz along east (0.15 m apart), a 3 s gap after sample 199.
struct Track {
  ProcessedSurvey survey;
  std::vector<double> east_m, north_m, field;
  Track() {
    for (int i = 0; i < 400; ++i) {
      survey.time_s.push_back(0.1 * i + (i >= 200 ? 3.0 : 0.0));
      survey.depth_m.push_back(27);
      east_m.push_back(0.15 * i);
      north_m.push_back(0);
      field.push_back(i);
    }
  }
};

std::vector<std::size_t> range(std::size_t begin, std::size_t end) {
  std::vector<std::size_t> v;
  for (std::size_t i = begin; i < end; ++i) v.push_back(i);
  return v;
}

}  // namespace

TEST_CASE("the run-in is 1.5 periods of the cutoff either side, not fitted, cut at a gap") {
  const Track t;
  FilterOptions lowpass;
  lowpass.lowpass_Hz = 0.32;  // 1.5 periods: 4.69 s, 46 samples
  const FitSampler sampler(t.survey, t.east_m, t.north_m, t.field, lowpass);
  auto s = sampler.samples(range(100, 120));
  CHECK(s.lowpass.lowpass_Hz == 0.32);
  CHECK(s.lowpass.order == 3);
  REQUIRE(s.size() == 20 + 2 * 46);
  CHECK(s.anomaly_nT.front() == 54);
  CHECK(s.anomaly_nT.back() == 165);
  CHECK(s.time_s.front() == Approx(5.4));
  std::size_t fitted = 0;
  for (std::size_t k = 0; k < s.size(); ++k) {
    const bool inside = s.anomaly_nT[k] >= 100 && s.anomaly_nT[k] < 120;
    CHECK((s.fitted[k] == 1) == inside);
    fitted += s.fitted[k];
  }
  CHECK(fitted == 20);
  s = sampler.samples(range(180, 190));
  CHECK(s.anomaly_nT.front() == 134);
  CHECK(s.anomaly_nT.back() == 199);  // not across the gap to 200
  // Two stretches whose run-ins meet are one; the samples between them are run-in.
  s = sampler.samples({10, 11, 12, 90, 91});
  CHECK(s.size() == 138);  // 0..137
  CHECK(s.anomaly_nT.back() == 137);
}

TEST_CASE("without a low-pass only the fitted samples are there") {
  const Track t;
  FilterOptions none;
  none.lowpass_Hz = 0;
  const FitSampler sampler(t.survey, t.east_m, t.north_m, t.field, none);
  const auto s = sampler.samples({5, 6, 7, 300});
  CHECK(s.lowpass.lowpass_Hz == 0);
  REQUIRE(s.size() == 4);
  CHECK(s.anomaly_nT[3] == 300);
  CHECK(s.fitted == std::vector<std::uint8_t>{1, 1, 1, 1});
}

TEST_CASE("a cutoff at or above the survey's Nyquist frequency is refused") {
  const Track t;
  FilterOptions high;
  high.lowpass_Hz = 6;
  CHECK_THROWS_WITH(FitSampler(t.survey, t.east_m, t.north_m, t.field, high),
                    Catch::Contains("not below the survey's Nyquist frequency 5.000 Hz"));
}
