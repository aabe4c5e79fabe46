#include "processing/butterworth.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>

#include "common/error.hpp"
#include "common/statistics.hpp"
#include "common/units.hpp"

namespace auvmag::processing {
namespace {

// Steady-state transposed direct form II state of a section for a unit constant input.
void steadyState(const Biquad& s, double& z1, double& z2) {
  const double gain = (s.b0 + s.b1 + s.b2) / (1.0 + s.a1 + s.a2);
  z2 = s.b2 - s.a2 * gain;
  z1 = gain - s.b0;
}

double dcGain(const Biquad& s) { return (s.b0 + s.b1 + s.b2) / (1.0 + s.a1 + s.a2); }

// One pass of the cascade over the `columns` series of x (rows `stride` apart, in place),
// forward or backward, each section started at its steady state for the first row's values
// (scipy's sosfilt_zi scaled by them). Row by row through all the sections, and the columns'
// independent recursions side by side, so that the pipeline stays full.
void filterPass(const std::vector<Biquad>& sections, double* x, std::size_t rows,
                std::size_t columns, std::size_t stride, bool backward) {
  const std::size_t first = backward ? rows - 1 : 0;
  std::vector<double> state(2 * sections.size() * columns);
  std::vector<double> level(x + first * stride, x + first * stride + columns);
  for (std::size_t k = 0; k < sections.size(); ++k) {
    double u1, u2;
    steadyState(sections[k], u1, u2);
    double* __restrict z1 = state.data() + 2 * k * columns;
    double* __restrict z2 = z1 + columns;
    for (std::size_t c = 0; c < columns; ++c) z1[c] = u1 * level[c], z2[c] = u2 * level[c];
    for (double& l : level) l *= dcGain(sections[k]);
  }
  for (std::size_t r = 0; r < rows; ++r) {
    double* __restrict row = x + (backward ? rows - 1 - r : r) * stride;
    for (std::size_t k = 0; k < sections.size(); ++k) {
      const Biquad& s = sections[k];
      double* __restrict z1 = state.data() + 2 * k * columns;
      double* __restrict z2 = z1 + columns;
      for (std::size_t c = 0; c < columns; ++c) {
        const double in = row[c];
        const double y = s.b0 * in + z1[c];
        z1[c] = s.b1 * in - s.a1 * y + z2[c];
        z2[c] = s.b2 * in - s.a2 * y;
        row[c] = y;
      }
    }
  }
}

std::string hertz(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g Hz", v);
  return buf;
}

// Checked here rather than only in butterworthLowPass, because here the rate is the log's and
// the message can say where the cutoff came from.
void requireBelowNyquist(const FilterOptions& options, double sample_rate_Hz) {
  const double nyquist_Hz = 0.5 * sample_rate_Hz;
  if (options.lowpass_Hz < nyquist_Hz) return;
  const std::string origin =
      options.lowpass_origin.empty() ? "the default low-pass cutoff" : options.lowpass_origin;
  throw Error(origin + ": the low-pass cutoff " + hertz(options.lowpass_Hz) +
              " is not below the Nyquist frequency " + hertz(nyquist_Hz) +
              " of the log (sampled at " + hertz(sample_rate_Hz) + "): lower it below " +
              hertz(nyquist_Hz));
}

}  // namespace

std::vector<Biquad> butterworthLowPass(int order, double cutoff_Hz, double sample_rate_Hz) {
  if (order < 1 || order > 20) {
    throw Error("Butterworth order " + std::to_string(order) + " is outside 1..20");
  }
  if (!(sample_rate_Hz > 0) || !(cutoff_Hz > 0) || !(cutoff_Hz < 0.5 * sample_rate_Hz)) {
    throw Error("low-pass cutoff " + std::to_string(cutoff_Hz) +
                " Hz must lie between 0 and the Nyquist frequency " +
                std::to_string(0.5 * sample_rate_Hz) + " Hz");
  }
  // Pre-warped analogue cutoff in units of 2·fs, so that the bilinear map is z = (1+s)/(1−s).
  const double k = std::tan(kPi * cutoff_Hz / sample_rate_Hz);
  std::vector<Biquad> sections;
  if (order % 2 == 1) {
    const double zp = (1.0 - k) / (1.0 + k);  // the real pole s = −k mapped
    Biquad s;
    s.a1 = -zp;
    const double g = (1.0 + s.a1) / 2.0;
    s.b0 = g;
    s.b1 = g;
    sections.push_back(s);
  }
  for (int m = 0; m < order / 2; ++m) {
    // Analogue pole pair k·exp(±i θ), θ on the left half circle.
    const double theta = kPi / 2.0 + kPi * (2.0 * m + 1.0) / (2.0 * order);
    const std::complex<double> sp = k * std::polar(1.0, theta);
    const std::complex<double> zp = (1.0 + sp) / (1.0 - sp);
    Biquad s;
    s.a1 = -2.0 * zp.real();
    s.a2 = std::norm(zp);
    const double g = (1.0 + s.a1 + s.a2) / 4.0;  // two zeros at z = −1, unit DC gain
    s.b0 = g;
    s.b1 = 2.0 * g;
    s.b2 = g;
    sections.push_back(s);
  }
  return sections;
}

double butterworthGain(int order, double cutoff_Hz, double sample_rate_Hz, double frequency_Hz) {
  const double r =
      std::tan(kPi * frequency_Hz / sample_rate_Hz) / std::tan(kPi * cutoff_Hz / sample_rate_Hz);
  return 1.0 / std::sqrt(1.0 + std::pow(r, 2.0 * order));
}

std::size_t filtfiltPadding(const std::vector<Biquad>& sections) {
  std::size_t first_order = 0;
  for (const Biquad& s : sections) first_order += (s.b2 == 0.0 && s.a2 == 0.0) ? 1 : 0;
  return 3 * (2 * sections.size() + 1 - first_order);
}

bool filtfiltColumns(const std::vector<Biquad>& sections, double* x, std::size_t rows,
                     std::size_t columns, std::size_t stride) {
  const std::size_t pad = filtfiltPadding(sections);
  const std::size_t n = rows;
  if (n <= pad) return false;
  // Odd reflection about the end values: 2·x[0] − x[pad..1], x, 2·x[n−1] − x[n−2..n−1−pad].
  std::vector<double> ext((n + 2 * pad) * columns);
  auto at = [&](std::size_t row, std::size_t c) { return x[row * stride + c]; };
  for (std::size_t c = 0; c < columns; ++c) {
    for (std::size_t i = 0; i < pad; ++i) {
      ext[i * columns + c] = 2.0 * at(0, c) - at(pad - i, c);
      ext[(pad + n + i) * columns + c] = 2.0 * at(n - 1, c) - at(n - 2 - i, c);
    }
    for (std::size_t i = 0; i < n; ++i) ext[(pad + i) * columns + c] = at(i, c);
  }
  filterPass(sections, ext.data(), n + 2 * pad, columns, columns, false);
  filterPass(sections, ext.data(), n + 2 * pad, columns, columns, true);
  for (std::size_t i = 0; i < n; ++i) {
    std::copy_n(ext.begin() + static_cast<std::ptrdiff_t>((pad + i) * columns), columns,
                x + i * stride);
  }
  return true;
}

bool filtfilt(const std::vector<Biquad>& sections, std::vector<double>& x) {
  return filtfiltColumns(sections, x.data(), x.size(), 1, 1);
}

SampleRuns contiguousRuns(const std::vector<double>& time_s, const std::vector<double>& values,
                          double max_gap_intervals) {
  SampleRuns out;
  const std::size_t n = values.size();
  if (n < 2) return out;
  std::vector<double> dt;
  dt.reserve(n - 1);
  for (std::size_t i = 1; i < n; ++i) {
    const double d = time_s[i] - time_s[i - 1];
    if (std::isfinite(d) && d > 0) dt.push_back(d);
  }
  if (dt.empty()) throw Error("low-pass: the series has no increasing times");
  const double interval_s = upperMedian(std::move(dt));
  out.sample_rate_Hz = 1.0 / interval_s;
  const double max_step_s = max_gap_intervals * interval_s;
  std::size_t i = 0;
  while (i < n) {
    if (!std::isfinite(values[i]) || !std::isfinite(time_s[i])) {
      ++i;
      continue;
    }
    std::size_t j = i + 1;
    while (j < n && std::isfinite(values[j]) && std::isfinite(time_s[j]) &&
           time_s[j] - time_s[j - 1] <= max_step_s) {
      ++j;
    }
    out.runs.emplace_back(i, j);
    i = j;
  }
  return out;
}

std::vector<double> lowPassSegments(const std::vector<double>& time_s,
                                    const std::vector<double>& values, const FilterOptions& options,
                                    FilterReport* report) {
  if (time_s.size() != values.size()) throw Error("low-pass: times and values differ in length");
  FilterReport local;
  FilterReport& rep = report ? *report : local;
  rep = FilterReport{};
  std::vector<double> out = values;
  if (values.size() < 2) return out;
  const SampleRuns runs = contiguousRuns(time_s, values, options.max_gap_intervals);
  rep.sample_rate_Hz = runs.sample_rate_Hz;
  requireBelowNyquist(options, rep.sample_rate_Hz);
  const auto sections = butterworthLowPass(options.order, options.lowpass_Hz, rep.sample_rate_Hz);
  // Each segment filtered where it lies in `out`: the padded copy is the only workspace.
  for (const auto& [i, j] : runs.runs) {
    ++rep.segments;
    if (filtfiltColumns(sections, out.data() + i, j - i, 1, 1)) {
      ++rep.filtered_segments;
    } else {
      rep.unfiltered_samples += j - i;
    }
  }
  if (rep.unfiltered_samples > 0) {
    rep.warnings.push_back(std::to_string(rep.segments - rep.filtered_segments) + " of " +
                           std::to_string(rep.segments) + " segments (" +
                           std::to_string(rep.unfiltered_samples) + " samples) too short to " +
                           "low-pass (at most " + std::to_string(filtfiltPadding(sections)) +
                           " samples): kept unfiltered");
  }
  return out;
}

}  // namespace auvmag::processing
