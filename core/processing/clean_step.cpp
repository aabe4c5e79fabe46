#include "processing/clean_step.hpp"

#include <algorithm>
#include <cmath>

#include "common/error.hpp"
#include "common/format.hpp"
#include "common/statistics.hpp"

namespace auvmag::processing {
namespace {

using cleaning::CleaningSettings;
using cleaning::FlagAction;

using cleaning::ChainFields;

/// Linear interpolation in time across each run of samples with `fill` set, when both ends of
/// the run have finite values and the run is at most max_run_s long; the run stays NaN
/// otherwise.
void bridge(const std::vector<double>& time_s, std::vector<double>& x,
            const std::vector<bool>& fill, double max_run_s) {
  const std::size_t n = x.size();
  for (std::size_t i = 0; i < n;) {
    if (!fill[i]) {
      ++i;
      continue;
    }
    std::size_t end = i;
    while (end < n && fill[end]) ++end;
    if (i > 0 && end < n && std::isfinite(x[i - 1]) && std::isfinite(x[end]) &&
        time_s[end] - time_s[i - 1] <= max_run_s) {
      const double t0 = time_s[i - 1], t1 = time_s[end], x0 = x[i - 1], x1 = x[end];
      for (std::size_t k = i; k < end; ++k) x[k] = x0 + (x1 - x0) * (time_s[k] - t0) / (t1 - t0);
    } else {
      for (std::size_t k = i; k < end; ++k) x[k] = NAN;
    }
    i = end;
  }
}

const std::vector<double>& channelOf(const std::string& name, const io::DiveLog& log,
                                     const ChainFields& chain, std::vector<double>& own) {
  const std::vector<double>& values = cleaning::chainOrLogChannel(name, log, chain, own);
  if (values.size() != log.size())
    throw Error("despike: the log has no channel \"" + name + "\" (tmi_cal, tmi_raw, mag_x, …)");
  return values;
}

/// The sample nearest to t_s within half a sample interval of it, or n.
std::size_t sampleAt(const std::vector<double>& time_s, double t_s) {
  const std::size_t n = time_s.size();
  const auto it = std::lower_bound(time_s.begin(), time_s.end(), t_s);
  std::size_t best = n;
  double best_d = INFINITY;
  for (const auto cand : {it, it == time_s.begin() ? it : it - 1}) {
    if (cand == time_s.end()) continue;
    const auto k = static_cast<std::size_t>(cand - time_s.begin());
    const double d = std::abs(time_s[k] - t_s);
    const double prev = k > 0 ? time_s[k] - time_s[k - 1] : INFINITY;
    const double next = k + 1 < n ? time_s[k + 1] - time_s[k] : INFINITY;
    if (d < best_d && d <= 0.5 * std::min(prev, next) + 1e-9) best = k, best_d = d;
  }
  return best;
}

/// Spike flags from the filter and the analyst; per sample the action taken (Exclude wins).
std::vector<FlagAction> markSpikes(const io::DiveLog& log, const ChainFields& chain,
                                   const CleaningSettings& c, cleaning::CleaningReport& rep) {
  std::vector<FlagAction> action(log.size(), FlagAction::Interpolate);
  auto mark = [&](std::size_t i, FlagAction a) {
    rep.flag[i] |= cleaning::kFlagSpike;
    if (a == FlagAction::Exclude) action[i] = a;
  };
  for (const cleaning::DespikeSettings& d : c.despike) {
    std::vector<double> own;
    const std::vector<std::size_t> spikes =
        cleaning::findSpikes(channelOf(d.channel, log, chain, own), d);
    rep.spikes_found.push_back(spikes.size());
    for (const std::size_t i : spikes) mark(i, d.action);
  }
  for (const double t : c.kept_spikes_s) {
    const std::size_t i = sampleAt(log.time_s, t);
    if (i < log.size() && (rep.flag[i] & cleaning::kFlagSpike)) {
      rep.flag[i] &= static_cast<std::uint8_t>(~cleaning::kFlagSpike);
      action[i] = FlagAction::Interpolate;
      ++rep.spikes_kept;
    }
  }
  for (const double t : c.added_spikes_s) {
    const std::size_t i = sampleAt(log.time_s, t);
    if (i < log.size()) mark(i, c.added_spikes_action), ++rep.spikes_added;
  }
  return action;
}

/// Filtered field minus IGRF and profiles of the log as read: what the lag is estimated from.
double estimatedLag(const io::DiveLog& log, const std::vector<double>& series,
                    const ProcessOptions& options, cleaning::CleaningReport& rep) {
  std::vector<double> input = series;
  std::vector<bool> gaps(series.size());
  for (std::size_t i = 0; i < series.size(); ++i) gaps[i] = !std::isfinite(series[i]);
  bridge(log.time_s, input, gaps, kMaxBridge_s);
  std::vector<double> field = lowPassSegments(log.time_s, input, options.filter);
  const std::vector<double> igrf = igrfTotal(log);
  for (std::size_t i = 0; i < field.size(); ++i) field[i] -= igrf[i];
  const Profiles prof = findProfiles(log, options);
  rep.lag_estimate = cleaning::estimateLag(log, field, prof.line, options.cleaning.lag);
  const cleaning::LagEstimate& e = rep.lag_estimate;
  if (e.pairs == 0) {
    rep.warnings.push_back(
        "lag estimate: no line with neighbours flown the other way either side; no lag applied");
    return 0.0;
  }
  // A lag within twice its uncertainty of zero is not told apart from none: shifting every
  // position by it would add an error as likely as remove one.
  if (!(std::abs(e.lag_s) >= kSignificantLagSigmas * e.sigma_s)) {
    rep.warnings.push_back(
        "lag estimate " + formatFixed(e.lag_s, 3) + " ± " + formatFixed(e.sigma_s, 3, "?") +
        " s is within 2σ of zero; no lag applied (set a fixed lag to force one)");
    return 0.0;
  }
  return e.lag_s;
}

}  // namespace

CleanedRecord cleanRecord(const io::DiveLog& log, const std::vector<double>& tmi_raw_nT,
                          const std::vector<double>& tmi_cal_nT, const ProcessOptions& options,
                          cleaning::CleaningReport& rep) {
  const CleaningSettings& c = options.cleaning;
  const std::size_t n = log.size();
  rep.flag.assign(n, 0);
  CleanedRecord out;
  if (c.empty()) return out;
  const ChainFields chain = {{"tmi_raw", &tmi_raw_nT}, {"tmi_cal", &tmi_cal_nT}};
  const std::vector<FlagAction> action = markSpikes(log, chain, c, rep);
  std::vector<double> series = tmi_cal_nT;
  std::vector<bool> spike(n);
  for (std::size_t i = 0; i < n; ++i) {
    spike[i] = (rep.flag[i] & cleaning::kFlagSpike) && action[i] == FlagAction::Interpolate;
    if (rep.flag[i] & cleaning::kFlagSpike) series[i] = NAN;
  }
  bridge(log.time_s, series, spike, INFINITY);

  rep.lag_s = c.lag.mode == cleaning::LagMode::Fixed      ? c.lag.lag_s
              : c.lag.mode == cleaning::LagMode::Estimate ? estimatedLag(log, series, options, rep)
                                                          : 0.0;
  if (rep.lag_s != 0) {
    out.lagged = log;
    cleaning::applyLag(out.lagged, rep.lag_s, rep.flag);
  }
  const io::DiveLog& nav = rep.lag_s != 0 ? out.lagged : log;
  cleaning::recordMasks(c.masks, nav, chain, rep);
  out.left_out.assign(n, false);
  for (std::size_t i = 0; i < n; ++i) {
    out.left_out[i] = (rep.flag[i] & (cleaning::kFlagMasked | cleaning::kFlagLagEdge)) ||
                      ((rep.flag[i] & cleaning::kFlagSpike) && !std::isfinite(series[i]));
    if (out.left_out[i]) series[i] = NAN;
  }
  out.cleaned_nT = series;
  bridge(log.time_s, series, out.left_out, kMaxBridge_s);
  out.filter_input_nT = std::move(series);
  return out;
}

io::ChannelSet cleaningChannels(const cleaning::CleaningSettings& settings) {
  io::ChannelSet set;
  auto add = [&](const std::string& name) {
    if (name == "mag_total") {
      for (const io::Channel c : {io::Channel::mag_x, io::Channel::mag_y, io::Channel::mag_z})
        set.set(static_cast<std::size_t>(c));
    } else if (const auto c = io::channelFromName(name)) {
      set.set(static_cast<std::size_t>(*c));
    }
  };
  for (const cleaning::DespikeSettings& d : settings.despike) add(d.channel);
  for (const cleaning::Mask& m : settings.masks)
    if (m.kind == cleaning::MaskKind::Range) add(m.channel);
  return set;
}

void leaveOut(std::vector<double>& values, const std::vector<bool>& left_out) {
  for (std::size_t i = 0; i < left_out.size(); ++i) {
    if (left_out[i]) values[i] = NAN;
  }
}

void flagSkipped(const std::vector<double>& anomaly_nT, std::vector<std::uint8_t>& flag) {
  flag.resize(anomaly_nT.size(), 0);
  for (std::size_t i = 0; i < anomaly_nT.size(); ++i) {
    if (flag[i] == 0 && !std::isfinite(anomaly_nT[i])) flag[i] = cleaning::kFlagSkipped;
  }
}

}  // namespace auvmag::processing
