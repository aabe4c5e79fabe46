#include "targets/detect.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <numeric>

#include "common/error.hpp"
#include "common/parallel.hpp"
#include "common/statistics.hpp"
#include "gridding/utm.hpp"
#include "targets/dipole_fit.hpp"
#include "targets/euler.hpp"
#include "targets/features.hpp"
#include "targets/fit_samples.hpp"
#include "targets/pick.hpp"
#include "transforms/transforms.hpp"

namespace auvmag::targets {
namespace {

constexpr double kDeg = 180.0 / M_PI;
/// Targets fitted between two progress reports (and cancel checks).
constexpr std::size_t kFitBatch = 32;

/// The survey's samples in the grid's zone and what the detection may use of them.
struct SurveySamples {
  std::vector<double> east_m, north_m;
  const std::vector<double>* field = nullptr;
  const std::vector<double>* altitude_m = nullptr;  ///< null: no `altitude` field
  std::vector<std::uint8_t> usable;
};

SurveySamples surveySamples(const processing::ProcessedSurvey& survey, const std::string& field,
                            const gridding::Grid& grid) {
  SurveySamples s;
  const gridding::UtmZone zone{grid.utm_zone, grid.northern};
  gridding::toUtm(zone, survey.lat_deg, survey.lon_deg, s.east_m, s.north_m);
  s.field = &survey.field(field);
  const auto& names = survey.field_names;
  if (std::find(names.begin(), names.end(), processing::kAltitudeField) != names.end())
    s.altitude_m = &survey.field(processing::kAltitudeField);
  s.usable.resize(survey.size());
  for (std::size_t i = 0; i < survey.size(); ++i)
    s.usable[i] = survey.line[i] >= 0 && (survey.flag.empty() || survey.flag[i] == 0) &&
                  std::isfinite((*s.field)[i]) && std::isfinite(survey.depth_m[i]);
  return s;
}

Eigen::Vector3d fieldUnitNed(const transforms::FieldDirection& d) {
  const double inc = d.inclination_deg / kDeg, dec = d.declination_deg / kDeg;
  return {std::cos(inc) * std::cos(dec), std::cos(inc) * std::sin(dec), std::sin(inc)};
}

double midTime(const processing::ProcessedSurvey& survey) {
  double lo = INFINITY, hi = -INFINITY;
  for (double t : survey.time_s)
    if (std::isfinite(t)) lo = std::min(lo, t), hi = std::max(hi, t);
  if (!std::isfinite(lo)) throw Error("target detection: the survey has no sample time");
  return 0.5 * (lo + hi);
}

/// The burial below the seabed at the sample nearest the target that has an altitude.
double burialOf(const Target& t, const std::vector<std::size_t>& idx,
                const processing::ProcessedSurvey& survey, const SurveySamples& s) {
  if (!s.altitude_m) return Target::kNaN;
  double best = INFINITY, burial = Target::kNaN;
  for (std::size_t i : idx) {
    const double alt = (*s.altitude_m)[i];
    const double d = std::hypot(s.east_m[i] - t.easting_m, s.north_m[i] - t.northing_m);
    if (std::isfinite(alt) && d < best) {
      best = d;
      burial = t.depth_m - (survey.depth_m[i] + alt);
    }
  }
  return burial;
}

/// What a target's samples show before any model: their number and peak-to-peak.
void observe(Target& t, const std::vector<std::size_t>& idx, const SurveySamples& s) {
  t.n_samples = idx.size();
  if (idx.empty()) return;
  double lo = INFINITY, hi = -INFINITY;
  for (std::size_t i : idx) lo = std::min(lo, (*s.field)[i]), hi = std::max(hi, (*s.field)[i]);
  t.amplitude_nT = hi - lo;
}

/// The largest 1σ of position or depth (m) a Fitted target may have.
constexpr double kMaxFittedSigma_m = 1.0;

/// The dipole inversion of one point pick, and its status.
void fitPoint(Candidate& c, const processing::ProcessedSurvey& survey, const SurveySamples& s,
              const FitSampler& sampler, const Eigen::Vector3d& t_hat, const DetectionOptions& o) {
  Target& t = c.target;
  const std::vector<std::size_t>& idx = c.samples;
  if (idx.size() < std::max<std::size_t>(o.min_samples, 10)) return;
  const DipoleFit fit = fitDipole(sampler.samples(idx), t_hat, t.easting_m, t.northing_m);
  if (!fit.converged) return;
  c.modelled_nT = fit.modelled_nT;
  const DipoleModel& m = fit.model;
  const double off_m = std::hypot(m.east_m - t.easting_m, m.north_m - t.northing_m);
  t.model = m;
  t.easting_m = m.east_m;
  t.northing_m = m.north_m;
  t.depth_m = m.depth_m;
  t.moment_Am2 = m.moment_ned_Am2.norm();
  t.inclination_deg = std::atan2(m.moment_ned_Am2.z(), m.moment_ned_Am2.head<2>().norm()) * kDeg;
  t.declination_deg = std::atan2(m.moment_ned_Am2.y(), m.moment_ned_Am2.x()) * kDeg;
  t.fit_rms_nT = fit.rms_nT;
  t.explained = fit.explained;
  t.sigma_h_m = fit.sigma_h_m;
  t.sigma_depth_m = fit.sigma_depth_m;
  t.sigma_moment_Am2 = fit.sigma_moment_Am2;
  // A position the samples leave undetermined (no σ, or σ beyond a metre: one line over the
  // object, say) is one to look at, not one a diver or a dredge can be sent to.
  const bool determined =
      fit.sigma_h_m <= kMaxFittedSigma_m && fit.sigma_depth_m <= kMaxFittedSigma_m;
  t.status = fit.explained >= o.min_explained && off_m <= o.sample_radius_m && determined
                 ? TargetStatus::Fitted
                 : TargetStatus::PoorFit;
  t.burial_m = burialOf(t, idx, survey, s);
}

/// The grid's derivatives Euler deconvolution needs.
struct Derivatives {
  gridding::Grid dx, dy, dz;
};

void eulerDepth(Target& t, const std::vector<std::size_t>& idx,
                const processing::ProcessedSurvey& survey, const gridding::Grid& grid,
                const Derivatives& d, const DetectionOptions& o) {
  if (idx.empty()) return;
  const EulerSolution e =
      eulerDeconvolution(grid, d.dx, d.dy, d.dz, t.easting_m, t.northing_m, o.euler_window_m);
  if (!e.valid) return;
  // The grid holds the field at the sensors, so its level is their mean depth.
  double level_m = 0;
  for (std::size_t i : idx) level_m += survey.depth_m[i];
  t.euler_depth_m = level_m / static_cast<double>(idx.size()) + e.depth_below_grid_m;
}

void fitAll(std::vector<Candidate>& candidates, const processing::ProcessedSurvey& survey,
            const SurveySamples& s, const FitSampler& sampler, const Eigen::Vector3d& t_hat,
            const gridding::Grid& grid, const Derivatives* d, const DetectionOptions& o,
            const Progress& progress) {
  for (std::size_t b = 0; b < candidates.size(); b += kFitBatch) {
    progress.update(static_cast<double>(b) / static_cast<double>(candidates.size()),
                    "fitting dipoles");
    const std::size_t end = std::min(candidates.size(), b + kFitBatch);
    parallelPieces(end - b, 1, [&](std::size_t lo, std::size_t hi) {
      for (std::size_t k = b + lo; k < b + hi; ++k) {
        Candidate& c = candidates[k];
        observe(c.target, c.samples, s);
        fitPoint(c, survey, s, sampler, t_hat, o);
        if (d) eulerDepth(c.target, c.samples, survey, grid, *d, o);
      }
    });
  }
}

/// Share of the variance of a target's samples that another target's dipole (without its
/// background, which belongs to its own samples) explains, up to a constant.
double explainedBy(const DipoleModel& model, const std::vector<std::size_t>& idx,
                   const processing::ProcessedSurvey& survey, const SurveySamples& s) {
  DipoleModel dipole = model;
  dipole.background_nT = dipole.gradient_east_nT_per_m = dipole.gradient_north_nT_per_m = 0;
  std::vector<double> observed, residual;
  for (std::size_t i : idx) {
    observed.push_back((*s.field)[i]);
    residual.push_back(observed.back() -
                       modelledAnomaly_nT(dipole, s.east_m[i], s.north_m[i], survey.depth_m[i]));
  }
  const double total = sampleStd(observed);
  return total > 0 ? 1 - std::pow(sampleStd(residual) / total, 2) : 0;
}

/// Drops the picks a stronger fitted target explains: the side lobes of its analytic signal
/// and the flanks of its anomaly on the neighbouring lines, which are that target again, not
/// others (nor links of a cable's chain).
std::vector<Candidate> dropSideLobes(std::vector<Candidate> candidates,
                                     const processing::ProcessedSurvey& survey,
                                     const SurveySamples& s, const DetectionOptions& o) {
  std::vector<Candidate> kept;
  const double reach_m = 2 * o.sample_radius_m;
  for (Candidate& c : candidates) {
    const bool lobe =
        c.samples.size() >= 2 &&
        std::any_of(kept.begin(), kept.end(), [&](const Candidate& strong) {
          return strong.target.status == TargetStatus::Fitted &&
                 std::hypot(strong.pick.east_m - c.pick.east_m,
                            strong.pick.north_m - c.pick.north_m) <= reach_m &&
                 explainedBy(strong.target.model, c.samples, survey, s) >= o.min_explained;
        });
    if (!lobe) kept.push_back(std::move(c));
  }
  return kept;
}

/// Known targets: each matched to its nearest target; a target keeps the nearest known one.
std::vector<KnownMatch> matchKnown(std::vector<Target>& targets,
                                   const std::vector<io::Target>& known, const gridding::Grid& grid,
                                   double radius_m) {
  const gridding::UtmZone zone{grid.utm_zone, grid.northern};
  std::vector<KnownMatch> matches;
  for (const io::Target& k : known) {
    KnownMatch m;
    m.known = k;
    gridding::toUtm(zone, k.lat_deg, k.lon_deg, m.easting_m, m.northing_m);
    m.distance_m = Target::kNaN;
    Target* nearest = nullptr;
    for (Target& t : targets) {
      const double dist = distanceToTarget(t, m.easting_m, m.northing_m);
      if (!nearest || dist < m.distance_m) nearest = &t, m.distance_m = dist;
    }
    if (nearest && m.distance_m <= radius_m) {
      m.target_id = nearest->id;
      if (nearest->known_target.empty() || m.distance_m < nearest->known_distance_m) {
        nearest->known_target = k.name;
        nearest->known_distance_m = m.distance_m;
      }
    }
    matches.push_back(m);
  }
  return matches;
}

void checkOptions(const DetectionOptions& o) {
  if (!(o.threshold_nT_per_m >= 0) || !(o.noise_factor > 0) || !(o.min_separation_m >= 0) ||
      !(o.sample_radius_m > 0) || !(o.min_explained <= 1) || !(o.euler_window_m > 0) ||
      !(o.chain_link_m > 0) || !(o.chain_max_offset_m > 0) || !(o.match_radius_m >= 0) ||
      o.min_chain < 2 || !(o.lowpass_Hz >= 0) || o.order < 1 || o.order > 20)
    throw Error(
        "target detection: threshold_nT_per_m must be ≥ 0, noise_factor, sample_radius_m, "
        "euler_window_m, chain_link_m and chain_max_offset_m > 0, min_separation_m and "
        "match_radius_m ≥ 0, min_explained ≤ 1, min_chain ≥ 2, lowpass_Hz ≥ 0 and order "
        "1..20");
}

}  // namespace

std::string defaultField(const processing::ProcessedSurvey& survey) {
  const auto& names = survey.field_names;
  return std::find(names.begin(), names.end(), "anomaly_lev") != names.end() ? "anomaly_lev"
                                                                             : "anomaly";
}

DetectionResult detectTargets(const processing::ProcessedSurvey& survey, const gridding::Grid& grid,
                              const DetectionOptions& options, const std::vector<io::Target>& known,
                              const Progress* progress) {
  checkOptions(options);
  DetectionResult result;
  result.field = options.field.empty() ? defaultField(survey) : options.field;
  const SurveySamples s = surveySamples(survey, result.field, grid);
  processing::FilterOptions lowpass;
  lowpass.order = options.order;
  lowpass.lowpass_Hz = options.lowpass_Hz;
  const FitSampler sampler(survey, s.east_m, s.north_m, *s.field, lowpass);
  const Eigen::Vector3d t_hat = fieldUnitNed(transforms::mainFieldDirection(grid, midTime(survey)));

  const Progress as_stage = stageProgress(progress, 0, 0.15);
  result.analytic_signal =
      transforms::transformGrid(hanningSmoothed(grid), transforms::Transform::As, {}, &as_stage);
  const PickResult picked = pickMaxima(result.analytic_signal, options.threshold_nT_per_m,
                                       options.noise_factor, options.min_separation_m);
  result.noise_nT_per_m = picked.noise_nT_per_m;
  result.threshold_nT_per_m = picked.threshold_nT_per_m;
  result.picks = picked.picks.size();

  const SampleIndex index(s.east_m, s.north_m, s.usable, options.sample_radius_m);
  std::vector<Candidate> candidates;
  for (const Pick& p : picked.picks) {
    Candidate c;
    c.pick = p;
    c.samples = index.within(p.east_m, p.north_m, options.sample_radius_m);
    c.target.easting_m = p.east_m;
    c.target.northing_m = p.north_m;
    c.target.peak_as_nT_per_m = p.as_nT_per_m;
    candidates.push_back(std::move(c));
  }
  std::unique_ptr<Derivatives> derivatives;
  if (options.euler) {
    derivatives = std::make_unique<Derivatives>();
    const transforms::Transform ops[] = {transforms::Transform::Dx, transforms::Transform::Dy,
                                         transforms::Transform::Dz};
    gridding::Grid* outs[] = {&derivatives->dx, &derivatives->dy, &derivatives->dz};
    for (int k = 0; k < 3; ++k) {
      const Progress stage = stageProgress(progress, 0.15 + 0.05 * k, 0.2 + 0.05 * k);
      *outs[k] = transforms::transformGrid(grid, ops[k], {}, &stage);
    }
  }
  const Progress fit_stage = stageProgress(progress, 0.3, 1.0);
  fitAll(candidates, survey, s, sampler, t_hat, grid, derivatives.get(), options, fit_stage);
  candidates = chainFeatures(dropSideLobes(std::move(candidates), survey, s, options), options);
  std::vector<Target> targets;
  for (Candidate& c : candidates) {
    if (c.target.status == TargetStatus::Linear) observe(c.target, c.samples, s);
    if (c.target.status == TargetStatus::Linear) c.modelled_nT.clear();
    targets.push_back(std::move(c.target));
    result.samples.push_back(std::move(c.samples));
    result.modelled_nT.push_back(std::move(c.modelled_nT));
  }

  const gridding::UtmZone zone{grid.utm_zone, grid.northern};
  for (Target& t : targets)
    gridding::fromUtm(zone, t.easting_m, t.northing_m, t.lat_deg, t.lon_deg);
  result.known = matchKnown(targets, known, grid, options.match_radius_m);
  result.targets = std::move(targets);
  if (progress) progress->update(1.0, "targets");
  return result;
}

}  // namespace auvmag::targets
