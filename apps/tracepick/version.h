#pragma once

#include <string>

namespace CLI {
class App;
}

namespace tracepick::apps {

/// The project version ("0.1.0", from CMake's project(VERSION)).
const char* TracepickVersion();

/// "tracepick 0.1.0 (Release build, GCC 12.2.0, Eigen 3.4.0)": what --version and `version` print.
std::string VersionText();

/// Adds the `version` subcommand (prints VersionText()).
CLI::App* AddVersionCommand(CLI::App* parent);

}  // namespace tracepick::apps
