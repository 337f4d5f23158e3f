#include "tracepick/apps/tracepick/simulate_command.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "tracepick/apps/tracepick/command_util.h"
#include "tracepick/apps/tracepick/graphviz_render.h"
#include "tracepick/apps/tracepick/policy_comparison.h"
#include "tracepick/apps/tracepick/progress_bar.h"
#include "tracepick/apps/tracepick/simulate_report.h"
#include "tracepick/apps/tracepick/version.h"
#include "tracepick/diagrams/pick_metrics.h"
#include "tracepick/diagrams/pick_simulation.h"
#include "tracepick/plants/parts/part_catalogue.h"

namespace tracepick::apps {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> SplitPolicies(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    if (!item.empty()) out.push_back(item);
  }
  return out;
}

std::string Percent(double rate) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(1) << 100.0 * rate << " %";
  return s.str();
}

// The diagram drawing as SVG text (empty when Graphviz is not installed).
std::string DiagramSvg(const diagrams::PickSimulation& simulation, const fs::path& dir) {
  const fs::path dot = dir / "diagram.dot";
  WriteTextFile(dot, simulation.DiagramDot());
  if (!FindExecutable("dot")) return "";
  const fs::path svg = dir / "diagram.svg";
  RenderGraphviz(dot, svg, "svg");
  std::ifstream in(svg);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// The annotated capture of a trial (pen point, prediction, outcome) for the report.
void WriteTrialImage(const fs::path& path, const diagrams::PickTrialRecord& record,
                     const diagrams::PickTrialArtifacts& artifacts) {
  DepthAnnotation annotation;
  annotation.pen_pixel = record.pen_pixel;
  annotation.predicted_pixel = record.predicted_pixel;
  if (artifacts.plan && artifacts.plan->tool == pick::GraspTool::kJaw) {
    annotation.jaw_angle = artifacts.plan->theta;
    annotation.jaw_width_px = std::max(1.0, artifacts.plan->jaw_opening_m * artifacts.capture->intrinsics.fx() /
                                                 std::max(0.05, (artifacts.capture->X_RC.inverse() * artifacts.plan->p_RS).z()));
  }
  annotation.success = record.success;
  annotation.label = "trial " + std::to_string(record.trial) + " " + record.part + " " + record.gripper + " " + record.cause;
  WriteAnnotatedDepthPng(path, artifacts.capture->depth, annotation);
}

struct PolicyRun {
  std::string policy;
  fs::path dir;
  diagrams::PickSummary summary;
  std::vector<diagrams::PickTrialRecord> records;
  std::string diagram_svg;
};

PolicyRun RunPolicy(const diagrams::PickSimulationConfig& config, const parts::PartCatalogue& catalogue,
                    const SimulateOptions& options, const fs::path& dir, std::ostream& out, std::ostream& err,
                    bool interactive) {
  PolicyRun run;
  run.policy = diagrams::to_string(config.policy);
  run.dir = dir;
  const diagrams::PickSimulation simulation(config, catalogue, options.seed);
  EnsureDirectory(dir);
  diagrams::TrialLog log(dir, run.policy, options.seed);
  if (log.dropped_truncated_line()) err << "simulate: dropped a truncated last line of " << log.path() << "\n";
  const std::int64_t resumed = log.size();
  if (resumed > 0) err << "simulate: resuming " << dir << " (" << resumed << " trials already done)\n";

  ProgressBar bar(err, options.trials, {"simulate " + run.policy, "trials", interactive});
  std::int64_t done = 0, successes = 0;
  systems::MonteCarloOptions mc;
  mc.num_trials = options.trials;
  mc.base_seed = options.seed;
  mc.num_threads = options.threads;
  std::map<std::int64_t, const diagrams::PickTrialRecord*> resumed_records;
  for (const auto& r : log.resumed_records()) resumed_records[r.trial] = &r;
  const auto trial = [&](const systems::TrialInfo& info) -> diagrams::PickTrialRecord {
    if (const auto it = resumed_records.find(info.index); it != resumed_records.end()) return *it->second;
    diagrams::PickTrialArtifacts artifacts;
    diagrams::PickTrialRecord record = simulation.RunTrial(info, &artifacts);
    if (info.index < options.images && artifacts.capture && artifacts.capture->depth.width() > 1) {
      char name[64];
      std::snprintf(name, sizeof(name), "images/trial_%06lld.png", static_cast<long long>(info.index));
      WriteTrialImage(dir / name, record, artifacts);
      record.image = name;
    }
    return record;
  };
  const auto on_result = [&](const systems::TrialResult<diagrams::PickTrialRecord>& result) {
    diagrams::PickTrialRecord record;
    if (result.ok()) {
      record = *result.record;
    } else {  // the trial threw outside the simulation: still one line, never lost
      record.trial = result.index;
      record.seed = result.seed;
      record.policy = run.policy;
      record.cause = "simulation_error";
      record.message = result.error;
    }
    if (!log.Contains(record.trial)) log.Append(record);
    done += 1;
    successes += record.success ? 1 : 0;
    bar.set_status("success " + Percent(static_cast<double>(successes) / static_cast<double>(done)));
    bar.Update(done);
  };
  // Nothing is kept per trial while they run (the log has them on disk): memory stays flat.
  systems::StreamMonteCarlo<diagrams::PickTrialRecord>(mc, trial, on_result);
  bar.Finish();
  // The summary and the report read the whole run back.
  for (auto& r : diagrams::ReadTrialsJsonl(log.path())) {
    if (r.trial < options.trials) run.records.push_back(std::move(r));
  }
  std::sort(run.records.begin(), run.records.end(),
            [](const auto& a, const auto& b) { return a.trial < b.trial; });
  run.summary = diagrams::Summarize(run.records, run.policy, options.seed, TracepickVersion());
  run.summary.scenario = diagrams::PickScenario{config.sequencer.touch_ahead, config.sequencer.view_height,
                                                config.sequencer.close_view_height, options.config};
  WriteTextFile(dir / "summary.json", diagrams::SummaryToJson(run.summary) + "\n");
  run.diagram_svg = DiagramSvg(simulation, dir);
  out << run.policy << ": " << run.summary.successes << "/" << run.summary.trials << " picks ("
      << Percent(run.summary.success_rate) << ", 95 % CI " << Percent(run.summary.success_rate_ci95_lo) << " - "
      << Percent(run.summary.success_rate_ci95_hi) << "), MPPH " << std::fixed << std::setprecision(0)
      << run.summary.mpph << ", mean cycle " << std::setprecision(2) << run.summary.mean_cycle_time_s << " s\n";
  for (const auto& [cause, count] : run.summary.failures) out << "  " << cause << ": " << count << "\n";
  return run;
}

ReportInput MakeReport(const std::vector<PolicyRun>& runs, const std::string& command_line,
                       std::vector<PolicyComparison> comparisons = {}) {
  ReportInput input;
  input.comparisons = std::move(comparisons);
  input.title = "tracepick simulate";
  input.command_line = command_line;
  for (const PolicyRun& run : runs) {
    input.runs.push_back(ReportRun{run.summary, run.records});
    for (const auto& record : run.records) {
      if (!record.image.empty()) {
        ReportImage image = ReportImageOf(record, run.dir);
        input.images.push_back(image);
      }
    }
  }
  input.diagram_svg = runs.front().diagram_svg;
  return input;
}

}  // namespace

CLI::App* AddSimulateCommand(CLI::App* parent, SimulateOptions* options) {
  CLI::App* app = parent->add_subcommand(
      "simulate",
      "Monte-Carlo evaluation of the pick diagram in the Bullet cell: trials.jsonl, summary.json, report.html");
  app->add_option("--config", options->config, "Simulation config YAML/JSON (default: the thesis scenario)")
      ->type_name("FILE");
  app->add_option("--parts", options->parts, "Part catalogue YAML (default: the five thesis parts)")
      ->type_name("CATALOGUE");
  app->add_option("--policy", options->policy,
                  "Proposer: fcn, pen or analytic; a comma list runs each into DIR/<policy>/ (default: the config's)");
  app->add_option("--trials", options->trials, "Number of trials")->check(CLI::Range(1, 100000000));
  app->add_option("--seed", options->seed, "Base seed: trial i uses DeriveSeed(seed, i)");
  app->add_option("--threads", options->threads, "Worker threads (0 = one per core); results do not depend on it")
      ->check(CLI::NonNegativeNumber);
  app->add_option("--out", options->out, "Output folder (a rerun with the same folder resumes)")->type_name("DIR");
  app->add_option("--trial", options->trial, "Replay one trial alone and print its record (no files written)")
      ->check(CLI::NonNegativeNumber);
  app->add_option("--trace", options->trace, "With --trial: write a CSV of every control step (phase, TCPs, gripper)")
      ->type_name("FILE.csv");
  app->add_option("--images", options->images, "Annotated depth images of the first trials in the report")
      ->check(CLI::Range(0, 10000));
  return app;
}

int RunSimulate(const SimulateOptions& options, const std::string& command_line, std::ostream& out,
                std::ostream& err, bool interactive) {
  diagrams::PickSimulationConfig base =
      options.config.empty() ? diagrams::PickSimulationConfig{} : diagrams::LoadPickSimulationConfig(options.config);
  const parts::PartCatalogue catalogue =
      options.parts.empty() ? parts::PartCatalogue::LoadDefault() : parts::PartCatalogue::LoadFile(options.parts);
  std::vector<std::string> policies = SplitPolicies(options.policy);
  if (policies.empty()) policies.push_back(diagrams::to_string(base.policy));
  std::vector<diagrams::PickSimulationConfig> configs;
  for (const std::string& policy : policies) {
    diagrams::PickSimulationConfig c = base;
    c.policy = diagrams::ParseProposerPolicy(policy);
    c.Validate();
    configs.push_back(c);
  }

  if (options.trial >= 0) {
    const diagrams::PickSimulation simulation(configs.front(), catalogue, options.seed);
    diagrams::PickTrialArtifacts artifacts;
    if (!options.trace.empty()) artifacts.trace.emplace();
    const auto result = systems::RunTrial<diagrams::PickTrialRecord>(
        options.seed, options.trial, [&](const systems::TrialInfo& info) { return simulation.RunTrial(info, &artifacts); });
    if (!options.trace.empty()) {
      std::string csv = diagrams::PickTrialArtifacts::TraceHeader() + "\n";
      for (const std::string& line : *artifacts.trace) csv += line + "\n";
      WriteTextFile(options.trace, csv);
    }
    out << (result.ok() ? diagrams::TrialRecordToJsonLine(*result.record) : "{\"error\": \"" + result.error + "\"}")
        << "\n";
    return result.ok() ? 0 : 1;
  }

  const fs::path root(options.out);
  std::vector<PolicyRun> runs;
  for (const auto& config : configs) {
    const fs::path dir = configs.size() == 1 ? root : root / diagrams::to_string(config.policy);
    runs.push_back(RunPolicy(config, catalogue, options, dir, out, err, interactive));
    if (configs.size() > 1) WritePickReport(dir / "report.html", MakeReport({runs.back()}, command_line));
  }
  // Several policies ran the same trials: compare each pair trial by trial.
  std::vector<PolicyComparison> comparisons;
  for (size_t i = 0; i < runs.size(); ++i) {
    for (size_t j = i + 1; j < runs.size(); ++j) {
      comparisons.push_back(ComparePolicies(runs[i].policy, runs[i].records, runs[j].policy, runs[j].records));
      out << ComparisonLine(comparisons.back()) << "\n";
    }
  }
  if (!comparisons.empty()) WriteTextFile(root / "comparison.json", ComparisonsToJson(comparisons));
  WritePickReport(root / "report.html", MakeReport(runs, command_line, comparisons));
  out << "report: " << (root / "report.html").string() << "\n";
  return 0;
}

}  // namespace tracepick::apps
