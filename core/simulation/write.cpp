#include "simulation/write.hpp"

#include <charconv>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "calibration/olsen9_units.hpp"
#include "common/atomic_file.hpp"
#include "common/error.hpp"
#include "common/time.hpp"

namespace auvmag::simulation {
namespace {

using Json = nlohmann::ordered_json;

// Rows are assembled in a buffer and flushed in large blocks: a day-long dive has ~10⁷ fields.
class RowWriter {
 public:
  explicit RowWriter(std::ostream& out) : out_(out) { buffer_.reserve(kFlushBytes + 4096); }

  void text(const std::string& s) { buffer_ += s; }
  void fixed(double v, int decimals) {
    char buf[64];
    const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, decimals);
    buffer_.append(buf, r.ptr);
  }
  void comma() { buffer_ += ','; }
  void endRow() {
    buffer_ += '\n';
    if (buffer_.size() >= kFlushBytes) flush();
  }
  void flush() {
    out_.write(buffer_.data(), static_cast<std::streamsize>(buffer_.size()));
    buffer_.clear();
  }

 private:
  static constexpr std::size_t kFlushBytes = 1 << 20;
  std::ostream& out_;
  std::string buffer_;
};

Json vec(const Eigen::Vector3d& v) { return Json::array({v.x(), v.y(), v.z()}); }

Json mat(const Eigen::Matrix3d& m) {
  Json rows = Json::array();
  for (int r = 0; r < 3; ++r) rows.push_back(Json::array({m(r, 0), m(r, 1), m(r, 2)}));
  return rows;
}

void reportRow(const Progress* progress, std::size_t i, std::size_t n, const char* stage) {
  if (progress && i % 16384 == 0) progress->update(static_cast<double>(i) / n, stage);
}

}  // namespace

void writeLogCsv(const SimulatedDive& dive, std::ostream& out, const Progress* progress) {
  const io::DiveLog& log = dive.log;
  RowWriter w(out);
  w.text("# auvmag simulate: preset " + dive.config.preset + ", seed " + std::to_string(dive.seed) +
         " (truth in truth.json and truth.csv)\n");
  const bool f_ref = !log.f_ref_nT.empty();
  const bool attitude = !log.heading_deg.empty();
  w.text(std::string("time,lat,lon,depth,altitude,") + (attitude ? "heading,pitch,roll," : "") +
         "mag_x,mag_y,mag_z,line,temp" + (f_ref ? ",f_ref\n" : "\n"));
  const std::size_t n = log.size();
  for (std::size_t i = 0; i < n; ++i) {
    reportRow(progress, i, n, "writing log.csv");
    w.text(formatIsoTime(log.time_s[i], 3));
    w.comma();
    w.fixed(log.lat_deg[i], 8);
    w.comma();
    w.fixed(log.lon_deg[i], 8);
    w.comma();
    w.fixed(log.depth_m[i], 3);
    w.comma();
    w.fixed(log.altitude_m[i], 3);
    w.comma();
    if (attitude) {
      w.fixed(log.heading_deg[i], 3);
      w.comma();
      w.fixed(log.pitch_deg[i], 3);
      w.comma();
      w.fixed(log.roll_deg[i], 3);
      w.comma();
    }
    w.fixed(log.mag_x_nT[i], 3);
    w.comma();
    w.fixed(log.mag_y_nT[i], 3);
    w.comma();
    w.fixed(log.mag_z_nT[i], 3);
    w.comma();
    if (log.line[i] >= 0) w.text(log.line_names[static_cast<std::size_t>(log.line[i])]);
    w.comma();
    w.fixed(log.temp_degC[i], 3);
    if (f_ref) {
      w.comma();
      w.fixed(log.f_ref_nT[i], 3);
    }
    w.endRow();
  }
  w.flush();
}

void writeTruthCsv(const SimulatedDive& dive, std::ostream& out, const Progress* progress) {
  const SimulationTruth& t = dive.truth;
  RowWriter w(out);
  w.text("time,f_true_nT,igrf_f_nT,anomaly_nT,diurnal_nT\n");
  const std::size_t n = dive.log.size();
  for (std::size_t i = 0; i < n; ++i) {
    reportRow(progress, i, n, "writing truth.csv");
    w.text(formatIsoTime(dive.log.time_s[i], 3));
    w.comma();
    w.fixed(t.f_true_nT[i], 4);
    w.comma();
    w.fixed(t.igrf_f_nT[i], 4);
    w.comma();
    w.fixed(t.anomaly_nT[i], 4);
    w.comma();
    w.fixed(t.diurnal_nT[i], 4);
    w.endRow();
  }
  w.flush();
}

namespace {

Json fomsJson(const std::vector<FomInterval>& foms) {
  Json out = Json::array();
  for (const FomInterval& f : foms)
    out.push_back({{"kind", f.kind},
                   {"start", formatIsoTime(f.start_s, 3)},
                   {"end", formatIsoTime(f.end_s, 3)},
                   {"samples", f.last - f.first + 1}});
  return out;
}

Json noiseJson(const SimulationConfig& c, const SimulationTruth& t) {
  Json tones = Json::array();
  for (std::size_t k = 0; k < c.sensor.tones.size(); ++k)
    tones.push_back({{"frequency_Hz", c.sensor.tones[k].frequency_Hz},
                     {"amplitude_nT", vec(c.sensor.tones[k].amplitude_nT)},
                     {"phase_rad", t.tone_phase_rad[k]}});
  return {{"sigma_nT", vec(c.sensor.noise_sigma_nT)}, {"tones", tones}};
}

Json dipolesJson(const std::vector<Dipole>& dipoles) {
  Json out = Json::array();
  for (const Dipole& d : dipoles)
    out.push_back({{"name", d.name},
                   {"kind", d.kind},
                   {"lat_deg", d.lat_deg},
                   {"lon_deg", d.lon_deg},
                   {"depth_m", d.position_ned_m.z()},
                   {"north_m", d.position_ned_m.x()},
                   {"east_m", d.position_ned_m.y()},
                   {"moment_ned_Am2", vec(d.moment_ned_Am2)}});
  return out;
}

Json geologyJson(const std::vector<GeologyWave>& waves) {
  Json out = Json::array();
  for (const GeologyWave& g : waves)
    out.push_back({{"wavelength_m", g.wavelength_m},
                   {"azimuth_deg", g.azimuth_deg},
                   {"amplitude_nT", g.amplitude_nT},
                   {"phase_rad", g.phase_rad}});
  return out;
}

Json linesJson(const std::vector<LineTruth>& lines) {
  Json out = Json::array();
  for (const LineTruth& l : lines)
    out.push_back({{"name", l.name},
                   {"kind", l.tie ? "tie" : "survey"},
                   {"heading_deg", l.heading_deg},
                   {"start",
                    {{"time", formatIsoTime(l.start_s, 3)},
                     {"lat_deg", l.start_lat_deg},
                     {"lon_deg", l.start_lon_deg}}},
                   {"end",
                    {{"time", formatIsoTime(l.end_s, 3)},
                     {"lat_deg", l.end_lat_deg},
                     {"lon_deg", l.end_lon_deg}}}});
  return out;
}

}  // namespace

std::string truthJson(const SimulatedDive& dive) {
  const SimulationConfig& c = dive.config;
  const SimulationTruth& t = dive.truth;
  Json j;
  j["generator"] = std::string("auvmag ") + AUVMAG_VERSION + " simulate";
  j["preset"] = c.preset;
  j["seed"] = dive.seed;
  j["sample_rate_Hz"] = c.sample_rate_Hz;
  j["samples"] = dive.log.size();
  j["start"] = formatIsoTime(dive.log.time_s.front(), 3);
  j["end"] = formatIsoTime(dive.log.time_s.back(), 3);
  j["origin"] = {{"lat_deg", c.origin_lat_deg}, {"lon_deg", c.origin_lon_deg}};
  j["foms"] = fomsJson(t.foms);

  // The parameters a perfect scalar calibration recovers, as in params.json (docs/spec.md §3).
  j["model"] = "olsen9";
  j.update(calibration::displayJson<Json>(t.olsen));
  j["vehicle"] = {{"speed_mps", c.vehicle.speed_mps},
                  {"soft_iron", mat(c.vehicle.soft_iron)},
                  {"hard_iron_nT", vec(c.vehicle.hard_iron_nT)},
                  {"model", "H_mes = S P ((I + soft_iron) H_body + hard_iron_nT) + O + noise"}};
  j["sensor"] = calibration::displayJson<Json>(c.sensor.olsen);
  j["noise"] = noiseJson(c, t);
  j["noise_floor_nT"] = t.noise_floor_nT;
  j["dipoles"] = dipolesJson(t.dipoles);
  j["geology"] = geologyJson(c.geology);
  j["geology_reference_ned_nT"] = vec(t.geology_reference_ned_nT);
  j["diurnal"] = {{"amplitude_24h_nT", c.diurnal.amplitude_24h_nT},
                  {"amplitude_12h_nT", c.diurnal.amplitude_12h_nT},
                  {"zero_at", formatIsoTime(t.diurnal_reference_s, 3)}};
  if (c.scalar_reference.enabled)
    j["scalar_reference"] = {{"column", "f_ref"}, {"sigma_nT", c.scalar_reference.sigma_nT}};
  j["lines"] = linesJson(t.lines);
  j["survey"] = {{"lines", c.survey.lines},
                 {"line_length_m", c.survey.line_length_m},
                 {"line_spacing_m", c.survey.line_spacing_m},
                 {"tie_lines", c.survey.tie_lines},
                 {"altitude_m", c.survey.altitude_m}};
  return j.dump(2) + "\n";
}

void writeSimulation(const SimulatedDive& dive, const std::string& dir, const Progress* progress) {
  if (dive.log.size() == 0) throw Error("the simulated dive has no samples");
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw Error("cannot create the output folder '" + dir + "': " + ec.message());
  const std::filesystem::path base(dir);
  writeFileAtomically((base / "log.csv").string(),
                      [&](std::ostream& out) { writeLogCsv(dive, out, progress); });
  writeFileAtomically((base / "truth.csv").string(),
                      [&](std::ostream& out) { writeTruthCsv(dive, out, progress); });
  const std::string json = truthJson(dive);
  writeFileAtomically((base / "truth.json").string(), [&](std::ostream& out) { out << json; });
}

}  // namespace auvmag::simulation
