// tracepick: the command-line tool. One subcommand per file (demo_command, diagram_command,
// version); this file only parses and dispatches.
//
// Exit status: 0 on success, 1 on a runtime error (bad config, unwritable output, missing
// Graphviz), 2 on a usage error (unknown subcommand or option, bad option value).

#include <cstdio>
#include <exception>
#include <iostream>
#include <string>

#include <CLI/CLI.hpp>

#include "tracepick/apps/tracepick/calibrate_command.h"
#include "tracepick/apps/tracepick/dataset_command.h"
#include "tracepick/apps/tracepick/demo_command.h"
#include "tracepick/apps/tracepick/diagram_command.h"
#include "tracepick/apps/tracepick/evaluate_command.h"
#include "tracepick/apps/tracepick/progress_bar.h"
#include "tracepick/apps/tracepick/run_command.h"
#include "tracepick/apps/tracepick/simulate_command.h"
#include "tracepick/apps/tracepick/train_command.h"
#include "tracepick/apps/tracepick/version.h"
#include "tracepick/perception/fcn/torch_runtime.h"

int main(int argc, char** argv) {
  // First, before libtorch allocates: keep its buffers on the heap (DESIGN.md, ~6x faster).
  tracepick::perception::TuneMallocForLibtorch();
  using namespace tracepick::apps;
  CLI::App app{"tracepick: operator-guided robot bin picking, built like Drake's systems framework.", "tracepick"};
  app.set_version_flag("--version", VersionText(), "Print the version and exit");
  app.require_subcommand(1);
  app.footer("Run 'tracepick <subcommand> --help' for the options of each subcommand.");

  DemoOptions demo_options;
  CLI::App* demo = AddDemoCommand(&app, &demo_options);
  DiagramOptions diagram_options;
  CLI::App* diagram = AddDiagramCommand(&app, &diagram_options);
  ToyDatasetOptions toy_dataset_options;
  CLI::App* toy_dataset = AddDatasetCommand(&app, &toy_dataset_options);
  GenerateDatasetOptions generate_dataset_options;
  CLI::App* generate_dataset = AddDatasetGenerateCommand(&app, &generate_dataset_options);
  TrainOptions train_options;
  CLI::App* train = AddTrainCommand(&app, &train_options);
  EvaluateOptions evaluate_options;
  CLI::App* evaluate = AddEvaluateCommand(&app, &evaluate_options);
  CalibrateOptions calibrate_options;
  CLI::App* calibrate = AddCalibrateCommand(&app, &calibrate_options);
  SimulateOptions simulate_options;
  CLI::App* simulate = AddSimulateCommand(&app, &simulate_options);
  RunOptions run_options;
  CLI::App* run = AddRunCommand(&app, &run_options);
  AddVersionCommand(&app);

  // The top level takes no option values, so the first word that is not an option names the
  // subcommand; CLI11 alone would only say "A subcommand is required" for a misspelled one.
  for (int i = 1; i < argc; ++i) {
    const std::string word = argv[i];
    if (!word.empty() && word[0] == '-') continue;
    const CLI::App& top = app;
    bool known = false;
    std::string names;
    for (const CLI::App* sub : top.get_subcommands(nullptr)) {
      known = known || sub->get_name() == word;
      names += (names.empty() ? "" : ", ") + sub->get_name();
    }
    if (!known) {
      std::cerr << "tracepick: unknown subcommand '" << word << "' (expected one of: " << names << ")\n"
                << "Run with --help for more information.\n";
      return 2;
    }
    break;
  }

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // CLI11 prints the message (or the help/version text) and gives its own codes (100+ for
    // errors); tracepick uses the Unix convention: 2 for a usage error.
    return app.exit(e) == 0 ? 0 : 2;
  }

  const char* command = "tracepick";
  try {
    if (demo->parsed()) {
      command = "tracepick demo";
      return RunDemo(demo_options, std::cout, std::cerr, ProgressBar::IsTerminal(stderr));
    }
    if (diagram->parsed()) {
      command = "tracepick diagram";
      return RunDiagram(diagram_options, std::cout);
    }
    if (toy_dataset->parsed()) {
      command = "tracepick dataset toy";
      return RunToyDataset(toy_dataset_options, std::cout);
    }
    if (generate_dataset->parsed()) {
      command = "tracepick dataset generate";
      return RunDatasetGenerate(generate_dataset_options, std::cout, std::cerr, ProgressBar::IsTerminal(stderr));
    }
    if (train->parsed()) {
      command = "tracepick train";
      return RunTrain(train_options, std::cout, std::cerr, ProgressBar::IsTerminal(stderr));
    }
    if (evaluate->parsed()) {
      command = "tracepick evaluate";
      return RunEvaluate(evaluate_options, std::cout, std::cerr, ProgressBar::IsTerminal(stderr));
    }
    if (simulate->parsed()) {
      command = "tracepick simulate";
      std::string line = "tracepick";
      for (int i = 1; i < argc; ++i) line += std::string(" ") + argv[i];
      return RunSimulate(simulate_options, line, std::cout, std::cerr, ProgressBar::IsTerminal(stderr));
    }
    if (run->parsed()) {
      command = "tracepick run";
      return RunRun(run_options, std::cout, std::cerr);
    }
    if (calibrate->parsed()) {
      command = "tracepick calibrate";
      return RunCalibrate(*calibrate, calibrate_options, std::cout);
    }
    return 0;  // `version` ran in its callback
  } catch (const std::exception& e) {
    std::cout.flush();
    std::cerr << command << ": error: " << e.what() << "\n";
    return 1;
  }
}
