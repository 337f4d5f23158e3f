#pragma once

#include <cstdint>
#include <ostream>
#include <string>

namespace CLI {
class App;
}

namespace tracepick::apps {

struct SimulateOptions {
  std::string config;    ///< YAML/JSON over the embedded default ("" = the default)
  std::string parts;     ///< part catalogue YAML ("" = the five thesis parts)
  std::string policy;    ///< fcn, pen, analytic or a comma list ("" = the config's)
  std::int64_t trials{20};
  std::uint64_t seed{1};
  int threads{0};        ///< 0 = one per hardware thread
  std::string out{"out/simulate"};
  std::int64_t trial{-1};  ///< >= 0: replay this trial alone, print its record
  int images{12};          ///< annotated depth images of the first trials in the report
  std::string trace;       ///< with --trial: a CSV trace of every control step
};

/// Adds `simulate`: the Monte-Carlo evaluation of the pick diagram (diagrams/pick_simulation.h)
/// writing DIR/trials.jsonl (streamed, resumable), DIR/summary.json and DIR/report.html. Several
/// policies (`--policy fcn,pen,analytic`) run one after another into DIR/<policy>/ with a
/// side-by-side DIR/report.html.
CLI::App* AddSimulateCommand(CLI::App* parent, SimulateOptions* options);
/// Runs it: progress on `err` (redrawn in place when `interactive`), the summary on `out`.
/// Returns the exit status; throws std::exception for bad options, config or catalogue (before
/// any trial runs).
int RunSimulate(const SimulateOptions& options, const std::string& command_line, std::ostream& out,
                std::ostream& err, bool interactive);

}  // namespace tracepick::apps
