#pragma once

#include <filesystem>
#include <string>

#include "tracepick/examples/servo/servo_config.h"

namespace tracepick::apps {

/// The servo config in `path`, or the defaults when `path` is empty (std::runtime_error naming
/// the file, key and problem otherwise).
examples::ServoConfig LoadServoConfig(const std::string& path);

/// Creates `dir` and its parents if needed (std::runtime_error naming it on failure).
void EnsureDirectory(const std::filesystem::path& dir);

/// Writes `text` to `path`, replacing it (std::runtime_error naming the path on failure).
void WriteTextFile(const std::filesystem::path& path, const std::string& text);

}  // namespace tracepick::apps
