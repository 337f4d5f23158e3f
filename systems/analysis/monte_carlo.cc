#include "tracepick/systems/analysis/monte_carlo.h"

#include <algorithm>
#include <atomic>
#include <stdexcept>
#include <thread>

namespace tracepick::systems::internal {

int ResolveThreadCount(int num_threads, std::int64_t n) {
  int threads = num_threads > 0 ? num_threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  return static_cast<int>(std::max<std::int64_t>(1, std::min<std::int64_t>(threads, n)));
}

void ValidateOptions(const MonteCarloOptions& options) {
  if (options.num_trials < 0) {
    throw std::logic_error("RunMonteCarlo: num_trials must be >= 0, got " + std::to_string(options.num_trials));
  }
  if (options.num_threads < 0) {
    throw std::logic_error("RunMonteCarlo: num_threads must be >= 0 (0 = one per hardware thread), got " +
                           std::to_string(options.num_threads));
  }
}

void ParallelFor(std::int64_t n, int num_threads, const std::function<void(std::int64_t)>& work) {
  if (n <= 0) return;
  std::atomic<std::int64_t> next{0};
  const auto worker = [&] {
    for (std::int64_t i = next.fetch_add(1); i < n; i = next.fetch_add(1)) work(i);
  };
  const int threads = ResolveThreadCount(num_threads, n);
  if (threads == 1) {
    worker();
    return;
  }
  std::vector<std::thread> pool;
  pool.reserve(threads - 1);
  for (int t = 0; t < threads - 1; ++t) pool.emplace_back(worker);
  worker();
  for (auto& thread : pool) thread.join();
}

}  // namespace tracepick::systems::internal
