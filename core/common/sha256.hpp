#pragma once
// SHA-256 digests for the run manifest (run.json) and the client report: they let whoever holds
// the files check that they are the very ones a run read and wrote. libcrypto does the hashing;
// GDAL already brings it into the process.

#include <string>
#include <string_view>

namespace auvmag {

/// The SHA-256 of `bytes` as 64 lower-case hex digits.
std::string sha256Hex(std::string_view bytes);

/// The SHA-256 of the file's content as 64 lower-case hex digits. Throws Error naming the path
/// when it cannot be read.
std::string sha256FileHex(const std::string& path);

}  // namespace auvmag
