#include "export/geopackage.hpp"

#include <gdal_priv.h>
#include <ogrsf_frmts.h>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "cleaning/summary.hpp"
#include "common/error.hpp"
#include "common/progress.hpp"
#include "common/time.hpp"
#include "export/gdal_support.hpp"
#include "gridding/utm.hpp"
#include "targets/target.hpp"

namespace auvmag::exporting {
namespace {

const char* const kCrossoverColumns[] = {"time_a", "time_b",  "line_a",  "line_b",    "lat",
                                         "lon",    "value_a", "value_b", "difference"};

std::vector<std::string> splitCsv(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, ',')) {
    if (!cell.empty() && cell.back() == '\r') cell.pop_back();
    cells.push_back(cell);
  }
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

/// x, y of a WGS84 position in the layer's SRS.
class Projector {
 public:
  explicit Projector(int epsg) : geographic_(epsg == 4326) {
    if (!geographic_) {
      const bool north = epsg > 32600 && epsg <= 32660;
      if (!north && !(epsg > 32700 && epsg <= 32760)) {
        throw Error("GeoPackage SRS must be EPSG:4326 or a WGS 84 / UTM zone, not EPSG:" +
                    std::to_string(epsg));
      }
      zone_.zone = epsg - (north ? 32600 : 32700);
      zone_.northern = north;
    }
  }
  void operator()(double lat_deg, double lon_deg, double& x, double& y) const {
    if (geographic_) {
      x = lon_deg;
      y = lat_deg;
    } else {
      gridding::toUtm(zone_, lat_deg, lon_deg, x, y);
    }
  }

 private:
  bool geographic_;
  gridding::UtmZone zone_;
};

/// A write that failed once the file existed: the first GDAL error is the cause, and a full
/// disk the likeliest one (SQLite then fails on whatever table it reaches next).
[[noreturn]] void failWriting(const std::string& path, const std::string& what = {}) {
  throw Error("cannot write " + path + ": " + what + firstGdalFailure() + " (disk full?)");
}

OGRLayer* createLayer(GDALDataset& ds, const std::string& path, const char* name,
                      OGRSpatialReference& srs, OGRwkbGeometryType type) {
  OGRLayer* layer = ds.CreateLayer(name, &srs, type, nullptr);
  if (!layer) failWriting(path, "layer " + std::string(name) + ": ");
  return layer;
}

void addField(OGRLayer* layer, const std::string& path, const std::string& name,
              OGRFieldType type) {
  OGRFieldDefn field(name.c_str(), type);
  if (layer->CreateField(&field) != OGRERR_NONE) {
    failWriting(path, "field " + name + ": ");
  }
}

void setReal(OGRFeature& f, const std::string& name, double v) {
  if (std::isfinite(v)) {
    f.SetField(name.c_str(), v);
  } else {
    f.SetFieldNull(f.GetFieldIndex(name.c_str()));
  }
}

void addFeature(OGRLayer* layer, OGRFeature& feature, const std::string& path) {
  if (layer->CreateFeature(&feature) != OGRERR_NONE) failWriting(path);
}

void writeTracks(GDALDataset& ds, const std::string& path, OGRSpatialReference& srs,
                 const Projector& project, const processing::ProcessedSurvey& s) {
  OGRLayer* layer = createLayer(ds, path, "tracks", srs, wkbLineString);
  addField(layer, path, "line", OFTString);
  addField(layer, path, "samples", OFTInteger64);
  addField(layer, path, "start", OFTString);
  addField(layer, path, "end", OFTString);
  for (const auto& name : s.field_names) addField(layer, path, "mean_" + name, OFTReal);

  std::vector<std::vector<std::size_t>> members(s.line_names.size());
  for (std::size_t i = 0; i < s.size(); ++i) {
    const auto line = s.line[i];
    if (line >= 0 && static_cast<std::size_t>(line) < members.size() &&
        std::isfinite(s.lat_deg[i]) && std::isfinite(s.lon_deg[i])) {
      members[static_cast<std::size_t>(line)].push_back(i);
    }
  }
  for (std::size_t l = 0; l < members.size(); ++l) {
    const auto& idx = members[l];
    if (idx.size() < 2) continue;
    OGRLineString geometry;
    for (std::size_t i : idx) {
      double x = 0, y = 0;
      project(s.lat_deg[i], s.lon_deg[i], x, y);
      geometry.addPoint(x, y);
    }
    OGRFeature feature(layer->GetLayerDefn());
    feature.SetField("line", s.line_names[l].c_str());
    feature.SetField("samples", static_cast<GIntBig>(idx.size()));
    feature.SetField("start", formatIsoTime(s.time_s[idx.front()], 3).c_str());
    feature.SetField("end", formatIsoTime(s.time_s[idx.back()], 3).c_str());
    for (std::size_t k = 0; k < s.field_names.size(); ++k) {
      double sum = 0;
      std::size_t n = 0;
      for (std::size_t i : idx) {
        if (std::isfinite(s.fields[k][i])) {
          sum += s.fields[k][i];
          ++n;
        }
      }
      setReal(feature, "mean_" + s.field_names[k], n ? sum / static_cast<double>(n) : std::nan(""));
    }
    feature.SetGeometry(&geometry);
    addFeature(layer, feature, path);
  }
}

void writeSamples(GDALDataset& ds, const std::string& path, OGRSpatialReference& srs,
                  const Projector& project, const processing::ProcessedSurvey& s, std::size_t step,
                  const Progress* progress) {
  OGRLayer* layer = createLayer(ds, path, "samples", srs, wkbPoint);
  addField(layer, path, "time", OFTString);
  addField(layer, path, "line", OFTString);
  addField(layer, path, "depth", OFTReal);
  for (const auto& name : s.field_names) addField(layer, path, name, OFTReal);
  for (std::size_t i = 0; i < s.size(); i += step) {
    if (!std::isfinite(s.lat_deg[i]) || !std::isfinite(s.lon_deg[i])) continue;
    double x = 0, y = 0;
    project(s.lat_deg[i], s.lon_deg[i], x, y);
    OGRPoint point(x, y);
    OGRFeature feature(layer->GetLayerDefn());
    feature.SetField("time", formatIsoTime(s.time_s[i], 3).c_str());
    if (s.line[i] >= 0) feature.SetField("line", s.line_names[s.line[i]].c_str());
    setReal(feature, "depth", s.depth_m[i]);
    for (std::size_t k = 0; k < s.field_names.size(); ++k) {
      setReal(feature, s.field_names[k], s.fields[k][i]);
    }
    feature.SetGeometry(&point);
    addFeature(layer, feature, path);
    if (progress && (i / step) % 10000 == 0) {
      progress->update(static_cast<double>(i) / s.size(), "writing samples");
    }
  }
}

void writeCrossovers(GDALDataset& ds, const std::string& path, OGRSpatialReference& srs,
                     const Projector& project, const std::vector<CrossoverRecord>& crossovers) {
  OGRLayer* layer = createLayer(ds, path, "crossovers", srs, wkbPoint);
  for (const char* name : kCrossoverColumns) {
    const std::string n = name;
    addField(layer, path, n,
             n.rfind("time", 0) == 0 || n.rfind("line", 0) == 0 ? OFTString : OFTReal);
  }
  for (const auto& c : crossovers) {
    double x = 0, y = 0;
    project(c.lat_deg, c.lon_deg, x, y);
    OGRPoint point(x, y);
    OGRFeature feature(layer->GetLayerDefn());
    feature.SetField("time_a", formatIsoTime(c.time_a_s, 3).c_str());
    feature.SetField("time_b", formatIsoTime(c.time_b_s, 3).c_str());
    feature.SetField("line_a", c.line_a.c_str());
    feature.SetField("line_b", c.line_b.c_str());
    setReal(feature, "lat", c.lat_deg);
    setReal(feature, "lon", c.lon_deg);
    setReal(feature, "value_a", c.value_a);
    setReal(feature, "value_b", c.value_b);
    setReal(feature, "difference", c.difference);
    feature.SetGeometry(&point);
    addFeature(layer, feature, path);
  }
}

// The stretches of track inside a time or range mask, one line per run of samples (a lone
// sample is left out: a line needs two points).
OGRMultiLineString maskedTrack(const Projector& project, const processing::ProcessedSurvey& s,
                               const std::vector<std::pair<std::size_t, std::size_t>>& runs) {
  OGRMultiLineString lines;
  for (const auto& [first, last] : runs) {
    OGRLineString line;
    for (std::size_t i = first; i <= last && i < s.size(); ++i) {
      if (!std::isfinite(s.lat_deg[i]) || !std::isfinite(s.lon_deg[i])) continue;
      double x = 0, y = 0;
      project(s.lat_deg[i], s.lon_deg[i], x, y);
      line.addPoint(x, y);
    }
    if (line.getNumPoints() >= 2) lines.addGeometry(&line);
  }
  return lines;
}

void writeMasks(GDALDataset& ds, const std::string& path, OGRSpatialReference& srs,
                const Projector& project, const processing::ProcessedSurvey& s,
                const cleaning::CleaningSettings& settings,
                const cleaning::CleaningReport& report) {
  OGRLayer* layer = createLayer(ds, path, "masks", srs, wkbUnknown);
  addField(layer, path, "kind", OFTString);
  addField(layer, path, "reason", OFTString);
  addField(layer, path, "samples", OFTInteger64);
  for (std::size_t k = 0; k < settings.masks.size(); ++k) {
    const cleaning::Mask& m = settings.masks[k];
    OGRFeature feature(layer->GetLayerDefn());
    feature.SetField("kind", cleaning::maskKindName(m.kind));
    feature.SetField("reason", m.reason.c_str());
    if (k < report.masked_samples.size())
      feature.SetField("samples", static_cast<GIntBig>(report.masked_samples[k]));
    if (m.kind == cleaning::MaskKind::Polygon) {
      OGRLinearRing ring;
      for (const auto& [lat, lon] : m.polygon_deg) {
        double x = 0, y = 0;
        project(lat, lon, x, y);
        ring.addPoint(x, y);
      }
      ring.closeRings();
      OGRPolygon polygon;
      polygon.addRing(&ring);
      feature.SetGeometry(&polygon);
    } else if (k < report.mask_runs.size()) {
      const OGRMultiLineString lines = maskedTrack(project, s, report.mask_runs[k]);
      feature.SetGeometry(&lines);
    }
    addFeature(layer, feature, path);
  }
}

/// A target's point (or a trace vertex) in the layer's SRS, from the grid's zone.
void projectUtm(const Projector& project, const gridding::UtmZone& zone, double east_m,
                double north_m, double& x, double& y) {
  double lat = 0, lon = 0;
  gridding::fromUtm(zone, east_m, north_m, lat, lon);
  project(lat, lon, x, y);
}

void writeTargets(GDALDataset& ds, const std::string& path, OGRSpatialReference& srs,
                  const Projector& project, const std::vector<targets::Target>& list,
                  const gridding::UtmZone& zone) {
  OGRLayer* points = createLayer(ds, path, "targets", srs, wkbPoint);
  const auto& columns = targets::targetColumns();
  for (const auto& c : columns)
    addField(points, path, c.name,
             c.kind == targets::ColumnKind::Real      ? OFTReal
             : c.kind == targets::ColumnKind::Integer ? OFTInteger64
                                                      : OFTString);
  OGRLayer* traces = createLayer(ds, path, "target_traces", srs, wkbLineString);
  addField(traces, path, "id", OFTInteger64);
  addField(traces, path, "picks", OFTInteger64);
  addField(traces, path, "length_m", OFTReal);
  addField(traces, path, "azimuth_deg", OFTReal);
  for (const targets::Target& t : list) {
    OGRFeature feature(points->GetLayerDefn());
    const std::vector<std::string> cells = targets::targetCells(t);
    for (std::size_t k = 0; k < columns.size(); ++k) {
      if (cells[k].empty() && columns[k].kind != targets::ColumnKind::Text)
        feature.SetFieldNull(feature.GetFieldIndex(columns[k].name));
      else
        feature.SetField(columns[k].name, cells[k].c_str());
    }
    double x = 0, y = 0;
    projectUtm(project, zone, t.easting_m, t.northing_m, x, y);
    OGRPoint point(x, y);
    feature.SetGeometry(&point);
    addFeature(points, feature, path);
    if (t.trace_m.size() < 2) continue;
    OGRLineString line;
    for (const auto& v : t.trace_m) {
      projectUtm(project, zone, v[0], v[1], x, y);
      line.addPoint(x, y);
    }
    OGRFeature trace(traces->GetLayerDefn());
    trace.SetField("id", static_cast<GIntBig>(t.id));
    trace.SetField("picks", static_cast<GIntBig>(t.picks));
    setReal(trace, "length_m", t.length_m);
    setReal(trace, "azimuth_deg", t.azimuth_deg);
    trace.SetGeometry(&line);
    addFeature(traces, trace, path);
  }
}

// gpkg_contents.last_change is the survey's last sample time, not the clock's: the same
// survey gives the same file to the byte (a campaign's dives run in parallel or one by one).
class ContentDate {
 public:
  explicit ContentDate(const processing::ProcessedSurvey& survey) {
    double last_s = 0;
    for (double t : survey.time_s)
      if (std::isfinite(t) && t > last_s) last_s = t;
    CPLSetThreadLocalConfigOption("OGR_CURRENT_DATE", formatIsoTime(last_s, 3).c_str());
  }
  ~ContentDate() { CPLSetThreadLocalConfigOption("OGR_CURRENT_DATE", nullptr); }
  ContentDate(const ContentDate&) = delete;
  ContentDate& operator=(const ContentDate&) = delete;
};

}  // namespace

std::vector<CrossoverRecord> readCrossoversCsv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, 0, 0, "cannot open the file");
  std::string text;
  std::size_t line_no = 0;
  std::vector<std::string> header;
  while (std::getline(in, text)) {
    ++line_no;
    if (text.empty() || text[0] == '#') continue;
    header = splitCsv(text);
    break;
  }
  if (header.empty()) throw InputError(path, line_no, 0, "no header row");
  std::map<std::string, std::size_t> column;
  for (std::size_t k = 0; k < header.size(); ++k) column[lower(header[k])] = k;
  std::size_t index[9];
  for (int k = 0; k < 9; ++k) {
    const auto it = column.find(kCrossoverColumns[k]);
    if (it == column.end()) {
      throw InputError(path, line_no, 0,
                       std::string("missing column '") + kCrossoverColumns[k] + "'");
    }
    index[k] = it->second;
  }
  std::vector<CrossoverRecord> records;
  while (std::getline(in, text)) {
    ++line_no;
    if (text.empty() || text == "\r") continue;
    const std::vector<std::string> cells = splitCsv(text);
    auto cell = [&](int k) -> const std::string& {
      if (index[k] >= cells.size()) {
        throw InputError(path, line_no, index[k] + 1,
                         std::string("missing ") + kCrossoverColumns[k]);
      }
      return cells[index[k]];
    };
    auto number = [&](int k) {
      const std::string& c = cell(k);
      char* end = nullptr;
      const double v = std::strtod(c.c_str(), &end);
      if (c.empty() || *end != '\0') {
        throw InputError(path, line_no, index[k] + 1,
                         std::string(kCrossoverColumns[k]) + " '" + c + "' is not a number");
      }
      return v;
    };
    auto time = [&](int k) {
      const std::string& c = cell(k);
      if (const auto t = parseIsoTime(c)) return *t;
      return number(k);
    };
    CrossoverRecord r;
    r.time_a_s = time(0);
    r.time_b_s = time(1);
    r.line_a = cell(2);
    r.line_b = cell(3);
    r.lat_deg = number(4);
    r.lon_deg = number(5);
    r.value_a = number(6);
    r.value_b = number(7);
    r.difference = number(8);
    if (!(std::abs(r.lat_deg) <= 90.0)) {
      throw InputError(path, line_no, index[4] + 1, "latitude outside ±90");
    }
    records.push_back(std::move(r));
  }
  return records;
}

void writeGeoPackage(const std::string& path, const processing::ProcessedSurvey& survey,
                     const std::vector<CrossoverRecord>* crossovers,
                     const GeoPackageOptions& options, const Progress* progress) {
  const Projector project(options.epsg);
  ensureGdalRegistered();
  GDALDriver* driver = GetGDALDriverManager()->GetDriverByName("GPKG");
  if (!driver) throw Error("cannot write " + path + ": GDAL has no GPKG driver");
  OGRSpatialReference srs;
  if (srs.importFromEPSG(options.epsg) != OGRERR_NONE) {
    throw Error("cannot write " + path + ": unknown EPSG:" + std::to_string(options.epsg));
  }
  srs.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);

  const QuietGdalErrors quiet;
  const ContentDate date(survey);
  const std::string tmp = temporaryPath(path, ".gpkg");
  removeQuietly(tmp);
  try {
    GdalDataset ds(driver->Create(tmp.c_str(), 0, 0, 0, GDT_Unknown, nullptr));
    if (!ds) throw Error("cannot write " + path + ": " + lastGdalError());
    // One transaction: GeoPackage inserts are orders of magnitude faster batched.
    if (ds->StartTransaction() != OGRERR_NONE) failWriting(path);
    if (progress) progress->update(0.0, "writing tracks");
    writeTracks(*ds.get(), path, srs, project, survey);
    if (options.sample_step > 0) {
      writeSamples(*ds.get(), path, srs, project, survey, options.sample_step, progress);
    }
    if (crossovers) writeCrossovers(*ds.get(), path, srs, project, *crossovers);
    if (options.cleaning && options.cleaning_report && !options.cleaning->masks.empty()) {
      writeMasks(*ds.get(), path, srs, project, survey, *options.cleaning,
                 *options.cleaning_report);
    }
    if (options.targets)
      writeTargets(*ds.get(), path, srs, project, *options.targets, options.targets_zone);
    if (ds->CommitTransaction() != OGRERR_NONE || ds.close() != CE_None) failWriting(path);
    renameOver(tmp, path);
  } catch (...) {
    removeQuietly(tmp);
    throw;
  }
}

}  // namespace auvmag::exporting
