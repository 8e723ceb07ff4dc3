// Private helper: a static-chunked parallel loop on std::thread. Each index is handled by
// exactly one call, so results written per index are identical to a serial run.
#pragma once

#include <algorithm>
#include <exception>
#include <thread>
#include <vector>

namespace matgrasp::detail {

inline int resolve_threads(int requested) {
  if (requested > 0) return requested;
  const unsigned hw = std::thread::hardware_concurrency();
  return hw == 0 ? 1 : static_cast<int>(hw);
}

// body(begin, end) over [0, n) split into contiguous chunks; the first exception is rethrown.
// min_chunk: fewest indices worth a thread (cheap bodies want many; the grasp test, at
// milliseconds per index, wants 1).
template <class Body>
void parallel_chunks(std::size_t n, int threads, Body&& body, std::size_t min_chunk = 256) {
  const std::size_t workers = std::min<std::size_t>(std::max(1, resolve_threads(threads)),
                                                    std::max<std::size_t>(1, n / std::max<std::size_t>(1, min_chunk)));
  if (workers <= 1) {
    body(std::size_t{0}, n);
    return;
  }
  std::vector<std::thread> pool;
  std::vector<std::exception_ptr> errors(workers);
  const std::size_t chunk = (n + workers - 1) / workers;
  for (std::size_t w = 0; w < workers; ++w) {
    const std::size_t b = w * chunk, e = std::min(n, b + chunk);
    pool.emplace_back([&, w, b, e] {
      try {
        body(b, e);
      } catch (...) {
        errors[w] = std::current_exception();
      }
    });
  }
  for (auto& t : pool) t.join();
  for (auto& err : errors)
    if (err) std::rethrow_exception(err);
}

}  // namespace matgrasp::detail
