// End-to-end tests of `tracepick run` (build/apps/tracepick): the bullet plant for one tiny
// cycle, and the option and config errors that must come before anything connects or moves.
// The hardware plant itself runs against loopback peers in tests/hardware/pick_diagram_on_hardware_test.

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_fixture.h"
#include "tracepick/apps/tracepick/run_command.h"
#include "tracepick/systems/framework/testing/expect_throws.h"

namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

using Outcome = tracepick::testing::CliOutcome;
using tracepick::testing::ReadWholeFile;

class RunCliTest : public tracepick::testing::CliFixture {};

TEST_F(RunCliTest, HelpNamesEveryOption) {
  const Outcome run = Tracepick({"run", "--help"});
  EXPECT_EQ(run.exit_code, 0) << run.err;
  for (const char* word : {"--plant", "--config", "--policy", "--cycles", "--duration", "--record", "--out"})
    EXPECT_NE(run.out.find(word), std::string::npos) << word << " missing from:\n" << run.out;
}

TEST_F(RunCliTest, OneBulletCycleWritesItsRecord) {
  const fs::path out = dir_ / "run";
  const Outcome run = Tracepick({"run", "--plant", "bullet", "--cycles", "1", "--policy", "pen", "--out", out.string()});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("cycle 1: "), std::string::npos) << run.out;
  std::ifstream in(out / "trials.jsonl");
  std::vector<Json> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(Json::parse(line));
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_EQ(lines[0]["trial"], 0);
  EXPECT_EQ(lines[0]["policy"], "pen");
  EXPECT_GT(lines[0]["cycle_time_s"].get<double>(), 0.0);
  const Json summary = Json::parse(ReadWholeFile(out / "summary.json"));
  EXPECT_EQ(summary["trials"], 1);
}

TEST_F(RunCliTest, BadOptionsAreUsageErrors) {
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"run", "--plant", "moon"}, {"run", "--cycles", "0"}}) {
    const Outcome run = Tracepick(args);
    EXPECT_EQ(run.exit_code, 2) << args[1] << " " << args[2] << ": " << run.err;
  }
}

// In process (RunRun throws what main prints after "tracepick run: error: ", exit status 1):
// fast, and the messages are pinned exactly.
TEST_F(RunCliTest, ConfigMistakesFailBeforeAnythingConnects) {
  std::ostringstream out, err;
  auto run = [&](const std::string& plant, const std::string& config, const std::string& record = "") {
    tracepick::apps::RunOptions o;
    o.plant = plant;
    o.config = config;
    o.record = record;
    return tracepick::apps::RunRun(o, out, err);
  };
  TRACEPICK_EXPECT_THROWS_MESSAGE(run("hardware", ""), std::invalid_argument, "--config: --plant hardware needs the cell's cell.yaml");
  TRACEPICK_EXPECT_THROWS_MESSAGE(run("hardware", (dir_ / "nope.yaml").string()), std::invalid_argument,
                                  "nope.yaml: cannot open the cell config");
  // 192.0.2.1 is TEST-NET-1 (never routed): a connection attempt would hang until its timeout,
  // so these errors coming at once show nothing was tried.
  const std::string no_pen = Write("no_pen.yaml", "robot: {host: 192.0.2.1}\n");
  TRACEPICK_EXPECT_THROWS_MESSAGE(run("hardware", no_pen), std::invalid_argument,
                                  "no_pen.yaml: tracepen: missing (tracepick run needs a pen source");
  const std::string typo =
      Write("typo.yaml", "robot: {host: 192.0.2.1}\ntracepen: {source: replay, replay: p.csv, calibraton: c.json}\n");
  TRACEPICK_EXPECT_THROWS_MESSAGE(run("hardware", typo), std::invalid_argument, "typo.yaml: tracepen.calibraton: unknown key");
  const std::string no_files =
      Write("no_files.yaml", "robot: {host: 192.0.2.1}\ntracepen: {source: replay, replay: p.csv, calibration: c.json}\n");
  TRACEPICK_EXPECT_THROWS_MESSAGE(run("hardware", no_files), std::runtime_error, (dir_ / "c.json").string());  // next to cell.yaml
  const std::string bad_pick = Write("bad_pick.yaml", "robot: {host: 192.0.2.1}\npick_config: pick.yaml\n");
  Write("pick.yaml", "sequencer: {view_hight: 0.4}\n");
  TRACEPICK_EXPECT_THROWS_MESSAGE(run("hardware", bad_pick), std::invalid_argument, "view_hight");
  TRACEPICK_EXPECT_THROWS_MESSAGE(run("bullet", "", (dir_ / "ports.jsonl").string()), std::invalid_argument,
                                  "--record: only with --plant hardware or replay");
  EXPECT_EQ(out.str(), "");  // no cycle ran
}

TEST_F(RunCliTest, ReplayMistakesFailBeforeAnythingRuns) {
  std::ostringstream out, err;
  auto replay = [&](const std::string& config, const std::string& log, const std::string& plant = "replay") {
    tracepick::apps::RunOptions o;
    o.plant = plant;
    o.config = config;
    o.record_in = log;
    return tracepick::apps::RunRun(o, out, err);
  };
  const std::string cell = Write("cell.yaml", "robot: {host: 192.0.2.1}\ntracepen: {source: replay, replay: p.csv, calibration: c.json}\n");
  TRACEPICK_EXPECT_THROWS_MESSAGE(replay("", "ports.jsonl"), std::invalid_argument,
                                  "--config: --plant replay needs the recorded run's cell.yaml");
  TRACEPICK_EXPECT_THROWS_MESSAGE(replay(cell, ""), std::invalid_argument, "--record-in: --plant replay needs the run's --record log");
  TRACEPICK_EXPECT_THROWS_MESSAGE(replay(cell, (dir_ / "none.jsonl").string()), std::runtime_error,
                                  "none.jsonl: cannot open the port log");
  const std::string bad = Write("bad.jsonl", "{\"t\": 0}\n");
  TRACEPICK_EXPECT_THROWS_MESSAGE(replay(cell, bad), std::runtime_error, "bad.jsonl:1: missing field 'joint_position'");
  const std::string line =
      R"({"t": 0, "joint_position": [0,0,0,0,0,0], "joint_velocity": [0,0,0,0,0,0], "gripper_state": {"jaw_width_m": 0,)"
      R"( "jaw_force_n": 0, "object_detected": false, "vacuum_on": false, "sealed": false, "vacuum_level": 0, "pad": "L"},)"
      R"( "fault": {"active": false, "source": "", "message": "", "time": 0}})";
  const std::string good = Write("good.jsonl", line + "\n");
  {
    tracepick::apps::RunOptions o;
    o.plant = "replay";
    o.config = cell;
    o.record_in = good;
    o.record = good;
    TRACEPICK_EXPECT_THROWS_MESSAGE(tracepick::apps::RunRun(o, out, err), std::invalid_argument,
                                    "is the --record-in log being replayed");
  }
  // A replay without the run's depth recording would run the diagram blind.
  TRACEPICK_EXPECT_THROWS_MESSAGE(replay(cell, good), std::invalid_argument,
                                  "camera.type is none: a replay needs the run's depth recording");
  TRACEPICK_EXPECT_THROWS_MESSAGE(replay("", "x.jsonl", "bullet"), std::invalid_argument, "--record-in: only with --plant replay");
  TRACEPICK_EXPECT_THROWS_MESSAGE(replay(cell, "x.jsonl", "hardware"), std::invalid_argument,
                                  "--record-in: only with --plant replay");
  EXPECT_EQ(out.str(), "");
}

}  // namespace
