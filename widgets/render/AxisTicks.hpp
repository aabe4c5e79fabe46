#pragma once
// Tick positions and labels for plot axes: "nice" 1-2-5 steps for values, clock steps
// (1 s … 1 day) for UTC time axes. Qt-free apart from QString so every plot shares one rule.

#include <QString>
#include <vector>

namespace auvmag::widgets {

struct Tick {
  double value = 0;
  QString label;
};

/// At most `max_ticks` (≥ 2) ticks at multiples of a 1, 2 or 5 × 10^k step inside [lo, hi],
/// labelled with just enough decimals for that step; a finer step when that gives fewer than
/// `min_ticks` (min_ticks wins over max_ticks). Empty for an empty or non-finite range.
std::vector<Tick> valueTicks(double lo, double hi, int max_ticks, int min_ticks = 2);

/// Ticks on a UTC time axis (Unix seconds) at multiples of 1, 2, 5, 10, 15, 30 s, 1, 2, 5, 10,
/// 15, 30 min, 1, 2, 3, 6, 12 h or 1 day, labelled "HH:MM:SS" (or "HH:MM" for steps of a minute
/// and more, "MM-DD HH:MM" for steps of 6 h and more); at most `max_ticks`, but at least
/// `min_ticks`: a finer clock step, or below a second 1-2-5 steps of a second labelled
/// "HH:MM:SS.ff".
std::vector<Tick> timeTicks(double t0_s, double t1_s, int max_ticks, int min_ticks = 2);

}  // namespace auvmag::widgets
