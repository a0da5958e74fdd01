// A minimal parallel for: chunks of [0, count) handed to `threads` workers in order of request.
#pragma once
#include <algorithm>
#include <atomic>
#include <functional>
#include <thread>
#include <vector>

namespace rastray {

// Number of worker threads for a request of `threads` (0 = all cores).
inline int resolve_threads(int threads) {
  if (threads > 0) return threads;
  return std::max(1u, std::thread::hardware_concurrency());
}

// Calls body(begin, end, worker) over chunks of `chunk` items; worker is in [0, workers).
// Results must not depend on which worker ran a chunk (the renderers write disjoint pixels).
inline void parallel_for(size_t count, size_t chunk, int threads,
                         const std::function<void(size_t, size_t, int)>& body) {
  int workers = std::min<int>(resolve_threads(threads), int((count + chunk - 1) / std::max<size_t>(chunk, 1)));
  if (workers <= 1) {
    for (size_t b = 0; b < count; b += chunk) body(b, std::min(count, b + chunk), 0);
    return;
  }
  std::atomic<size_t> next{0};
  auto run = [&](int worker) {
    for (size_t b; (b = next.fetch_add(chunk)) < count;) body(b, std::min(count, b + chunk), worker);
  };
  std::vector<std::thread> pool;
  for (int w = 1; w < workers; ++w) pool.emplace_back(run, w);
  run(0);
  for (auto& t : pool) t.join();
}

}  // namespace rastray
