#include "project/manifest.hpp"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "cleaning/summary.hpp"
#include "common/atomic_file.hpp"
#include "common/error.hpp"
#include "common/json_text.hpp"
#include "common/parallel.hpp"
#include "common/sha256.hpp"
#include "common/time.hpp"
#include "project/manifest_file.hpp"

namespace auvmag::project {
namespace {

namespace fs = std::filesystem;

fs::path projectFolder(const Project& p) { return fs::absolute(p.path).parent_path(); }

nlohmann::ordered_json stepsJson(const std::vector<RecordedStep>& steps) {
  auto list = nlohmann::ordered_json::array();
  for (const RecordedStep& s : steps) {
    list.push_back({{"step", stepName(s.step)},
                    {"read_sha256", s.read_sha256},
                    {"own_sha256", s.own_sha256},
                    {"sha256", s.sha256},
                    {"products", s.products}});
  }
  return list;
}

}  // namespace

std::string utcNow() {
  const auto now = std::chrono::system_clock::now().time_since_epoch();
  return formatIsoTime(std::chrono::duration<double>(now).count(), 0);
}

RecordedStep recordStep(const Project& p, const ProjectStamps& stamps, Step step) {
  RecordedStep r{step, stamps.read_sha256, stamps.of(step).own_sha256, stamps.of(step).sha256, {}};
  const fs::path dir = fs::absolute(p.outputs.dir).lexically_normal();
  for (const auto& f : stepProducts(p, step))
    r.products.push_back(
        fs::absolute(f).lexically_normal().lexically_relative(dir).generic_string());
  return r;
}

void recordProducts(const Project& p, const ProjectStamps& stamps,
                    const std::vector<Step>& written) {
  const std::vector<StepStatus> before = assessProducts(p, stamps, readRecordedSteps(p));
  RunManifest m{"complete", utcNow(), utcNow(), "", describeInputs(p), {}, {}, {}};
  for (Step step : kSteps) {
    const bool wrote = std::find(written.begin(), written.end(), step) != written.end();
    if (!wrote && !before[static_cast<std::size_t>(step)].current()) continue;
    m.steps.push_back(recordStep(p, stamps, step));
    for (const auto& f : stepProducts(p, step)) m.products.push_back(describeProduct(p, f));
  }
  writeManifest(p, m);
}

std::string manifestPath(const Project& p) {
  return (fs::path(p.outputs.dir) / "run.json").string();
}

std::vector<ManifestFile> describeInputs(const Project& p, const std::vector<NamedPath>& also) {
  std::vector<NamedPath> inputs = projectInputs(p);
  inputs.insert(inputs.end(), also.begin(), also.end());
  std::vector<ManifestFile> files;
  for (const NamedPath& input : inputs) {
    if (input.path.empty()) continue;
    files.push_back(describeFile(
        input.path, input.role == "the project file" ? "project" : input.role, projectFolder(p)));
  }
  return files;
}

ManifestFile describeProduct(const Project& p, const std::string& path) {
  std::string role;
  for (const NamedPath& output : projectOutputs(p)) {
    if (output.path == path) role = output.role;
  }
  return describeFile(path, role, fs::absolute(p.outputs.dir).lexically_normal());
}

std::vector<ManifestFile> describeProducts(const Project& p,
                                           const std::vector<std::string>& paths) {
  std::vector<ManifestFile> out(paths.size());
  parallelPieces(paths.size(), 1,
                 [&](std::size_t k, std::size_t) { out[k] = describeProduct(p, paths[k]); });
  return out;
}

CleaningCounts cleaningCounts(const cleaning::CleaningReport& r) {
  CleaningCounts c{r.spikes_found,   r.spikes_kept, r.spikes_added,
                   r.masked_samples, r.lag_s,       r.lag_estimate};
  for (const std::uint8_t f : r.flag) {
    c.spike += (f & cleaning::kFlagSpike) != 0;
    c.masked += (f & cleaning::kFlagMasked) != 0;
    c.lag_edge += (f & cleaning::kFlagLagEdge) != 0;
    c.skipped += (f & cleaning::kFlagSkipped) != 0;
  }
  return c;
}

namespace {

nlohmann::ordered_json cleaningJson(const cleaning::CleaningSettings& s, const CleaningCounts& c) {
  using ordered = nlohmann::ordered_json;
  ordered j;
  j["spikes"] = ordered::array();
  for (std::size_t k = 0; k < c.spikes_found.size() && k < s.despike.size(); ++k)
    j["spikes"].push_back({{"channel", s.despike[k].channel}, {"found", c.spikes_found[k]}});
  j["spikes_kept"] = c.spikes_kept;
  j["spikes_added"] = c.spikes_added;
  j["masks"] = ordered::array();
  for (std::size_t k = 0; k < c.masked_samples.size() && k < s.masks.size(); ++k) {
    j["masks"].push_back({{"kind", cleaning::maskKindName(s.masks[k].kind)},
                          {"reason", s.masks[k].reason},
                          {"samples", c.masked_samples[k]}});
  }
  j["lag_s"] = c.lag_s;
  if (s.lag.mode == cleaning::LagMode::Estimate) {
    j["lag_estimate"] = {{"lag_s", jsonNumber<ordered>(c.lag_estimate.lag_s)},
                         {"sigma_s", jsonNumber<ordered>(c.lag_estimate.sigma_s)},
                         {"lines", c.lag_estimate.pairs}};
  }
  j["flagged"] = {
      {"spike", c.spike}, {"masked", c.masked}, {"lag_edge", c.lag_edge}, {"skipped", c.skipped}};
  return j;
}

}  // namespace

nlohmann::ordered_json manifestFilesJson(const std::vector<ManifestFile>& files) {
  auto list = nlohmann::ordered_json::array();
  for (const ManifestFile& f : files) {
    list.push_back({{"role", f.role},
                    {"path", f.path},
                    {"file", f.file},
                    {"size_bytes", f.size_bytes},
                    {"sha256", f.sha256}});
  }
  return list;
}

nlohmann::ordered_json manifestHeadJson(const RunManifest& m) {
  nlohmann::ordered_json j;
  j["status"] = m.status;
  if (!m.error.empty()) j["error"] = m.error;
  j["auvmag_version"] = AUVMAG_VERSION;
  j["started_utc"] = m.started_utc;
  j["finished_utc"] = nullptr;
  if (!m.finished_utc.empty()) j["finished_utc"] = m.finished_utc;
  return j;
}

std::string manifestJsonText(const Project& p, const RunManifest& m) {
  nlohmann::ordered_json j = manifestHeadJson(m);
  j["inputs"] = manifestFilesJson(m.inputs);
  j["products"] = manifestFilesJson(m.products);
  if (!m.steps.empty()) j["steps"] = stepsJson(m.steps);
  if (m.cleaning) j["cleaning"] = cleaningJson(p.processing.options.cleaning, *m.cleaning);
  j["settings"] = nlohmann::ordered_json::parse(projectJsonText(p, p.path));
  return j.dump(2) + "\n";
}

void writeManifest(const Project& p, const RunManifest& m) {
  const std::string text = manifestJsonText(p, m);
  writeFileAtomically(manifestPath(p), [&](std::ostream& out) { out << text; });
}

ManifestFile describeFile(const std::string& path, const std::string& role, const fs::path& base) {
  std::error_code ec;
  const std::uintmax_t size = fs::file_size(path, ec);
  if (ec) throw Error("cannot read " + path + ": " + ec.message());
  const fs::path absolute = fs::absolute(path).lexically_normal();
  return {role, absolute.lexically_relative(base).generic_string(), absolute.filename().string(),
          size, sha256FileHex(path)};
}

}  // namespace auvmag::project
