// End-to-end tests of build/apps/tracepick: run it as a user would and check exit codes,
// messages and the files it writes.

#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_fixture.h"

namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

using Outcome = tracepick::testing::CliOutcome;
using tracepick::testing::ReadWholeFile;

class CliTest : public tracepick::testing::CliFixture {};

TEST_F(CliTest, HelpExitsZeroAndListsTheSubcommands) {
  const Outcome run = Tracepick({"--help"});
  EXPECT_EQ(run.exit_code, 0) << run.err;
  for (const char* word : {"demo", "diagram", "version", "--version"}) {
    EXPECT_NE(run.out.find(word), std::string::npos) << word << " missing from:\n" << run.out;
  }
}

TEST_F(CliTest, EverySubcommandHasHelp) {
  for (const char* sub : {"demo", "diagram", "simulate", "version"}) {
    const Outcome run = Tracepick({sub, "--help"});
    EXPECT_EQ(run.exit_code, 0) << sub << ": " << run.err;
    EXPECT_NE(run.out.find(std::string("tracepick ") + sub), std::string::npos) << run.out;
  }
  const Outcome demo = Tracepick({"demo", "--help"});
  for (const char* option : {"--config", "--trials", "--seed", "--threads", "--out"}) {
    EXPECT_NE(demo.out.find(option), std::string::npos) << option;
  }
}

TEST_F(CliTest, PrintsTheVersion) {
  const std::string expected = std::string("tracepick ") + TRACEPICK_EXPECTED_VERSION;
  const Outcome flag = Tracepick({"--version"});
  EXPECT_EQ(flag.exit_code, 0);
  EXPECT_EQ(flag.out.rfind(expected, 0), 0u) << flag.out;
  const Outcome command = Tracepick({"version"});
  EXPECT_EQ(command.exit_code, 0);
  EXPECT_EQ(command.out, flag.out);
}

TEST_F(CliTest, UsageErrorsExitWithTwo) {
  const Outcome bogus = Tracepick({"bogus"});
  EXPECT_EQ(bogus.exit_code, 2);
  EXPECT_NE(bogus.err.find("unknown subcommand 'bogus'"), std::string::npos) << bogus.err;
  const Outcome none = Tracepick({});
  EXPECT_EQ(none.exit_code, 2);
  EXPECT_NE(none.err.find("subcommand is required"), std::string::npos) << none.err;
  const Outcome option = Tracepick({"demo", "--bogus"});
  EXPECT_EQ(option.exit_code, 2);
  EXPECT_NE(option.err.find("--bogus"), std::string::npos) << option.err;
  const Outcome value = Tracepick({"demo", "--trials", "-3"});
  EXPECT_EQ(value.exit_code, 2) << value.err;
  const Outcome seed = Tracepick({"demo", "--seed", "-1"});
  EXPECT_EQ(seed.exit_code, 2) << seed.err;
  const Outcome extension = Tracepick({"diagram", "--out", (dir_ / "d.png").string()});
  EXPECT_EQ(extension.exit_code, 2);
  EXPECT_NE(extension.err.find("unknown extension '.png'"), std::string::npos) << extension.err;
  EXPECT_EQ(Tracepick({"diagram"}).exit_code, 2);  // --out is required
}

TEST_F(CliTest, ABadConfigIsARuntimeErrorNamingFileAndKey) {
  const fs::path config = dir_ / "bad.yaml";
  std::ofstream(config) << "plant:\n  mass: -1\n";
  const Outcome run = Tracepick({"demo", "--config", config.string(), "--out", (dir_ / "out").string()});
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.err.find("tracepick demo: error: " + config.string() + ":2: key 'plant.mass'"), std::string::npos)
      << run.err;
  const Outcome missing = Tracepick({"diagram", "--config", (dir_ / "none.yaml").string(), "--out", "x.dot"});
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_NE(missing.err.find("cannot open the config file"), std::string::npos) << missing.err;
}

TEST_F(CliTest, DemoWritesItsFiles) {
  const fs::path out = dir_ / "demo";
  const Outcome run = Tracepick({"demo", "--trials", "8", "--threads", "2", "--out", out.string(), "--config",
                             TRACEPICK_SERVO_YAML});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  for (const char* file : {"log.csv", "diagram.dot", "trials.jsonl", "summary.json"}) {
    EXPECT_TRUE(fs::is_regular_file(out / file)) << file;
    EXPECT_NE(run.out.find((out / file).string()), std::string::npos) << "the demo should say where " << file << " is";
  }
  EXPECT_NE(run.out.find("overshoot"), std::string::npos);
  EXPECT_NE(run.err.find("8/8 100.0%"), std::string::npos) << "progress on stderr:\n" << run.err;

  const Json summary = Json::parse(ReadWholeFile(out / "summary.json"));
  EXPECT_EQ(summary.at("trials").get<int>(), 8);
  EXPECT_EQ(summary.at("threads").get<int>(), 2);
  EXPECT_EQ(summary.at("seed").get<std::uint64_t>(), 0u);
  EXPECT_EQ(summary.at("version").get<std::string>(), TRACEPICK_EXPECTED_VERSION);
  const int successes = summary.at("successes").get<int>();
  EXPECT_LE(successes, 8);
  EXPECT_DOUBLE_EQ(summary.at("success_rate").get<double>(), successes / 8.0);
  const auto ci = summary.at("success_rate_ci95");
  ASSERT_EQ(ci.size(), 2u);
  EXPECT_LE(ci[0].get<double>(), successes / 8.0);
  EXPECT_GE(ci[1].get<double>(), successes / 8.0);
  EXPECT_TRUE(summary.at("settling_time_mean_s").is_number());
  EXPECT_TRUE(summary.at("settling_time_p95_s").is_number());

  std::istringstream lines(ReadWholeFile(out / "trials.jsonl"));
  std::string line;
  int index = 0, line_successes = 0;
  while (std::getline(lines, line)) {
    const Json trial = Json::parse(line);
    EXPECT_EQ(trial.at("trial").get<int>(), index++);  // in trial order
    for (const char* key : {"seed", "mass", "stiffness", "damping", "overshoot_pct", "settling_time_s",
                            "steady_state_error", "success"}) {
      EXPECT_TRUE(trial.contains(key)) << key << " missing in " << line;
    }
    line_successes += trial.at("success").get<bool>() ? 1 : 0;
  }
  EXPECT_EQ(index, 8);
  EXPECT_EQ(line_successes, successes);

  const std::string csv = ReadWholeFile(out / "log.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "time,setpoint,position,velocity,command");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 1001);  // header + 1 s at 1 kHz, both ends
  EXPECT_NE(ReadWholeFile(out / "diagram.dot").find("digraph"), std::string::npos);
}

TEST_F(CliTest, DemoResultsDoNotDependOnTheThreadCount) {
  std::vector<Json> summaries;
  std::vector<std::string> trials, logs;
  for (const char* threads : {"1", "2", "3"}) {
    const fs::path out = dir_ / (std::string("t") + threads);
    const Outcome run = Tracepick({"demo", "--trials", "24", "--seed", "7", "--threads", threads, "--out", out.string()});
    ASSERT_EQ(run.exit_code, 0) << run.err;
    Json summary = Json::parse(ReadWholeFile(out / "summary.json"));
    EXPECT_EQ(summary.at("threads").get<int>(), std::stoi(threads));
    summary.erase("threads");
    summaries.push_back(summary);
    trials.push_back(ReadWholeFile(out / "trials.jsonl"));
    logs.push_back(ReadWholeFile(out / "log.csv"));
  }
  for (size_t i = 1; i < summaries.size(); ++i) {
    EXPECT_EQ(summaries[i], summaries[0]) << summaries[i].dump(2) << "\nvs\n" << summaries[0].dump(2);
    EXPECT_EQ(trials[i], trials[0]);  // byte for byte: same numbers, same order
    EXPECT_EQ(logs[i], logs[0]);
  }
  EXPECT_EQ(std::count(trials[0].begin(), trials[0].end(), '\n'), 24);
}

TEST_F(CliTest, DatasetToyWritesTheThesisLayoutDeterministically) {
  const Outcome run = Tracepick({"dataset", "toy", "--out", (dir_ / "a").string(), "--frames-per-part", "2"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("wrote 4 frames"), std::string::npos) << run.out;
  for (const char* part : {"box", "cylinder"}) {
    EXPECT_TRUE(fs::exists(dir_ / "a" / part / "rec_00" / "Label" / "0000_image.json")) << part;
    EXPECT_TRUE(fs::exists(dir_ / "a" / part / "rec_00" / "Depth" / "0000_depth.png")) << part;
  }
  ASSERT_EQ(Tracepick({"dataset", "toy", "--out", (dir_ / "b").string(), "--frames-per-part", "2"}).exit_code, 0);
  EXPECT_EQ(ReadWholeFile(dir_ / "a" / "box" / "rec_00" / "Depth" / "0001_depth.png"),
            ReadWholeFile(dir_ / "b" / "box" / "rec_00" / "Depth" / "0001_depth.png"));
  EXPECT_EQ(Tracepick({"dataset", "toy", "--out", (dir_ / "c").string(), "--holes", "2"}).exit_code, 2);
  EXPECT_EQ(Tracepick({"dataset", "toy"}).exit_code, 2);  // --out is required
}

// --robot-camera: views the cell's UR10 cannot take with its camera (far and low, 1 m out at
// 60-80 deg from the vertical) are reported and left out; the free camera takes them all.
TEST_F(CliTest, DatasetGenerateWithTheRobotCameraLeavesOutViewsItCannotTake) {
  const std::vector<std::string> args = {"dataset", "generate", "--scenes", "1", "--views", "2", "--dome-radius", "1.0",
                                         "--zenith-min", "60", "--zenith-max", "80"};
  std::vector<std::string> robot = args, free = args;
  robot.insert(robot.end(), {"--out", (dir_ / "robot").string(), "--robot-camera"});
  free.insert(free.end(), {"--out", (dir_ / "free").string()});
  const Outcome with_robot = Tracepick(robot);
  ASSERT_EQ(with_robot.exit_code, 0) << with_robot.err;
  EXPECT_NE(with_robot.out.find("the robot cannot take this view: "), std::string::npos) << with_robot.out;
  EXPECT_EQ(with_robot.out.find("0 views the robot cannot take"), std::string::npos) << with_robot.out;
  const Outcome free_camera = Tracepick(free);
  ASSERT_EQ(free_camera.exit_code, 0) << free_camera.err;
  EXPECT_NE(free_camera.out.find("wrote 10 frames"), std::string::npos) << free_camera.out;
  EXPECT_EQ(with_robot.out.find("wrote 10 frames"), std::string::npos) << with_robot.out;
}

TEST_F(CliTest, CalibrateTracepenRecoversAKnownTransform) {
  // Points in the tracker frame P and the same points in R = X_RP * p, X_RP a 30 deg yaw + offset.
  const double c = std::cos(M_PI / 6), s = std::sin(M_PI / 6);
  const double points[5][3] = {{0.1, 0.0, 0.0}, {0.0, 0.2, 0.0}, {0.0, 0.0, 0.3}, {0.2, 0.1, 0.05}, {-0.1, 0.3, 0.2}};
  std::ofstream csv(dir_ / "pairs.csv");
  csv << "p_x,p_y,p_z,r_x,r_y,r_z\n";
  for (const auto& p : points) {
    csv << p[0] << "," << p[1] << "," << p[2] << "," << c * p[0] - s * p[1] + 0.5 << "," << s * p[0] + c * p[1] - 0.2
        << "," << p[2] + 0.8 << "\n";
  }
  csv.close();
  for (const char* method : {"lstsq", "three-point"}) {
    const fs::path out = dir_ / (std::string(method) + ".json");
    const Outcome run = Tracepick({"calibrate", "tracepen", "--pairs", (dir_ / "pairs.csv").string(), "--method",
                                   method, "--out", out.string()});
    ASSERT_EQ(run.exit_code, 0) << method << ": " << run.err;
    const Json json = Json::parse(ReadWholeFile(out));
    EXPECT_EQ(json["method"], method);
    EXPECT_LT(json["rms_m"].get<double>(), 1e-6) << method;
    EXPECT_EQ(json["residuals_m"].size(), 5u) << method;
    EXPECT_NEAR(json["X_RP"][0][0].get<double>(), c, 1e-6) << method;
    EXPECT_NEAR(json["X_RP"][1][0].get<double>(), s, 1e-6) << method;
    EXPECT_NEAR(json["X_RP"][0][3].get<double>(), 0.5, 1e-6) << method;
    EXPECT_NEAR(json["X_RP"][2][3].get<double>(), 0.8, 1e-6) << method;
  }
  // Two pairs cannot define a frame: a runtime error naming the problem.
  std::ofstream(dir_ / "two.csv") << "p_x,p_y,p_z,r_x,r_y,r_z\n0,0,0,0,0,0\n1,0,0,1,0,0\n";
  const Outcome bad = Tracepick({"calibrate", "tracepen", "--pairs", (dir_ / "two.csv").string(), "--method", "lstsq",
                                 "--out", (dir_ / "bad.json").string()});
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_FALSE(bad.err.empty());
  EXPECT_FALSE(fs::exists(dir_ / "bad.json"));
}

// Without --servo: the pick diagram of `tracepick simulate`, every block named.
TEST_F(CliTest, DiagramDrawsThePickDiagram) {
  const Outcome dot = Tracepick({"diagram", "--out", (dir_ / "pick.dot").string()});
  ASSERT_EQ(dot.exit_code, 0) << dot.err;
  const std::string text = ReadWholeFile(dir_ / "pick.dot");
  for (const char* block : {"plant", "pen", "proposer", "grasp_planner", "sequencer", "trajectory", "roi", "camera_faults"}) {
    EXPECT_NE(text.find(block), std::string::npos) << block;
  }
}

TEST_F(CliTest, DiagramWritesDotAndSvg) {
  const Outcome dot = Tracepick({"diagram", "--servo", "--out", (dir_ / "sub" / "servo.dot").string()});
  ASSERT_EQ(dot.exit_code, 0) << dot.err;
  const std::string text = ReadWholeFile(dir_ / "sub" / "servo.dot");
  EXPECT_EQ(text.rfind("digraph", 0), 0u);
  EXPECT_NE(text.find("MassSpringDamperPlant"), std::string::npos);
  if (std::system("command -v dot >/dev/null 2>&1") != 0) GTEST_SKIP() << "Graphviz 'dot' is not installed";
  const Outcome svg = Tracepick({"diagram", "--servo", "--out", (dir_ / "servo.svg").string()});
  ASSERT_EQ(svg.exit_code, 0) << svg.err;
  EXPECT_NE(ReadWholeFile(dir_ / "servo.svg").find("<svg"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir_ / ("servo.svg." + std::to_string(::getpid()) + ".dot")));
  for (const auto& entry : fs::directory_iterator(dir_)) {
    EXPECT_NE(entry.path().extension(), ".dot") << "left a temporary file: " << entry.path();
  }
}

TEST_F(CliTest, WithoutGraphvizSvgFailsClearlyAndTheDemoSkipsIt) {
  const Outcome svg = Tracepick({"diagram", "--servo", "--out", (dir_ / "servo.svg").string()}, "PATH=/nonexistent");
  EXPECT_EQ(svg.exit_code, 1);
  EXPECT_NE(svg.err.find("Graphviz 'dot' is not on PATH"), std::string::npos) << svg.err;
  const fs::path out = dir_ / "demo";
  const Outcome demo = Tracepick({"demo", "--trials", "2", "--out", out.string()}, "PATH=/nonexistent");
  EXPECT_EQ(demo.exit_code, 0) << demo.err;
  EXPECT_TRUE(fs::exists(out / "diagram.dot"));
  EXPECT_FALSE(fs::exists(out / "diagram.svg"));
  EXPECT_NE(demo.out.find("diagram.svg skipped"), std::string::npos) << demo.out;
}

}  // namespace

// `tracepick simulate` end to end on a tiny scenario: the contract's files, resuming, replaying
// one trial from its seed, thread independence, and a bad config failing before any trial.
class SimulateCliTest : public CliTest {
 protected:
  fs::path TinyConfig() const {
    const fs::path config = dir_ / "tiny.yaml";
    std::ofstream(config) << "policy: pen\nscene: {parts_per_bin: 2, pool: 1, mix: [baseplate, housing]}\n"
                             "trial: {timeout_s: 30}\n";
    return config;
  }
  static std::vector<nlohmann::json> Lines(const std::string& text) {
    std::vector<nlohmann::json> lines;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) {
      if (!line.empty()) lines.push_back(nlohmann::json::parse(line));
    }
    return lines;
  }
};

TEST_F(SimulateCliTest, WritesTheContractFilesResumesAndReplays) {
  const std::string out = (dir_ / "run").string();
  const Outcome run = Tracepick({"simulate", "--config", TinyConfig().string(), "--trials", "2", "--threads", "2",
                                 "--seed", "5", "--out", out, "--images", "1"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto trials = Lines(ReadWholeFile(fs::path(out) / "trials.jsonl"));
  ASSERT_EQ(trials.size(), 2u);
  for (const auto& t : trials) {
    for (const char* key : {"trial", "seed", "part", "gripper", "success", "cause", "cycle_time_s", "predicted_point",
                            "true_point", "pen_point"}) {
      EXPECT_TRUE(t.contains(key)) << key << " missing in " << t.dump();
    }
    EXPECT_EQ(t["success"].get<bool>(), t["cause"] == "ok") << t.dump();
    EXPECT_GT(t["cycle_time_s"].get<double>(), 0.0);
  }
  const auto summary = nlohmann::json::parse(ReadWholeFile(fs::path(out) / "summary.json"));
  EXPECT_EQ(summary["trials"], 2);
  EXPECT_EQ(summary["policy"], "pen");
  EXPECT_EQ(summary["seed"], 5);
  for (const char* key : {"successes", "success_rate", "success_rate_ci95", "mpph", "mean_cycle_time_s", "mtbf_picks",
                          "per_part", "failures", "grippers", "version"}) {
    EXPECT_TRUE(summary.contains(key)) << key;
  }
  EXPECT_EQ(summary["scenario"]["touch_ahead"], true);  // the simulation's default cycle
  EXPECT_DOUBLE_EQ(summary["scenario"]["close_view_height_m"].get<double>(), 0.32);
  EXPECT_EQ(summary["scenario"]["config"], TinyConfig().string());
  const std::string html = ReadWholeFile(fs::path(out) / "report.html");
  EXPECT_NE(html.find("<html"), std::string::npos);
  EXPECT_NE(run.err.find("success"), std::string::npos) << run.err;  // the progress line

  // A rerun with the same folder resumes: nothing new is appended.
  const Outcome again = Tracepick({"simulate", "--config", TinyConfig().string(), "--trials", "2", "--seed", "5",
                                   "--out", out});
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_NE(again.err.find("resuming"), std::string::npos) << again.err;
  EXPECT_EQ(Lines(ReadWholeFile(fs::path(out) / "trials.jsonl")).size(), 2u);

  // --trial 1 alone gives the same record (one thread, no run around it).
  const Outcome replay = Tracepick({"simulate", "--config", TinyConfig().string(), "--seed", "5", "--trial", "1"});
  ASSERT_EQ(replay.exit_code, 0) << replay.err;
  const auto replayed = Lines(replay.out);
  ASSERT_EQ(replayed.size(), 1u);
  const auto& original = trials[0]["trial"] == 1 ? trials[0] : trials[1];
  nlohmann::json a = original, b = replayed[0];
  a.erase("image");
  b.erase("image");
  EXPECT_EQ(a, b);
}

// A comma list runs each policy on the same trials into DIR/<policy>/ and compares them pair
// by pair in DIR/comparison.json.
TEST_F(SimulateCliTest, SeveralPoliciesAreComparedTrialByTrial) {
  const fs::path out = dir_ / "both";
  const Outcome run = Tracepick({"simulate", "--config", TinyConfig().string(), "--policy", "pen,analytic", "--trials",
                                 "2", "--seed", "5", "--out", out.string()});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  for (const char* policy : {"pen", "analytic"}) EXPECT_TRUE(fs::exists(out / policy / "trials.jsonl")) << policy;
  const auto comparison = nlohmann::json::parse(ReadWholeFile(out / "comparison.json"));
  ASSERT_EQ(comparison.size(), 1u);
  EXPECT_EQ(comparison[0]["a"], "pen");
  EXPECT_EQ(comparison[0]["b"], "analytic");
  EXPECT_EQ(comparison[0]["paired_trials"], 2);
  EXPECT_EQ(comparison[0]["both_succeeded"].get<int>() + comparison[0]["only_a"].get<int>() +
                comparison[0]["only_b"].get<int>() + comparison[0]["both_failed"].get<int>(),
            2);
  EXPECT_NE(run.out.find("pen vs analytic: "), std::string::npos) << run.out;
  EXPECT_NE(ReadWholeFile(out / "report.html").find("Paired comparison"), std::string::npos);
}

TEST_F(SimulateCliTest, ABadConfigFailsBeforeAnyTrial) {
  const fs::path config = dir_ / "bad.yaml";
  std::ofstream(config) << "scene: {parts_per_bin: 2, pools: 1}\n";
  const Outcome run = Tracepick({"simulate", "--config", config.string(), "--out", (dir_ / "x").string()});
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.err.find("scene.pools"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("unknown key"), std::string::npos) << run.err;
  EXPECT_FALSE(fs::exists(dir_ / "x" / "trials.jsonl"));
  const Outcome policy = Tracepick({"simulate", "--policy", "magic", "--out", (dir_ / "y").string()});
  EXPECT_EQ(policy.exit_code, 1);
  EXPECT_NE(policy.err.find("unknown policy 'magic'"), std::string::npos) << policy.err;
}
