#pragma once

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "tracepick/diagrams/pick_trial_record.h"

namespace tracepick::diagrams {

// ---------------------------------------------------------------------------------------------
// trials.jsonl: one compact JSON object per line, keys in this order:
//   trial, seed, policy, part, part_id, picked_part_id, gripper, success, cause, message,
//   cycle_time_s, attempts, quality, pen_point, predicted_point, true_point, pen_pixel,
//   predicted_pixel, phases, image
// Points are [x, y, z] (m, frame R) or null; pixels [u, v] or null. `seed` is an unsigned
// 64-bit integer (exact: no double rounding above 2^53). `phases` is an array of
// [name, seconds] pairs, in cycle order: an array rather than an object so that the order is
// kept by every JSON reader and a phase that repeats (a re-approach) is not merged.
// Doubles are written in the shortest form that reads back to the same bits.
// ---------------------------------------------------------------------------------------------

/// One record as a compact JSON object, without a trailing newline. Throws
/// std::invalid_argument naming the trial and key for a value that is not finite (JSON has no
/// NaN; writing it as null would hide the bug that made it).
std::string TrialRecordToJsonLine(const PickTrialRecord& record);

/// The inverse of TrialRecordToJsonLine. Throws std::runtime_error naming the key for a line
/// that is not a JSON object, a missing key or a value of the wrong type or out of range.
/// Unknown keys are ignored (later versions may add some).
PickTrialRecord TrialRecordFromJson(const std::string& line);

/// Reads a trials.jsonl without changing it: every complete record, in file order. A last line
/// without a trailing newline or that does not parse (a run that crashed or is still writing)
/// is skipped; blank lines are skipped; any other bad line throws std::runtime_error naming the
/// file and the 1-based line number. A missing file throws too.
std::vector<PickTrialRecord> ReadTrialsJsonl(const std::filesystem::path& file);

/// DIR/trials.jsonl of one `tracepick simulate` run, open for resuming and appending.
/// Constructing it creates DIR if needed, reads the records already there (a truncated last
/// line, from a crash mid-write, is dropped and the file cut back to the last complete line),
/// and checks that they belong to the same run: every record's policy must equal `policy` and
/// its seed DeriveSeed(base_seed, trial); otherwise it throws std::runtime_error
/// ("DIR holds a run with policy X ...; use another --out"). A corrupt line that is not the
/// last, or the same trial twice, throws naming the file and line number.
/// Append() is thread-safe and flushes to the disk (fflush + fsync) before it returns, so a
/// crash loses at most the record being written.
class TrialLog {
 public:
  TrialLog(const std::filesystem::path& dir, const std::string& policy, std::uint64_t base_seed);
  ~TrialLog();
  TrialLog(const TrialLog&) = delete;
  TrialLog& operator=(const TrialLog&) = delete;

  /// DIR/trials.jsonl.
  const std::filesystem::path& path() const { return path_; }
  /// The records the file held when it was opened (a resumed run's), in file order. Appended
  /// records are not kept, so a long run's memory stays flat: read the file back
  /// (ReadTrialsJsonl) for all of them.
  const std::vector<PickTrialRecord>& resumed_records() const { return resumed_; }
  /// Whether trial `trial` already has a record (a resumed run skips it).
  bool Contains(std::int64_t trial) const;
  /// How many trials the file holds now.
  std::int64_t size() const;
  /// Whether a last line was dropped when the file was opened (a crash mid-write).
  bool dropped_truncated_line() const { return dropped_truncated_line_; }

  /// Writes `record` as one line. Throws std::invalid_argument for a record of another policy
  /// or seed, a negative trial index or a trial already written, std::runtime_error when the
  /// write fails.
  void Append(const PickTrialRecord& record);

 private:
  void CheckBelongs(const PickTrialRecord& record, const std::string& where) const;
  void MarkDone(std::int64_t trial);  // trial >= 0 (CheckBelongs)

  std::filesystem::path dir_;
  std::filesystem::path path_;
  std::string policy_;
  std::uint64_t base_seed_;
  std::vector<PickTrialRecord> resumed_;
  std::vector<bool> done_;  // by trial index: one bit per trial, not a record
  std::int64_t size_{0};
  bool dropped_truncated_line_{false};
  std::FILE* file_{nullptr};
  mutable std::mutex mutex_;
};

// ---------------------------------------------------------------------------------------------
// summary.json
// ---------------------------------------------------------------------------------------------

/// Successes out of trials for one part type or gripper.
struct RateStats {
  std::int64_t trials{0};
  std::int64_t successes{0};
  double success_rate{0.0};
};

/// The manufacturing metrics of one run (thesis ch. 5; Dex-Net's MPPH): what summary.json holds.
/// What defines a run's cycle, so a summary can be read without its config: whether the next
/// touch overlapped the transfer (touch-ahead: a cycle ends when its part is out of the bin) and
/// the camera heights.
struct PickScenario {
  bool touch_ahead{false};
  double view_height_m{0.0};
  double close_view_height_m{0.0};  ///< 0: no close look
  std::string config;               ///< the --config file, "" for the built-in default
};

struct PickSummary {
  std::string policy;
  std::uint64_t seed{0};  ///< the run's base seed (--seed)
  std::string version;    ///< tracepick version that ran it
  std::int64_t trials{0};
  std::int64_t successes{0};
  double success_rate{0.0};
  double success_rate_ci95_lo{0.0};  ///< Wilson score interval, 95 %
  double success_rate_ci95_hi{1.0};
  double total_cycle_time_s{0.0};    ///< simulated time of all trials
  double mpph{0.0};                  ///< mean picks per hour: 3600 x successes / total_cycle_time_s
  double mean_cycle_time_s{0.0};
  double cycle_time_p50_s{0.0};      ///< nearest-rank percentiles of all trials' cycle times
  double cycle_time_p90_s{0.0};
  /// Mean successful picks between failures: successes / failures. With no failure it is
  /// `successes` and mtbf_censored is true (the true MTBF is at least that).
  double mtbf_picks{0.0};
  bool mtbf_censored{false};
  /// Mean cycle time of the failed trials: the time a failure costs. Empty with no failure.
  std::optional<double> mttr_s;
  std::map<std::string, RateStats> per_part;     ///< part type -> stats ("" shows as "(none)")
  std::map<std::string, std::int64_t> failures;  ///< cause -> count, successes excluded
  std::map<std::string, std::int64_t> grippers;  ///< gripper -> trials that used it ("none" too)
  std::map<std::string, RateStats> per_gripper;  ///< gripper -> stats
  std::optional<PickScenario> scenario;          ///< set by `tracepick simulate`
};

/// Successes out of trials as a Wilson score interval at normal quantile z (95 %: 1.96).
/// 0 trials gives [0, 1]. Throws std::invalid_argument unless 0 <= successes <= trials.
void WilsonScoreInterval(std::int64_t successes, std::int64_t trials, double z, double* lo, double* hi);

/// The metrics of `records`. Throws std::invalid_argument for no records, a cycle time that is
/// negative or not finite (naming the trial), records of another policy, or successes with a
/// total cycle time of 0 (an infinite MPPH).
PickSummary Summarize(const std::vector<PickTrialRecord>& records, const std::string& policy,
                      std::uint64_t seed, const std::string& version);

/// summary.json: pretty-printed (2-space indent), keys in a fixed order. The CI is written as
/// `success_rate_ci95: [lo, hi]`, mttr_s as null when there was no failure, per_part / per_gripper
/// as objects name -> {trials, successes, success_rate}, and `scenario` (when set) as
/// {touch_ahead, view_height_m, close_view_height_m, config}.
std::string SummaryToJson(const PickSummary& summary);

/// The inverse of SummaryToJson (the multi-policy report reads other runs' summaries). Throws
/// std::runtime_error naming the key for a missing key or a value of the wrong type (`scenario`
/// may be missing: summaries written before it).
PickSummary SummaryFromJson(const std::string& json);

}  // namespace tracepick::diagrams
