#include "simulation/presets.hpp"

#include <cmath>

#include "calibration/olsen9_units.hpp"
#include "common/error.hpp"

namespace auvmag::simulation {
namespace {

// What every preset shares: the site, the buried sources and the external field.
SimulationConfig common() {
  SimulationConfig c;
  // A wreck under the middle line: ~1 000 nT at 3 m altitude, hundreds on the neighbouring
  // samples; small objects of ~10 nT under lines; one object between lines.
  c.sources.push_back({"wreck", 0.5, 0.5, true, 1.5, 300.0, {60.0, -90.0, 20.0}});
  c.sources.push_back({"object-1", 0.2, 0.25, true, 0.5, 2.5, {0.5, 0.3, 0.0}});
  c.sources.push_back({"object-2", 0.75, 0.7, true, 0.5, 2.0, {-0.4, 0.6, 0.2}});
  c.sources.push_back({"object-3", 0.35, 0.85, true, 0.8, 3.0, {0.0, 0.0, 0.8}});
  c.sources.push_back({"object-4", 0.85, 0.15, false, 0.5, 3.0, {0.0, -0.5, 0.0}});
  c.cables.push_back(CableSource{});
  // A regional trend of ~0.02 nT/m: a few nT across the survey, and about 1 nT over the
  // manoeuvre, so an IGRF-referenced calibration there still sees the truth.
  c.geology = {{6000.0, 150.0, 15.0, 1.1}, {2500.0, 60.0, 10.0, 0.3}, {1200.0, 20.0, 3.0, 2.0}};
  c.sensor.temp_degC = 14.0;
  return c;
}

calibration::Olsen9 sensor(double s1, double s2, double s3, double u1_deg, double u2_deg,
                           double u3_deg, double o1_nT, double o2_nT, double o3_nT) {
  Eigen::Matrix<double, 9, 1> values;
  values << s1, s2, s3, u1_deg, u2_deg, u3_deg, o1_nT, o2_nT, o3_nT;
  return calibration::fromDisplayValues(values);
}

Eigen::Matrix3d matrix(double a00, double a01, double a02, double a10, double a11, double a12,
                       double a20, double a21, double a22) {
  Eigen::Matrix3d m;
  m << a00, a01, a02, a10, a11, a12, a20, a21, a22;
  return m;
}

SimulationConfig nemosens() {
  SimulationConfig c = common();
  c.preset = "nemosens";
  c.sample_rate_Hz = 10;
  c.vehicle.speed_mps = 1.5;
  c.fom.pattern = FomPattern::FigureEight;
  c.fom.radius_m = 25;
  c.fom.repeats = 1;
  c.fom.roll_deg = 25;
  c.fom.wobble_deg = 0.5;
  c.vehicle.hard_iron_nT = {60.0, -38.0, 49.0};
  c.vehicle.soft_iron =
      matrix(4.2e-4, 1.4e-4, -0.7e-4, 0.7e-4, -2.8e-4, 2.1e-4, -1.4e-4, 0.7e-4, 3.5e-4);
  c.sensor.olsen = sensor(1.0012, 0.9991, 1.0006, 0.05, -0.08, 0.04, 12.0, -18.0, 25.0);
  c.sensor.noise_sigma_nT = {1.0, 1.0, 1.2};
  c.sensor.tones = {{1.6, {1.5, 1.0, 0.6}}, {3.1, {0.6, 1.2, 0.5}}};
  return c;
}

SimulationConfig sentry() {
  SimulationConfig c = common();
  c.preset = "sentry";
  c.sample_rate_Hz = 10;
  c.vehicle.speed_mps = 1.0;
  c.survey.line_length_m = 250;
  c.fom.pattern = FomPattern::Spins;
  c.fom.radius_m = 10;
  c.fom.repeats = 2;
  c.fom.wobble_deg = 1.0;
  c.vehicle.hard_iron_nT = {183.0, 141.0, -216.0};
  c.vehicle.soft_iron =
      matrix(1.25e-3, -3.3e-4, 2.5e-4, 2.5e-4, -8.3e-4, -1.7e-4, 1.7e-4, 3.3e-4, 6.6e-4);
  c.sensor.olsen = sensor(0.9985, 1.0010, 1.0020, -0.06, 0.10, -0.07, -22.0, 9.0, -15.0);
  c.sensor.noise_sigma_nT = {1.5, 1.5, 1.5};
  c.sensor.tones = {{1.1, {2.5, 1.5, 1.0}}, {2.4, {1.0, 2.0, 1.2}}};
  return c;
}

SimulationConfig hugin() {
  SimulationConfig c = common();
  c.preset = "hugin";
  c.sample_rate_Hz = 20;
  c.vehicle.speed_mps = 2.0;
  c.survey.lines = 8;
  c.survey.line_length_m = 280;
  c.survey.line_spacing_m = 25;
  c.survey.turn_radius_m = 10;
  c.fom.pattern = FomPattern::Squares;
  c.fom.side_m = 100;
  c.fom.radius_m = 10;
  c.fom.repeats = 2;
  c.fom.pitch_deg = 20.5;  // smoothing to the vehicle's response trims the peak to ~20°
  c.fom.altitude_m = 25;
  c.vehicle.hard_iron_nT = {-266.0, 211.0, 366.0};
  c.vehicle.soft_iron =
      matrix(2.0e-3, 5.5e-4, -4.4e-4, -3.3e-4, -1.33e-3, 6.7e-4, 5.5e-4, -3.3e-4, 1.55e-3);
  c.sensor.olsen = sensor(1.0008, 0.9994, 1.0015, 0.03, 0.06, -0.05, 8.0, 14.0, -30.0);
  c.sensor.noise_sigma_nT = {0.8, 0.8, 1.0};
  c.sensor.tones = {{1.3, {1.2, 0.8, 1.5}}, {2.7, {0.7, 1.0, 0.6}}};
  return c;
}

// Two coincident 40 m squares turned at the corners within a few samples (Bloomer et al.'s
// HUGIN manoeuvre as logged): the headings are four clusters, not a filled circle.
SimulationConfig squaresSharp() {
  SimulationConfig c = hugin();
  c.preset = "squares-sharp";
  c.fom.side_m = 40;
  c.fom.radius_m = 0.25;  // a quarter turn in ~0.4 m: 4 samples at 20 Hz and 2 m/s
  return c;
}

// HUGIN's squares flown level: the same headings without the dives.
SimulationConfig squaresLevel() {
  SimulationConfig c = hugin();
  c.preset = "squares-level";
  c.fom.pitch_deg = 0;
  return c;
}

// A small AUV with a MEMS magnetometer: hard-iron offsets of the size of the Earth's field
// (the CK-Explorer record's were about (15, 39, −6) µT), sensitivities off by up to 3 %,
// axes up to 4° off orthogonal, and a noise of tens of nT. Against that noise a level
// figure-8 leaves S3 and O3 undetermined (banked to 20°, one combination's sigma is 3 times the
// limit), so the vehicle porpoises through it, pitch ±14°, banked to 25°: a steeper bank
// would hide the turns from a heading taken from mag_x/mag_y when the log has no attitude.
SimulationConfig mems() {
  SimulationConfig c = common();
  c.preset = "mems";
  c.sample_rate_Hz = 10;
  c.vehicle.speed_mps = 1.2;
  c.survey.line_length_m = 250;
  c.fom.pattern = FomPattern::FigureEight;
  c.fom.radius_m = 20;
  c.fom.roll_deg = 25;
  c.fom.wobble_deg = 14;
  c.vehicle.hard_iron_nT = {140.0, -95.0, 110.0};
  c.vehicle.soft_iron =
      matrix(6.0e-4, 2.0e-4, -1.0e-4, 1.0e-4, -4.0e-4, 3.0e-4, -2.0e-4, 1.0e-4, 5.0e-4);
  c.sensor.olsen = sensor(1.028, 0.971, 1.017, -3.6, 2.9, 3.9, 15200.0, 38900.0, -5900.0);
  c.sensor.noise_sigma_nT = {30.0, 30.0, 35.0};
  c.sensor.tones = {{1.9, {12.0, 8.0, 6.0}}};
  return c;
}

}  // namespace

std::vector<std::string> presetNames() {
  return {"nemosens", "sentry", "hugin", "squares-sharp", "squares-level", "mems"};
}

void setSurveyAltitude(SimulationConfig& config, double altitude_m) {
  config.seabed.base_depth_m += altitude_m - config.survey.altitude_m;
  config.survey.altitude_m = altitude_m;
}

void scaleWreckPeak(SimulationConfig& config, double peak_nT) {
  for (PointSource& s : config.sources) {
    if (s.name != "wreck") continue;
    const double d_m = config.survey.altitude_m + s.burial_m;
    const double moment_Am2 = std::hypot(s.induced_Am2, s.remanent_ned_Am2.norm());
    const double wanted_Am2 = peak_nT * d_m * d_m * d_m / 200.0;  // µ0/4π = 1e-7, T → nT
    s.induced_Am2 *= wanted_Am2 / moment_Am2;
    s.remanent_ned_Am2 *= wanted_Am2 / moment_Am2;
  }
}

SimulationConfig preset(const std::string& name) {
  if (name == "nemosens") return nemosens();
  if (name == "sentry") return sentry();
  if (name == "hugin") return hugin();
  if (name == "squares-sharp") return squaresSharp();
  if (name == "squares-level") return squaresLevel();
  if (name == "mems") return mems();
  std::string known;
  for (const std::string& n : presetNames()) known += (known.empty() ? "" : ", ") + n;
  throw Error("unknown simulation preset '" + name + "' (known: " + known + ")");
}

}  // namespace auvmag::simulation
