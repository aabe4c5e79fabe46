// `auvmag run campaign.json --merge`: the campaign-wide steps on the products the dives wrote,
// read from disk, so the merge after a Slurm job array and after the local pool is the same.

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <future>
#include <nlohmann/json.hpp>
#include <thread>

#include "common/atomic_file.hpp"
#include "common/error.hpp"
#include "common/parallel.hpp"
#include "common/progress.hpp"
#include "export/geopackage.hpp"
#include "export/geotiff.hpp"
#include "levelling/levelling.hpp"
#include "pipeline/grid.hpp"
#include "project/campaign.hpp"
#include "project/manifest_file.hpp"

namespace auvmag::project {
namespace {

namespace fs = std::filesystem;
using ordered = nlohmann::ordered_json;

std::string diveRunHint(const Campaign& c, std::size_t i) {
  return "run `auvmag run " + c.path + " --dive " + std::to_string(i + 1) + "` first";
}

// The dive's run.json says its products are all there and of one run.
void requireComplete(const Campaign& c, std::size_t i) {
  const Project& p = c.dives[i].project;
  const std::string manifest = manifestPath(p);
  std::ifstream in(manifest, std::ios::binary);
  const std::string who = c.path + ": dive " + c.dives[i].name + " (" + std::to_string(i + 1) + ")";
  if (!in)
    throw InputError(c.path, 0, 0,
                     who + " has no products (no " + manifest + "): " + diveRunHint(c, i));
  std::string status;
  try {
    status = nlohmann::json::parse(in).value("status", "");
  } catch (const nlohmann::json::exception&) {
    status = "unreadable";
  }
  if (status != "complete") {
    throw InputError(
        c.path, 0, 0,
        who + ": its run.json says \"" + status + "\", not \"complete\": " + diveRunHint(c, i));
  }
  if (p.outputs.processed.empty())
    throw InputError(c.path, 0, 0, who + " writes no processed.csv (outputs.processed is empty)");
}

// Keeps the fields `dive` has too: the merge holds the columns every dive has.
void keepSharedFields(processing::ProcessedSurvey& merged,
                      const processing::ProcessedSurvey& dive) {
  for (std::size_t k = merged.field_names.size(); k-- > 0;) {
    const auto& names = dive.field_names;
    if (std::find(names.begin(), names.end(), merged.field_names[k]) != names.end()) continue;
    merged.field_names.erase(merged.field_names.begin() + std::ptrdiff_t(k));
    merged.fields.erase(merged.fields.begin() + std::ptrdiff_t(k));
  }
}

template <class T>
void append(std::vector<T>& to, const std::vector<T>& from) {
  to.insert(to.end(), from.begin(), from.end());
}

void appendDive(MergeReport& m, const std::string& name, const processing::ProcessedSurvey& d) {
  processing::ProcessedSurvey& s = m.survey;
  const std::size_t samples = s.size();
  const auto offset = static_cast<std::int32_t>(s.line_names.size());
  append(s.time_s, d.time_s);
  append(s.lat_deg, d.lat_deg);
  append(s.lon_deg, d.lon_deg);
  append(s.depth_m, d.depth_m);
  for (std::int32_t line : d.line) s.line.push_back(line < 0 ? line : line + offset);
  for (const std::string& line : d.line_names) {
    s.line_names.push_back(name + "/" + line);
    m.dive_of_line.push_back(name);
  }
  for (std::size_t k = 0; k < s.field_names.size(); ++k)
    append(s.fields[k], d.field(s.field_names[k]));
  if (!d.flag.empty() || !s.flag.empty()) {
    s.flag.resize(samples, 0);
    if (d.flag.empty()) {
      s.flag.resize(samples + d.size(), 0);
    } else {
      append(s.flag, d.flag);
    }
  }
}

// Reading a processed.csv is one thread's work: as many dives read at once as there are
// cores (two on a survey laptop), appended in dive order, and only those in memory beside the
// merged samples.
void readDives(const Campaign& c, MergeReport& m, const Progress* progress) {
  const std::size_t n = c.dives.size();
  const std::size_t at_once = std::max(1u, std::thread::hardware_concurrency());
  for (std::size_t first = 0; first < n; first += at_once) {
    if (progress) progress->update(0.3 * double(first) / double(n), "reading dives");
    std::vector<processing::ProcessedSurvey> dives(std::min(at_once, n - first));
    parallelPieces(dives.size(), 1, [&](std::size_t k, std::size_t) {
      dives[k] = processing::readProcessedCsv(c.dives[first + k].project.outputs.processed);
    });
    for (std::size_t k = 0; k < dives.size(); ++k) {
      if (first + k == 0) {
        m.survey.field_names = dives[k].field_names;
        m.survey.fields.resize(dives[k].field_names.size());
      }
      keepSharedFields(m.survey, dives[k]);
      m.dive_samples.push_back(dives[k].size());
      appendDive(m, c.dives[first + k].name, dives[k]);
      dives[k] = {};
    }
  }
}

crossovers::CrossoverSummary partSummary(const crossovers::CrossoverResult& all,
                                         const std::vector<std::string>& dive_of_line, bool intra) {
  crossovers::CrossoverResult part;
  part.field = all.field;
  part.line_names = all.line_names;
  for (const crossovers::Crossing& x : all.crossings) {
    const bool same = dive_of_line[std::size_t(x.line_a)] == dive_of_line[std::size_t(x.line_b)];
    if (same == intra) part.crossings.push_back(x);
  }
  return crossovers::summarize(part);
}

// crossovers_summary.json of a run, each field's object with its crossings split by dive.
std::string splitSummariesText(const MergeReport& m) {
  ordered list = ordered::parse(m.crossovers.summariesJsonText());
  for (std::size_t k = 0; k < m.split.size() && k < list.size(); ++k) {
    for (const auto& [key, s] : {std::pair{"intra_dive", &m.split[k].intra_dive},
                                 std::pair{"inter_dive", &m.split[k].inter_dive}}) {
      ordered part = ordered::parse(crossovers::summariesJsonText({*s}))[0];
      part.erase("field");
      part.erase("skipped_nan");
      list[k][key] = part;
    }
  }
  return list.dump(2) + "\n";
}

void writeText(const std::string& path, const std::string& text) {
  writeFileAtomically(path, [&](std::ostream& o) { o << text; });
}

// The merge as a project of its own for run.json's product records (paths in campaign/).
Project mergeProject(const Campaign& c) {
  Project p;
  p.path = c.path;
  p.outputs = c.outputs;
  p.outputs.dir = (fs::path(c.outputs.dir) / "campaign").string();
  p.crossovers = c.crossovers;
  p.levelling = c.levelling;
  p.grid = c.grid;
  return p;
}

// The dives' processed.csv, not their run.json: that holds the times of the run, and the
// merge's run.json must not change with them.
std::vector<ManifestFile> mergeInputs(const Campaign& c) {
  const fs::path base = fs::absolute(c.path).parent_path();
  std::vector<ManifestFile> out(c.dives.size() + 1);
  // Hashing 12 dives' processed.csv is seconds of one core's work.
  parallelPieces(out.size(), 1, [&](std::size_t k, std::size_t) {
    if (k == 0) {
      out[k] = describeFile(c.path, "campaign", base);
      return;
    }
    const std::string at = "dives[" + std::to_string(k - 1) + "] " + c.dives[k - 1].name;
    out[k] = describeFile(c.dives[k - 1].project.outputs.processed, at + " processed.csv", base);
  });
  return out;
}

std::string mergeManifestText(const Campaign& c, const RunManifest& m) {
  ordered j = manifestHeadJson(m);
  j["dives"] = ordered::array();
  for (const Dive& d : c.dives) j["dives"].push_back(d.name);
  j["inputs"] = manifestFilesJson(m.inputs);
  j["products"] = manifestFilesJson(m.products);
  const ordered settings = ordered::parse(projectJsonText(mergeProject(c), c.path));
  for (const char* key : {"crossovers", "levelling", "grid"})
    if (settings.contains(key)) j["settings"][key] = settings[key];
  return j.dump(2) + "\n";
}

void writeMergeManifest(const Campaign& c, const RunManifest& m) {
  writeText(manifestPath(mergeProject(c)), mergeManifestText(c, m));
}

void mergeSteps(const Campaign& c, MergeReport& m, const Progress* progress) {
  readDives(c, m, progress);
  const Project p = mergeProject(c);
  // One geometry for the levelling and every field: the dives' tracks overlap, and finding
  // where 12 M samples cross is most of the merge.
  const Progress geometry_progress = stageProgress(progress, 0.3, 0.5);
  const crossovers::CrossingGeometry geometry =
      crossovers::findCrossingGeometry(m.survey, &geometry_progress);
  if (c.levelling.enabled) {
    if (progress) progress->update(0.5, "levelling the campaign");
    m.levelling = pipeline::level(m.survey, c.levelling, geometry);
    m.warnings = m.levelling->result.warnings;
    levelling::writeCorrectionsCsv(p.outputs.corrections, m.levelling->result);
    m.written.push_back(p.outputs.corrections);
  }
  // The survey is not changed from here on: processed.csv (1.5 GB for 12 M samples) is written
  // beside the crossovers, the mosaic and the GeoPackage, whose writing is one thread's work.
  const std::size_t processed_at = m.written.size();
  std::future<void> processed = std::async(
      std::launch::async, [&] { processing::writeProcessedCsv(p.outputs.processed, m.survey); });

  m.crossovers = pipeline::analyseCrossovers(
      m.survey, pipeline::withLevelledField(c.crossovers, c.levelling), geometry);
  for (const pipeline::CrossoverTable& t : m.crossovers.tables) {
    m.split.push_back({t.result.field, t.summary, partSummary(t.result, m.dive_of_line, true),
                       partSummary(t.result, m.dive_of_line, false)});
  }
  const pipeline::CrossoverTable* grid_table = m.crossovers.find(c.grid.field);
  const crossovers::CrossoverResult grid_crossings =
      grid_table ? grid_table->result : crossovers::crossingsAt(geometry, m.survey, c.grid.field);
  crossovers::writeCrossoversCsv(p.outputs.crossovers, grid_crossings);
  writeText(p.outputs.crossovers_summary, splitSummariesText(m));
  m.written.insert(m.written.end(), {p.outputs.crossovers, p.outputs.crossovers_summary});

  const Progress grid_progress = stageProgress(progress, 0.6, 0.9);
  m.mosaic = pipeline::microLevelGrid(m.survey, pipeline::grid(m.survey, c.grid, &grid_progress),
                                      c.levelling);
  exporting::GeoTiffOptions tiff;
  tiff.band_description = c.grid.field;
  exporting::writeGeoTiff(p.outputs.grid, m.mosaic, tiff);
  m.written.push_back(p.outputs.grid);
  if (progress) progress->update(0.95, "writing GeoPackage");
  const auto rows = crossoverRecords(grid_crossings);
  exporting::GeoPackageOptions gpkg;
  gpkg.epsg = m.mosaic.epsg();
  exporting::writeGeoPackage(p.outputs.geopackage, m.survey, &rows, gpkg);
  m.written.push_back(p.outputs.geopackage);
  if (progress) progress->update(0.98, "writing processed.csv");
  processed.get();
  m.written.insert(m.written.begin() + std::ptrdiff_t(processed_at), p.outputs.processed);
  if (progress) progress->update(1.0, "done");
}

}  // namespace

MergeReport mergeCampaign(const Campaign& c, const Progress* progress) {
  for (std::size_t i = 0; i < c.dives.size(); ++i) requireComplete(c, i);
  const Project p = mergeProject(c);
  std::error_code ec;
  fs::create_directories(p.outputs.dir, ec);
  if (ec) throw Error("cannot create the output folder " + p.outputs.dir + ": " + ec.message());
  MergeReport m;
  m.manifest = {"running", utcNow(), "", "", mergeInputs(c), {}, {}, {}};
  writeMergeManifest(c, m.manifest);
  const auto stop = [&](const std::string& status, const std::string& error) noexcept {
    try {
      m.manifest.status = status;
      m.manifest.error = error;
      m.manifest.finished_utc = utcNow();
      m.manifest.products = describeProducts(p, m.written);
      writeMergeManifest(c, m.manifest);
    } catch (...) {
    }
  };
  try {
    mergeSteps(c, m, progress);
  } catch (const Cancelled&) {
    stop("cancelled", "");
    throw;
  } catch (const std::exception& e) {
    stop("failed", e.what());
    throw;
  }
  m.manifest.products = describeProducts(p, m.written);
  m.manifest.status = "complete";
  m.manifest.finished_utc = utcNow();
  writeMergeManifest(c, m.manifest);
  return m;
}

}  // namespace auvmag::project
