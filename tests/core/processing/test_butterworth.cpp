// The zero-phase Butterworth low-pass against known truth: coefficients by hand (and scipy's
// butter() where it has a closed form), the analytic |H|² of the forward-backward pass on
// pure tones, the edges on constants and ramps, symmetry (zero phase) and gap splitting.
#include <catch2/catch.hpp>
#include <cmath>
#include <complex>
#include <vector>

#include "common/units.hpp"
#include "processing/butterworth.hpp"

using namespace auvmag::processing;
using auvmag::kPi;

namespace {

std::vector<double> times(std::size_t n, double rate_Hz, double t0 = 1.7e9) {
  std::vector<double> t(n);
  for (std::size_t i = 0; i < n; ++i) t[i] = t0 + static_cast<double>(i) / rate_Hz;
  return t;
}

// Amplitude and phase of a tone of frequency f in x[first, last) by least squares on sin/cos.
std::pair<double, double> toneFit(const std::vector<double>& t, const std::vector<double>& x,
                                  double f, std::size_t first, std::size_t last) {
  double ss = 0, cc = 0, sc = 0, xs = 0, xc = 0;
  for (std::size_t i = first; i < last; ++i) {
    const double w = 2 * kPi * f * (t[i] - t[0]);
    const double s = std::sin(w), c = std::cos(w);
    ss += s * s, cc += c * c, sc += s * c, xs += x[i] * s, xc += x[i] * c;
  }
  const double det = ss * cc - sc * sc;
  const double a = (xs * cc - xc * sc) / det, b = (xc * ss - xs * sc) / det;
  return {std::hypot(a, b), std::atan2(b, a)};
}

}  // namespace

TEST_CASE("butterworth: order 1 and 2 coefficients equal the bilinear formulas") {
  const double fs = 10, fc = 0.3;
  const double k = std::tan(kPi * fc / fs);
  const auto s1 = butterworthLowPass(1, fc, fs);
  REQUIRE(s1.size() == 1);
  CHECK(s1[0].b0 == Approx(k / (1 + k)).epsilon(1e-14));
  CHECK(s1[0].b1 == Approx(k / (1 + k)).epsilon(1e-14));
  CHECK(s1[0].a1 == Approx((k - 1) / (k + 1)).epsilon(1e-14));
  CHECK(s1[0].b2 == 0.0);
  CHECK(s1[0].a2 == 0.0);

  const auto s2 = butterworthLowPass(2, fc, fs);
  REQUIRE(s2.size() == 1);
  const double d = 1 + std::sqrt(2.0) * k + k * k;
  CHECK(s2[0].b0 == Approx(k * k / d).epsilon(1e-13));
  CHECK(s2[0].b1 == Approx(2 * k * k / d).epsilon(1e-13));
  CHECK(s2[0].a1 == Approx(2 * (k * k - 1) / d).epsilon(1e-13));
  CHECK(s2[0].a2 == Approx((1 - std::sqrt(2.0) * k + k * k) / d).epsilon(1e-13));

  // scipy.signal.butter(2, 0.5) (cutoff at half Nyquist): b = [0.29289322, 0.58578644,
  // 0.29289322], a = [1, 0, 0.17157288] (k = tan(π/4) = 1: b0 = 1/(2+√2), a2 = (2−√2)/(2+√2)).
  const auto h = butterworthLowPass(2, 2.5, 10);
  CHECK(h[0].b0 == Approx(0.29289322).epsilon(1e-8));
  CHECK(h[0].b1 == Approx(0.58578644).epsilon(1e-8));
  CHECK(h[0].a1 == Approx(0.0).margin(1e-15));
  CHECK(h[0].a2 == Approx(0.17157288).epsilon(1e-7));
}

TEST_CASE("butterworth: the cascade has the analytic Butterworth magnitude") {
  for (int order : {1, 2, 3, 4, 5, 8}) {
    const auto sec = butterworthLowPass(order, 0.3, 10);
    CHECK(sec.size() == static_cast<std::size_t>((order + 1) / 2));
    for (double f : {0.0, 0.1, 0.3, 1.0, 2.0, 4.0}) {
      std::complex<double> h = 1.0;
      const std::complex<double> z1 = std::polar(1.0, -2 * kPi * f / 10);
      for (const auto& s : sec) {
        h *= (s.b0 + s.b1 * z1 + s.b2 * z1 * z1) / (1.0 + s.a1 * z1 + s.a2 * z1 * z1);
      }
      INFO("order " << order << " f " << f);
      CHECK(std::abs(h) == Approx(butterworthGain(order, 0.3, 10, f)).epsilon(1e-9).margin(1e-14));
    }
    CHECK(butterworthGain(order, 0.3, 10, 0.3) == Approx(1 / std::sqrt(2.0)));
  }
  CHECK(filtfiltPadding(butterworthLowPass(3, 0.3, 10)) == 12);  // scipy: 3 × (2·2 + 1 − 1)
  CHECK(filtfiltPadding(butterworthLowPass(4, 0.3, 10)) == 15);
  CHECK_THROWS(butterworthLowPass(3, 5.0, 10));
  CHECK_THROWS(butterworthLowPass(0, 0.3, 10));
}

TEST_CASE("butterworth: a tone below the cutoff passes unchanged and in phase") {
  const std::size_t n = 3000;
  const auto t = times(n, 10);
  const double f = 0.05;  // 20 s period: a 30 m anomaly at 1.5 m/s
  std::vector<double> x(n);
  for (std::size_t i = 0; i < n; ++i)
    x[i] = 48000 + 20 * std::sin(2 * kPi * f * (t[i] - t[0]) + 0.4);
  FilterOptions o;
  FilterReport rep;
  const auto y = lowPassSegments(t, x, o, &rep);
  CHECK(rep.sample_rate_Hz == Approx(10.0));
  CHECK(rep.filtered_segments == 1);
  const auto [amp, phase] = toneFit(t, y, f, 0, n);
  const double expected = butterworthGain(3, 0.3, 10, f) * butterworthGain(3, 0.3, 10, f);
  CHECK(std::abs(amp / 20 - 1) < 0.005);
  CHECK(amp / 20 == Approx(expected).epsilon(1e-4));
  CHECK(phase == Approx(0.4).margin(1e-4));
  // Peaks at the same samples as the input (zero phase), edges included.
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const bool peak_x = x[i] > x[i - 1] && x[i] >= x[i + 1];
    if (peak_x) CHECK((y[i] >= y[i - 1] && y[i] >= y[i + 1]));
  }
  // Within 0.5 % of the 20 nT amplitude at every sample 5 s or more from an edge. At the
  // edges the odd reflection keeps value and slope but flips the curvature, so a tone caught
  // near its crest is off by up to ~2.5 % over the first seconds (as scipy's filtfilt).
  double max_err = 0, max_edge_err = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double e = std::abs(y[i] - x[i]);
    (i < 50 || i >= n - 50 ? max_edge_err : max_err) =
        std::max(i < 50 || i >= n - 50 ? max_edge_err : max_err, e);
  }
  CHECK(max_err < 0.1);
  CHECK(max_edge_err < 0.5);
}

TEST_CASE("butterworth: thruster tones are attenuated by the analytic |H|²") {
  const std::size_t n = 4000;
  const auto t = times(n, 10);
  for (double f : {1.0, 1.6, 3.1}) {
    std::vector<double> x(n);
    for (std::size_t i = 0; i < n; ++i) x[i] = 2.0 * std::sin(2 * kPi * f * (t[i] - t[0]));
    const auto y = lowPassSegments(t, x, {});
    const double g = butterworthGain(3, 0.3, 10, f);
    // |H|² at 1.6 Hz: 1/(1 + (tan(0.16π)/tan(0.03π))^6) = 2.58e-5.
    if (f == 1.6) CHECK(g * g == Approx(2.58e-5).epsilon(0.01));
    const auto [amp, phase] = toneFit(t, y, f, 200, n - 200);
    INFO("f " << f << " Hz: amplitude " << amp << " expected " << 2 * g * g);
    CHECK(amp == Approx(2.0 * g * g).epsilon(0.02));
  }
}

TEST_CASE("butterworth: constants and ramps are reproduced to the last sample") {
  const std::size_t n = 500;
  const auto t = times(n, 10);
  std::vector<double> dc(n, 48123.456), ramp(n);
  for (std::size_t i = 0; i < n; ++i) ramp[i] = 47000 + 0.37 * static_cast<double>(i);
  const auto ydc = lowPassSegments(t, dc, {});
  const auto yramp = lowPassSegments(t, ramp, {});
  for (std::size_t i = 0; i < n; ++i) {
    REQUIRE(ydc[i] == Approx(dc[i]).margin(1e-9));
    REQUIRE(yramp[i] == Approx(ramp[i]).margin(1e-7));
  }
}

TEST_CASE("butterworth: zero phase: the impulse response is symmetric, a step antisymmetric") {
  const std::size_t n = 401;
  std::vector<double> imp(n, 0.0), step(n, 0.0);
  imp[200] = 1.0;
  for (std::size_t i = 201; i < n; ++i) step[i] = 1.0;
  step[200] = 0.5;
  const auto sec = butterworthLowPass(3, 0.3, 10);
  REQUIRE(filtfilt(sec, imp));
  REQUIRE(filtfilt(sec, step));
  double sum = 0;
  for (std::size_t k = 1; k < 150; ++k) {
    REQUIRE(imp[200 + k] == Approx(imp[200 - k]).margin(1e-11));
    REQUIRE(step[200 + k] - 0.5 == Approx(0.5 - step[200 - k]).margin(1e-11));
  }
  for (double v : imp) sum += v;
  CHECK(sum == Approx(1.0).epsilon(1e-9));  // unit DC gain
  CHECK(step[200] == Approx(0.5).margin(1e-12));
}

TEST_CASE("butterworth: a time gap or NaN splits the series, short segments stay unfiltered") {
  // 300 samples, a 10 s gap, 300 samples at a level 500 nT higher, a NaN, 300 samples, then a
  // 5-sample scrap after another gap.
  std::vector<double> t, x;
  auto add = [&](std::size_t count, double t0, double level) {
    for (std::size_t i = 0; i < count; ++i) {
      t.push_back(t0 + 0.1 * static_cast<double>(i));
      x.push_back(level + std::sin(0.05 * static_cast<double>(i)));
    }
  };
  add(300, 0, 48000);
  add(300, 40, 48500);
  x[450] = NAN;
  add(5, 80, 47000);
  FilterReport rep;
  const auto y = lowPassSegments(t, x, {}, &rep);
  CHECK(rep.segments == 4);
  CHECK(rep.filtered_segments == 3);
  CHECK(rep.unfiltered_samples == 5);
  REQUIRE(rep.warnings.size() == 1);
  // Each side alone gives the same values: the 500 nT step does not leak across the gap.
  const std::vector<double> t1(t.begin(), t.begin() + 300), x1(x.begin(), x.begin() + 300);
  const auto y1 = lowPassSegments(t1, x1, {});
  for (std::size_t i = 0; i < 300; ++i) REQUIRE(y[i] == Approx(y1[i]).margin(1e-9));
  for (std::size_t i = 295; i < 300; ++i) REQUIRE(std::abs(y[i] - 48000) < 2.0);
  for (std::size_t i = 300; i < 305; ++i) REQUIRE(std::abs(y[i] - 48500) < 2.0);
  CHECK(std::isnan(y[450]));
  CHECK(std::abs(y[449] - 48500) < 2.0);
  for (std::size_t i = 600; i < 605; ++i) CHECK(y[i] == x[i]);
}
