#include "common/parallel.hpp"

#include <algorithm>
#include <atomic>
#include <exception>
#include <thread>
#include <vector>

namespace auvmag {
void parallelPieces(std::size_t n, std::size_t piece,
                    const std::function<void(std::size_t begin, std::size_t end)>& work) {
  piece = std::max<std::size_t>(1, piece);
  const std::size_t pieces = (n + piece - 1) / piece;
  const std::size_t threads_wanted =
      std::min<std::size_t>(std::max(1u, std::thread::hardware_concurrency()), pieces);
  std::vector<std::exception_ptr> errors(pieces);
  std::atomic<std::size_t> next{0};
  std::atomic<bool> failed{false};
  const auto take = [&] {
    // A piece once taken always runs: every piece below one that threw has run too.
    while (!failed) {
      const std::size_t k = next++;
      if (k >= pieces) break;
      try {
        work(k * piece, std::min(n, (k + 1) * piece));
      } catch (...) {
        errors[k] = std::current_exception();
        failed = true;
      }
    }
  };
  std::vector<std::thread> helpers;
  for (std::size_t t = 1; t < threads_wanted; ++t) {
    helpers.emplace_back(take);
  }
  take();
  for (std::thread& t : helpers) t.join();
  for (const std::exception_ptr& e : errors)
    if (e) std::rethrow_exception(e);
}

}  // namespace auvmag
