#include "crossovers/crossovers.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <mutex>
#include <utility>

#include "common/error.hpp"
#include "common/parallel.hpp"
#include "geodesy/local_projection.hpp"

namespace auvmag::crossovers {
namespace {

/// Samples in local metres about the survey's centre; samples off the profiles are NaN.
struct Plane {
  std::vector<double> x_m, y_m;
};

bool onProfile(const TrackColumns& c, std::size_t i) {
  return (*c.line)[i] >= 0 && std::isfinite((*c.lat_deg)[i]) && std::isfinite((*c.lon_deg)[i]) &&
         std::isfinite((*c.time_s)[i]);
}

Plane project(const TrackColumns& c, const Progress* progress) {
  const std::size_t n = c.time_s->size();
  const std::vector<double>& lat = *c.lat_deg;
  const std::vector<double>& lon = *c.lon_deg;
  std::vector<bool> on_profile(n, false);
  double lat_lo = 90, lat_hi = -90, lon_lo = 180, lon_hi = -180;
  for (std::size_t i = 0; i < n; ++i) {
    if (!onProfile(c, i)) continue;
    on_profile[i] = true;
    lat_lo = std::min(lat_lo, lat[i]);
    lat_hi = std::max(lat_hi, lat[i]);
    lon_lo = std::min(lon_lo, lon[i]);
    lon_hi = std::max(lon_hi, lon[i]);
  }
  if (lat_lo < -90 || lat_hi > 90) throw Error("crossovers: latitude outside ±90°");
  Plane p;
  const geodesy::LocalProjection local(0.5 * (lat_lo + lat_hi), 0.5 * (lon_lo + lon_hi));
  const Progress stage = stageProgress(progress, 0.0, 0.3);
  local.toLocal(lat, lon, p.x_m, p.y_m, &stage, &on_profile);
  return p;
}

/// Cell index range of a segment's bounding box.
struct CellBox {
  std::int64_t ix0, iy0, ix1, iy1;
};

struct Grid {
  double x_min = 0, y_min = 0, cell_m = 1;
  std::int64_t nx = 1, ny = 1;

  std::int64_t cx(double x) const {
    return std::clamp<std::int64_t>(static_cast<std::int64_t>(std::floor((x - x_min) / cell_m)), 0,
                                    nx - 1);
  }
  std::int64_t cy(double y) const {
    return std::clamp<std::int64_t>(static_cast<std::int64_t>(std::floor((y - y_min) / cell_m)), 0,
                                    ny - 1);
  }
};

double cross(double ax, double ay, double bx, double by) { return ax * by - ay * bx; }

/// Below this sine of their angle (0.06°) two segments are taken as parallel: a crossing that
/// grazing is ill-conditioned (its place along the tracks moves by metres per millimetre of
/// position noise), and two collinear profiles would otherwise "cross" wherever the rounding of
/// their positions (1e-8° in a CSV is about a millimetre) makes their segments meet.
constexpr double kMinSinAngle = 1e-3;

/// Parameters within the projection's error (below a micrometre on segments of decimetres to
/// metres) of a segment's end are put on it, so that a crossing through a sample is seen as the
/// end of one segment and the start of the next, never as both or neither.
double snapToEnds(double s) {
  constexpr double kEps = 1e-6;
  if (std::abs(s) < kEps) return 0.0;
  if (std::abs(s - 1.0) < kEps) return 1.0;
  return s;
}

// The value column is checked only when `field_name` is given: the geometry does not read it.
void checkColumns(const TrackColumns& c, const std::string* field_name) {
  if (!c.time_s || !c.lat_deg || !c.lon_deg || !c.line || !c.line_names ||
      (field_name && !c.value)) {
    throw Error("crossovers: a column is missing");
  }
  const std::size_t n = c.time_s->size();
  if (c.lat_deg->size() != n || c.lon_deg->size() != n || c.line->size() != n ||
      (field_name && c.value->size() != n)) {
    throw Error("crossovers: time, lat, lon, line" + (field_name ? " and " + *field_name : "") +
                " must have the same number of samples");
  }
  for (std::int32_t id : *c.line) {
    if (id >= static_cast<std::int32_t>(c.line_names->size())) {
      throw Error("crossovers: a line id has no name (" + std::to_string(id) + ")");
    }
  }
  if (n > std::numeric_limits<std::uint32_t>::max()) throw Error("crossovers: too many samples");
}

/// The segments of the profiles and their extent.
struct Segments {
  /// Segment k joins samples first[k] and first[k] + 1 of the same profile.
  std::vector<std::uint32_t> first;
  double x_min, y_min, x_max, y_max, length_sum_m;
};

Segments findSegments(const Plane& plane, const std::vector<std::int32_t>& line) {
  const std::vector<double>& x = plane.x_m;
  const std::vector<double>& y = plane.y_m;
  const std::size_t n = line.size();
  Segments s;
  s.first.reserve(n);
  s.x_min = std::numeric_limits<double>::infinity();
  s.y_min = s.x_min;
  s.x_max = -s.x_min;
  s.y_max = -s.x_min;
  s.length_sum_m = 0;
  for (std::size_t i = 0; i + 1 < n; ++i) {
    if (line[i] < 0 || line[i + 1] != line[i] || !std::isfinite(x[i]) || !std::isfinite(x[i + 1])) {
      continue;
    }
    s.first.push_back(static_cast<std::uint32_t>(i));
    s.x_min = std::min({s.x_min, x[i], x[i + 1]});
    s.x_max = std::max({s.x_max, x[i], x[i + 1]});
    s.y_min = std::min({s.y_min, y[i], y[i + 1]});
    s.y_max = std::max({s.y_max, y[i], y[i + 1]});
    const double dx = x[i + 1] - x[i], dy = y[i + 1] - y[i];
    s.length_sum_m += std::sqrt(dx * dx + dy * dy);
  }
  return s;
}

// About one segment per cell and cells a few segments long: a bucket then holds a handful
// of segments, and only buckets where profiles meet hold segments of two of them.
Grid gridOver(const Segments& s) {
  Grid grid;
  grid.x_min = s.x_min;
  grid.y_min = s.y_min;
  const double width_m = std::max(s.x_max - s.x_min, 1e-3);
  const double height_m = std::max(s.y_max - s.y_min, 1e-3);
  const double nseg = static_cast<double>(s.first.size());
  constexpr double kMaxCellsPerAxis = 8192;
  grid.cell_m = std::max({std::sqrt(width_m * height_m / nseg), 4.0 * s.length_sum_m / nseg,
                          width_m / kMaxCellsPerAxis, height_m / kMaxCellsPerAxis, 1e-6});
  grid.nx = static_cast<std::int64_t>(width_m / grid.cell_m) + 1;
  grid.ny = static_cast<std::int64_t>(height_m / grid.cell_m) + 1;
  return grid;
}

/// The projected samples, their profiles and the grid of cells their segments are put in.
struct Tracks {
  const std::vector<double>& x;
  const std::vector<double>& y;
  const std::vector<std::int32_t>& line;
  std::size_t n;
  Grid grid;

  CellBox box(std::uint32_t i) const {
    return CellBox{grid.cx(std::min(x[i], x[i + 1])), grid.cy(std::min(y[i], y[i + 1])),
                   grid.cx(std::max(x[i], x[i + 1])), grid.cy(std::max(y[i], y[i + 1]))};
  }

  // A segment's parameter range is [0, 1) so that a crossing at a shared sample is found once,
  // except on a profile's last segment, which keeps its end point.
  bool lastOfRun(std::uint32_t i) const {
    return i + 2 >= n || line[i + 2] != line[i] || !std::isfinite(x[i + 2]);
  }
};

/// Buckets in compressed rows: counts, prefix sums, then the segment ids.
struct Buckets {
  std::vector<std::uint32_t> start, ids;
};

// Takes the segment list: the buckets hold every segment, so it is freed before the
// intersections (44 MB at 11 M samples).
Buckets bucketSegments(const Tracks& tracks, std::vector<std::uint32_t> seg) {
  const Grid& grid = tracks.grid;
  const std::size_t ncells = static_cast<std::size_t>(grid.nx * grid.ny);
  Buckets b;
  std::vector<std::uint32_t>& start = b.start;
  start.assign(ncells + 1, 0);
  for (std::uint32_t i : seg) {
    const CellBox box = tracks.box(i);
    for (std::int64_t iy = box.iy0; iy <= box.iy1; ++iy)
      for (std::int64_t ix = box.ix0; ix <= box.ix1; ++ix) ++start[iy * grid.nx + ix + 1];
  }
  for (std::size_t k = 0; k < ncells; ++k) start[k + 1] += start[k];
  b.ids.resize(start[ncells]);
  // start[k] is bucket k's fill position, so the cell array is not copied (at 10 M cells that
  // is 40 MB): it walks to its bucket's end, which the shift below makes bucket k + 1's start.
  for (std::uint32_t i : seg) {
    const CellBox box = tracks.box(i);
    for (std::int64_t iy = box.iy0; iy <= box.iy1; ++iy)
      for (std::int64_t ix = box.ix0; ix <= box.ix1; ++ix) b.ids[start[iy * grid.nx + ix]++] = i;
  }
  std::copy_backward(start.begin(), start.end() - 1, start.end());
  start[0] = 0;
  return b;
}

// A segment of a bucket with what the pair test reads, gathered once per bucket rather than
// once per pair: where tracks of many dives overlap, a bucket holds dozens of segments.
struct BucketSegment {
  std::uint32_t id;
  std::int32_t line;
  std::int64_t ix0, iy0;
  double x0, y0, rx, ry;
};

// Adds the crossing of segment a (of the profile with the lower id) and segment b, if they cross.
void intersect(const Tracks& tracks, const BucketSegment& a, const BucketSegment& b,
               std::vector<CrossingPoint>& points) {
  const double rx = a.rx, ry = a.ry;
  const double sx = b.rx, sy = b.ry;
  const double denom = cross(rx, ry, sx, sy);
  if (!(denom * denom > kMinSinAngle * kMinSinAngle * (rx * rx + ry * ry) * (sx * sx + sy * sy))) {
    return;
  }
  const double qx = b.x0 - a.x0, qy = b.y0 - a.y0;
  const double ta = snapToEnds(cross(qx, qy, sx, sy) / denom);
  const double tb = snapToEnds(cross(qx, qy, rx, ry) / denom);
  if (ta < 0 || tb < 0) return;
  if (ta >= 1 && !(ta == 1 && tracks.lastOfRun(a.id))) return;
  if (tb >= 1 && !(tb == 1 && tracks.lastOfRun(b.id))) return;
  points.push_back({a.id, b.id, ta, tb});
}

void gather(const Tracks& tracks, const Buckets& buckets, std::size_t cell,
            std::vector<BucketSegment>& out) {
  out.clear();
  for (std::uint32_t p = buckets.start[cell]; p < buckets.start[cell + 1]; ++p) {
    const std::uint32_t i = buckets.ids[p];
    const CellBox box = tracks.box(i);
    out.push_back({i, tracks.line[i], box.ix0, box.iy0, tracks.x[i], tracks.y[i],
                   tracks.x[i + 1] - tracks.x[i], tracks.y[i + 1] - tracks.y[i]});
  }
}

void intersectCell(const Tracks& tracks, const Buckets& buckets, std::size_t cell,
                   std::vector<BucketSegment>& segments, std::vector<CrossingPoint>& points) {
  if (buckets.start[cell + 1] - buckets.start[cell] < 2) return;
  gather(tracks, buckets, cell, segments);
  const auto cell_x = static_cast<std::int64_t>(cell) % tracks.grid.nx;
  const auto cell_y = static_cast<std::int64_t>(cell) / tracks.grid.nx;
  for (std::size_t p = 0; p < segments.size(); ++p) {
    for (std::size_t q = p + 1; q < segments.size(); ++q) {
      const BucketSegment* a = &segments[p];
      const BucketSegment* b = &segments[q];
      if (a->line == b->line) continue;
      if (a->line > b->line) std::swap(a, b);
      // A pair sharing several cells is examined only in the first cell both boxes cover.
      if (std::max(a->ix0, b->ix0) != cell_x || std::max(a->iy0, b->iy0) != cell_y) continue;
      intersect(tracks, *a, *b, points);
    }
  }
}

// The buckets in pieces over the cores, each piece's crossings in bucket order, joined in
// piece order: the order of one thread's loop.
std::vector<CrossingPoint> intersectBuckets(const Tracks& tracks, const Buckets& buckets,
                                            const Progress* progress) {
  const std::size_t ncells = buckets.start.size() - 1;
  constexpr std::size_t kPieces = 64;
  const std::size_t piece = std::max<std::size_t>(ncells / kPieces, 1);
  std::vector<std::vector<CrossingPoint>> found((ncells + piece - 1) / piece);
  std::mutex report;
  std::size_t done = 0;
  parallelPieces(ncells, piece, [&](std::size_t begin, std::size_t end) {
    std::vector<BucketSegment> segments;
    std::vector<CrossingPoint>& points = found[begin / piece];
    for (std::size_t cell = begin; cell < end; ++cell)
      intersectCell(tracks, buckets, cell, segments, points);
    const std::lock_guard<std::mutex> lock(report);
    done += end - begin;
    if (progress) progress->update(0.5 + 0.5 * double(done) / double(ncells), "intersecting");
  });
  std::vector<CrossingPoint> points;
  for (const auto& part : found) points.insert(points.end(), part.begin(), part.end());
  return points;
}

void sortCrossings(std::vector<Crossing>& crossings) {
  std::sort(crossings.begin(), crossings.end(), [](const Crossing& a, const Crossing& b) {
    if (a.line_a != b.line_a) return a.line_a < b.line_a;
    if (a.line_b != b.line_b) return a.line_b < b.line_b;
    return a.time_a_s < b.time_a_s;
  });
}

TrackColumns surveyTracks(const processing::ProcessedSurvey& survey) {
  TrackColumns columns;
  columns.time_s = &survey.time_s;
  columns.lat_deg = &survey.lat_deg;
  columns.lon_deg = &survey.lon_deg;
  columns.line = &survey.line;
  columns.line_names = &survey.line_names;
  return columns;
}

}  // namespace

CrossingGeometry findCrossingGeometry(const TrackColumns& c, const Progress* progress) {
  checkColumns(c, nullptr);
  CrossingGeometry geometry;
  geometry.line_names = *c.line_names;
  geometry.samples = c.time_s->size();

  const Plane plane = project(c, progress);
  Segments segments = findSegments(plane, *c.line);
  if (segments.first.empty()) return geometry;
  const Tracks tracks{plane.x_m, plane.y_m, *c.line, c.time_s->size(), gridOver(segments)};
  const Buckets buckets = bucketSegments(tracks, std::move(segments.first));
  if (progress) progress->update(0.5, "intersecting");
  geometry.points = intersectBuckets(tracks, buckets, progress);
  if (progress) progress->update(1.0, "intersecting");
  return geometry;
}

CrossoverResult crossingsAt(const CrossingGeometry& geometry, const TrackColumns& c,
                            const std::string& field_name) {
  checkColumns(c, &field_name);
  if (c.time_s->size() != geometry.samples || *c.line_names != geometry.line_names)
    throw Error("crossovers: the geometry is of other tracks than " + field_name + "'s");
  CrossoverResult result;
  result.field = field_name;
  result.line_names = geometry.line_names;
  const std::vector<double>& v = *c.value;
  const std::vector<double>& t = *c.time_s;
  const std::vector<double>& lat = *c.lat_deg;
  const std::vector<double>& lon = *c.lon_deg;
  for (const CrossingPoint& p : geometry.points) {
    const std::uint32_t i = p.i, j = p.j;
    const double va = v[i] + p.ta * (v[i + 1] - v[i]);
    const double vb = v[j] + p.tb * (v[j + 1] - v[j]);
    if (!std::isfinite(va) || !std::isfinite(vb)) {
      ++result.skipped_nan;
      continue;
    }
    Crossing xo;
    xo.time_a_s = t[i] + p.ta * (t[i + 1] - t[i]);
    xo.time_b_s = t[j] + p.tb * (t[j + 1] - t[j]);
    xo.line_a = (*c.line)[i];
    xo.line_b = (*c.line)[j];
    xo.lat_deg = lat[i] + p.ta * (lat[i + 1] - lat[i]);
    xo.lon_deg = lon[i] + p.ta * (lon[i + 1] - lon[i]);
    xo.value_a = va;
    xo.value_b = vb;
    result.crossings.push_back(xo);
  }
  sortCrossings(result.crossings);
  return result;
}

CrossoverResult findCrossovers(const TrackColumns& c, const std::string& field_name,
                               const Progress* progress) {
  checkColumns(c, &field_name);
  return crossingsAt(findCrossingGeometry(c, progress), c, field_name);
}

CrossingGeometry findCrossingGeometry(const processing::ProcessedSurvey& survey,
                                      const Progress* progress) {
  return findCrossingGeometry(surveyTracks(survey), progress);
}

namespace {

const std::vector<double>& surveyField(const processing::ProcessedSurvey& survey,
                                       const std::string& field) {
  if (field == "depth") return survey.depth_m;
  for (std::size_t k = 0; k < survey.field_names.size(); ++k) {
    if (survey.field_names[k] == field) return survey.fields[k];
  }
  std::string known = "depth";
  for (const auto& name : survey.field_names) known += ", " + name;
  throw Error("crossovers: no field \"" + field + "\" (there are: " + known + ")");
}

}  // namespace

CrossoverResult crossingsAt(const CrossingGeometry& geometry,
                            const processing::ProcessedSurvey& survey, const std::string& field) {
  TrackColumns columns = surveyTracks(survey);
  columns.value = &surveyField(survey, field);
  return crossingsAt(geometry, columns, field);
}

CrossoverResult findCrossovers(const processing::ProcessedSurvey& survey, const std::string& field,
                               const Progress* progress) {
  TrackColumns columns = surveyTracks(survey);
  columns.value = &surveyField(survey, field);
  return findCrossovers(columns, field, progress);
}

}  // namespace auvmag::crossovers
