#include "tracepick/apps/tracepick/graphviz_render.h"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <vector>

extern char** environ;

namespace tracepick::apps {

std::optional<std::filesystem::path> FindExecutable(const std::string& name) {
  const char* path = std::getenv("PATH");
  if (path == nullptr || name.empty()) return std::nullopt;
  const std::string dirs = path;
  size_t begin = 0;
  while (begin <= dirs.size()) {
    const size_t end = std::min(dirs.find(':', begin), dirs.size());
    const std::string dir = end > begin ? dirs.substr(begin, end - begin) : ".";
    const std::filesystem::path candidate = std::filesystem::path(dir) / name;
    std::error_code ec;
    if (std::filesystem::is_regular_file(candidate, ec) && ::access(candidate.c_str(), X_OK) == 0) return candidate;
    begin = end + 1;
  }
  return std::nullopt;
}

void RenderGraphviz(const std::filesystem::path& dot_file, const std::filesystem::path& output,
                    const std::string& format) {
  const std::optional<std::filesystem::path> dot = FindExecutable("dot");
  if (!dot) {
    throw std::runtime_error("cannot write " + output.string() +
                             ": Graphviz 'dot' is not on PATH (install graphviz, or write a .dot file instead)");
  }
  std::vector<std::string> args = {dot->string(), "-T" + format, "-o", output.string(), dot_file.string()};
  std::vector<char*> argv;
  for (std::string& arg : args) argv.push_back(arg.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int spawn_error = ::posix_spawn(&pid, dot->c_str(), nullptr, nullptr, argv.data(), environ);
  if (spawn_error != 0) {
    throw std::runtime_error("cannot run " + dot->string() + ": " + std::strerror(spawn_error));
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) throw std::runtime_error("waiting for " + dot->string() + ": " + std::strerror(errno));
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    throw std::runtime_error(dot->string() + " -T" + format + " failed on " + dot_file.string() +
                             (WIFEXITED(status) ? " (exit status " + std::to_string(WEXITSTATUS(status)) + ")"
                                                : std::string(" (killed by a signal)")));
  }
}

}  // namespace tracepick::apps
