#pragma once
// Every product auvmag writes goes through here: the content is written to a temporary file in
// the destination's folder and renamed over the destination only once complete, so an error,
// a cancel or a crash never leaves half a file behind.

#include <functional>
#include <ostream>
#include <string>

namespace auvmag {

/// Calls write(stream) on a temporary file beside `path`, then renames it to `path`.
/// Throws Error naming the path when the folder is not writable or the write fails; on any
/// exception (including Cancelled) the temporary file is removed and `path` is untouched.
void writeFileAtomically(const std::string& path, const std::function<void(std::ostream&)>& write);

}  // namespace auvmag
