#include "tracepick/apps/tracepick/diagram_command.h"

#include <unistd.h>

#include <filesystem>
#include <stdexcept>

#include <CLI/CLI.hpp>

#include "tracepick/apps/tracepick/command_util.h"
#include "tracepick/apps/tracepick/graphviz_render.h"
#include "tracepick/examples/servo/servo_diagram.h"
#include "tracepick/diagrams/pick_simulation.h"
#include "tracepick/plants/parts/part_catalogue.h"

namespace tracepick::apps {
namespace {

namespace fs = std::filesystem;

/// "" for a supported output name, else why not (CLI11 validator convention).
std::string CheckOutputName(const std::string& name) {
  const std::string extension = fs::path(name).extension().string();
  if (extension == ".dot" || extension == ".svg") return "";
  return "unknown extension '" + extension + "' in '" + name + "' (use FILE.dot or FILE.svg)";
}

}  // namespace

CLI::App* AddDiagramCommand(CLI::App* parent, DiagramOptions* options) {
  CLI::App* diagram =
      parent->add_subcommand("diagram", "Write the pick diagram (or the servo demo's) as Graphviz DOT (.dot) or SVG (.svg)");
  diagram->add_option("--config", options->config,
                      "Simulate config (YAML/JSON, see 'tracepick simulate'); with --servo the servo config "
                      "(examples/servo/servo.yaml)")
      ->type_name("FILE.yaml");
  diagram->add_flag("--servo", options->servo, "Draw the demo's servo diagram instead of the pick diagram");
  diagram->add_option("--out", options->out, "Output file; .svg needs Graphviz 'dot' on PATH")
      ->type_name("FILE.dot|FILE.svg")
      ->required()
      ->check(CLI::Validator([](std::string& name) { return CheckOutputName(name); }, "", "extension"));
  return diagram;
}

int RunDiagram(const DiagramOptions& options, std::ostream& out) {
  const std::string problem = CheckOutputName(options.out);
  if (!problem.empty()) throw std::runtime_error(problem);
  std::string dot_text;
  if (options.servo) {
    dot_text = examples::BuildServoDiagram(LoadServoConfig(options.config)).diagram->GetGraphvizString();
  } else {
    const diagrams::PickSimulationConfig config =
        options.config.empty() ? diagrams::PickSimulationConfig{} : diagrams::LoadPickSimulationConfig(options.config);
    dot_text = diagrams::PickSimulation(config, parts::PartCatalogue::LoadDefault(), 1).DiagramDot();
  }
  const fs::path path = options.out;
  if (path.has_parent_path()) EnsureDirectory(path.parent_path());
  if (path.extension() == ".dot") {
    WriteTextFile(path, dot_text);
  } else {
    if (!FindExecutable("dot")) {
      throw std::runtime_error("cannot write " + path.string() +
                               ": Graphviz 'dot' is not on PATH (install graphviz, or write a .dot file instead)");
    }
    // dot reads a file; write the DOT text next to the output, render, remove it.
    const fs::path dot_file = path.string() + "." + std::to_string(::getpid()) + ".dot";
    WriteTextFile(dot_file, dot_text);
    try {
      RenderGraphviz(dot_file, path, "svg");
    } catch (...) {
      std::error_code ignored;
      fs::remove(dot_file, ignored);
      throw;
    }
    std::error_code ignored;
    fs::remove(dot_file, ignored);
  }
  out << "wrote " << path.string() << "\n";
  return 0;
}

}  // namespace tracepick::apps
