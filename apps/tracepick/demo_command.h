#pragma once

#include <cstdint>
#include <ostream>
#include <string>

namespace CLI {
class App;
}

namespace tracepick::apps {

struct DemoOptions {
  std::string config;  ///< YAML file; empty = built-in defaults
  std::int64_t trials{200};
  std::uint64_t seed{0};
  int threads{0};  ///< 0 = one per hardware thread
  std::string out{"out/demo"};
};

/// Adds `demo`: runs the servo example once (log.csv, diagram.dot, diagram.svg when Graphviz is
/// installed), then a Monte-Carlo evaluation over randomized plants (trials.jsonl, summary.json).
/// Fills `options` when parsed.
CLI::App* AddDemoCommand(CLI::App* parent, DemoOptions* options);

/// Runs the demo: results to `out`, progress to `err` (redrawn in place only if
/// `err_is_terminal`). Returns the exit status (0); throws std::exception on runtime errors.
/// Results (every file but summary.json's "threads") do not depend on options.threads.
int RunDemo(const DemoOptions& options, std::ostream& out, std::ostream& err, bool err_is_terminal);

}  // namespace tracepick::apps
