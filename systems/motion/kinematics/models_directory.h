#pragma once

#include <string>

namespace tracepick::motion {

/// The folder holding tracepick's model files (models/: URDFs, meshes). Looked up in this order:
///   1. the environment variable TRACEPICK_MODELS_DIR, when set and not empty (it must name an
///      existing folder: a wrong value is an error, not a silent fallback);
///   2. the source tree's models/ folder, compiled in (so tests and tools in a build tree work);
///   3. <install prefix>/share/tracepick/models, compiled in from CMAKE_INSTALL_PREFIX, where
///      `cmake --install` puts models/.
/// An installed library used after the source tree is gone falls back to 3. A relocated install
/// (`cmake --install --prefix elsewhere`) must set TRACEPICK_MODELS_DIR.
/// Throws std::runtime_error naming every place it tried when none exists.
std::string ModelsDirectory();

/// ModelsDirectory() + "/" + `relative_path` (e.g. "ur10/ur10.urdf"). Throws std::runtime_error
/// naming the full path when that file does not exist.
std::string FindModelFile(const std::string& relative_path);

}  // namespace tracepick::motion
