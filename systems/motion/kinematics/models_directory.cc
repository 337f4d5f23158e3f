#include "tracepick/systems/motion/kinematics/models_directory.h"

#include <cstdlib>
#include <filesystem>
#include <stdexcept>

// Both are set by systems/motion/kinematics/CMakeLists.txt for this file only.
#ifndef TRACEPICK_SOURCE_MODELS_DIR
#error "TRACEPICK_SOURCE_MODELS_DIR must be defined by the build"
#endif
#ifndef TRACEPICK_INSTALL_MODELS_DIR
#error "TRACEPICK_INSTALL_MODELS_DIR must be defined by the build"
#endif

namespace tracepick::motion {

std::string ModelsDirectory() {
  namespace fs = std::filesystem;
  std::error_code ignored;
  const char* env = std::getenv("TRACEPICK_MODELS_DIR");
  if (env != nullptr && env[0] != '\0') {
    if (!fs::is_directory(env, ignored)) {
      throw std::runtime_error(std::string("TRACEPICK_MODELS_DIR='") + env + "' is not an existing directory");
    }
    return env;
  }
  for (const char* candidate : {TRACEPICK_SOURCE_MODELS_DIR, TRACEPICK_INSTALL_MODELS_DIR}) {
    if (fs::is_directory(candidate, ignored)) return candidate;
  }
  throw std::runtime_error(std::string("cannot find the tracepick models directory: TRACEPICK_MODELS_DIR is not set, "
                                       "and neither the source tree's '") +
                           TRACEPICK_SOURCE_MODELS_DIR + "' nor the installed '" + TRACEPICK_INSTALL_MODELS_DIR +
                           "' exists; set TRACEPICK_MODELS_DIR to the models/ folder");
}

std::string FindModelFile(const std::string& relative_path) {
  const std::string path = ModelsDirectory() + "/" + relative_path;
  std::error_code ignored;
  if (!std::filesystem::is_regular_file(path, ignored)) {
    throw std::runtime_error("model file '" + path + "' does not exist");
  }
  return path;
}

}  // namespace tracepick::motion
