#pragma once
// A dive log in memory (docs/spec.md §1): every stream resampled onto the magnetometer's
// timestamps.

#include <bitset>
#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "common/progress.hpp"
#include "common/time.hpp"
#include "io/format_spec.hpp"
#include "io/source_lines.hpp"

namespace auvmag::io {

/// One problem with one record, reported rather than thrown (rows skipped, NaN, gaps).
struct RecordIssue {
  std::string file;
  std::size_t line = 0;    ///< 1-based line in file
  std::size_t column = 0;  ///< 1-based column (field index), 0 when the whole row is concerned
  std::string reason;
};

/// Samples of the magnetometer stream for which another stream gave no value: outside that
/// stream's time span, or inside one of its gaps longer than ReadOptions::max_gap_s.
struct StreamGap {
  std::string file;         ///< the stream's (first) file
  std::string channels;     ///< comma-separated channel names of that stream
  double start_s = 0;       ///< first sample time without a value (Unix seconds, UTC)
  double end_s = 0;         ///< last sample time without a value
  std::size_t samples = 0;  ///< magnetometer samples that got NaN
};

/// A set of docs/spec.md §1 channels (bit i is Channel i), e.g. the ones a step needs.
using ChannelSet = std::bitset<kChannelCount>;
/// Every channel: what a read keeps unless told otherwise.
inline ChannelSet allChannels() { return ChannelSet().set(); }
/// The set of these channels.
inline ChannelSet channelSet(std::initializer_list<Channel> channels) {
  ChannelSet set;
  for (Channel c : channels) set.set(static_cast<std::size_t>(c));
  return set;
}

struct LoadReport {
  std::vector<std::string> files;
  std::size_t rows_read = 0;     ///< data rows seen in all files (not comments or headers)
  std::size_t rows_skipped = 0;  ///< rows refused for a problem (listed in `skipped`)
  /// Rows left out because their time is outside every ReadOptions::time_windows; rows_read -
  /// rows_skipped - rows_outside_windows rows contributed.
  std::size_t rows_outside_windows = 0;
  /// Every channel some file has a column for, read or not (ReadOptions::channels).
  ChannelSet channels_in_files;
  /// Skipped rows in file order, at most kMaxListedIssues of them (rows_skipped has the count).
  std::vector<RecordIssue> skipped;
  std::vector<StreamGap> gaps;
  /// Human-readable lines for the user ("N rows skipped: first at file:line (reason)", …).
  std::vector<std::string> warnings;

  static constexpr std::size_t kMaxListedIssues = 100;
};

struct DiveLog {
  /// Sample times, seconds since 1970-01-01 UTC, strictly increasing.
  std::vector<double> time_s;
  // Channels: each either empty (absent from every file) or time_s.size() long; NaN = no value.
  std::vector<double> lat_deg, lon_deg;  ///< WGS84
  std::vector<double> depth_m;           ///< below sea surface, positive down (height = −depth)
  std::vector<double> altitude_m;        ///< above the seabed
  std::vector<double> heading_deg;       ///< clockwise from true north, [0, 360)
  std::vector<double> pitch_deg;         ///< positive nose up
  std::vector<double> roll_deg;          ///< positive starboard down
  std::vector<double> mag_x_nT, mag_y_nT, mag_z_nT;  ///< sensor frame
  std::vector<double> temp_degC;
  std::vector<double> f_ref_nT;  ///< scalar reference magnetometer
  /// Profile id per sample as an index into line_names; -1 = not on a profile. Empty if absent.
  std::vector<std::int32_t> line;
  std::vector<std::string> line_names;

  LoadReport report;
  /// Where each sample was read: the magnetometer row's file (index into report.files) and
  /// line. Empty for logs not read from files (the simulator's).
  SourceLines source;
  /// "file:line" of sample i, or "" when the log does not know it.
  std::string sourcePlace(std::size_t i) const;

  std::size_t size() const { return time_s.size(); }
  bool hasPosition() const { return !lat_deg.empty() && !lon_deg.empty(); }
  /// Memory the samples hold: every channel's values, the source runs, the profile names.
  std::size_t heldBytes() const;
  /// Names (docs/spec.md §1 spelling) of the channels present, in §1 order, "time" first.
  std::vector<std::string> channelNames() const;
};

struct ReadOptions {
  /// A gap longer than this in a non-magnetometer stream leaves NaN (seconds).
  double max_gap_s = 2.0;
  /// Path of a format file (docs/spec.md §1 "--format layout.json"); empty = §1 layout.
  std::string format;
  /// Throw InputError at the first row-level problem instead of skipping the row.
  bool strict = false;
  /// Largest plausible |component| of the magnetometer, and f_ref (nT, docs/spec.md §1.7).
  double max_field_nT = 1e6;
  /// Share of a file's data rows (percent) that may be skipped before the read is refused.
  double max_skipped_pct = 1.0;
  /// The channels to keep. The others are checked as in a whole read but not stored, so they
  /// take no memory and stay empty in the log, and a read skips the same rows whatever it
  /// keeps (a bad value `process` ignored would otherwise stay in its survey and not in `run`'s).
  /// time is always kept; a channel the files lack stays absent, as without this set. Set by the
  /// steps from what they use, not by the user.
  ChannelSet channels = allChannels();
  /// When not empty, only samples whose time lies in one of these windows are kept (the other
  /// streams' rows are kept within max_gap_s of a window, so the interpolation onto the kept
  /// samples is the same as in a whole read). Set by the steps (a calibration needs only its
  /// FoM's rows), not by the user.
  std::vector<TimeInterval> time_windows;
};

/// A file's name (for messages) and its whole contents.
struct TextInput {
  std::string name;
  std::string_view text;
};

/// Reads one or many CSV files into one log. Files with the same set of columns are one stream
/// (concatenated in time order); the stream holding mag_x/mag_y/mag_z gives the sample times and
/// every other stream is interpolated onto them (linear; angles through unit vectors).
/// Throws InputError (file, line, column) for malformed files, Error for impossible requests;
/// per-row problems go to DiveLog::report. Reports progress and honours cancellation.
DiveLog readDiveLog(const std::vector<std::string>& paths, const ReadOptions& options = {},
                    const Progress* progress = nullptr);

/// readDiveLog on text already in memory (tests, fuzzing, network sources). `format`, when
/// given, is the format file's name and JSON text and takes precedence over options.format.
DiveLog readDiveLogFromBuffers(const std::vector<TextInput>& files, const ReadOptions& options = {},
                               const Progress* progress = nullptr,
                               const TextInput* format = nullptr);

/// What `auvmag info` prints (docs/spec.md §2).
struct LogSummary {
  std::size_t samples = 0;
  double rate_Hz = 0;  ///< median sample rate
  double start_s = 0, end_s = 0;
  std::vector<std::string> columns;
  /// Gaps in the sample times longer than max_gap_s (start, end Unix seconds).
  std::vector<std::pair<double, double>> gaps;
  bool has_bbox = false;
  double lat_min_deg = 0, lat_max_deg = 0, lon_min_deg = 0, lon_max_deg = 0;
  double depth_min_m = 0, depth_max_m = 0;
};

LogSummary summarize(const DiveLog& log, double max_gap_s = 2.0);

}  // namespace auvmag::io
