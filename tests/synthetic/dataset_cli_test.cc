// `tracepick dataset generate` end to end: the built executable, as a user runs it.
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "tracepick/perception/dataset/dataset.h"

namespace {
namespace fs = std::filesystem;

struct Outcome {
  int exit_code;
  std::string output;
};

Outcome RunCli(const std::string& args, const fs::path& log) {
  const std::string command = std::string(TRACEPICK_CLI) + " " + args + " > " + log.string() + " 2>&1";
  const int status = std::system(command.c_str());
  std::ifstream in(log);
  std::ostringstream os;
  os << in.rdbuf();
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, os.str()};
}

TEST(DatasetCliTest, GenerateWritesResumesAndRefusesBadOptions) {
  const fs::path dir = fs::temp_directory_path() / ("tracepick_synth_cli_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string out = (dir / "data").string();
  const std::string args = "dataset generate --out " + out + " --seed 3 --scenes 1 --views 2 --width 160 --height 120";
  const Outcome first = RunCli(args, dir / "log1");
  ASSERT_EQ(first.exit_code, 0) << first.output;
  EXPECT_NE(first.output.find("wrote 10 frames (0 already there)"), std::string::npos) << first.output;
  EXPECT_NE(first.output.find("gearwheel: no suctionable point for pad M"), std::string::npos) << first.output;
  EXPECT_EQ(tracepick::perception::LoadDataset(out, tracepick::perception::BadSamplePolicy::kThrow).frames.size(), 10u);
  const Outcome again = RunCli(args, dir / "log2");
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_NE(again.output.find("wrote 0 frames (10 already there)"), std::string::npos) << again.output;
  EXPECT_EQ(RunCli("dataset generate --out " + out + " --views 0", dir / "log3").exit_code, 2);
  EXPECT_EQ(RunCli("dataset generate", dir / "log4").exit_code, 2);  // --out is required
  const Outcome missing = RunCli("dataset generate --out " + out + " --parts /nonexistent/catalogue.yaml", dir / "log5");
  EXPECT_NE(missing.exit_code, 0);
  EXPECT_NE(missing.output.find("/nonexistent/catalogue.yaml"), std::string::npos) << missing.output;
  fs::remove_all(dir);
}

}  // namespace
