#pragma once
// Ready-made dives after the three vehicles of Oehler et al. (2024), Table 1: each preset's
// calibration manoeuvre, sample rate and vehicle field give about the raw total-field scatter
// reported there (STD of |H_mes| − F_IGRF over the manoeuvre): NemoSens ≈ 40 nT (figure-8,
// ±25° roll), Sentry ≈ 100 nT (level spins), HUGIN ≈ 120 nT (squares with ±20° dives).

#include <string>
#include <vector>

#include "simulation/config.hpp"

namespace auvmag::simulation {

/// "nemosens", "sentry", "hugin"; "squares-sharp" (two coincident 40 m squares with ±20° dives
/// and corners turned within a few samples), "squares-level" (HUGIN's squares without dives) and
/// "mems" (a small AUV whose MEMS magnetometer has offsets of tens of µT, a figure-8).
std::vector<std::string> presetNames();

/// The named preset; throws Error naming the known presets for any other name.
SimulationConfig preset(const std::string& name);

/// The survey flown at `altitude_m` above the seabed, the seabed lowered by the change so the
/// vehicle keeps its depth (`simulate --altitude`).
void setSurveyAltitude(SimulationConfig& config, double altitude_m);
/// The wreck's moment scaled so that a dipole's peak below the line, 2·(µ0/4π)·m/d³ at
/// d = survey altitude + burial, is `peak_nT` (`simulate --wreck-nT`): at 60 m and 1,600 nT,
/// issue 14's Sentry-like anomaly, wider than 120 m profiles.
void scaleWreckPeak(SimulationConfig& config, double peak_nT);

}  // namespace auvmag::simulation
