#include "render/AxisTicks.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <ctime>

namespace auvmag::widgets {

std::vector<Tick> valueTicks(double lo, double hi, int max_ticks) {
  std::vector<Tick> ticks;
  if (!std::isfinite(lo) || !std::isfinite(hi) || hi <= lo || max_ticks < 2) return ticks;
  const double raw_step = (hi - lo) / (max_ticks - 1);
  const double decade = std::pow(10.0, std::floor(std::log10(raw_step)));
  double step = 10 * decade;
  for (const double m : {1.0, 2.0, 5.0, 10.0}) {
    if (m * decade >= raw_step) {
      step = m * decade;
      break;
    }
  }
  const int decimals = std::max(0, -static_cast<int>(std::floor(std::log10(step) + 1e-9)));
  for (double k = std::ceil(lo / step); k * step <= hi + step * 1e-9; k += 1) {
    const double v = k * step;
    const double shown = std::abs(v) < step * 1e-9 ? 0.0 : v;  // no "-0"
    ticks.push_back({v, QString::number(shown, 'f', decimals)});
  }
  return ticks;
}

std::vector<Tick> timeTicks(double t0_s, double t1_s, int max_ticks) {
  std::vector<Tick> ticks;
  if (!std::isfinite(t0_s) || !std::isfinite(t1_s) || t1_s <= t0_s || max_ticks < 2) return ticks;
  static constexpr std::array<double, 20> kSteps{1,     2,     5,     10,    15,     30,    60,
                                                 120,   300,   600,   900,   1800,   3600,  7200,
                                                 10800, 21600, 43200, 86400, 172800, 604800};
  const double raw_step = (t1_s - t0_s) / (max_ticks - 1);
  double step = kSteps.back();
  for (const double s : kSteps) {
    if (s >= raw_step) {
      step = s;
      break;
    }
  }
  if (raw_step < 1) {  // sub-second zoom: fall back to decimal seconds within the minute
    for (const Tick& t : valueTicks(t0_s, t1_s, max_ticks)) {
      const double within_minute = std::fmod(t.value, 60.0);
      ticks.push_back({t.value, QString::number(within_minute, 'f', 1) + QStringLiteral(" s")});
    }
    return ticks;
  }
  for (double k = std::ceil(t0_s / step); k * step <= t1_s; k += 1) {
    const double v = k * step;
    const std::time_t whole = static_cast<std::time_t>(std::floor(v));
    std::tm utc{};
    gmtime_r(&whole, &utc);
    char text[32];
    if (step >= 21600)
      std::strftime(text, sizeof text, "%m-%d %H:%M", &utc);
    else if (step >= 60)
      std::strftime(text, sizeof text, "%H:%M", &utc);
    else
      std::strftime(text, sizeof text, "%H:%M:%S", &utc);
    ticks.push_back({v, QString::fromLatin1(text)});
  }
  return ticks;
}

}  // namespace auvmag::widgets
