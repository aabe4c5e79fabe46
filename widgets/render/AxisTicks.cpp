#include "render/AxisTicks.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <ctime>

namespace auvmag::widgets {
namespace {

// Multiples of `step` inside [lo, hi].
int tickCount(double lo, double hi, double step) {
  return static_cast<int>(std::floor(hi / step + 1e-9) - std::ceil(lo / step - 1e-9)) + 1;
}

// The next step below `step` among 1, 2, 2.5 and 5 × 10^k: a fine ladder so the step that
// reaches min_ticks gives no more ticks than needed.
double smallerNiceStep(double step) {
  const double decade = std::pow(10.0, std::floor(std::log10(step) + 1e-9));
  const double mantissa = step / decade;
  if (mantissa > 4) return 2.5 * decade;
  if (mantissa > 2.2) return 2 * decade;
  if (mantissa > 1.5) return decade;
  return 0.5 * decade;
}

// Decimals that show every multiple of `step` exactly (2.5 needs one more than 2 or 5).
int decimalsFor(double step) {
  int decimals = std::max(0, -static_cast<int>(std::floor(std::log10(step) + 1e-9)));
  while (decimals < 9) {
    const double scaled = step * std::pow(10.0, decimals);
    if (std::abs(scaled - std::round(scaled)) < 1e-6 * scaled) break;
    ++decimals;
  }
  return decimals;
}

double niceStep(double lo, double hi, int max_ticks, int min_ticks) {
  const double raw_step = (hi - lo) / (std::max(max_ticks, 2) - 1);
  const double decade = std::pow(10.0, std::floor(std::log10(raw_step)));
  double step = 10 * decade;
  for (const double m : {1.0, 2.0, 5.0, 10.0}) {
    if (m * decade >= raw_step) {
      step = m * decade;
      break;
    }
  }
  while (tickCount(lo, hi, step) < min_ticks) step = smallerNiceStep(step);
  return step;
}

QString clockLabel(double t_s, double step_s) {
  const std::time_t whole = static_cast<std::time_t>(std::floor(t_s));
  std::tm utc{};
  gmtime_r(&whole, &utc);
  char text[32];
  if (step_s >= 21600)
    std::strftime(text, sizeof text, "%m-%d %H:%M", &utc);
  else if (step_s >= 60)
    std::strftime(text, sizeof text, "%H:%M", &utc);
  else
    std::strftime(text, sizeof text, "%H:%M:%S", &utc);
  QString label = QString::fromLatin1(text);
  if (step_s < 1) {
    // Sub-second steps: the fraction after the whole second, with the step's decimals.
    const double fraction = t_s - std::floor(t_s);
    label += QString::number(fraction, 'f', decimalsFor(step_s)).mid(1);
  }
  return label;
}

}  // namespace

std::vector<Tick> valueTicks(double lo, double hi, int max_ticks, int min_ticks) {
  std::vector<Tick> ticks;
  if (!std::isfinite(lo) || !std::isfinite(hi) || hi <= lo || max_ticks < 2) return ticks;
  const double step = niceStep(lo, hi, max_ticks, min_ticks);
  const int decimals = decimalsFor(step);
  for (double k = std::ceil(lo / step - 1e-9); k * step <= hi + step * 1e-9; k += 1) {
    const double v = k * step;
    const double shown = std::abs(v) < step * 1e-9 ? 0.0 : v;  // no "-0"
    ticks.push_back({v, QString::number(shown, 'f', decimals)});
  }
  return ticks;
}

std::vector<Tick> timeTicks(double t0_s, double t1_s, int max_ticks, int min_ticks) {
  std::vector<Tick> ticks;
  if (!std::isfinite(t0_s) || !std::isfinite(t1_s) || t1_s <= t0_s || max_ticks < 2) return ticks;
  static constexpr std::array<double, 20> kSteps{1,     2,     5,     10,    15,     30,    60,
                                                 120,   300,   600,   900,   1800,   3600,  7200,
                                                 10800, 21600, 43200, 86400, 172800, 604800};
  const double raw_step = (t1_s - t0_s) / (max_ticks - 1);
  std::size_t index = kSteps.size() - 1;
  for (std::size_t i = 0; i < kSteps.size(); ++i) {
    if (kSteps[i] >= raw_step) {
      index = i;
      break;
    }
  }
  while (index > 0 && tickCount(t0_s, t1_s, kSteps[index]) < min_ticks) --index;
  double step = kSteps[index];
  if (raw_step < 1 || tickCount(t0_s, t1_s, step) < min_ticks)
    step = std::min(step, niceStep(t0_s, t1_s, max_ticks, min_ticks));
  for (double k = std::ceil(t0_s / step - 1e-9); k * step <= t1_s + step * 1e-9; k += 1) {
    const double v = k * step;
    ticks.push_back({v, clockLabel(v, step)});
  }
  return ticks;
}

}  // namespace auvmag::widgets
