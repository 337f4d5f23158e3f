#pragma once

#include <cstdint>
#include <exception>
#include <functional>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "tracepick/common/random_generator.h"
#include "tracepick/systems/analysis/simulator.h"

namespace tracepick::systems {

/// Identity of one Monte-Carlo trial: everything a trial may depend on.
struct TrialInfo {
  std::int64_t index;
  std::uint64_t seed;  ///< DeriveSeed(base_seed, index)
};

/// What one trial produced. `record` is set when the trial returned; otherwise `error` holds
/// the message of what it threw.
template <typename Record>
struct TrialResult {
  std::int64_t index{0};
  std::uint64_t seed{0};
  std::optional<Record> record;
  std::string error;

  bool ok() const { return record.has_value(); }
};

struct MonteCarloOptions {
  std::int64_t num_trials{0};
  std::uint64_t base_seed{0};
  /// Worker threads; 0 means one per hardware thread. Results do not depend on it.
  int num_threads{0};
};

namespace internal {
/// Calls work(i) for i in [0, n) on `num_threads` threads (0 = hardware) that take indices from
/// a shared counter; returns when all are done. No polling: workers end when the counter runs out.
void ParallelFor(std::int64_t n, int num_threads, const std::function<void(std::int64_t)>& work);
int ResolveThreadCount(int num_threads, std::int64_t n);
void ValidateOptions(const MonteCarloOptions& options);
}  // namespace internal

/// Runs one trial alone, exactly as RunMonteCarlo would run it (replay by index).
template <typename Record, typename TrialFunction>
TrialResult<Record> RunTrial(std::uint64_t base_seed, std::int64_t index, const TrialFunction& trial) {
  TrialResult<Record> result;
  result.index = index;
  result.seed = DeriveSeed(base_seed, static_cast<std::uint64_t>(index));
  try {
    result.record.emplace(trial(TrialInfo{index, result.seed}));
  } catch (const std::exception& e) {
    result.error = e.what();
  } catch (...) {
    result.error = "unknown exception (not derived from std::exception)";
  }
  return result;
}

/// Runs options.num_trials trials of `trial` (Record(const TrialInfo&)) on a thread pool and
/// hands each result to `on_result` as it finishes (in completion order, one call at a time),
/// keeping none: memory stays flat however many trials run (for long runs that write each
/// result out). Trial i sees only (base_seed, i), so results are identical for any thread
/// count and any trial can be replayed alone with RunTrial. A trial that throws becomes a failed
/// TrialResult; the run goes on. An exception from `on_result` stops further calls and is
/// rethrown once the running trials end.
template <typename Record, typename TrialFunction>
void StreamMonteCarlo(const MonteCarloOptions& options, const TrialFunction& trial,
                      const std::function<void(const TrialResult<Record>&)>& on_result) {
  internal::ValidateOptions(options);
  if (!on_result) throw std::invalid_argument("StreamMonteCarlo: on_result is empty (nothing would see the results)");
  std::mutex report_mutex;
  std::exception_ptr callback_error;
  internal::ParallelFor(options.num_trials, options.num_threads, [&](std::int64_t i) {
    const TrialResult<Record> result = RunTrial<Record>(options.base_seed, i, trial);
    std::lock_guard<std::mutex> lock(report_mutex);
    if (callback_error) return;
    try {
      on_result(result);
    } catch (...) {
      callback_error = std::current_exception();
    }
  });
  if (callback_error) std::rethrow_exception(callback_error);
}

/// StreamMonteCarlo that also returns all results, in index order. `on_result`, if given,
/// receives each result as it finishes (for progress bars and crash-safe output).
template <typename Record, typename TrialFunction>
std::vector<TrialResult<Record>> RunMonteCarlo(
    const MonteCarloOptions& options, const TrialFunction& trial,
    const std::function<void(const TrialResult<Record>&)>& on_result = nullptr) {
  internal::ValidateOptions(options);
  std::vector<TrialResult<Record>> results(static_cast<size_t>(options.num_trials));
  StreamMonteCarlo<Record>(options, trial, [&](const TrialResult<Record>& result) {
    TrialResult<Record>& kept = results[static_cast<size_t>(result.index)];
    kept = result;
    if (on_result) on_result(kept);
  });
  return results;
}

/// A trial that simulates `system` (shared by all trials; systems are const) in a new context
/// randomized from the trial's seed, up to `final_time`, and returns record(context, status).
template <typename Record>
std::function<Record(const TrialInfo&)> MakeSimulationTrial(
    const System& system, double final_time,
    std::function<Record(const Context&, const SimulatorStatus&)> record) {
  return [&system, final_time, record = std::move(record)](const TrialInfo& info) {
    std::unique_ptr<Context> context = system.CreateDefaultContext();
    RandomGenerator generator(info.seed);
    system.SetRandomContext(context.get(), &generator);
    Simulator simulator(system, std::move(context));
    const SimulatorStatus status = simulator.AdvanceTo(final_time);
    return record(simulator.get_context(), status);
  };
}

}  // namespace tracepick::systems
