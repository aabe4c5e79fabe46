#pragma once
// Spherical-harmonic coefficient tables in the igrfNNcoeffs.txt layout (IAGA V-MOD release
// files): comment lines "# …", a label line "c/s deg ord …", a header "g/h n m <epochs…> [SV]"
// and one row per coefficient "g|h n m <value per epoch…> [SV]". Values are Schmidt
// semi-normalised, in nT for the main field and nT/yr for the secular variation (SV).

#include <string>
#include <string_view>
#include <vector>

namespace auvmag::geomag {

/// Highest degree supported by the synthesis (IGRF-11 … IGRF-14 stop at 13).
constexpr int kMaxDegree = 13;
/// Number of (n, m) pairs with 0 ≤ m ≤ n ≤ kMaxDegree (n = 0 included so that the index is
/// simply n(n+1)/2 + m).
constexpr int kCoefficientCount = (kMaxDegree + 1) * (kMaxDegree + 2) / 2;
/// Position of (n, m) in the coefficient arrays below.
constexpr int coefficientIndex(int n, int m) { return n * (n + 1) / 2 + m; }

/// One parsed table, as it stands in the file.
struct CoefficientTable {
  std::vector<double> epochs_yr;  ///< main-field epochs (decimal years), strictly increasing
  /// g and h per epoch (nT), each of size kCoefficientCount, indexed by coefficientIndex().
  /// Coefficients absent from the file for an epoch (h(n,0), n = 0) are 0.
  std::vector<std::vector<double>> g_nT, h_nT;
  /// Secular variation after the last epoch (nT/yr), empty when the table has no SV column.
  std::vector<double> g_sv_nT_per_yr, h_sv_nT_per_yr;
  /// End of the SV extrapolation (decimal year), e.g. 2030.0 for the column "2025-30";
  /// equal to the last epoch when the table has no SV column.
  double sv_end_yr = 0;
  int degree = 0;  ///< highest n present in the table
};

/// Parses a table. `name` is used in error messages (usually the file path). Throws
/// auvmag::InputError naming the line and column of the first malformed item, or line 0
/// when a coefficient is missing altogether.
CoefficientTable parseCoefficientTable(std::string_view text, const std::string& name);

/// The released igrf14coeffs.txt, compiled into the library from resources/ at build time.
std::string_view igrf14TableText();

}  // namespace auvmag::geomag
