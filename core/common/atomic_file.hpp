#pragma once
// Every product auvmag writes goes through here: the content is written to a temporary file in
// the destination's folder and renamed over the destination only once complete, so an error,
// a cancel or a crash never leaves half a file behind. On Linux the temporary file has no name
// (O_TMPFILE) until it is complete, so even kill -9 leaves nothing; where it must have one
// (other systems, GDAL's drivers), the next write of the same file removes what a killed
// writer left. The data is synced to the disk before the file gets its name and the folder after,
// so a power cut leaves the old file or the new one, never an empty or a torn one.

#include <functional>
#include <ostream>
#include <string>

namespace auvmag {

/// Calls write(stream) on a temporary file beside `path`, then renames it to `path`.
/// Throws Error naming the path when the folder is not writable or the write fails; on any
/// exception (including Cancelled) the temporary file is removed and `path` is untouched.
void writeFileAtomically(const std::string& path, const std::function<void(std::ostream&)>& write);

/// Removes the temporary files "<dir>/.<name>.tmp-<pid>…" beside `path` whose process no longer
/// runs (killed, or the machine lost power, before it could clean up). Those of a running
/// process stay: it may be writing the same file right now.
void removeStaleTemporaries(const std::string& path);

}  // namespace auvmag
