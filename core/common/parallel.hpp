#pragma once
// Splits an index range over the machine's cores (two on a survey laptop): for loops whose
// iterations are independent, so that the result is the same bit for bit as one thread's.

#include <cstddef>
#include <functional>

namespace auvmag {

/// Calls work(begin, end) on the pieces [0, piece), [piece, 2·piece), … of [0, n) (the last
/// shorter), spread over the cores: each thread, the caller's among them, takes the next piece
/// nobody has taken, so uneven pieces still keep every core busy. Returns when all are done.
/// With one core or one piece it is a loop on the caller's thread. After an exception no new
/// piece starts, and the exception of the lowest piece that threw is rethrown here (the one a
/// sequential loop would have met first).
void parallelPieces(std::size_t n, std::size_t piece,
                    const std::function<void(std::size_t begin, std::size_t end)>& work);

}  // namespace auvmag
