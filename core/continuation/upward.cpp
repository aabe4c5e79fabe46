#include "continuation/upward.hpp"

#include <fftw3.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdio>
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

}  // namespace

gridding::Grid continueUpward(const gridding::Grid& grid, double height_m,
                              const ContinuationOptions& options, const Progress* progress) {
  checkHeight(height_m);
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
  if (height_m == 0) return grid;

  if (progress) progress->update(0.0, "continuation: filling gaps");
  const int cols = grid.cols, rows = grid.rows;
  std::vector<double> v = grid.values;
  fillGaps(v, cols, rows);

  // Trend in cell units about the grid's centre, which keeps the normal equations well scaled.
  std::vector<double> x(cells), y(cells);
  for (std::size_t i = 0; i < cells; ++i) {
    x[i] = static_cast<double>(i % cols) - 0.5 * (cols - 1);
    y[i] = static_cast<double>(i / cols) - 0.5 * (rows - 1);
  }
  const Eigen::Vector3d trend = fitTrend(x, y, grid.values, valid, options.detrend);
  for (std::size_t i = 0; i < cells; ++i) v[i] -= trend[0] + trend[1] * x[i] + trend[2] * y[i];

  const double pad_cells = options.pad_heights * height_m / grid.cell_m;
  const PaddedAxis ax(cols, pad_cells), ay(rows, pad_cells);
  const std::size_t padded = static_cast<std::size_t>(ax.size) * ay.size;
  if (padded > kMaxPaddedCells) {
    throw Error("continuation: " + std::to_string(ax.size) + " x " + std::to_string(ay.size) +
                " padded cells are too many; use a coarser grid or a smaller height");
  }
  const int half = ax.size / 2 + 1;
  FftwBuffer<double> real(padded);
  FftwBuffer<fftw_complex> spectrum(static_cast<std::size_t>(ay.size) * half);
  std::unique_ptr<FftwPlan> forward, inverse;
  {
    std::lock_guard<std::mutex> lock(fftwPlannerMutex());
    fftw_plan f = fftw_plan_dft_r2c_2d(ay.size, ax.size, real.data, spectrum.data, FFTW_ESTIMATE);
    fftw_plan b = fftw_plan_dft_c2r_2d(ay.size, ax.size, spectrum.data, real.data, FFTW_ESTIMATE);
    if (f == nullptr || b == nullptr) {
      if (f) fftw_destroy_plan(f);
      if (b) fftw_destroy_plan(b);
      throw Error("continuation: FFTW could not plan the transform");
    }
    forward.reset(new FftwPlan(f));
    inverse.reset(new FftwPlan(b));
  }

  std::vector<int> src_col(ax.size);
  std::vector<double> w_col(ax.size);
  for (int p = 0; p < ax.size; ++p) {
    src_col[p] = ax.source(p);
    w_col[p] = ax.weight(p);
  }
  for (int pr = 0; pr < ay.size; ++pr) {
    const int r = ay.source(pr);
    const double wr = ay.weight(pr);
    double* out = real.data + static_cast<std::size_t>(pr) * ax.size;
    const double* in = v.data() + static_cast<std::size_t>(r) * cols;
    for (int pc = 0; pc < ax.size; ++pc) out[pc] = wr * w_col[pc] * in[src_col[pc]];
  }
  if (progress) progress->update(0.3, "continuation: FFT");
  forward->execute();

  if (progress) progress->update(0.6, "continuation: filtering");
  const double norm = 1.0 / static_cast<double>(padded);
  for (int i = 0; i < ay.size; ++i) {
    const double ky = ay.wavenumber(i, grid.cell_m);
    fftw_complex* row = spectrum.data + static_cast<std::size_t>(i) * half;
    for (int j = 0; j < half; ++j) {
      const double kx = static_cast<double>(j) / (ax.size * grid.cell_m);
      const double gain = norm * std::exp(-2.0 * kPi * std::hypot(kx, ky) * height_m);
      row[j][0] *= gain;
      row[j][1] *= gain;
    }
  }
  inverse->execute();

  gridding::Grid result = grid;
  for (int r = 0; r < rows; ++r) {
    const double* in = real.data + static_cast<std::size_t>(r + ay.left) * ax.size + ax.left;
    for (int c = 0; c < cols; ++c) {
      const std::size_t i = static_cast<std::size_t>(r) * cols + c;
      result.values[i] =
          valid[i] ? in[c] + trend[0] + trend[1] * x[i] + trend[2] * y[i] : gridding::Grid::kNoData;
    }
  }
  if (progress) progress->update(1.0, "continuation: done");
  return result;
}

std::vector<double> continueProfileUpward(const std::vector<double>& distance_m,
                                          const std::vector<double>& value, double height_m,
                                          const ContinuationOptions& options) {
  checkHeight(height_m);
  if (distance_m.size() != value.size()) {
    throw Error("continuation: " + std::to_string(distance_m.size()) + " distances for " +
                std::to_string(value.size()) + " values");
  }
  std::vector<double> d, f;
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
      d.push_back(distance_m[i]);
      f.push_back(value[i]);
    }
  }
  if (d.size() < 2) throw Error("continuation: a profile needs at least two values");
  if (height_m == 0) return value;

  std::vector<double> steps(d.size() - 1);
  for (std::size_t i = 0; i + 1 < d.size(); ++i) steps[i] = d[i + 1] - d[i];
  const double median_m = upperMedian(std::move(steps));
  const double length_m = d.back() - d.front();
  const double samples = std::round(length_m / median_m) + 1;
  if (samples > static_cast<double>(kMaxPaddedCells) / 4) {
    throw Error("continuation: a profile " + std::to_string(length_m) + " m long sampled every " +
                std::to_string(median_m) + " m is too long");
  }
  const int n = static_cast<int>(samples);
  const double dx_m = length_m / (n - 1);

  // Linear resampling onto the uniform spacing, then the trend about the profile's centre.
  std::vector<double> u(n), x(n);
  std::size_t k = 0;
  for (int i = 0; i < n; ++i) {
    const double s = d.front() + i * dx_m;
    while (k + 2 < d.size() && d[k + 1] < s) ++k;
    const double t = std::clamp((s - d[k]) / (d[k + 1] - d[k]), 0.0, 1.0);
    u[i] = f[k] + t * (f[k + 1] - f[k]);
    x[i] = i - 0.5 * (n - 1);
  }
  const std::vector<double> y(n, 0.0);
  const Eigen::Vector3d trend = fitTrend(x, y, u, std::vector<char>(n, 1), options.detrend);
  for (int i = 0; i < n; ++i) u[i] -= trend[0] + trend[1] * x[i];

  const PaddedAxis axis(n, options.pad_heights * height_m / dx_m);
  if (static_cast<std::size_t>(axis.size) > kMaxPaddedCells / 4) {
    throw Error("continuation: " + std::to_string(axis.size) +
                " padded samples are too many; use a smaller height");
  }
  const int half = axis.size / 2 + 1;
  FftwBuffer<double> real(axis.size);
  FftwBuffer<fftw_complex> spectrum(half);
  std::unique_ptr<FftwPlan> forward, inverse;
  {
    std::lock_guard<std::mutex> lock(fftwPlannerMutex());
    fftw_plan fp = fftw_plan_dft_r2c_1d(axis.size, real.data, spectrum.data, FFTW_ESTIMATE);
    fftw_plan bp = fftw_plan_dft_c2r_1d(axis.size, spectrum.data, real.data, FFTW_ESTIMATE);
    if (fp == nullptr || bp == nullptr) {
      if (fp) fftw_destroy_plan(fp);
      if (bp) fftw_destroy_plan(bp);
      throw Error("continuation: FFTW could not plan the transform");
    }
    forward.reset(new FftwPlan(fp));
    inverse.reset(new FftwPlan(bp));
  }
  for (int p = 0; p < axis.size; ++p) real.data[p] = axis.weight(p) * u[axis.source(p)];
  forward->execute();
  for (int j = 0; j < half; ++j) {
    const double kx = axis.wavenumber(j, dx_m);
    const double gain = std::exp(-2.0 * kPi * std::abs(kx) * height_m) / axis.size;
    spectrum.data[j][0] *= gain;
    spectrum.data[j][1] *= gain;
  }
  inverse->execute();
  for (int i = 0; i < n; ++i) u[i] = real.data[axis.left + i] + trend[0] + trend[1] * x[i];

  std::vector<double> result(value.size(), gridding::Grid::kNoData);
  for (std::size_t i = 0; i < value.size(); ++i) {
    if (std::isnan(value[i])) continue;
    const double s = (distance_m[i] - d.front()) / dx_m;
    const int j = std::clamp(static_cast<int>(std::floor(s)), 0, n - 2);
    const double t = std::clamp(s - j, 0.0, 1.0);
    result[i] = u[j] + t * (u[j + 1] - u[j]);
  }
  return result;
}

}  // namespace auvmag::continuation
