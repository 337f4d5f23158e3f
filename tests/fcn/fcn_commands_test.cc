// `tracepick train` and `tracepick evaluate` end to end on a small generated dataset (in process),
// and their --help through the built executable.
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tracepick/apps/tracepick/evaluate_command.h"
#include "tracepick/apps/tracepick/train_command.h"
#include "tracepick/perception/dataset/toy_dataset.h"
#include "tracepick/perception/fcn/fcn_model_file.h"
#include "tracepick/systems/framework/testing/expect_throws.h"

namespace tracepick::apps {
namespace {

namespace fs = std::filesystem;

fs::path Fresh(const std::string& name) {
  const fs::path dir = fs::path(::testing::TempDir()) / ("tracepick_fcn_cli_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string RunCommand(const std::string& command, int* status) {
  std::string output;
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  char buffer[4096];
  while (pipe && fgets(buffer, sizeof(buffer), pipe)) output += buffer;
  *status = pipe ? pclose(pipe) : -1;
  return output;
}

TEST(FcnCommandsTest, TrainThenEvaluateOnAToyDataset) {
  const fs::path root = Fresh("toy");
  perception::ToyDatasetConfig toy;
  toy.frames_per_part = 3;
  perception::WriteToyDataset((root / "data").string(), toy);

  TrainOptions train;
  train.data = (root / "data").string();
  train.model = "suction";
  train.epochs = 2;
  train.seed = 3;
  train.crop_size = 32;
  train.validation_fraction = 0.34;
  train.architecture = "c8k5,p,c8k3,u,c8k3";
  train.threads = 1;
  train.out = (root / "models" / "suction.pt").string();
  std::ostringstream out, err;
  ASSERT_EQ(RunTrain(train, out, err, false), 0) << err.str();
  EXPECT_NE(out.str().find("best epoch"), std::string::npos) << out.str();
  EXPECT_NE(err.str().find("epoch 2/2"), std::string::npos) << err.str();  // one progress line per epoch
  EXPECT_NE(err.str().find("loss"), std::string::npos);
  EXPECT_NE(err.str().find("ETA"), std::string::npos);
  for (const char* file : {"suction.pt", "suction.pt.json", "losses.csv", "losses.png"}) {
    EXPECT_TRUE(fs::is_regular_file(root / "models" / file)) << file;
  }
  const perception::LoadedFcnModel loaded = perception::LoadFcnModel(train.out);
  EXPECT_EQ(loaded.metadata.preprocess.crop_size, 32);
  EXPECT_EQ(loaded.metadata.training_data_hash.size(), 16u);

  train.model = "grasp";
  train.out = (root / "models" / "grasp.pt").string();
  ASSERT_EQ(RunTrain(train, out, err, false), 0) << err.str();

  EvaluateOptions evaluate;
  evaluate.data = (root / "data").string();
  evaluate.suction_model = (root / "models" / "suction.pt").string();
  evaluate.grasp_model = (root / "models" / "grasp.pt").string();
  evaluate.out = (root / "eval" / "evaluation.json").string();
  evaluate.overlays = 2;
  evaluate.threads = 1;
  ASSERT_EQ(RunEvaluate(evaluate, out, err, false), 0) << err.str();
  std::ifstream in(evaluate.out);
  const nlohmann::json json = nlohmann::json::parse(in);
  for (const char* key : {"samples", "suction_success_rate", "grasp_success_rate", "grasp_position_success_rate",
                          "per_part"}) {
    EXPECT_TRUE(json.contains(key)) << key;
  }
  EXPECT_GT(json["samples"].get<int>(), 0);
  const double rate = json["suction_success_rate"].get<double>();
  EXPECT_GE(rate, 0.0);
  EXPECT_LE(rate, 1.0);
  EXPECT_TRUE(json["per_part"].contains("box"));
  EXPECT_TRUE(json["per_part"]["box"].contains("suction_success_rate"));
  int overlays = 0;
  for (const auto& entry : fs::directory_iterator(root / "eval" / "overlays")) overlays += entry.path().extension() == ".png";
  EXPECT_EQ(overlays, 4);  // 2 per task

  // A model trained with other preprocessing than the other one is refused.
  train.crop_size = 40;
  train.out = (root / "models" / "grasp40.pt").string();
  ASSERT_EQ(RunTrain(train, out, err, false), 0);
  evaluate.grasp_model = train.out;
  TRACEPICK_EXPECT_THROWS_MESSAGE(RunEvaluate(evaluate, out, err, false), std::runtime_error,
                                  "was trained with preprocessing");
  evaluate.grasp_model = (root / "models" / "grasp.pt").string();
  evaluate.precision = "fp16";
  TRACEPICK_EXPECT_THROWS_MESSAGE(RunEvaluate(evaluate, out, err, false), std::invalid_argument, "'fp16'");

  // No model given: the shipped ones (issue #5's contract), here in bfloat16.
  evaluate.suction_model.clear();
  evaluate.grasp_model.clear();
  evaluate.precision = "bf16";
  evaluate.overlays = 0;
  std::ostringstream shipped_err;
  ASSERT_EQ(RunEvaluate(evaluate, out, shipped_err, false), 0) << shipped_err.str();
  EXPECT_NE(shipped_err.str().find("the shipped models"), std::string::npos) << shipped_err.str();
  EXPECT_NE(shipped_err.str().find("fcn/grasp.pt"), std::string::npos) << shipped_err.str();
}

// `evaluate --baseline analytic`: the geometric proposer scored on the samples the networks see.
TEST(FcnCommandsTest, TheAnalyticBaselineIsScoredOnTheSameSamples) {
  const fs::path root = Fresh("baseline");
  perception::ToyDatasetConfig toy;
  toy.frames_per_part = 3;
  perception::WriteToyDataset((root / "data").string(), toy);
  const auto rates = [](const std::string& path) {
    std::ifstream in(path);
    return nlohmann::json::parse(in);
  };
  EvaluateOptions evaluate;
  evaluate.data = (root / "data").string();
  evaluate.overlays = 1;
  evaluate.threads = 1;
  evaluate.out = (root / "fcn" / "evaluation.json").string();
  std::ostringstream out, err;
  ASSERT_EQ(RunEvaluate(evaluate, out, err, false), 0) << err.str();  // the shipped networks
  evaluate.baseline = "analytic";
  evaluate.out = (root / "analytic" / "evaluation.json").string();
  std::ostringstream table;
  ASSERT_EQ(RunEvaluate(evaluate, table, err, false), 0) << err.str();
  const nlohmann::json fcn = rates((root / "fcn" / "evaluation.json").string());
  const nlohmann::json analytic = rates(evaluate.out);
  EXPECT_EQ(analytic["suction_samples"], fcn["suction_samples"]);
  EXPECT_EQ(analytic["grasp_samples"], fcn["grasp_samples"]);
  EXPECT_GT(analytic["suction_samples"].get<int>(), 0);
  // The toy parts' tops are flat and their labels at the middle: the planes find them.
  EXPECT_GE(analytic["suction_success_rate"].get<double>(), 0.8) << analytic.dump();
  EXPECT_GE(analytic["grasp_position_success_rate"].get<double>(), 0.5) << analytic.dump();
  EXPECT_NE(table.str().find("total"), std::string::npos) << table.str();
  EXPECT_TRUE(fs::exists(root / "analytic" / "overlays"));

  // Bad input, named: a model with the baseline, a frame without intrinsics.
  evaluate.suction_model = (root / "no.pt").string();
  TRACEPICK_EXPECT_THROWS_MESSAGE(RunEvaluate(evaluate, out, err, false), std::invalid_argument,
                                  "leave out --suction-model");
  evaluate.suction_model.clear();
  fs::remove(root / "data" / "box" / "rec_00" / "camera.json");
  TRACEPICK_EXPECT_THROWS_MESSAGE(RunEvaluate(evaluate, out, err, false), std::runtime_error,
                                  "needs the camera intrinsics, but box/rec_00/");
}

TEST(FcnCommandsTest, HelpWorksForBothSubcommands) {
  int status = 0;
  const std::string train = RunCommand(std::string(TRACEPICK_CLI) + " train --help", &status);
  EXPECT_EQ(status, 0) << train;
  for (const char* option : {"--data", "--model", "--epochs", "--seed", "--out"}) {
    EXPECT_NE(train.find(option), std::string::npos) << option;
  }
  const std::string evaluate = RunCommand(std::string(TRACEPICK_CLI) + " evaluate --help", &status);
  EXPECT_EQ(status, 0) << evaluate;
  for (const char* option : {"--data", "--suction-model", "--grasp-model", "--baseline", "--out"}) {
    EXPECT_NE(evaluate.find(option), std::string::npos) << option;
  }
  RunCommand(std::string(TRACEPICK_CLI) + " train --data /nonexistent --model suction --out x.pt", &status);
  EXPECT_EQ(WEXITSTATUS(status), 2);  // usage error: no such folder
}

}  // namespace
}  // namespace tracepick::apps
