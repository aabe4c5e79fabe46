#pragma once
// What a synthetic dive is made of: the track plan, the seabed, the magnetic sources, the
// vehicle's own field and the sensor. Plain values, filled by preset() and adjustable before
// simulate(). Frames: local NED about the origin (north_m, east_m, depth_m positive down);
// the vehicle/sensor frame is x forward, y starboard, z down.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "calibration/olsen9.hpp"

namespace auvmag::simulation {

enum class FomPattern {
  FigureEight,  ///< two circles tangent at the entry point: clockwise, then counter-clockwise
  Spins,        ///< `repeats` level turns clockwise, then as many counter-clockwise
  Squares,      ///< `repeats` coincident clockwise squares with a climb and a dive per side
};

/// The calibration manoeuvre (figure of merit), flown at the start of the dive.
struct FomPlan {
  FomPattern pattern = FomPattern::FigureEight;
  double radius_m = 30;  ///< circle radius (FigureEight, Spins); corner radius (Squares)
  double side_m = 100;   ///< square side (Squares)
  int repeats = 1;       ///< figure-8s, rotations each way, or squares
  double roll_deg = 0;   ///< bank held in the FigureEight circles (starboard down in a right turn)
  double pitch_deg = 0;  ///< peak pitch of the climb and dive on each square side
  double wobble_deg = 0.3;  ///< amplitude of the small pitch and roll oscillations
  double altitude_m = 20;   ///< above the seabed at the manoeuvre's centre
  double standoff_m = 350;  ///< horizontal distance from the manoeuvre to the survey's edge
};

/// Parallel survey lines (alternating direction) crossed by perpendicular tie lines.
struct SurveyPlan {
  int lines = 10;
  double line_length_m = 300;
  double line_spacing_m = 20;
  int tie_lines = 3;
  double azimuth_deg = 30;  ///< heading of the first line
  double altitude_m = 3;    ///< above the seabed, held on lines, ties and turns
  double run_in_m = 15;     ///< straight run before and after each line (not on the profile)
  double turn_radius_m = 8;
  double turn_roll_deg = 4;  ///< bank in turns of the survey and transits
  double wobble_deg = 0.3;   ///< amplitude of the small pitch and roll oscillations
};

/// Smooth synthetic seabed: depth_m(n, e) = base + slopes + one undulation.
struct SeabedModel {
  double base_depth_m = 60;
  double slope_north = 0.004;  ///< metres of depth per metre north
  double slope_east = -0.003;
  double undulation_m = 2.5;
  double undulation_wavelength_m = 450;
};

/// A buried point source placed relative to the survey box (so it stays in place when the
/// survey is scaled): fractions 0..1 along the lines and across them. Its moment is an induced
/// part along the local main field plus a remanent part.
struct PointSource {
  std::string name;
  double along_fraction = 0.5;
  double across_fraction = 0.5;
  bool under_line = false;  ///< snap across to the nearest survey line
  double burial_m = 1;      ///< magnetic centre below the seabed
  double induced_Am2 = 0;
  Eigen::Vector3d remanent_ned_Am2 = Eigen::Vector3d::Zero();
};

/// A buried cable: a chain of weak dipoles from one survey-box point to another (fractions may
/// lie outside 0..1 so the cable runs past the survey).
struct CableSource {
  std::string name = "cable";
  double from_along = -0.2, from_across = 0.1;
  double to_along = 1.2, to_across = 0.8;
  double burial_m = 0.5;
  double spacing_m = 2;
  double induced_Am2 = 0.6;   ///< per dipole, along the main field
  double remanent_Am2 = 0.4;  ///< per dipole, along the cable, its sign and size varying along it
};

/// One term of the geological trend: the field of a potential V = (a/k) e^{k·depth} cos(k·x),
/// harmonic in the water, so long-wavelength, source-free and physically consistent. The
/// simulator refers the trend to the manoeuvre's centroid (its field there is subtracted, a
/// constant and so still source-free), as a calibration site is chosen where the IGRF holds.
struct GeologyWave {
  double wavelength_m = 3000;
  double azimuth_deg = 0;    ///< direction of the wave vector, clockwise from north
  double amplitude_nT = 20;  ///< |B| at the sea surface
  double phase_rad = 0;
};

/// Sq-like daily variation added along the main field: a 24 h and a 12 h harmonic of local
/// solar time with minimum near noon, referred to its value at the middle of the manoeuvre
/// (the calibration's reference epoch).
struct DiurnalModel {
  double amplitude_24h_nT = 8;
  double amplitude_12h_nT = 3;
};

/// The vehicle's own field in its frame: induced (I + A)·H and permanent h.
struct VehicleModel {
  double speed_mps = 1.5;
  Eigen::Matrix3d soft_iron = Eigen::Matrix3d::Zero();  ///< A (dimensionless)
  Eigen::Vector3d hard_iron_nT = Eigen::Vector3d::Zero();
};

/// A thruster tone in the sensor output (phase drawn from the seed).
struct Tone {
  double frequency_Hz = 2;
  Eigen::Vector3d amplitude_nT = Eigen::Vector3d::Zero();
};

/// The fluxgate: H_mes = S·P·H + O (docs/spec.md §3) plus white noise and tones.
struct SensorModel {
  calibration::Olsen9 olsen;
  Eigen::Vector3d noise_sigma_nT{1.0, 1.0, 1.0};
  std::vector<Tone> tones;
  double temp_degC = 14.0;  ///< mean sensor temperature (a slow drift of ±0.3 °C is added)
};

/// An optional scalar reference magnetometer towed with the vehicle (docs/spec.md §1 `f_ref`): the
/// true total field plus white noise, for calibrations with `--reference column`.
struct ScalarReference {
  bool enabled = false;
  double sigma_nT = 0.05;
};

struct SimulationConfig {
  std::string preset;
  double sample_rate_Hz = 10;
  double origin_lat_deg = 43.05;  ///< start point and origin of the local frame (off Toulon)
  double origin_lon_deg = 5.95;
  double start_s = 1714554000;  ///< 2024-05-01T09:00:00Z
  double smoothing_s = 4;       ///< attitude/depth response time of the vehicle
  FomPlan fom;
  SurveyPlan survey;
  SeabedModel seabed;
  VehicleModel vehicle;
  SensorModel sensor;
  std::vector<PointSource> sources;
  std::vector<CableSource> cables;
  std::vector<GeologyWave> geology;
  DiurnalModel diurnal;
  ScalarReference scalar_reference;
  /// false: the log has no heading, pitch or roll (a magnetometer logged without the vehicle's
  /// navigation), so manoeuvres must be found from the field alone.
  bool attitude_columns = true;
  /// The magnetometer's time stamps late by this much (s): the sample stamped t was measured
  /// where the vehicle was at t − mag_lag_s (docs/spec.md §4.3 lag), so the logged navigation
  /// of each row is the vehicle's at the row's time while its field is from earlier.
  double mag_lag_s = 0;
};

}  // namespace auvmag::simulation
