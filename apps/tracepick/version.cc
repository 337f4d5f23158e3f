#include "tracepick/apps/tracepick/version.h"

#include <iostream>

#include <CLI/CLI.hpp>
#include <Eigen/Core>

#ifndef TRACEPICK_VERSION
#error "TRACEPICK_VERSION must be defined by the build (apps/CMakeLists.txt)"
#endif
#ifndef TRACEPICK_BUILD_TYPE
#define TRACEPICK_BUILD_TYPE "unknown"
#endif

namespace tracepick::apps {

const char* TracepickVersion() { return TRACEPICK_VERSION; }

std::string VersionText() {
  std::string compiler;
#if defined(__clang__)
  compiler = "Clang " __clang_version__;
#elif defined(__GNUC__)
  compiler = "GCC " + std::to_string(__GNUC__) + "." + std::to_string(__GNUC_MINOR__) + "." +
             std::to_string(__GNUC_PATCHLEVEL__);
#else
  compiler = "unknown compiler";
#endif
  const std::string eigen = std::to_string(EIGEN_WORLD_VERSION) + "." + std::to_string(EIGEN_MAJOR_VERSION) + "." +
                            std::to_string(EIGEN_MINOR_VERSION);
  return std::string("tracepick ") + TracepickVersion() + " (" + TRACEPICK_BUILD_TYPE + " build, " + compiler +
         ", Eigen " + eigen + ")";
}

CLI::App* AddVersionCommand(CLI::App* parent) {
  CLI::App* command = parent->add_subcommand("version", "Print the version and build information");
  command->callback([] { std::cout << VersionText() << "\n"; });
  return command;
}

}  // namespace tracepick::apps
