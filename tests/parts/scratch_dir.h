#pragma once

#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

namespace tracepick::parts::testing {

// A fresh folder per test (pid + name), so parallel ctest runs do not share files.
inline std::filesystem::path ScratchDir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("tracepick_parts_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

inline void WriteText(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path) << text;
}

}  // namespace tracepick::parts::testing
