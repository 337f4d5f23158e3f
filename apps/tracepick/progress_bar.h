#pragma once

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <ostream>
#include <string>

namespace tracepick::apps {

/// The text of one progress line, a pure function of its inputs:
///   "[##############----------------]   93/200  46.5%  1240.3 trials/s  ETA 0:00:01"
/// Rate and ETA read "--" until something is done; when done == total the ETA becomes the
/// elapsed time ("in 0:00:02"). total <= 0 counts as complete.
std::string FormatProgress(std::int64_t done, std::int64_t total, double elapsed_s, int bar_width = 30,
                           const std::string& unit = "trials");

/// "H:MM:SS" of a non-negative number of seconds (rounded down), "--:--" if negative or not finite.
std::string FormatDuration(double seconds);

/// Progress of a long batch (Monte-Carlo trials, pick evaluations) on a stream, usually stderr.
/// On a terminal it redraws one line in place (at most every `redraw_interval_s`, and always at
/// the end); otherwise — a log file, CI — it prints a full line each time another 10 % is done,
/// so logs stay short. Not thread-safe: call it from one thread at a time (RunMonteCarlo calls
/// its on_result callback one at a time).
class ProgressBar {
 public:
  struct Options {
    std::string label;         ///< printed before the bar, e.g. "monte-carlo"
    std::string unit{"trials"};
    bool interactive{false};   ///< redraw in place (use IsTerminal(stderr))
    int bar_width{30};
    double redraw_interval_s{0.1};
  };

  ProgressBar(std::ostream& out, std::int64_t total, Options options);

  /// Whether `stream` is a terminal (isatty).
  static bool IsTerminal(std::FILE* stream);

  /// Reports `done` items, timed from construction.
  void Update(std::int64_t done);
  /// Reports `done` items after `elapsed_s` seconds (for tests and replays).
  void Update(std::int64_t done, double elapsed_s);
  /// Prints the final state (if not printed yet) and ends the line. Idempotent.
  void Finish();
  void Finish(double elapsed_s);

  double elapsed_s() const;
  /// Text shown after the ETA from the next redraw on (e.g. "success 97.0 %").
  void set_status(std::string status) { status_ = std::move(status); }

 private:
  void Print(std::int64_t done, double elapsed_s);

  std::ostream* out_;
  std::int64_t total_;
  Options options_;
  std::chrono::steady_clock::time_point start_;
  std::int64_t done_{0};
  double last_draw_s_{-1.0};
  int last_decile_{-1};
  bool printed_final_{false};
  bool finished_{false};
  std::string status_;
};

}  // namespace tracepick::apps
