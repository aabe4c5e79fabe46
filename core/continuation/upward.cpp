#include "continuation/upward.hpp"

#include <fftw3.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <complex>
#include <cstddef>
#include <cstdio>
#include <cstring>
#include <memory>
#include <mutex>
#include <string>

#include "common/error.hpp"
#include "common/statistics.hpp"
#include "common/units.hpp"

namespace auvmag::continuation {
namespace {

// Beyond this many padded cells (1 GiB of doubles) the request is a mistake, not a map.
constexpr std::size_t kMaxPaddedCells = std::size_t{1} << 27;
constexpr int kMinPad = 8;

// FFTW's planner (and plan destruction) is not thread-safe; execution of a plan is.
std::mutex& fftwPlannerMutex() {
  static std::mutex mutex;
  return mutex;
}

template <typename T>
struct FftwBuffer {
  explicit FftwBuffer(std::size_t n) : data(static_cast<T*>(fftw_malloc(sizeof(T) * n))) {
    if (data == nullptr) throw Error("continuation: out of memory for the FFT");
  }
  ~FftwBuffer() { fftw_free(data); }
  FftwBuffer(const FftwBuffer&) = delete;
  FftwBuffer& operator=(const FftwBuffer&) = delete;
  T* data;
};

class FftwPlan {
 public:
  explicit FftwPlan(fftw_plan plan) : plan_(plan) {
    if (plan_ == nullptr) throw Error("continuation: FFTW could not plan the transform");
  }
  ~FftwPlan() {
    std::lock_guard<std::mutex> lock(fftwPlannerMutex());
    fftw_destroy_plan(plan_);
  }
  FftwPlan(const FftwPlan&) = delete;
  FftwPlan& operator=(const FftwPlan&) = delete;
  void execute() const { fftw_execute(plan_); }

 private:
  fftw_plan plan_;
};

void checkHeight(double height_m) {
  if (!std::isfinite(height_m)) throw Error("continuation: the height is not a finite number");
  if (height_m < 0) {
    char text[32];
    std::snprintf(text, sizeof text, "%g", height_m);
    throw Error(std::string("continuation: downward continuation (height ") + text +
                " m) amplifies noise without bound and is not supported; give a height > 0");
  }
}

// Smallest n' ≥ n whose only prime factors are 2, 3, 5 and 7 (FFTW's fast sizes).
int fftSize(int n) {
  for (int m = std::max(n, 1);; ++m) {
    int r = m;
    for (int p : {2, 3, 5, 7}) {
      while (r % p == 0) r /= p;
    }
    if (r == 1) return m;
  }
}

// One axis of the padded domain: `n` data samples placed at `left` in `size`, the padding
// filled by mirroring the data (half-sample symmetric, so no step at the data's edge) and
// weighted by a cosine taper that reaches zero where the periodic domain wraps round.
struct PaddedAxis {
  int n = 0, size = 0, left = 0;

  PaddedAxis(int samples, double pad_cells) : n(samples) {
    // Clamped so a silly height gives a "too many cells" error, not an int overflow.
    const int pad = std::max(
        {kMinPad, (samples + 1) / 2, static_cast<int>(std::ceil(std::min(pad_cells, 1e8)))});
    size = fftSize(samples + 2 * pad);
    left = (size - samples) / 2;
  }

  int source(int p) const {
    const int period = 2 * n;
    int i = (p - left) % period;
    if (i < 0) i += period;
    return i < n ? i : period - 1 - i;
  }

  double weight(int p) const {
    if (p < left) return 0.5 * (1.0 - std::cos(kPi * p / left));
    const int right = size - left - n;
    const int s = p - (left + n - 1);
    if (s <= 0) return 1.0;
    return 0.5 * (1.0 + std::cos(kPi * s / (right + 1)));
  }

  /// Wavenumber (cycles per metre) of FFT bin j.
  double wavenumber(int j, double spacing_m) const {
    return (j <= size / 2 ? j : j - size) / (size * spacing_m);
  }
};

// Fills the no-data cells layer by layer outward from the data (each cell the mean of its
// already-known 8-neighbours), so the FFT sees a continuous surface.
void fillGaps(std::vector<double>& v, int cols, int rows) {
  std::vector<int> layer(v.size(), -1);
  std::vector<std::size_t> order;
  order.reserve(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (!std::isnan(v[i])) {
      layer[i] = 0;
      order.push_back(i);
    }
  }
  for (std::size_t q = 0; q < order.size(); ++q) {
    const int c = static_cast<int>(order[q] % cols), r = static_cast<int>(order[q] / cols);
    for (int dr = -1; dr <= 1; ++dr) {
      for (int dc = -1; dc <= 1; ++dc) {
        const int cc = c + dc, rr = r + dr;
        if (cc < 0 || rr < 0 || cc >= cols || rr >= rows) continue;
        const std::size_t k = static_cast<std::size_t>(rr) * cols + cc;
        if (layer[k] >= 0) continue;
        layer[k] = layer[order[q]] + 1;
        order.push_back(k);
      }
    }
  }
  for (std::size_t i : order) {
    if (layer[i] == 0) continue;
    const int c = static_cast<int>(i % cols), r = static_cast<int>(i / cols);
    double sum = 0;
    int count = 0;
    for (int dr = -1; dr <= 1; ++dr) {
      for (int dc = -1; dc <= 1; ++dc) {
        const int cc = c + dc, rr = r + dr;
        if (cc < 0 || rr < 0 || cc >= cols || rr >= rows) continue;
        const std::size_t k = static_cast<std::size_t>(rr) * cols + cc;
        if (layer[k] < layer[i]) {
          sum += v[k];
          ++count;
        }
      }
    }
    v[i] = sum / count;
  }
}

// Least-squares a + b·x + c·y (or the mean a) over the points where `valid`.
Eigen::Vector3d fitTrend(const std::vector<double>& x, const std::vector<double>& y,
                         const std::vector<double>& v, const std::vector<char>& valid,
                         Detrend detrend) {
  Eigen::Matrix3d ata = Eigen::Matrix3d::Zero();
  Eigen::Vector3d atb = Eigen::Vector3d::Zero();
  double sum = 0;
  std::size_t count = 0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (!valid[i]) continue;
    const Eigen::Vector3d a(1.0, x[i], y[i]);
    ata += a * a.transpose();
    atb += a * v[i];
    sum += v[i];
    ++count;
  }
  if (detrend == Detrend::Mean) return {sum / static_cast<double>(count), 0, 0};
  // The minimum-norm solution keeps the slope along a single row, column or profile (where
  // y is 0 throughout) and sets the undetermined one to 0.
  return ata.completeOrthogonalDecomposition().solve(atb);
}

/// A real array, its half spectrum and the FFTW plans between them.
class Transform {
 public:
  /// One dimension of n samples.
  explicit Transform(int n) : real(n), spectrum(n / 2 + 1) {
    std::lock_guard<std::mutex> lock(fftwPlannerMutex());
    adopt(fftw_plan_dft_r2c_1d(n, real.data, spectrum.data, FFTW_ESTIMATE),
          fftw_plan_dft_c2r_1d(n, spectrum.data, real.data, FFTW_ESTIMATE));
  }
  /// Two dimensions, rows x cols, row-major.
  Transform(int rows, int cols)
      : real(static_cast<std::size_t>(cols) * rows),
        spectrum(static_cast<std::size_t>(rows) * (cols / 2 + 1)) {
    std::lock_guard<std::mutex> lock(fftwPlannerMutex());
    adopt(fftw_plan_dft_r2c_2d(rows, cols, real.data, spectrum.data, FFTW_ESTIMATE),
          fftw_plan_dft_c2r_2d(rows, cols, spectrum.data, real.data, FFTW_ESTIMATE));
  }

  FftwBuffer<double> real;
  FftwBuffer<fftw_complex> spectrum;
  std::unique_ptr<FftwPlan> forward, inverse;

 private:
  // Called with the planner's lock held.
  void adopt(fftw_plan f, fftw_plan b) {
    if (f == nullptr || b == nullptr) {
      if (f) fftw_destroy_plan(f);
      if (b) fftw_destroy_plan(b);
      throw Error("continuation: FFTW could not plan the transform");
    }
    forward.reset(new FftwPlan(f));
    inverse.reset(new FftwPlan(b));
  }
};

// Which cells hold data; throws on a grid that cannot be continued.
std::vector<char> validCells(const gridding::Grid& grid) {
  if (grid.cols <= 0 || grid.rows <= 0) throw Error("continuation: the grid is empty");
  const std::size_t cells = static_cast<std::size_t>(grid.cols) * grid.rows;
  if (grid.values.size() != cells) {
    throw Error("continuation: the grid holds " + std::to_string(grid.values.size()) +
                " values for " + std::to_string(grid.cols) + " x " + std::to_string(grid.rows) +
                " cells");
  }
  if (!(grid.cell_m > 0) || !std::isfinite(grid.cell_m)) {
    throw Error("continuation: the cell size must be a positive number of metres");
  }
  std::vector<char> valid(cells);
  bool any = false;
  for (std::size_t i = 0; i < cells; ++i) {
    if (std::isinf(grid.values[i])) {
      throw Error("continuation: cell (column " + std::to_string(i % grid.cols + 1) + ", row " +
                  std::to_string(i / grid.cols + 1) + ") is infinite");
    }
    valid[i] = !std::isnan(grid.values[i]);
    any = any || valid[i];
  }
  if (!any) throw Error("continuation: the grid has no data");
  return valid;
}

/// Values with their gaps filled and the trend removed; x and y in cells about the centre.
struct Detrended {
  std::vector<double> v, x, y;
  Eigen::Vector3d trend;
};

Detrended detrendGrid(const gridding::Grid& grid, const std::vector<char>& valid, Detrend detrend) {
  const int cols = grid.cols, rows = grid.rows;
  const std::size_t cells = valid.size();
  Detrended d;
  d.v = grid.values;
  fillGaps(d.v, cols, rows);
  // Trend in cell units about the grid's centre, which keeps the normal equations well scaled.
  d.x.resize(cells);
  d.y.resize(cells);
  for (std::size_t i = 0; i < cells; ++i) {
    d.x[i] = static_cast<double>(i % cols) - 0.5 * (cols - 1);
    d.y[i] = static_cast<double>(i / cols) - 0.5 * (rows - 1);
  }
  d.trend = fitTrend(d.x, d.y, grid.values, valid, detrend);
  for (std::size_t i = 0; i < cells; ++i) {
    d.v[i] -= d.trend[0] + d.trend[1] * d.x[i] + d.trend[2] * d.y[i];
  }
  return d;
}

// The padded, tapered copy of the cols-wide grid v.
void fillPadded(const PaddedAxis& ax, const PaddedAxis& ay, const std::vector<double>& v, int cols,
                double* real) {
  std::vector<int> src_col(ax.size);
  std::vector<double> w_col(ax.size);
  for (int p = 0; p < ax.size; ++p) {
    src_col[p] = ax.source(p);
    w_col[p] = ax.weight(p);
  }
  for (int pr = 0; pr < ay.size; ++pr) {
    const int r = ay.source(pr);
    const double wr = ay.weight(pr);
    double* out = real + static_cast<std::size_t>(pr) * ax.size;
    const double* in = v.data() + static_cast<std::size_t>(r) * cols;
    for (int pc = 0; pc < ax.size; ++pc) out[pc] = wr * w_col[pc] * in[src_col[pc]];
  }
}

// The odd part of a gain along one axis (the part that changes sign with that axis's
// wavenumber, as i·k does) jumps where +k and −k meet at the Nyquist wavenumber of the periodic
// spectrum, and the jump rings, alternating cell by cell and decaying only as 1/distance, along
// the rows or columns through every anomaly too sharp for the cells. So the odd part is tapered
// (cosine) to 0 over the top kOddTaper of each axis's band; at the Nyquist bin itself, which
// stands for +k and −k alike, that leaves the even part and the spectrum Hermitian. Even gains
// (continuation, micro-levelling) are untouched.
constexpr double kOddTaper = 0.15;

// The odd part's weight at wavenumber k of an axis whose Nyquist wavenumber is `nyquist`.
double oddWeight(double k, double nyquist) {
  const double from = 1.0 - kOddTaper;
  const double r = std::abs(k) / nyquist;
  if (r <= from) return 1.0;
  return 0.5 * (1.0 + std::cos(kPi * std::min(1.0, (r - from) / kOddTaper)));
}

// The gain of one bin with the odd parts along east and north weighted by w_east, w_north.
std::complex<double> binGain(const ComplexGain& gain, double k_east, double k_north, double w_east,
                             double w_north) {
  const auto east_weighted = [&](double k_n) {
    const std::complex<double> g = gain(k_east, k_n);
    if (w_east == 1.0) return g;
    const std::complex<double> mirrored = gain(-k_east, k_n);
    return 0.5 * (g + mirrored) + (0.5 * w_east) * (g - mirrored);
  };
  if (w_north == 1.0) return east_weighted(k_north);
  const std::complex<double> a = east_weighted(k_north), b = east_weighted(-k_north);
  return 0.5 * (a + b) + (0.5 * w_north) * (a - b);
}

// `out` = `in` times gain(k_east, k_north) and the 1/N the inverse FFT leaves out. Columns run
// east and rows south, so a row's wavenumber is minus the northward one.
void filterSpectrum(const PaddedAxis& ax, const PaddedAxis& ay, double cell_m,
                    const ComplexGain& gain, const fftw_complex* in, fftw_complex* out) {
  const std::size_t padded = static_cast<std::size_t>(ax.size) * ay.size;
  const int half = ax.size / 2 + 1;
  const double norm = 1.0 / static_cast<double>(padded);
  const double nyquist = 0.5 / cell_m;
  for (int i = 0; i < ay.size; ++i) {
    const double k_north = -ay.wavenumber(i, cell_m);
    const double w_north = oddWeight(k_north, nyquist);
    const std::size_t offset = static_cast<std::size_t>(i) * half;
    for (int j = 0; j < half; ++j) {
      const double k_east = static_cast<double>(j) / (ax.size * cell_m);
      const std::complex<double> g =
          norm * binGain(gain, k_east, k_north, oddWeight(k_east, nyquist), w_north);
      // Written out: std::complex's operator* checks for infinities (__muldc3), 4x slower.
      const double re = in[offset + j][0], im = in[offset + j][1];
      out[offset + j][0] = g.real() * re - g.imag() * im;
      out[offset + j][1] = g.real() * im + g.imag() * re;
    }
  }
}

// The data window of the filtered padded grid; NaN where the input has no data.
gridding::Grid dataWindow(const gridding::Grid& grid, const PaddedAxis& ax, const PaddedAxis& ay,
                          const double* real, const std::vector<char>& valid) {
  const int cols = grid.cols, rows = grid.rows;
  gridding::Grid result = grid;
  for (int r = 0; r < rows; ++r) {
    const double* in = real + static_cast<std::size_t>(r + ay.left) * ax.size + ax.left;
    for (int c = 0; c < cols; ++c) {
      const std::size_t i = static_cast<std::size_t>(r) * cols + c;
      result.values[i] = valid[i] ? in[c] : gridding::Grid::kNoData;
    }
  }
  return result;
}

// The fitted trend (in cells about the centre, rows southward) in metres east and north.
Trend physicalTrend(const Eigen::Vector3d& trend, double cell_m) {
  return {trend[0], trend[1] / cell_m, -trend[2] / cell_m};
}

/// The finite samples of a profile.
struct ProfileSamples {
  std::vector<double> d, f;
};

ProfileSamples profileSamples(const std::vector<double>& distance_m,
                              const std::vector<double>& value) {
  if (distance_m.size() != value.size()) {
    throw Error("continuation: " + std::to_string(distance_m.size()) + " distances for " +
                std::to_string(value.size()) + " values");
  }
  ProfileSamples s;
  for (std::size_t i = 0; i < value.size(); ++i) {
    if (!std::isfinite(distance_m[i])) {
      throw Error("continuation: distance " + std::to_string(i + 1) + " is not a finite number");
    }
    if (i > 0 && !(distance_m[i] > distance_m[i - 1])) {
      throw Error("continuation: distance " + std::to_string(i + 1) + " (" +
                  std::to_string(distance_m[i]) + " m) is not greater than the one before it");
    }
    if (std::isinf(value[i])) {
      throw Error("continuation: value " + std::to_string(i + 1) + " is infinite");
    }
    if (!std::isnan(value[i])) {
      s.d.push_back(distance_m[i]);
      s.f.push_back(value[i]);
    }
  }
  if (s.d.size() < 2) throw Error("continuation: a profile needs at least two values");
  return s;
}

/// A profile linearly resampled at n points dx_m apart, its trend about the centre removed.
struct UniformProfile {
  int n = 0;
  double dx_m = 0;
  std::vector<double> u, x;
  Eigen::Vector3d trend;
};

UniformProfile resampleUniformly(const ProfileSamples& s, Detrend detrend) {
  const std::vector<double>& d = s.d;
  const std::vector<double>& f = s.f;
  std::vector<double> steps(d.size() - 1);
  for (std::size_t i = 0; i + 1 < d.size(); ++i) steps[i] = d[i + 1] - d[i];
  const double median_m = upperMedian(std::move(steps));
  const double length_m = d.back() - d.front();
  const double samples = std::round(length_m / median_m) + 1;
  if (samples > static_cast<double>(kMaxPaddedCells) / 4) {
    throw Error("continuation: a profile " + std::to_string(length_m) + " m long sampled every " +
                std::to_string(median_m) + " m is too long");
  }
  UniformProfile p;
  p.n = static_cast<int>(samples);
  const int n = p.n;
  p.dx_m = length_m / (n - 1);
  p.u.resize(n);
  p.x.resize(n);
  std::size_t k = 0;
  for (int i = 0; i < n; ++i) {
    const double at = d.front() + i * p.dx_m;
    while (k + 2 < d.size() && d[k + 1] < at) ++k;
    const double t = std::clamp((at - d[k]) / (d[k + 1] - d[k]), 0.0, 1.0);
    p.u[i] = f[k] + t * (f[k + 1] - f[k]);
    p.x[i] = i - 0.5 * (n - 1);
  }
  const std::vector<double> y(n, 0.0);
  p.trend = fitTrend(p.x, y, p.u, std::vector<char>(n, 1), detrend);
  for (int i = 0; i < n; ++i) p.u[i] -= p.trend[0] + p.trend[1] * p.x[i];
  return p;
}

// Continues p.u up by height_m in place and adds the trend back.
void continueUniform(UniformProfile& p, double height_m, double pad_heights) {
  const int n = p.n;
  const PaddedAxis axis(n, pad_heights * height_m / p.dx_m);
  if (static_cast<std::size_t>(axis.size) > kMaxPaddedCells / 4) {
    throw Error("continuation: " + std::to_string(axis.size) +
                " padded samples are too many; use a smaller height");
  }
  const int half = axis.size / 2 + 1;
  Transform fft(axis.size);
  for (int q = 0; q < axis.size; ++q) fft.real.data[q] = axis.weight(q) * p.u[axis.source(q)];
  fft.forward->execute();
  for (int j = 0; j < half; ++j) {
    const double kx = axis.wavenumber(j, p.dx_m);
    const double gain = std::exp(-2.0 * kPi * std::abs(kx) * height_m) / axis.size;
    fft.spectrum.data[j][0] *= gain;
    fft.spectrum.data[j][1] *= gain;
  }
  fft.inverse->execute();
  for (int i = 0; i < n; ++i) {
    p.u[i] = fft.real.data[axis.left + i] + p.trend[0] + p.trend[1] * p.x[i];
  }
}

// The continued profile interpolated back at the given distances of the finite values.
std::vector<double> atDistances(const UniformProfile& p, double d0_m,
                                const std::vector<double>& distance_m,
                                const std::vector<double>& value) {
  const std::vector<double>& u = p.u;
  std::vector<double> result(value.size(), gridding::Grid::kNoData);
  for (std::size_t i = 0; i < value.size(); ++i) {
    if (std::isnan(value[i])) continue;
    const double s = (distance_m[i] - d0_m) / p.dx_m;
    const int j = std::clamp(static_cast<int>(std::floor(s)), 0, p.n - 2);
    const double t = std::clamp(s - j, 0.0, 1.0);
    result[i] = u[j] + t * (u[j + 1] - u[j]);
  }
  return result;
}

}  // namespace

void addTrend(gridding::Grid& grid, const Trend& trend) {
  const double centre_col = 0.5 * (grid.cols - 1), centre_row = 0.5 * (grid.rows - 1);
  for (int r = 0; r < grid.rows; ++r) {
    const double north_m = (centre_row - r) * grid.cell_m;
    for (int c = 0; c < grid.cols; ++c) {
      const double east_m = (c - centre_col) * grid.cell_m;
      grid.at(c, r) += trend.centre + trend.east_per_m * east_m + trend.north_per_m * north_m;
    }
  }
}

FilteredGrids filterGrids(const gridding::Grid& grid, const std::vector<ComplexGain>& gains,
                          double pad_m, Detrend detrend, const Progress* progress) {
  const std::vector<char> valid = validCells(grid);
  if (progress) progress->update(0.0, "filtering: filling gaps");
  const Detrended d = detrendGrid(grid, valid, detrend);

  const double pad_cells = pad_m / grid.cell_m;
  const PaddedAxis ax(grid.cols, pad_cells), ay(grid.rows, pad_cells);
  const std::size_t padded = static_cast<std::size_t>(ax.size) * ay.size;
  if (padded > kMaxPaddedCells) {
    throw Error("continuation: " + std::to_string(ax.size) + " x " + std::to_string(ay.size) +
                " padded cells are too many; use a coarser grid or a smaller height");
  }
  Transform fft(ay.size, ax.size);
  fillPadded(ax, ay, d.v, grid.cols, fft.real.data);
  if (progress) progress->update(0.2, "filtering: FFT");
  fft.forward->execute();

  // The inverse FFT overwrites its input, so with several gains each starts from a copy of
  // the spectrum; one gain filters it in place.
  const std::size_t bins = static_cast<std::size_t>(ay.size) * (ax.size / 2 + 1);
  std::unique_ptr<FftwBuffer<fftw_complex>> copy;
  const fftw_complex* spectrum = fft.spectrum.data;
  if (gains.size() > 1) {
    copy = std::make_unique<FftwBuffer<fftw_complex>>(bins);
    std::memcpy(copy->data, fft.spectrum.data, sizeof(fftw_complex) * bins);
    spectrum = copy->data;
  }
  FilteredGrids result;
  result.trend = physicalTrend(d.trend, grid.cell_m);
  for (std::size_t g = 0; g < gains.size(); ++g) {
    if (progress) {
      progress->update(0.2 + 0.8 * static_cast<double>(g) / static_cast<double>(gains.size()),
                       "filtering: wavenumber domain");
    }
    filterSpectrum(ax, ay, grid.cell_m, gains[g], spectrum, fft.spectrum.data);
    fft.inverse->execute();
    result.grids.push_back(dataWindow(grid, ax, ay, fft.real.data, valid));
  }
  if (progress) progress->update(1.0, "filtering: done");
  return result;
}

gridding::Grid filterGrid(const gridding::Grid& grid, const SpectralGain& gain, double pad_m,
                          Detrend detrend, bool add_trend, const Progress* progress) {
  const ComplexGain complex_gain = [&gain](double k_east, double k_north) {
    return std::complex<double>(gain(k_east, k_north), 0.0);
  };
  FilteredGrids filtered = filterGrids(grid, {complex_gain}, pad_m, detrend, progress);
  gridding::Grid result = std::move(filtered.grids.front());
  if (add_trend) addTrend(result, filtered.trend);
  return result;
}

gridding::Grid continueUpward(const gridding::Grid& grid, double height_m,
                              const ContinuationOptions& options, const Progress* progress) {
  checkHeight(height_m);
  validCells(grid);
  if (height_m == 0) return grid;
  const auto upward = [height_m](double k_east, double k_north) {
    return std::exp(-2.0 * kPi * std::hypot(k_east, k_north) * height_m);
  };
  return filterGrid(grid, upward, options.pad_heights * height_m, options.detrend, true, progress);
}

std::vector<double> continueProfileUpward(const std::vector<double>& distance_m,
                                          const std::vector<double>& value, double height_m,
                                          const ContinuationOptions& options) {
  checkHeight(height_m);
  const ProfileSamples samples = profileSamples(distance_m, value);
  if (height_m == 0) return value;
  UniformProfile profile = resampleUniformly(samples, options.detrend);
  continueUniform(profile, height_m, options.pad_heights);
  return atDistances(profile, samples.d.front(), distance_m, value);
}

}  // namespace auvmag::continuation
