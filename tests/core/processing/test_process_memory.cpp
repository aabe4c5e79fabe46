// What processLog reads of the log and what it lets go of: the channel set a read for `process`
// keeps, the lean path (a log given away) giving the same survey as a log lent when the
// cleaning reads channels the chain frees, and the levelling of profiles flown in several runs.
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "processing/clean_step.hpp"
#include "processing/process.hpp"
#include "simulation/presets.hpp"
#include "simulation/simulator.hpp"
#include "test_compare.hpp"

using namespace auvmag;
using namespace auvmag::processing;
using io::Channel;

using auvmag::testing::sameValues;

TEST_CASE("process: the channels read are the chain's and those the cleaning names") {
  const io::ChannelSet chain = io::channelSet(
      {Channel::time, Channel::lat, Channel::lon, Channel::depth, Channel::altitude, Channel::pitch,
       Channel::mag_x, Channel::mag_y, Channel::mag_z, Channel::line});
  ProcessOptions options;
  CHECK(processChannels(options) == chain);
  CHECK(processChannels(options).count() == 10);

  // The chain's own fields name no channel of the log.
  options.cleaning.despike.emplace_back();
  options.cleaning.despike.back().channel = "tmi_raw";
  CHECK(processChannels(options) == chain);

  options.cleaning.despike.back().channel = "f_ref";
  cleaning::Mask warm;
  warm.kind = cleaning::MaskKind::Range;
  warm.channel = "temp";
  warm.min = 20;
  cleaning::Mask steep;
  steep.kind = cleaning::MaskKind::Range;
  steep.channel = "roll";
  options.cleaning.masks = {warm, steep};
  CHECK(cleaningChannels(options.cleaning) ==
        io::channelSet({Channel::f_ref, Channel::temp, Channel::roll}));
  CHECK(processChannels(options) ==
        (chain | io::channelSet({Channel::f_ref, Channel::temp, Channel::roll})));

  // A time mask reads only the times; the total of the components reads all three.
  cleaning::CleaningSettings total;
  total.despike.emplace_back();
  total.despike.back().channel = "mag_total";
  total.masks.emplace_back();
  CHECK(cleaningChannels(total) ==
        io::channelSet({Channel::mag_x, Channel::mag_y, Channel::mag_z}));
}

TEST_CASE("process: a log given away, its channels read by the cleaning, gives the lent survey") {
  const auto dive = simulation::simulate(simulation::preset("nemosens"), 3);
  REQUIRE(dive.log.temp_degC.size() == dive.log.size());
  calibration::CalibrationParams params;
  params.params = dive.truth.olsen;
  // A range mask on the temperature and a despike of mag_x: the chain frees both channels
  // from a log given away, and must not before the cleaning has read them (nor overwrite
  // mag_x with tmi_raw).
  double t_min = INFINITY, t_max = -INFINITY;
  for (const double t : dive.log.temp_degC) t_min = std::min(t_min, t), t_max = std::max(t_max, t);
  ProcessOptions options;
  cleaning::Mask warm;
  warm.kind = cleaning::MaskKind::Range;
  warm.channel = "temp";
  warm.min = 0.5 * (t_min + t_max);
  options.cleaning.masks = {warm};
  options.cleaning.despike.emplace_back();
  options.cleaning.despike.back().channel = "mag_x";
  std::size_t warm_samples = 0;
  for (const double t : dive.log.temp_degC) warm_samples += t >= warm.min ? 1 : 0;
  REQUIRE(warm_samples > 0);

  const ProcessResult lent = processLog(dive.log, params, options);
  io::DiveLog copy = dive.log;
  const ProcessResult given = processLog(std::move(copy), params, options);
  CHECK(lent.report.cleaning.masked_samples.at(0) == warm_samples);
  CHECK(given.report.cleaning.masked_samples.at(0) == warm_samples);
  CHECK(given.report.cleaning.spikes_found == lent.report.cleaning.spikes_found);
  REQUIRE(given.survey.field_names == lent.survey.field_names);
  for (std::size_t k = 0; k < lent.survey.fields.size(); ++k)
    CHECK(sameValues(given.survey.fields[k], lent.survey.fields[k]));
  CHECK(given.survey.flag == lent.survey.flag);
  // The summaries (the CLI's, run.json's, the report's) count the report's flags.
  CHECK(given.report.cleaning.flag == given.survey.flag);
  CHECK(sameValues(given.cleaned_nT, lent.cleaned_nT));
  CHECK(given.cleaned_nT.size() == dive.log.size());
  CHECK(copy.temp_degC.empty());
  CHECK(copy.mag_x_nT.empty());

  // The mask alone: nothing else reads the temperature before the cleaning.
  options.cleaning.despike.clear();
  io::DiveLog again = dive.log;
  const ProcessResult masked = processLog(std::move(again), params, options);
  CHECK(masked.report.cleaning.masked_samples.at(0) == warm_samples);
}

TEST_CASE("process: without cleaning no cleaned copy is made, and the fields are tmi_cal's") {
  const auto dive = simulation::simulate(simulation::preset("nemosens"), 4);
  calibration::CalibrationParams params;
  params.params = dive.truth.olsen;
  io::DiveLog copy = dive.log;
  const ProcessResult r = processLog(std::move(copy), params, {});
  CHECK(r.cleaned_nT.empty());
  std::vector<double> raw, cal;
  applyCalibration(dive.log, params.params, raw, cal);
  CHECK(sameValues(r.survey.field("tmi_raw"), raw));
  CHECK(sameValues(r.survey.field("tmi_cal"), cal));
  // The low-pass is fed tmi_cal itself.
  CHECK(sameValues(r.survey.field("tmi_filt"),
                   lowPassSegments(dive.log.time_s, cal, ProcessOptions{}.filter)));
  std::size_t flagged = 0;
  for (const std::uint8_t f : r.survey.flag) flagged += f != 0 && f != cleaning::kFlagSkipped;
  CHECK(flagged == 0);
}

TEST_CASE("process: levelByProfile takes a profile's median over all its runs") {
  // Profile 0 is flown twice (samples 0–1 and 4–6): its median is that of {1, 3, 5, 7, 100}
  // = 5, not of either run alone (2 or 7). Profile 1 = {10, 20, NaN, 30} → 20.
  const std::vector<double> v = {1, 3, 10, 20, 5, 7, 100, NAN, 30, 8};
  const std::vector<std::int32_t> line = {0, 0, 1, 1, 0, 0, 0, 1, 1, -1};
  const auto a = levelByProfile(v, line, 3);
  const std::vector<double> expect = {-4, -2, -10, 0, 0, 2, 95, NAN, 10, NAN};
  REQUIRE(a.size() == expect.size());
  for (std::size_t i = 0; i < expect.size(); ++i) {
    if (std::isnan(expect[i])) {
      CHECK(std::isnan(a[i]));
    } else {
      CHECK(a[i] == expect[i]);
    }
  }
}
