#include "tracepick/apps/tracepick/demo_command.h"

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <stdexcept>
#include <thread>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "tracepick/apps/tracepick/command_util.h"
#include "tracepick/apps/tracepick/graphviz_render.h"
#include "tracepick/apps/tracepick/progress_bar.h"
#include "tracepick/apps/tracepick/statistics.h"
#include "tracepick/apps/tracepick/version.h"
#include "tracepick/examples/servo/servo_diagram.h"
#include "tracepick/examples/servo/servo_trial.h"
#include "tracepick/systems/analysis/monte_carlo.h"
#include "tracepick/systems/analysis/simulator.h"

namespace tracepick::apps {
namespace {

namespace fs = std::filesystem;
using examples::ServoConfig;
using examples::ServoDiagram;
using examples::ServoTrialRecord;
using Json = nlohmann::json;
using TrialResult = systems::TrialResult<ServoTrialRecord>;

Json OptionalJson(const std::optional<double>& value) { return value ? Json(*value) : Json(nullptr); }
Json NumberOrNull(double value) { return std::isfinite(value) ? Json(value) : Json(nullptr); }

Json TrialJson(const TrialResult& result) {
  Json line = {{"trial", result.index}, {"seed", result.seed}};
  if (!result.ok()) {
    line["success"] = false;
    line["error"] = result.error;
    return line;
  }
  const ServoTrialRecord& r = *result.record;
  line["mass"] = r.parameters.mass;
  line["stiffness"] = r.parameters.stiffness;
  line["damping"] = r.parameters.damping;
  line["overshoot_pct"] = r.metrics.overshoot_pct;
  line["rise_time_s"] = OptionalJson(r.metrics.rise_time_s);
  line["settling_time_s"] = OptionalJson(r.metrics.settling_time_s);
  line["steady_state_error"] = r.metrics.steady_state_error;
  line["success"] = r.success;
  return line;
}

std::string Percent(double fraction) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.1f %%", fraction * 100.0);
  return buffer;
}

std::string Fixed(double value, const char* format) {
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), format, value);
  return buffer;
}

/// Writes trial lines in index order as soon as every earlier trial is written: streamed (a
/// crash keeps what finished) yet identical for any thread count.
class OrderedJsonLines {
 public:
  explicit OrderedJsonLines(const fs::path& path) : path_(path), out_(path, std::ios::trunc) {
    if (!out_) throw std::runtime_error("cannot write " + path.string());
  }
  void Add(std::int64_t index, std::string line) {
    pending_.emplace(index, std::move(line));
    while (!pending_.empty() && pending_.begin()->first == next_) {
      out_ << pending_.begin()->second << '\n';
      pending_.erase(pending_.begin());
      ++next_;
    }
    out_.flush();
    if (!out_) throw std::runtime_error("error while writing " + path_.string());
  }

 private:
  fs::path path_;
  std::ofstream out_;
  std::map<std::int64_t, std::string> pending_;
  std::int64_t next_{0};
};

}  // namespace

CLI::App* AddDemoCommand(CLI::App* parent, DemoOptions* options) {
  CLI::App* demo = parent->add_subcommand(
      "demo",
      "Run the servo example: one nominal step response (log.csv, diagram.dot/.svg), then a Monte-Carlo "
      "evaluation over randomized plants (trials.jsonl, summary.json)");
  demo->add_option("--config", options->config, "Servo configuration (YAML; see examples/servo/servo.yaml)")
      ->type_name("FILE.yaml");
  demo->add_option("--trials", options->trials, "Monte-Carlo trials")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  demo->add_option("--seed", options->seed, "Base seed; trial i uses DeriveSeed(seed, i)")
      ->check(CLI::Validator(  // CLI11 2.1 would wrap -1 to 2^64 - 1
          [](std::string& text) -> std::string {
            if (!text.empty() && text.find_first_not_of("0123456789") == std::string::npos) {
              errno = 0;
              std::strtoull(text.c_str(), nullptr, 10);
              if (errno == 0) return "";
            }
            return "must be an integer in [0, 2^64 - 1], got '" + text + "'";
          },
          "", "seed"))
      ->capture_default_str();
  demo->add_option("--threads", options->threads, "Worker threads (0 = one per hardware thread); results do not "
                                                  "depend on it")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  demo->add_option("--out", options->out, "Output directory")->type_name("DIR")->capture_default_str();
  demo->footer(
      "Writes DIR/log.csv, DIR/diagram.dot, DIR/diagram.svg (if Graphviz 'dot' is on PATH), DIR/trials.jsonl "
      "(one JSON object per trial, in trial order) and DIR/summary.json. Progress goes to stderr.");
  return demo;
}

int RunDemo(const DemoOptions& options, std::ostream& out, std::ostream& err, bool err_is_terminal) {
  const ServoConfig config = LoadServoConfig(options.config);
  const fs::path dir = options.out;
  EnsureDirectory(dir);
  std::vector<fs::path> written;

  // 1. The nominal run.
  const ServoDiagram servo = examples::BuildServoDiagram(config);
  systems::Simulator simulator(*servo.diagram);
  simulator.AdvanceTo(config.duration);
  const systems::VectorLog& log = servo.GetLog(simulator.get_context());
  {
    std::ofstream csv(dir / "log.csv", std::ios::trunc);
    if (!csv) throw std::runtime_error("cannot write " + (dir / "log.csv").string());
    log.WriteCsv(csv, examples::ServoLogColumns());
    if (!csv.flush()) throw std::runtime_error("error while writing " + (dir / "log.csv").string());
    written.push_back(dir / "log.csv");
  }
  WriteTextFile(dir / "diagram.dot", servo.diagram->GetGraphvizString());
  written.push_back(dir / "diagram.dot");
  std::string svg_note;
  if (FindExecutable("dot")) {
    RenderGraphviz(dir / "diagram.dot", dir / "diagram.svg", "svg");
    written.push_back(dir / "diagram.svg");
  } else {
    svg_note = "  (diagram.svg skipped: Graphviz 'dot' is not on PATH)\n";
  }

  const examples::StepResponseMetrics nominal =
      examples::ComputeStepResponseMetrics(log, ServoDiagram::kSetpointRow, ServoDiagram::kPositionRow);
  out << "servo step response, nominal plant (m = " << config.plant.mass << " kg, k = " << config.plant.stiffness
      << " N/m, c = " << config.plant.damping << " N*s/m), " << log.num_samples() << " samples:\n";
  examples::PrintStepResponseTable(out, nominal);
  out << "  success              " << (examples::IsServoSuccess(nominal, config) ? "yes" : "no")
      << " (settled, overshoot < " << config.max_overshoot_pct << " %)\n";

  // 2. Monte-Carlo over randomized plants.
  const int threads = options.threads > 0 ? options.threads
                                          : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  out << "\nmonte-carlo: " << options.trials << " trials, mass/stiffness/damping within +-"
      << config.parameter_uncertainty * 100.0 << " %, seed " << options.seed << ", " << threads << " threads\n";
  out.flush();
  OrderedJsonLines lines(dir / "trials.jsonl");
  ProgressBar::Options bar_options;
  bar_options.label = "monte-carlo";
  bar_options.interactive = err_is_terminal;
  ProgressBar bar(err, options.trials, bar_options);
  std::int64_t done = 0;
  const auto results = systems::RunMonteCarlo<ServoTrialRecord>(
      {options.trials, options.seed, threads}, examples::MakeServoTrial(servo, config),
      [&](const TrialResult& result) {
        lines.Add(result.index, TrialJson(result).dump());
        bar.Update(++done);
      });
  bar.Finish();
  written.push_back(dir / "trials.jsonl");

  // 3. Summary.
  std::int64_t successes = 0, errors = 0;
  std::vector<double> settling_times;
  for (const TrialResult& result : results) {
    if (!result.ok()) {
      ++errors;
      continue;
    }
    successes += result.record->success ? 1 : 0;
    if (result.record->metrics.settling_time_s) settling_times.push_back(*result.record->metrics.settling_time_s);
  }
  const Interval ci = WilsonInterval(successes, options.trials);
  const double rate = options.trials > 0 ? static_cast<double>(successes) / static_cast<double>(options.trials)
                                         : std::nan("");
  const double mean_settling = Mean(settling_times);
  const double p95_settling = Percentile(settling_times, 95.0);
  Json summary = {
      {"version", TracepickVersion()},
      {"config", options.config.empty() ? Json(nullptr) : Json(options.config)},
      {"seed", options.seed},
      {"threads", threads},
      {"trials", options.trials},
      {"successes", successes},
      {"errors", errors},
      {"success_rate", NumberOrNull(rate)},
      {"success_rate_ci95", {ci.lo, ci.hi}},
      {"settled_trials", settling_times.size()},
      {"settling_time_mean_s", NumberOrNull(mean_settling)},
      {"settling_time_p95_s", NumberOrNull(p95_settling)},
      {"criteria",
       {{"settling_band", 0.02}, {"max_overshoot_pct", config.max_overshoot_pct}, {"duration_s", config.duration}}},
      {"parameter_uncertainty", config.parameter_uncertainty},
  };
  WriteTextFile(dir / "summary.json", summary.dump(2) + "\n");
  written.push_back(dir / "summary.json");

  out << "  successes            " << successes << " / " << options.trials;
  if (options.trials > 0) {
    out << " (" << Percent(rate) << ", 95 % CI [" << Percent(ci.lo) << ", " << Percent(ci.hi) << "])";
  }
  out << "\n";
  if (errors > 0) out << "  failed trials        " << errors << " (see \"error\" in trials.jsonl)\n";
  if (!settling_times.empty()) {
    out << "  settling time        mean " << Fixed(mean_settling, "%.4f") << " s, p95 " << Fixed(p95_settling, "%.4f")
        << " s (" << settling_times.size() << " settled)\n";
  }
  out << "\nwrote:\n";
  for (const fs::path& path : written) out << "  " << path.string() << "\n";
  out << svg_note;
  return 0;
}

}  // namespace tracepick::apps
