#pragma once
// A fixture for end-to-end tests of build/apps/tracepick (TRACEPICK_CLI): runs it as a user
// would, in a fresh folder per test (kept when the test fails), and returns the exit code and
// what it printed.

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace tracepick::testing {

struct CliOutcome {
  int exit_code{-1};
  std::string out, err;
};

/// `s` in single quotes for /bin/sh.
inline std::string ShellQuote(const std::string& s) {
  std::string quoted = "'";
  for (char c : s) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

inline std::string ReadWholeFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

class CliFixture : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = std::filesystem::path(::testing::TempDir()) /
           (std::string("tracepick_") + info->test_suite_name() + "_" + info->name() + "_" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override {
    if (!HasFailure()) std::filesystem::remove_all(dir_);
  }

  /// Runs `tracepick args...` (with `env` prepended, e.g. "PATH=/nonexistent").
  CliOutcome Tracepick(const std::vector<std::string>& args, const std::string& env = "") const {
    std::string command = env.empty() ? "" : env + " ";
    command += ShellQuote(TRACEPICK_CLI);
    for (const std::string& arg : args) command += " " + ShellQuote(arg);
    const std::filesystem::path out = dir_ / "stdout.txt", err = dir_ / "stderr.txt";
    command += " >" + ShellQuote(out.string()) + " 2>" + ShellQuote(err.string());
    const int status = std::system(command.c_str());
    CliOutcome run;
    run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    run.out = ReadWholeFile(out);
    run.err = ReadWholeFile(err);
    return run;
  }

  /// Writes `text` to dir_/name and returns the path.
  std::string Write(const std::string& name, const std::string& text) const {
    std::ofstream(dir_ / name) << text;
    return (dir_ / name).string();
  }

  std::filesystem::path dir_;
};

}  // namespace tracepick::testing
