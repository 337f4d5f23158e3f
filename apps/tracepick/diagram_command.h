#pragma once

#include <ostream>
#include <string>

namespace CLI {
class App;
}

namespace tracepick::apps {

struct DiagramOptions {
  std::string config;  ///< YAML file (simulate config, or with `servo` the servo config); empty = defaults
  std::string out;     ///< FILE.dot or FILE.svg
  bool servo{false};   ///< the demo's servo diagram instead of the pick diagram
};

/// Adds `diagram`: writes the pick diagram of `tracepick simulate` (or with --servo the demo's
/// servo diagram) as Graphviz DOT, or as SVG through `dot`.
CLI::App* AddDiagramCommand(CLI::App* parent, DiagramOptions* options);

/// Writes the file; returns the exit status (0). Throws std::runtime_error if the config is
/// bad, the extension is not .dot or .svg, or Graphviz `dot` is missing for an .svg.
int RunDiagram(const DiagramOptions& options, std::ostream& out);

}  // namespace tracepick::apps
