#include "tracepick/apps/tracepick/command_util.h"

#include <fstream>
#include <stdexcept>
#include <system_error>

namespace tracepick::apps {

examples::ServoConfig LoadServoConfig(const std::string& path) {
  return path.empty() ? examples::ServoConfig{} : examples::ServoConfig::FromYamlFile(path);
}

void EnsureDirectory(const std::filesystem::path& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir)) {
    throw std::runtime_error("cannot create the output directory " + dir.string() + ": " +
                             (ec ? ec.message() : "a file of that name exists"));
  }
}

void WriteTextFile(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw std::runtime_error("cannot write " + path.string());
  out << text;
  out.close();
  if (!out) throw std::runtime_error("error while writing " + path.string());
}

}  // namespace tracepick::apps
