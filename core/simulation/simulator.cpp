#include "simulation/simulator.hpp"

#include <Eigen/LU>
#include <GeographicLib/LocalCartesian.hpp>
#include <algorithm>
#include <cmath>
#include <random>

#include "common/error.hpp"
#include "common/time.hpp"
#include "common/units.hpp"
#include "geomag/igrf.hpp"
#include "simulation/track.hpp"

namespace auvmag::simulation {
namespace {

// Periods of the small attitude oscillations (s): incommensurate, so pitch and roll do not
// lock together.
constexpr double kPitchWobblePeriod_s = 9.0;
constexpr double kRollWobblePeriod_s = 6.3;
constexpr double kTempDriftPeriod_s = 5400.0;
constexpr double kTempDrift_degC = 0.3;

// Centred moving average over `window` samples (shrinking at the ends).
std::vector<double> boxSmooth(const std::vector<double>& x, std::size_t window) {
  const std::size_t n = x.size();
  if (window < 2 || n == 0) return x;
  const std::size_t half = window / 2;
  std::vector<double> prefix(n + 1, 0.0);
  for (std::size_t i = 0; i < n; ++i) prefix[i + 1] = prefix[i] + x[i];
  std::vector<double> y(n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t a = i > half ? i - half : 0;
    const std::size_t b = std::min(n, i + half + 1);
    y[i] = (prefix[b] - prefix[a]) / static_cast<double>(b - a);
  }
  return y;
}

// Twice, so the result (depth, roll) has a continuous slope: pitch stays smooth.
std::vector<double> smooth(const std::vector<double>& x, std::size_t window) {
  return boxSmooth(boxSmooth(x, window), window);
}

double normalizedHeadingDeg(double heading_rad) {
  double h = std::fmod(radToDeg(heading_rad), 360.0);
  if (h < 0) h += 360.0;
  if (h >= 360.0) h = 0.0;
  return h;
}

const char* fomKind(FomPattern p) {
  switch (p) {
    case FomPattern::FigureEight:
      return "figure-8";
    case FomPattern::Spins:
      return "spins";
    case FomPattern::Squares:
      return "squares";
  }
  return "";
}

void validate(const SimulationConfig& c) {
  if (!(c.sample_rate_Hz > 0) || !(c.vehicle.speed_mps > 0))
    throw Error("the sample rate and the vehicle speed must be positive");
  if (!(std::abs(c.origin_lat_deg) < 89) || !std::isfinite(c.origin_lon_deg))
    throw Error("the origin must be a finite position away from the poles");
  if (!(c.survey.altitude_m > 0) || !(c.fom.altitude_m > 0))
    throw Error("survey and manoeuvre altitudes must be positive");
  for (int i = 0; i < 3; ++i)
    if (!(c.sensor.noise_sigma_nT[i] >= 0)) throw Error("noise sigmas must not be negative");
  for (const Tone& t : c.sensor.tones)
    if (!(t.frequency_Hz > 0)) throw Error("tone frequencies must be positive");
}

// Altitude each phase is flown at; transits blend between their neighbours'.
double phaseAltitude(const SimulationConfig& c, Phase p) {
  return p == Phase::Fom ? c.fom.altitude_m : c.survey.altitude_m;
}

void report(const Progress* progress, double f, const char* stage) {
  if (progress) progress->update(f, stage);
}

// The plan together with its samples: each sample's segment and phase.
struct SampledPlan {
  const DivePlan& plan;
  const TrackSamples& track;
  std::size_t size() const { return track.size(); }
  const Segment& segmentOf(std::size_t i) const { return plan.segments[track.segment[i]]; }
  Phase phaseOf(std::size_t i) const { return segmentOf(i).phase; }
};

std::vector<double> seabedAlong(const SimulationConfig& config, const TrackSamples& track) {
  std::vector<double> seabed(track.size());
  for (std::size_t i = 0; i < track.size(); ++i)
    seabed[i] = seabedDepth_m(config.seabed, track.north_m[i], track.east_m[i]);
  return seabed;
}

// Seabed-following at the phase's altitude, constant in the manoeuvre (plus the climbs and
// dives of the squares); the caller smooths it to the vehicle's response time.
std::vector<double> depthTarget(const SimulationConfig& config, const SampledPlan& sp,
                                const std::vector<double>& seabed) {
  const std::size_t n = sp.size();
  std::vector<double> depth_target(n);
  const double fom_depth_m =
      seabedDepth_m(config.seabed, sp.plan.fom_centre.north_m, sp.plan.fom_centre.east_m) -
      config.fom.altitude_m;
  // Peak slope of −H/2·(1 − cos(2πs/L)) is H·π/L: H gives the planned peak pitch.
  const double dive_side_m = config.fom.side_m - 2 * config.fom.radius_m;
  const double dive_height_m = std::tan(degToRad(config.fom.pitch_deg)) * dive_side_m / kPi;
  for (std::size_t i = 0; i < n;) {
    const Phase p = sp.phaseOf(i);
    std::size_t j = i;
    while (j < n && sp.phaseOf(j) == p) ++j;
    for (std::size_t k = i; k < j; ++k) {
      if (p == Phase::Fom) {
        double d = fom_depth_m;
        const Segment& s = sp.segmentOf(k);
        if (config.fom.pattern == FomPattern::Squares && s.turn == 0)
          d -= 0.5 * dive_height_m *
               (1 - std::cos(2 * kPi * sp.track.s_in_segment_m[k] / s.length_m));
        depth_target[k] = d;
      } else if (p == Phase::Transit) {
        const double from =
            i == 0 ? config.fom.altitude_m : phaseAltitude(config, sp.phaseOf(i - 1));
        const double to = j == n ? config.survey.altitude_m : phaseAltitude(config, sp.phaseOf(j));
        const double f = static_cast<double>(k - i) / static_cast<double>(j - i);
        depth_target[k] = seabed[k] - (from + (to - from) * 0.5 * (1 - std::cos(kPi * f)));
      } else {
        depth_target[k] = seabed[k] - config.survey.altitude_m;
      }
    }
    i = j;
  }
  return depth_target;
}

// Amplitude of the small pitch and roll oscillations and the banked roll in turns, with the
// values of the phase, blended at phase changes.
struct AttitudeShape {
  std::vector<double> wobble_deg;
  std::vector<double> roll_deg;
};

AttitudeShape attitudeShape(const SimulationConfig& config, const SampledPlan& sp,
                            std::size_t window) {
  const std::size_t n = sp.size();
  std::vector<double> wobble_deg(n), roll_target(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Segment& s = sp.segmentOf(i);
    const bool fom = s.phase == Phase::Fom;
    wobble_deg[i] = fom ? config.fom.wobble_deg : config.survey.wobble_deg;
    double bank = config.survey.turn_roll_deg;
    if (fom && config.fom.pattern == FomPattern::FigureEight) bank = config.fom.roll_deg;
    if (fom && config.fom.pattern == FomPattern::Spins) bank = 0;
    roll_target[i] = s.turn * bank;
  }
  AttitudeShape shape;
  shape.wobble_deg = smooth(wobble_deg, window);
  shape.roll_deg = smooth(roll_target, window);
  return shape;
}

// Pitch oscillates through a matching depth ripple, so depth and pitch stay consistent.
void addPitchRipple(const SimulationConfig& config, const std::vector<double>& wobble_deg,
                    std::vector<double>& depth) {
  const double rate = config.sample_rate_Hz;
  const double ripple_per_deg_m = config.vehicle.speed_mps * kPitchWobblePeriod_s / (2 * kPi);
  for (std::size_t i = 0; i < depth.size(); ++i) {
    const double t = static_cast<double>(i) / rate;
    depth[i] += std::tan(degToRad(wobble_deg[i])) * ripple_per_deg_m *
                std::sin(2 * kPi * t / kPitchWobblePeriod_s);
  }
}

void logDepthAndAttitude(const SimulationConfig& config, const TrackSamples& track,
                         const std::vector<double>& seabed, const std::vector<double>& depth,
                         const AttitudeShape& shape, io::DiveLog& log) {
  const std::size_t n = track.size();
  const double rate = config.sample_rate_Hz;
  const double spacing_m = config.vehicle.speed_mps / rate;
  if (*std::min_element(depth.begin(), depth.end()) < 1.0)
    throw Error("the seabed is too shallow for the planned altitudes: the vehicle would surface");
  log.depth_m = depth;
  log.altitude_m.resize(n);
  log.heading_deg.resize(n);
  log.pitch_deg.resize(n);
  log.roll_deg.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double t = static_cast<double>(i) / rate;
    log.altitude_m[i] = seabed[i] - depth[i];
    log.heading_deg[i] = normalizedHeadingDeg(track.heading_rad[i]);
    const std::size_t a = i > 0 ? i - 1 : 0;
    const std::size_t b = std::min(n - 1, i + 1);
    const double run_m = static_cast<double>(b - a) * spacing_m;
    log.pitch_deg[i] = b > a ? radToDeg(std::atan2(-(depth[b] - depth[a]), run_m)) : 0.0;
    log.roll_deg[i] =
        shape.roll_deg[i] + shape.wobble_deg[i] * std::sin(2 * kPi * t / kRollWobblePeriod_s + 1.0);
  }
}

void logPositions(const GeographicLib::LocalCartesian& local, const TrackSamples& track,
                  const std::vector<double>& depth, io::DiveLog& log) {
  const std::size_t n = track.size();
  log.lat_deg.resize(n);
  log.lon_deg.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    double h = 0;
    local.Reverse(track.east_m[i], track.north_m[i], -depth[i], log.lat_deg[i], log.lon_deg[i], h);
  }
}

// Marks the samples of every profile in the log and records where profiles and manoeuvres
// begin and end.
void labelProfiles(const SimulationConfig& config, const SampledPlan& sp, io::DiveLog& log,
                   SimulationTruth& truth) {
  const std::size_t n = sp.size();
  const DivePlan& plan = sp.plan;
  log.line.assign(n, -1);
  for (const PlannedLine& l : plan.lines) log.line_names.push_back(l.name);
  truth.lines.resize(plan.lines.size());
  std::vector<bool> seen(plan.lines.size(), false);
  for (std::size_t i = 0; i < n; ++i) {
    const Segment& s = sp.segmentOf(i);
    if (s.phase == Phase::Fom) {
      if (truth.foms.empty() || truth.foms.back().last + 1 != i) {
        truth.foms.push_back(
            {fomKind(config.fom.pattern), config.fom.pattern, log.time_s[i], log.time_s[i], i, i});
      }
      truth.foms.back().last = i;
      truth.foms.back().end_s = log.time_s[i];
    }
    if (s.phase != Phase::Line && s.phase != Phase::Tie) continue;
    log.line[i] = s.group;
    LineTruth& lt = truth.lines[s.group];
    if (!seen[s.group]) {
      seen[s.group] = true;
      lt.name = plan.lines[s.group].name;
      lt.tie = plan.lines[s.group].tie;
      lt.heading_deg = normalizedHeadingDeg(s.start.heading_rad);
      lt.start_s = log.time_s[i];
      lt.start_lat_deg = log.lat_deg[i];
      lt.start_lon_deg = log.lon_deg[i];
      lt.start_north_m = sp.track.north_m[i];
      lt.start_east_m = sp.track.east_m[i];
    }
    lt.end_s = log.time_s[i];
    lt.end_lat_deg = log.lat_deg[i];
    lt.end_lon_deg = log.lon_deg[i];
    lt.end_north_m = sp.track.north_m[i];
    lt.end_east_m = sp.track.east_m[i];
  }
}

// Buried sources are placed below the local seabed.
void placeDipole(const SimulationConfig& config, const GeographicLib::LocalCartesian& local,
                 Dipole d, double north_m, double east_m, double burial_m,
                 std::vector<Dipole>& dipoles) {
  d.position_ned_m = {north_m, east_m, seabedDepth_m(config.seabed, north_m, east_m) + burial_m};
  double h = 0;
  local.Reverse(east_m, north_m, -d.position_ned_m.z(), d.lat_deg, d.lon_deg, h);
  dipoles.push_back(std::move(d));
}

void addPointSources(const SimulationConfig& config, const DivePlan& plan,
                     const GeographicLib::LocalCartesian& local, const Eigen::Vector3d& b_hat,
                     std::vector<Dipole>& dipoles) {
  for (const PointSource& src : config.sources) {
    double north_m = 0, east_m = 0;
    plan.surveyPoint(src.along_fraction, src.across_fraction, north_m, east_m);
    if (src.under_line) {
      const double across_m = (src.across_fraction - 0.5) * plan.survey_width_m;
      const double step_m = plan.line_count > 1 ? plan.survey_width_m / (plan.line_count - 1) : 1.0;
      const int k =
          std::clamp(static_cast<int>(std::lround(across_m / step_m + 0.5 * (plan.line_count - 1))),
                     0, plan.line_count - 1);
      const double shift_m = plan.lineOffset(k) - across_m;
      north_m += shift_m * plan.across_north;
      east_m += shift_m * plan.across_east;
    }
    Dipole d;
    d.name = src.name;
    d.kind = src.name.rfind("wreck", 0) == 0 ? "wreck" : "object";
    d.moment_ned_Am2 = src.induced_Am2 * b_hat + src.remanent_ned_Am2;
    placeDipole(config, local, d, north_m, east_m, src.burial_m, dipoles);
  }
}

void addCables(const SimulationConfig& config, const DivePlan& plan,
               const GeographicLib::LocalCartesian& local, const Eigen::Vector3d& b_hat,
               std::vector<Dipole>& dipoles) {
  for (const CableSource& cable : config.cables) {
    double n0 = 0, e0 = 0, n1 = 0, e1 = 0;
    plan.surveyPoint(cable.from_along, cable.from_across, n0, e0);
    plan.surveyPoint(cable.to_along, cable.to_across, n1, e1);
    const double length_m = std::hypot(n1 - n0, e1 - e0);
    if (!(cable.spacing_m > 0)) throw Error("the cable's dipole spacing must be positive");
    const int count = static_cast<int>(std::floor(length_m / cable.spacing_m)) + 1;
    const Eigen::Vector3d along((n1 - n0) / length_m, (e1 - e0) / length_m, 0.0);
    for (int k = 0; k < count; ++k) {
      const double f = count > 1 ? static_cast<double>(k) / (count - 1) : 0.0;
      Dipole d;
      d.name = cable.name + "-" + std::to_string(k + 1);
      d.kind = "cable";
      // The armour's magnetisation varies along the cable: periods of 17 and 23 dipoles.
      d.moment_ned_Am2 = cable.induced_Am2 * (1 + 0.3 * std::sin(2 * kPi * k / 17.0)) * b_hat +
                         cable.remanent_Am2 * std::cos(2 * kPi * k / 23.0 + 0.5) * along;
      placeDipole(config, local, d, n0 + f * (n1 - n0), e0 + f * (e1 - e0), cable.burial_m,
                  dipoles);
    }
  }
}

// The trend and the external variation are referred to the manoeuvre (see config.hpp).
// Returns the external variation at the reference time.
double referToManoeuvre(const SimulationConfig& config, const TrackSamples& track,
                        const std::vector<double>& depth, const io::DiveLog& log,
                        SimulationTruth& truth) {
  const std::size_t fom_first = truth.foms.empty() ? 0 : truth.foms.front().first;
  const std::size_t fom_last = truth.foms.empty() ? 0 : truth.foms.front().last;
  const std::size_t fom_mid = (fom_first + fom_last) / 2;
  Eigen::Vector3d fom_centroid_m = Eigen::Vector3d::Zero();
  for (std::size_t i = fom_first; i <= fom_last; ++i)
    fom_centroid_m += Eigen::Vector3d(track.north_m[i], track.east_m[i], depth[i]);
  fom_centroid_m /= static_cast<double>(fom_last - fom_first + 1);
  truth.geology_reference_ned_nT = geologyField_nT(config.geology, fom_centroid_m);
  truth.diurnal_reference_s = log.time_s[fom_mid];
  return diurnal_nT(config.diurnal, log.time_s[fom_mid], log.lon_deg[fom_mid]);
}

// The field at every sample as the vehicle's sensor reads it, with its noise; one instance
// draws all the vector noise from one generator, sample after sample.
class SensorRun {
 public:
  SensorRun(const SimulationConfig& config, std::uint64_t seed, const TrackSamples& track,
            const std::vector<double>& depth, const std::vector<geomag::FieldNED>& main_field,
            const DipoleSet& sources, double diurnal_reference_nT, io::DiveLog& log,
            SimulationTruth& truth)
      : config_(config),
        track_(track),
        depth_(depth),
        main_field_(main_field),
        sources_(sources),
        diurnal_reference_nT_(diurnal_reference_nT),
        log_(log),
        truth_(truth),
        rng_(seed),
        m_total_(config.sensor.olsen.SP() *
                 (Eigen::Matrix3d::Identity() + config.vehicle.soft_iron)),
        o_total_(config.sensor.olsen.SP() * config.vehicle.hard_iron_nT + config.sensor.olsen.O_nT),
        // Noise maps into the calibrated frame through the equivalent model's inverse (S·P)⁻¹.
        to_cal_(truth.olsen.SP().inverse()) {
    std::uniform_real_distribution<double> uniform_phase(0.0, 2 * kPi);
    for (std::size_t k = 0; k < config.sensor.tones.size(); ++k)
      truth.tone_phase_rad.push_back(uniform_phase(rng_));
    for (const Tone& t : config.sensor.tones) tone_cal_.push_back(to_cal_ * t.amplitude_nT);
  }

  void run(const Progress* progress) {
    const std::size_t n = track_.size();
    for (auto* v : {&truth_.f_true_nT, &truth_.igrf_f_nT, &truth_.anomaly_nT, &truth_.diurnal_nT,
                    &truth_.clean_x_nT, &truth_.clean_y_nT, &truth_.clean_z_nT, &log_.mag_x_nT,
                    &log_.mag_y_nT, &log_.mag_z_nT, &log_.temp_degC})
      v->resize(n);
    double floor_variance_sum = 0;
    const std::size_t chunk = 8192;
    for (std::size_t i = 0; i < n; ++i) {
      if (i % chunk == 0)
        report(progress, 0.5 + 0.5 * static_cast<double>(i) / n, "field and sensor");
      floor_variance_sum += sample(i);
    }
    truth_.noise_floor_nT = std::sqrt(floor_variance_sum / static_cast<double>(n));
  }

  // The scalar reference draws through this same distribution: it may hold a spare value left
  // by the vector noise, which the reference's first draw takes.
  std::normal_distribution<double>& gauss() { return gauss_; }

 private:
  // Fills the sample's readings; returns its noise-floor variance.
  double sample(std::size_t i) {
    const double t = static_cast<double>(i) / config_.sample_rate_Hz;
    const Eigen::Vector3d b_true = trueField(i);
    const Eigen::Matrix3d r =
        bodyToNed(track_.heading_rad[i], degToRad(log_.pitch_deg[i]), degToRad(log_.roll_deg[i]));
    const Eigen::Vector3d h_body = r.transpose() * b_true;
    const Eigen::Vector3d clean = m_total_ * h_body + o_total_;
    const Eigen::Vector3d disturbance = sensorDisturbance(t);
    truth_.clean_x_nT[i] = clean.x();
    truth_.clean_y_nT[i] = clean.y();
    truth_.clean_z_nT[i] = clean.z();
    log_.mag_x_nT[i] = clean.x() + disturbance.x();
    log_.mag_y_nT[i] = clean.y() + disturbance.y();
    log_.mag_z_nT[i] = clean.z() + disturbance.z();
    log_.temp_degC[i] =
        config_.sensor.temp_degC + kTempDrift_degC * std::sin(2 * kPi * t / kTempDriftPeriod_s);
    return floorVariance(clean);
  }

  // The true field vector (NED) at sample i; records its total-field parts in the truth.
  Eigen::Vector3d trueField(std::size_t i) {
    const geomag::FieldNED& f = main_field_[i];
    const Eigen::Vector3d b_igrf(f.north_nT, f.east_nT, f.down_nT);
    const Eigen::Vector3d p(track_.north_m[i], track_.east_m[i], depth_[i]);
    const Eigen::Vector3d b_anom = sources_.field_nT(p) + geologyField_nT(config_.geology, p) -
                                   truth_.geology_reference_ned_nT;
    const Eigen::Vector3d b_internal = b_igrf + b_anom;
    const double external_nT =
        diurnal_nT(config_.diurnal, log_.time_s[i], log_.lon_deg[i]) - diurnal_reference_nT_;
    const Eigen::Vector3d b_true = b_internal + external_nT * b_igrf.normalized();
    const double f_igrf = b_igrf.norm();
    const double f_internal = b_internal.norm();
    truth_.igrf_f_nT[i] = f_igrf;
    truth_.anomaly_nT[i] = f_internal - f_igrf;
    truth_.f_true_nT[i] = b_true.norm();
    truth_.diurnal_nT[i] = truth_.f_true_nT[i] - f_internal;
    return b_true;
  }

  Eigen::Vector3d sensorDisturbance(double t) {
    const std::vector<Tone>& tones = config_.sensor.tones;
    Eigen::Vector3d disturbance;
    for (int a = 0; a < 3; ++a) disturbance[a] = config_.sensor.noise_sigma_nT[a] * gauss_(rng_);
    for (std::size_t k = 0; k < tones.size(); ++k)
      disturbance += tones[k].amplitude_nT *
                     std::sin(2 * kPi * tones[k].frequency_Hz * t + truth_.tone_phase_rad[k]);
    return disturbance;
  }

  // To first order the total-field error is the calibrated disturbance along the field.
  double floorVariance(const Eigen::Vector3d& clean) const {
    const Eigen::Vector3d g = truth_.olsen.calibrate(clean).normalized();
    double variance = 0;
    for (int a = 0; a < 3; ++a) {
      const double proj = g.dot(to_cal_.col(a)) * config_.sensor.noise_sigma_nT[a];
      variance += proj * proj;
    }
    for (const Eigen::Vector3d& tc : tone_cal_) variance += 0.5 * g.dot(tc) * g.dot(tc);
    return variance;
  }

  const SimulationConfig& config_;
  const TrackSamples& track_;
  const std::vector<double>& depth_;
  const std::vector<geomag::FieldNED>& main_field_;
  const DipoleSet& sources_;
  const double diurnal_reference_nT_;
  io::DiveLog& log_;
  SimulationTruth& truth_;
  std::mt19937_64 rng_;
  const Eigen::Matrix3d m_total_;
  const Eigen::Vector3d o_total_;
  const Eigen::Matrix3d to_cal_;
  std::vector<Eigen::Vector3d> tone_cal_;
  std::normal_distribution<double> gauss_{0.0, 1.0};
};

// A generator of its own, so adding the reference leaves the vector noise unchanged.
void addScalarReference(const SimulationConfig& config, std::uint64_t seed,
                        std::normal_distribution<double>& gauss, const SimulationTruth& truth,
                        io::DiveLog& log) {
  std::mt19937_64 ref_rng(seed ^ 0x5ca1a5ef5ca1a5efULL);
  log.f_ref_nT.resize(truth.f_true_nT.size());
  for (std::size_t i = 0; i < truth.f_true_nT.size(); ++i)
    log.f_ref_nT[i] = truth.f_true_nT[i] + config.scalar_reference.sigma_nT * gauss(ref_rng);
}

}  // namespace

calibration::Olsen9 equivalentOlsen(const SimulationConfig& config) {
  const Eigen::Matrix3d sp = config.sensor.olsen.SP();
  const Eigen::Matrix3d m = sp * (Eigen::Matrix3d::Identity() + config.vehicle.soft_iron);
  const Eigen::Vector3d o = sp * config.vehicle.hard_iron_nT + config.sensor.olsen.O_nT;
  return calibration::Olsen9::fromAffine(m, o);
}

namespace {

// The field was computed at each row's own position; a late magnetometer stamp means the
// navigation logged with the row is the vehicle's lag_s later: every navigation and attitude
// channel is read lag_s ahead (held at the last value past the end).
void delayMagnetometer(double lag_s, io::DiveLog& log) {
  const std::size_t n = log.size();
  for (std::vector<double>* c : {&log.lat_deg, &log.lon_deg, &log.depth_m, &log.altitude_m,
                                 &log.heading_deg, &log.pitch_deg, &log.roll_deg}) {
    if (c->size() != n) continue;
    const std::vector<double> v = *c;
    const bool angle = c == &log.heading_deg;
    std::size_t j = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const double t = std::clamp(log.time_s[i] + lag_s, log.time_s.front(), log.time_s.back());
      while (j + 2 < n && log.time_s[j + 1] <= t) ++j;
      while (j > 0 && log.time_s[j] > t) --j;
      const std::size_t k = std::min(j + 1, n - 1);
      const double span = log.time_s[k] - log.time_s[j];
      const double w = span > 0 ? std::clamp((t - log.time_s[j]) / span, 0.0, 1.0) : 0.0;
      const double d = angle ? std::remainder(v[k] - v[j], 360.0) : v[k] - v[j];
      (*c)[i] = angle ? std::fmod(v[j] + w * d + 360.0, 360.0) : v[j] + w * d;
    }
  }
}

}  // namespace

SimulatedDive simulate(const SimulationConfig& config, std::uint64_t seed,
                       const Progress* progress) {
  validate(config);
  report(progress, 0.0, "planning the track");

  SimulatedDive dive;
  dive.config = config;
  dive.seed = seed;
  SimulationTruth& truth = dive.truth;
  truth.olsen = equivalentOlsen(config);

  const DivePlan plan = planDive(config);
  const double rate = config.sample_rate_Hz;
  const double spacing_m = config.vehicle.speed_mps / rate;
  const TrackSamples track = sampleTrack(plan, spacing_m);
  const SampledPlan sampled{plan, track};
  const std::size_t n = track.size();

  io::DiveLog& log = dive.log;
  log.time_s.resize(n);
  for (std::size_t i = 0; i < n; ++i)
    log.time_s[i] = config.start_s + static_cast<double>(i) / rate;

  report(progress, 0.05, "attitude and depth");
  const std::vector<double> seabed = seabedAlong(config, track);
  const auto window =
      static_cast<std::size_t>(std::max(1.0, std::round(config.smoothing_s * rate)));
  std::vector<double> depth = smooth(depthTarget(config, sampled, seabed), window);
  const AttitudeShape shape = attitudeShape(config, sampled, window);
  addPitchRipple(config, shape.wobble_deg, depth);
  logDepthAndAttitude(config, track, seabed, depth, shape, log);

  const GeographicLib::LocalCartesian local(config.origin_lat_deg, config.origin_lon_deg, 0.0);
  logPositions(local, track, depth, log);
  labelProfiles(config, sampled, log, truth);

  report(progress, 0.15, "IGRF-14");
  const geomag::Igrf& igrf = geomag::Igrf::igrf14();
  std::vector<geomag::GeodeticPoint> points(n);
  std::vector<double> years(n);
  for (std::size_t i = 0; i < n; ++i) {
    points[i] = {log.lat_deg[i], log.lon_deg[i], -depth[i]};
    years[i] = decimalYear(log.time_s[i]);
  }
  const std::vector<geomag::FieldNED> main_field = igrf.field(points, years);

  // Buried sources: induced moments along the main field over the survey.
  report(progress, 0.45, "buried sources");
  const geomag::FieldNED centre_field = igrf.field(
      geomag::GeodeticPoint{log.lat_deg[n / 2], log.lon_deg[n / 2], -depth[n / 2]}, years[n / 2]);
  const Eigen::Vector3d b_hat =
      Eigen::Vector3d(centre_field.north_nT, centre_field.east_nT, centre_field.down_nT)
          .normalized();
  std::vector<Dipole> dipoles;
  addPointSources(config, plan, local, b_hat, dipoles);
  addCables(config, plan, local, b_hat, dipoles);
  const auto [nmin, nmax] = std::minmax_element(track.north_m.begin(), track.north_m.end());
  const auto [emin, emax] = std::minmax_element(track.east_m.begin(), track.east_m.end());
  const DipoleSet sources(dipoles, *nmin, *nmax, *emin, *emax);
  truth.dipoles = std::move(dipoles);
  const double diurnal_reference_nT = referToManoeuvre(config, track, depth, log, truth);

  report(progress, 0.5, "field and sensor");
  SensorRun sensor(config, seed, track, depth, main_field, sources, diurnal_reference_nT, log,
                   truth);
  sensor.run(progress);
  if (config.scalar_reference.enabled) addScalarReference(config, seed, sensor.gauss(), truth, log);
  if (config.mag_lag_s != 0) delayMagnetometer(config.mag_lag_s, log);
  // Dropped only now: the sensor saw the attitude whether or not the log records it.
  if (!config.attitude_columns) {
    log.heading_deg.clear();
    log.pitch_deg.clear();
    log.roll_deg.clear();
  }
  report(progress, 1.0, "done");
  return dive;
}

}  // namespace auvmag::simulation
