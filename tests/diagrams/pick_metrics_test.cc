#include "tracepick/diagrams/pick_metrics.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>
#include <stdexcept>
#include <thread>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tracepick/common/random_generator.h"
#include "tracepick/systems/framework/testing/expect_throws.h"

namespace tracepick::diagrams {
namespace {

namespace fs = std::filesystem;

PickTrialRecord FullRecord() {
  PickTrialRecord r;
  r.trial = 41;
  r.seed = std::numeric_limits<std::uint64_t>::max();  // far above 2^53: a double would round it
  r.policy = "fcn";
  r.part = "flange \"A\" <1>";
  r.part_id = 7;
  r.picked_part_id = 9;
  r.gripper = "suction_M";
  r.success = false;
  r.cause = "wrong_part";
  r.message = "picked part 9, not 7\nsecond line";
  r.cycle_time_s = 0.1 + 0.2;  // 0.30000000000000004: needs all 17 digits
  r.attempts = 2;
  r.quality = 1.0 / 3.0;
  r.pen_point_R = Eigen::Vector3d(0.5, -1e-300, 1.0 / 7.0);
  r.predicted_point_R = Eigen::Vector3d(0.51, -0.02, 0.123456789012345678);
  r.true_point_R = Eigen::Vector3d(std::nextafter(0.5, 1.0), 0.0, -0.0);
  r.pen_pixel = Eigen::Vector2d(320.25, 240.0);
  r.predicted_pixel = Eigen::Vector2d(330.0, 250.5);
  r.phases = {{"touch", 0.5}, {"approach", 1.25}, {"grip", 0.3}, {"approach", 0.75}};
  r.image = "images/trial_000041.png";
  return r;
}

void ExpectSameRecord(const PickTrialRecord& a, const PickTrialRecord& b) {
  EXPECT_EQ(a.trial, b.trial);
  EXPECT_EQ(a.seed, b.seed);
  EXPECT_EQ(a.policy, b.policy);
  EXPECT_EQ(a.part, b.part);
  EXPECT_EQ(a.part_id, b.part_id);
  EXPECT_EQ(a.picked_part_id, b.picked_part_id);
  EXPECT_EQ(a.gripper, b.gripper);
  EXPECT_EQ(a.success, b.success);
  EXPECT_EQ(a.cause, b.cause);
  EXPECT_EQ(a.message, b.message);
  EXPECT_EQ(a.cycle_time_s, b.cycle_time_s);  // exact: doubles must round-trip
  EXPECT_EQ(a.attempts, b.attempts);
  EXPECT_EQ(a.quality, b.quality);
  EXPECT_EQ(a.pen_point_R, b.pen_point_R);
  EXPECT_EQ(a.predicted_point_R, b.predicted_point_R);
  EXPECT_EQ(a.true_point_R, b.true_point_R);
  EXPECT_EQ(a.pen_pixel, b.pen_pixel);
  EXPECT_EQ(a.predicted_pixel, b.predicted_pixel);
  EXPECT_EQ(a.phases, b.phases);
  EXPECT_EQ(a.image, b.image);
}

TEST(PickMetricsTest, RecordRoundTripsExactly) {
  const PickTrialRecord r = FullRecord();
  const std::string line = TrialRecordToJsonLine(r);
  EXPECT_EQ(line.find('\n'), std::string::npos) << "one line: the message's newline must be escaped";
  EXPECT_NE(line.find("\"seed\":18446744073709551615"), std::string::npos) << line;
  EXPECT_NE(line.find("\"phases\":[[\"touch\",0.5],[\"approach\",1.25],[\"grip\",0.3],[\"approach\",0.75]]"),
            std::string::npos)
      << line;
  EXPECT_EQ(line.rfind("{\"trial\":41,\"seed\":", 0), 0u) << "keys in the documented order: " << line;
  ExpectSameRecord(TrialRecordFromJson(line), r);
  // Seeds just above 2^53 are exact too.
  PickTrialRecord s = r;
  s.seed = (std::uint64_t{1} << 53) + 1;
  EXPECT_EQ(TrialRecordFromJson(TrialRecordToJsonLine(s)).seed, (std::uint64_t{1} << 53) + 1);
}

TEST(PickMetricsTest, RecordWithNoPointsWritesNulls) {
  PickTrialRecord r;
  r.policy = "pen";
  r.cause = "no_touch";
  const std::string line = TrialRecordToJsonLine(r);
  const auto j = nlohmann::json::parse(line);
  for (const char* key : {"pen_point", "predicted_point", "true_point", "pen_pixel", "predicted_pixel"}) {
    EXPECT_TRUE(j.at(key).is_null()) << key << " in " << line;
  }
  EXPECT_TRUE(j.at("phases").is_array());
  EXPECT_EQ(j.at("gripper"), "none");
  EXPECT_EQ(j.at("success"), false);
  ExpectSameRecord(TrialRecordFromJson(line), r);
}

TEST(PickMetricsTest, NonFiniteValuesAreRefusedNamingTheKey) {
  PickTrialRecord r = FullRecord();
  r.cycle_time_s = std::nan("");
  TRACEPICK_EXPECT_THROWS_MESSAGE(TrialRecordToJsonLine(r), std::invalid_argument, "trial 41: cycle_time_s");
  r = FullRecord();
  r.pen_pixel = Eigen::Vector2d(1.0, std::numeric_limits<double>::infinity());
  TRACEPICK_EXPECT_THROWS_MESSAGE(TrialRecordToJsonLine(r), std::invalid_argument, "pen_pixel");
  r = FullRecord();
  r.phases.emplace_back("place", std::nan(""));
  TRACEPICK_EXPECT_THROWS_MESSAGE(TrialRecordToJsonLine(r), std::invalid_argument, "phases.place");
}

TEST(PickMetricsTest, BadLinesNameTheKey) {
  const std::string good = TrialRecordToJsonLine(FullRecord());
  auto with = [&](const std::string& key, const nlohmann::json& value) {
    auto j = nlohmann::ordered_json::parse(good);
    if (value.is_discarded()) {
      j.erase(key);
    } else {
      j[key] = value;
    }
    return j.dump();
  };
  const auto missing = nlohmann::json(nlohmann::json::value_t::discarded);
  TRACEPICK_EXPECT_THROWS_MESSAGE(TrialRecordFromJson("{\"trial\": 1,"), std::runtime_error, "not valid JSON");
  TRACEPICK_EXPECT_THROWS_MESSAGE(TrialRecordFromJson("[1, 2]"), std::runtime_error, "expected a JSON object");
  TRACEPICK_EXPECT_THROWS_MESSAGE(TrialRecordFromJson(with("cause", missing)), std::runtime_error,
                                  "missing key 'cause'");
  TRACEPICK_EXPECT_THROWS_MESSAGE(TrialRecordFromJson(with("success", "yes")), std::runtime_error,
                                  "key 'success' must be true or false");
  TRACEPICK_EXPECT_THROWS_MESSAGE(TrialRecordFromJson(with("seed", -3)), std::runtime_error,
                                  "key 'seed' must be an unsigned integer, got integer -3");
  TRACEPICK_EXPECT_THROWS_MESSAGE(TrialRecordFromJson(with("seed", 1.5)), std::runtime_error, "key 'seed'");
  TRACEPICK_EXPECT_THROWS_MESSAGE(TrialRecordFromJson(with("trial", 2.5)), std::runtime_error,
                                  "key 'trial' must be an integer");
  TRACEPICK_EXPECT_THROWS_MESSAGE(TrialRecordFromJson(with("part_id", 1ll << 40)), std::runtime_error, "key 'part_id'");
  TRACEPICK_EXPECT_THROWS_MESSAGE(TrialRecordFromJson(with("cycle_time_s", "1.0")), std::runtime_error,
                                  "key 'cycle_time_s' must be a number");
  TRACEPICK_EXPECT_THROWS_MESSAGE(TrialRecordFromJson(with("pen_point", nlohmann::json::array({1, 2}))),
                                  std::runtime_error, "key 'pen_point' must be null or an array of 3 numbers");
  TRACEPICK_EXPECT_THROWS_MESSAGE(TrialRecordFromJson(with("phases", nlohmann::json::array({{"grip"}}))),
                                  std::runtime_error, "key 'phases' must be an array of [name, seconds] pairs");
}

// ------------------------------------------------------------------------------------ Summarize

PickTrialRecord Trial(std::int64_t i, const std::string& part, const std::string& gripper, bool success,
                      const std::string& cause, double cycle_time) {
  PickTrialRecord r;
  r.trial = i;
  r.seed = DeriveSeed(7, static_cast<std::uint64_t>(i));
  r.policy = "fcn";
  r.part = part;
  r.gripper = gripper;
  r.success = success;
  r.cause = success ? "ok" : cause;
  r.cycle_time_s = cycle_time;
  return r;
}

// 8 successes (4 x 3 s, 4 x 5 s) and 2 failures (10 s, 8 s): 50 s in all.
std::vector<PickTrialRecord> TenTrials() {
  return {Trial(0, "flange", "suction_M", true, "", 3.0), Trial(1, "flange", "suction_M", true, "", 3.0),
          Trial(2, "flange", "suction_M", true, "", 5.0), Trial(3, "flange", "jaw", true, "", 5.0),
          Trial(4, "flange", "suction_M", false, "seal_not_achieved", 10.0),
          Trial(5, "flange", "jaw", true, "", 3.0),     Trial(6, "shaft", "jaw", true, "", 3.0),
          Trial(7, "shaft", "suction_M", true, "", 5.0), Trial(8, "shaft", "suction_M", true, "", 5.0),
          Trial(9, "shaft", "none", false, "no_ik", 8.0)};
}

TEST(PickMetricsTest, SummarizeGivesTheManufacturingMetrics) {
  const PickSummary s = Summarize(TenTrials(), "fcn", 7, "1.2.3");
  EXPECT_EQ(s.policy, "fcn");
  EXPECT_EQ(s.seed, 7u);
  EXPECT_EQ(s.version, "1.2.3");
  EXPECT_EQ(s.trials, 10);
  EXPECT_EQ(s.successes, 8);
  EXPECT_DOUBLE_EQ(s.success_rate, 0.8);
  // Wilson 95 % for 8/10 (Newcombe 1998): [0.4902, 0.9433].
  EXPECT_NEAR(s.success_rate_ci95_lo, 0.4902, 1e-4);
  EXPECT_NEAR(s.success_rate_ci95_hi, 0.9433, 1e-4);
  EXPECT_DOUBLE_EQ(s.total_cycle_time_s, 50.0);
  EXPECT_DOUBLE_EQ(s.mpph, 576.0);  // 3600 x 8 / 50
  EXPECT_DOUBLE_EQ(s.mean_cycle_time_s, 5.0);
  EXPECT_DOUBLE_EQ(s.cycle_time_p50_s, 5.0);  // sorted 3 3 3 3 5 5 5 5 8 10: rank 5
  EXPECT_DOUBLE_EQ(s.cycle_time_p90_s, 8.0);  // rank 9
  EXPECT_DOUBLE_EQ(s.mtbf_picks, 4.0);        // 8 successes / 2 failures
  EXPECT_FALSE(s.mtbf_censored);
  ASSERT_TRUE(s.mttr_s.has_value());
  EXPECT_DOUBLE_EQ(*s.mttr_s, 9.0);  // (10 + 8) / 2
  ASSERT_EQ(s.per_part.size(), 2u);
  EXPECT_EQ(s.per_part.at("flange").trials, 6);
  EXPECT_EQ(s.per_part.at("flange").successes, 5);
  EXPECT_DOUBLE_EQ(s.per_part.at("flange").success_rate, 5.0 / 6.0);
  EXPECT_EQ(s.per_part.at("shaft").trials, 4);
  EXPECT_EQ(s.per_part.at("shaft").successes, 3);
  EXPECT_EQ(s.failures, (std::map<std::string, std::int64_t>{{"no_ik", 1}, {"seal_not_achieved", 1}}));
  EXPECT_EQ(s.grippers, (std::map<std::string, std::int64_t>{{"jaw", 3}, {"none", 1}, {"suction_M", 6}}));
  EXPECT_EQ(s.per_gripper.at("suction_M").successes, 5);
  EXPECT_DOUBLE_EQ(s.per_gripper.at("jaw").success_rate, 1.0);
  EXPECT_DOUBLE_EQ(s.per_gripper.at("none").success_rate, 0.0);
}

TEST(PickMetricsTest, NoFailureCensorsMtbfAndLeavesMttrEmpty) {
  std::vector<PickTrialRecord> records;
  for (int i = 0; i < 5; ++i) records.push_back(Trial(i, "flange", "jaw", true, "", 4.0));
  const PickSummary s = Summarize(records, "fcn", 7, "v");
  EXPECT_DOUBLE_EQ(s.mtbf_picks, 5.0);
  EXPECT_TRUE(s.mtbf_censored);
  EXPECT_FALSE(s.mttr_s.has_value());
  EXPECT_TRUE(s.failures.empty());
  EXPECT_DOUBLE_EQ(s.success_rate_ci95_hi, 1.0);
  EXPECT_DOUBLE_EQ(s.mpph, 900.0);
  const auto j = nlohmann::json::parse(SummaryToJson(s));
  EXPECT_TRUE(j.at("mttr_s").is_null());
  EXPECT_EQ(j.at("mtbf_censored"), true);
  EXPECT_TRUE(j.at("failures").is_object());
  EXPECT_TRUE(j.at("failures").empty());
}

TEST(PickMetricsTest, SummarizeRejectsBadRecords) {
  TRACEPICK_EXPECT_THROWS_MESSAGE(Summarize({}, "fcn", 7, "v"), std::invalid_argument, "no trial records");
  auto records = TenTrials();
  records[3].cycle_time_s = std::nan("");
  TRACEPICK_EXPECT_THROWS_MESSAGE(Summarize(records, "fcn", 7, "v"), std::invalid_argument,
                                  "trial 3 has cycle_time_s");
  records = TenTrials();
  records[2].cycle_time_s = -1.0;
  TRACEPICK_EXPECT_THROWS_MESSAGE(Summarize(records, "fcn", 7, "v"), std::invalid_argument, "trial 2");
  records = TenTrials();
  records[5].policy = "pen";
  TRACEPICK_EXPECT_THROWS_MESSAGE(Summarize(records, "fcn", 7, "v"), std::invalid_argument,
                                  "trial 5 has policy 'pen'");
  records = {Trial(0, "flange", "jaw", true, "", 0.0)};
  TRACEPICK_EXPECT_THROWS_MESSAGE(Summarize(records, "fcn", 7, "v"), std::invalid_argument, "MPPH would be infinite");
  // Failures only, all at 0 s: a valid run with MPPH 0.
  records = {Trial(0, "flange", "none", false, "camera_timeout", 0.0)};
  EXPECT_DOUBLE_EQ(Summarize(records, "fcn", 7, "v").mpph, 0.0);
}

TEST(PickMetricsTest, WilsonIntervalMatchesPublishedValues) {
  double lo = 0, hi = 0;
  WilsonScoreInterval(0, 10, 1.959963984540054, &lo, &hi);
  EXPECT_EQ(lo, 0.0);
  EXPECT_NEAR(hi, 0.2775, 1e-4);
  WilsonScoreInterval(500, 1000, 1.959963984540054, &lo, &hi);
  EXPECT_NEAR(lo, 0.4691, 1e-4);
  EXPECT_NEAR(hi, 0.5309, 1e-4);
  WilsonScoreInterval(0, 0, 1.96, &lo, &hi);
  EXPECT_EQ(lo, 0.0);
  EXPECT_EQ(hi, 1.0);
  TRACEPICK_EXPECT_THROWS_MESSAGE(WilsonScoreInterval(11, 10, 1.96, &lo, &hi), std::invalid_argument,
                                  "11 of 10");
}

TEST(PickMetricsTest, SummaryJsonHasTheContractKeysAndRoundTrips) {
  const PickSummary s = Summarize(TenTrials(), "fcn", 18446744073709551615ull, "1.2.3");
  const std::string text = SummaryToJson(s);
  EXPECT_NE(text.find("\n  \"trials\": 10,"), std::string::npos) << "2-space pretty print:\n" << text;
  const auto j = nlohmann::json::parse(text);
  for (const char* key : {"trials", "successes", "success_rate", "success_rate_ci95", "mpph", "mean_cycle_time_s",
                          "mtbf_picks", "per_part", "failures", "grippers", "policy", "seed", "version"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_EQ(j.at("seed").get<std::uint64_t>(), 18446744073709551615ull);
  EXPECT_EQ(j.at("success_rate_ci95").size(), 2u);
  EXPECT_EQ(j.at("per_part").at("shaft").at("successes"), 3);
  EXPECT_EQ(j.at("failures").at("no_ik"), 1);
  EXPECT_EQ(j.at("grippers").at("suction_M"), 6);
  EXPECT_DOUBLE_EQ(j.at("mpph").get<double>(), 576.0);

  const PickSummary back = SummaryFromJson(text);
  EXPECT_EQ(back.seed, s.seed);
  EXPECT_EQ(back.trials, s.trials);
  EXPECT_EQ(back.success_rate_ci95_lo, s.success_rate_ci95_lo);
  EXPECT_EQ(back.success_rate_ci95_hi, s.success_rate_ci95_hi);
  EXPECT_EQ(back.mttr_s, s.mttr_s);
  EXPECT_EQ(back.failures, s.failures);
  EXPECT_EQ(back.grippers, s.grippers);
  EXPECT_EQ(back.per_part.at("flange").successes, 5);
  EXPECT_EQ(back.per_gripper.at("jaw").trials, 3);
  EXPECT_EQ(SummaryToJson(back), text);

  auto broken = nlohmann::ordered_json::parse(text);
  broken.erase("mpph");
  TRACEPICK_EXPECT_THROWS_MESSAGE(SummaryFromJson(broken.dump()), std::runtime_error, "missing key 'mpph'");
  broken = nlohmann::ordered_json::parse(text);
  broken["per_part"]["shaft"]["trials"] = "four";
  TRACEPICK_EXPECT_THROWS_MESSAGE(SummaryFromJson(broken.dump()), std::runtime_error, "per_part.shaft");
  broken = nlohmann::ordered_json::parse(text);
  broken["success_rate_ci95"] = 0.5;
  TRACEPICK_EXPECT_THROWS_MESSAGE(SummaryFromJson(broken.dump()), std::runtime_error, "success_rate_ci95");
}

TEST(PickMetricsTest, TheSummarySaysWhatTheCycleWasAndOlderSummariesStillRead) {
  PickSummary s = Summarize(TenTrials(), "fcn", 3, "1.2.3");
  const std::string without = SummaryToJson(s);
  EXPECT_FALSE(nlohmann::json::parse(without).contains("scenario"));
  EXPECT_FALSE(SummaryFromJson(without).scenario.has_value());  // a summary from before the field
  s.scenario = PickScenario{true, 0.45, 0.32, "my.yaml"};
  const std::string text = SummaryToJson(s);
  const auto j = nlohmann::json::parse(text);
  EXPECT_EQ(j.at("scenario").at("touch_ahead"), true);
  EXPECT_DOUBLE_EQ(j.at("scenario").at("close_view_height_m").get<double>(), 0.32);
  EXPECT_EQ(j.at("scenario").at("config"), "my.yaml");
  const PickSummary back = SummaryFromJson(text);
  ASSERT_TRUE(back.scenario.has_value());
  EXPECT_TRUE(back.scenario->touch_ahead);
  EXPECT_DOUBLE_EQ(back.scenario->view_height_m, 0.45);
  EXPECT_EQ(SummaryToJson(back), text);
  auto broken = nlohmann::ordered_json::parse(text);
  broken["scenario"]["touch_ahead"] = "yes";
  TRACEPICK_EXPECT_THROWS_MESSAGE(SummaryFromJson(broken.dump()), std::runtime_error, "touch_ahead");
}

// ------------------------------------------------------------------------------------ TrialLog

class PickMetricsTrialLogTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::path(::testing::TempDir()) /
           ("tracepick_trial_log_" + std::string(info->name()) + "_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(dir_);
  }
  fs::path file() const { return dir_ / "trials.jsonl"; }
  std::string Contents() const {
    std::ifstream in(file(), std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
  }
  void AppendRaw(const std::string& text) const {
    std::ofstream out(file(), std::ios::binary | std::ios::app);
    out << text;
  }
  void WriteThree() const {
    TrialLog log(dir_, "fcn", 7);
    for (int i = 0; i < 3; ++i) log.Append(TenTrials()[i]);
  }

  fs::path dir_;
};

TEST_F(PickMetricsTrialLogTest, MissingFolderStartsEmptyAndRecordsResume) {
  {
    TrialLog log(dir_, "fcn", 7);
    EXPECT_TRUE(fs::is_directory(dir_));
    EXPECT_TRUE(log.resumed_records().empty());
    EXPECT_EQ(log.size(), 0);
    EXPECT_FALSE(log.Contains(0));
    log.Append(TenTrials()[0]);
    log.Append(TenTrials()[4]);
    EXPECT_TRUE(log.Contains(4));
    EXPECT_FALSE(log.Contains(3));
    EXPECT_FALSE(log.Contains(5));
    EXPECT_EQ(log.size(), 2);
    EXPECT_TRUE(log.resumed_records().empty()) << "appended records are on disk only";
    // Flushed at once: another reader sees both lines while the log is still open.
    EXPECT_EQ(ReadTrialsJsonl(file()).size(), 2u);
  }
  const std::string text = Contents();
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 2);
  EXPECT_EQ(text.back(), '\n');
  TrialLog resumed(dir_, "fcn", 7);
  ASSERT_EQ(resumed.resumed_records().size(), 2u);
  EXPECT_EQ(resumed.size(), 2);
  EXPECT_EQ(resumed.resumed_records()[1].trial, 4);
  EXPECT_EQ(resumed.resumed_records()[1].cause, "seal_not_achieved");
  EXPECT_TRUE(resumed.Contains(0));
  EXPECT_FALSE(resumed.Contains(1));
  EXPECT_FALSE(resumed.dropped_truncated_line());
  resumed.Append(TenTrials()[1]);
  EXPECT_EQ(resumed.size(), 3);
  EXPECT_EQ(resumed.resumed_records().size(), 2u);
  EXPECT_EQ(ReadTrialsJsonl(file()).size(), 3u);
}

TEST_F(PickMetricsTrialLogTest, EmptyFileHasNoRecords) {
  fs::create_directories(dir_);
  AppendRaw("");
  TrialLog log(dir_, "fcn", 7);
  EXPECT_TRUE(log.resumed_records().empty());
  EXPECT_TRUE(ReadTrialsJsonl(file()).empty());
}

TEST_F(PickMetricsTrialLogTest, ReadingAMissingFileNamesIt) {
  TRACEPICK_EXPECT_THROWS_MESSAGE(ReadTrialsJsonl(file()), std::runtime_error, "trials.jsonl");
}

TEST_F(PickMetricsTrialLogTest, TruncatedLastLineIsDroppedAndCutOff) {
  WriteThree();
  const std::string good = Contents();
  const std::string next = TrialRecordToJsonLine(TenTrials()[3]);
  AppendRaw(next.substr(0, next.size() / 2));  // a crash mid-write
  EXPECT_EQ(ReadTrialsJsonl(file()).size(), 3u) << "the reader skips it without changing the file";
  EXPECT_NE(Contents(), good);
  {
    TrialLog log(dir_, "fcn", 7);
    EXPECT_TRUE(log.dropped_truncated_line());
    EXPECT_EQ(log.resumed_records().size(), 3u);
    EXPECT_EQ(Contents(), good) << "cut back to the last complete line";
    log.Append(TenTrials()[3]);
  }
  EXPECT_EQ(Contents(), good + next + "\n");
  // A complete JSON object whose newline never made it is dropped too (its trial reruns).
  AppendRaw(TrialRecordToJsonLine(TenTrials()[4]));
  EXPECT_EQ(TrialLog(dir_, "fcn", 7).resumed_records().size(), 4u);
  // So is a last line that ends in a newline but does not parse.
  AppendRaw("{\"trial\": 5, \"se\n");
  TrialLog log(dir_, "fcn", 7);
  EXPECT_TRUE(log.dropped_truncated_line());
  EXPECT_EQ(log.resumed_records().size(), 4u);
  EXPECT_EQ(Contents(), good + next + "\n");
}

TEST_F(PickMetricsTrialLogTest, CorruptMiddleLineNamesFileAndLine) {
  WriteThree();
  std::string text = Contents();
  const size_t second = text.find('\n') + 1;
  text.replace(second, 12, "{oops garbage");
  std::ofstream(file(), std::ios::binary | std::ios::trunc) << text;
  const std::string where = file().string() + ":2: corrupt record";
  TRACEPICK_EXPECT_THROWS_MESSAGE(TrialLog(dir_, "fcn", 7), std::runtime_error, where);
  TRACEPICK_EXPECT_THROWS_MESSAGE(ReadTrialsJsonl(file()), std::runtime_error, where);
  EXPECT_EQ(Contents(), text) << "never repaired: only a last line is";
}

TEST_F(PickMetricsTrialLogTest, MissingKeyInTheMiddleNamesKeyAndLine) {
  WriteThree();
  std::string text = Contents();
  const size_t at = text.find("\"cause\"", text.find('\n'));
  text.replace(at, 7, "\"kause\"");
  std::ofstream(file(), std::ios::binary | std::ios::trunc) << text;
  TRACEPICK_EXPECT_THROWS_MESSAGE(TrialLog(dir_, "fcn", 7), std::runtime_error, ":2: corrupt record (trial record: missing key 'cause')");
}

TEST_F(PickMetricsTrialLogTest, DuplicateTrialIsAnError) {
  WriteThree();
  AppendRaw(TrialRecordToJsonLine(TenTrials()[1]) + "\n");
  TRACEPICK_EXPECT_THROWS_MESSAGE(TrialLog(dir_, "fcn", 7), std::runtime_error, ":4: trial 1 again (first on line 2)");
  fs::remove(file());
  TrialLog log(dir_, "fcn", 7);
  log.Append(TenTrials()[0]);
  TRACEPICK_EXPECT_THROWS_MESSAGE(log.Append(TenTrials()[0]), std::invalid_argument, "trial 0 is already in");
}

TEST_F(PickMetricsTrialLogTest, AnotherRunsFolderIsRefused) {
  WriteThree();
  TRACEPICK_EXPECT_THROWS_MESSAGE(TrialLog(dir_, "pen", 7), std::runtime_error,
                                  dir_.string() + " holds a run with policy fcn");
  TRACEPICK_EXPECT_THROWS_MESSAGE(TrialLog(dir_, "pen", 7), std::runtime_error, "not policy pen seed 7; use another --out");
  TRACEPICK_EXPECT_THROWS_MESSAGE(TrialLog(dir_, "fcn", 8), std::runtime_error,
                                  "holds a run with policy fcn and another seed");
  TRACEPICK_EXPECT_THROWS_MESSAGE(TrialLog(dir_, "fcn", 8), std::runtime_error, "use another --out");
  EXPECT_EQ(TrialLog(dir_, "fcn", 7).resumed_records().size(), 3u) << "the refusals changed nothing";

  TrialLog log(dir_, "fcn", 7);
  PickTrialRecord other = TenTrials()[5];
  other.seed = DeriveSeed(8, 5);
  TRACEPICK_EXPECT_THROWS_MESSAGE(log.Append(other), std::invalid_argument, "another seed");
  other = TenTrials()[5];
  other.policy = "analytic";
  TRACEPICK_EXPECT_THROWS_MESSAGE(log.Append(other), std::invalid_argument, "policy analytic");
}

TEST_F(PickMetricsTrialLogTest, OutputPathThatIsAFileIsRefused) {
  fs::create_directories(dir_.parent_path());
  std::ofstream(dir_) << "not a folder";
  TRACEPICK_EXPECT_THROWS_MESSAGE(TrialLog(dir_, "fcn", 7), std::runtime_error, "cannot create the output folder");
  fs::remove(dir_);
}

TEST_F(PickMetricsTrialLogTest, ConcurrentAppendsWriteWholeLines) {
  {
    TrialLog log(dir_, "fcn", 7);
    std::vector<std::thread> threads;
    for (int t = 0; t < 4; ++t) {
      threads.emplace_back([&log, t] {
        for (int k = 0; k < 25; ++k) {
          PickTrialRecord r = Trial(t * 25 + k, "flange", "jaw", k % 3 != 0, "no_ik", 1.0 + k);
          r.message = std::string(200, 'x');  // long lines make interleaving visible if it happened
          log.Append(r);
        }
      });
    }
    for (auto& thread : threads) thread.join();
    EXPECT_EQ(log.size(), 100);
  }
  const auto records = ReadTrialsJsonl(file());
  ASSERT_EQ(records.size(), 100u);
  std::set<std::int64_t> trials;
  for (const auto& r : records) trials.insert(r.trial);
  EXPECT_EQ(trials.size(), 100u);
  EXPECT_EQ(*trials.rbegin(), 99);
}

}  // namespace
}  // namespace tracepick::diagrams
