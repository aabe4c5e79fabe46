#pragma once
// Files of a simulated dive (docs/spec.md §2 `auvmag simulate`), each written atomically:
//   DIR/log.csv    the dive log in the docs/spec.md §1 layout
//   DIR/truth.json the parameters and sources behind it (true Olsen parameters in params.json
//                  key style: S, u_deg, O_nT)
//   DIR/truth.csv  per sample: time, f_true_nT, igrf_f_nT, anomaly_nT, diurnal_nT
// Output is a pure function of the dive: the same dive gives byte-identical files.

#include <ostream>
#include <string>

#include "common/progress.hpp"
#include "simulation/simulator.hpp"

namespace auvmag::simulation {

/// Creates dir if needed and writes the three files. Throws Error naming the path.
void writeSimulation(const SimulatedDive& dive, const std::string& dir,
                     const Progress* progress = nullptr);

void writeLogCsv(const SimulatedDive& dive, std::ostream& out, const Progress* progress = nullptr);
void writeTruthCsv(const SimulatedDive& dive, std::ostream& out,
                   const Progress* progress = nullptr);
std::string truthJson(const SimulatedDive& dive);

}  // namespace auvmag::simulation
