#pragma once

#include <filesystem>
#include <optional>
#include <string>

namespace tracepick::apps {

/// The first executable file called `name` in the directories of $PATH, or nothing.
std::optional<std::filesystem::path> FindExecutable(const std::string& name);

/// Renders the DOT file `dot_file` to `output` in `format` ("svg", "png", ...) by running
/// Graphviz `dot -T<format> -o <output> <dot_file>` directly (posix_spawn: no shell, so paths
/// need no quoting). Throws std::runtime_error if `dot` is not on PATH or fails.
void RenderGraphviz(const std::filesystem::path& dot_file, const std::filesystem::path& output,
                    const std::string& format);

}  // namespace tracepick::apps
