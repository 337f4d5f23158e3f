#include "tracepick/diagrams/pick_metrics.h"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "tracepick/common/random_generator.h"

namespace tracepick::diagrams {
namespace {

namespace fs = std::filesystem;
// ordered_json keeps the keys in the order written, so lines and summaries read naturally.
using Json = nlohmann::ordered_json;

constexpr double kZ95 = 1.959963984540054;

// ----------------------------------------------------------------------------- writing helpers

double Finite(double value, const std::string& where) {
  if (!std::isfinite(value)) {
    throw std::invalid_argument(where + " is " + std::to_string(value) + ": JSON has no NaN or infinity");
  }
  return value;
}

template <int N>
Json OptionalVector(const std::optional<Eigen::Matrix<double, N, 1>>& v, const std::string& where) {
  if (!v) return nullptr;
  Json array = Json::array();
  for (int i = 0; i < N; ++i) array.push_back(Finite((*v)(i), where));
  return array;
}

std::string Dump(const Json& json, int indent) {
  // Part names come from user YAML and messages from exceptions: never let a stray byte that is
  // not UTF-8 abort the run, write U+FFFD instead.
  return json.dump(indent, ' ', false, nlohmann::json::error_handler_t::replace);
}

// ----------------------------------------------------------------------------- reading helpers

std::string TypeName(const Json& v) {
  if (v.is_number_unsigned()) return "unsigned integer " + v.dump();
  if (v.is_number_integer()) return "integer " + v.dump();
  if (v.is_number_float()) return "number " + v.dump();
  std::string text = v.dump();
  if (text.size() > 40) text = text.substr(0, 37) + "...";
  return std::string(v.type_name()) + " " + text;
}

const Json& Get(const Json& object, const std::string& key, const std::string& what) {
  const auto it = object.find(key);
  if (it == object.end()) throw std::runtime_error(what + ": missing key '" + key + "'");
  return *it;
}

[[noreturn]] void WrongType(const std::string& what, const std::string& key, const std::string& expected,
                            const Json& v) {
  throw std::runtime_error(what + ": key '" + key + "' must be " + expected + ", got " + TypeName(v));
}

std::string GetString(const Json& o, const std::string& key, const std::string& what) {
  const Json& v = Get(o, key, what);
  if (!v.is_string()) WrongType(what, key, "a string", v);
  return v.get<std::string>();
}

bool GetBool(const Json& o, const std::string& key, const std::string& what) {
  const Json& v = Get(o, key, what);
  if (!v.is_boolean()) WrongType(what, key, "true or false", v);
  return v.get<bool>();
}

double NumberValue(const Json& v, const std::string& what, const std::string& key) {
  if (!v.is_number()) WrongType(what, key, "a number", v);
  return v.get<double>();
}

double GetDouble(const Json& o, const std::string& key, const std::string& what) {
  return NumberValue(Get(o, key, what), what, key);
}

std::int64_t GetInt(const Json& o, const std::string& key, const std::string& what, std::int64_t lo,
                    std::int64_t hi) {
  const Json& v = Get(o, key, what);
  if (!v.is_number_integer()) WrongType(what, key, "an integer", v);
  if (v.is_number_unsigned() && v.get<std::uint64_t>() > static_cast<std::uint64_t>(hi)) {
    WrongType(what, key, "an integer <= " + std::to_string(hi), v);
  }
  const std::int64_t value = v.get<std::int64_t>();
  if (value < lo || value > hi) {
    WrongType(what, key, "an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]", v);
  }
  return value;
}

std::uint64_t GetUnsigned(const Json& o, const std::string& key, const std::string& what) {
  const Json& v = Get(o, key, what);
  // nlohmann parses every non-negative integer literal as unsigned, up to 2^64 - 1 exactly.
  if (!v.is_number_unsigned()) WrongType(what, key, "an unsigned integer", v);
  return v.get<std::uint64_t>();
}

template <int N>
std::optional<Eigen::Matrix<double, N, 1>> GetOptionalVector(const Json& o, const std::string& key,
                                                             const std::string& what) {
  const Json& v = Get(o, key, what);
  if (v.is_null()) return std::nullopt;
  const std::string expected = "null or an array of " + std::to_string(N) + " numbers";
  if (!v.is_array() || v.size() != static_cast<size_t>(N)) WrongType(what, key, expected, v);
  Eigen::Matrix<double, N, 1> out;
  for (int i = 0; i < N; ++i) {
    if (!v[i].is_number()) WrongType(what, key, expected, v);
    out(i) = v[i].get<double>();
  }
  return out;
}

Json ParseJson(const std::string& text, const std::string& what) {
  try {
    return Json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw std::runtime_error(what + ": not valid JSON (" + e.what() + ")");
  }
}

// ----------------------------------------------------------------------------- trials.jsonl files

struct ParsedLog {
  std::vector<PickTrialRecord> records;
  std::vector<int> lines;     // 1-based line number of each record
  std::uintmax_t good_end{0}; // bytes up to and including the last complete, good line
  bool dropped_last{false};   // a truncated or unparsable last line was skipped
};

std::string ReadWhole(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open " + file.string() + ": " + std::strerror(errno));
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw std::runtime_error("cannot read " + file.string());
  return text.str();
}

bool Blank(const std::string& s) {
  return std::all_of(s.begin(), s.end(), [](char c) { return c == ' ' || c == '\t' || c == '\r'; });
}

ParsedLog ParseLog(const std::string& content, const fs::path& file) {
  ParsedLog log;
  std::map<std::int64_t, int> line_of;
  size_t pos = 0;
  int line_no = 0;
  while (pos < content.size()) {
    const size_t newline = content.find('\n', pos);
    const bool complete = newline != std::string::npos;
    const size_t end = complete ? newline : content.size();
    const size_t next = complete ? newline + 1 : content.size();
    const std::string text = content.substr(pos, end - pos);
    const bool last = next >= content.size();
    ++line_no;
    pos = next;
    if (Blank(text)) {
      if (complete) log.good_end = next;
      continue;
    }
    // A line without its newline was cut by a crash mid-write, even if it parses: drop it (the
    // trial is rerun, identically, from its seed).
    if (!complete) {
      log.dropped_last = true;
      break;
    }
    PickTrialRecord record;
    try {
      record = TrialRecordFromJson(text);
    } catch (const std::runtime_error& e) {
      if (last) {
        log.dropped_last = true;
        break;
      }
      throw std::runtime_error(file.string() + ":" + std::to_string(line_no) + ": corrupt record (" + e.what() +
                               "); only a truncated last line is repaired on resume");
    }
    if (const auto it = line_of.find(record.trial); it != line_of.end()) {
      throw std::runtime_error(file.string() + ":" + std::to_string(line_no) + ": trial " +
                               std::to_string(record.trial) + " again (first on line " + std::to_string(it->second) +
                               ")");
    }
    line_of[record.trial] = line_no;
    log.records.push_back(std::move(record));
    log.lines.push_back(line_no);
    log.good_end = next;
  }
  return log;
}

// ----------------------------------------------------------------------------- statistics

double NearestRank(std::vector<double> values, double p) {
  std::sort(values.begin(), values.end());
  const double rank = std::ceil(p / 100.0 * static_cast<double>(values.size()));
  const size_t index = rank < 1.0 ? 0 : static_cast<size_t>(rank) - 1;
  return values[std::min(index, values.size() - 1)];
}

double Rate(std::int64_t successes, std::int64_t trials) {
  return trials > 0 ? static_cast<double>(successes) / static_cast<double>(trials) : 0.0;
}

Json RateJson(const RateStats& s) {
  Json j = Json::object();
  j["trials"] = s.trials;
  j["successes"] = s.successes;
  j["success_rate"] = Finite(s.success_rate, "success_rate");
  return j;
}

std::map<std::string, RateStats> RateMap(const Json& o, const std::string& key, const std::string& what) {
  const Json& v = Get(o, key, what);
  if (!v.is_object()) WrongType(what, key, "an object", v);
  std::map<std::string, RateStats> out;
  for (auto it = v.begin(); it != v.end(); ++it) {
    const std::string sub = what + " " + key + "." + it.key();
    if (!it->is_object()) WrongType(what, key + "." + it.key(), "an object", *it);
    RateStats s;
    s.trials = GetInt(*it, "trials", sub, 0, std::numeric_limits<std::int64_t>::max());
    s.successes = GetInt(*it, "successes", sub, 0, s.trials);
    s.success_rate = GetDouble(*it, "success_rate", sub);
    out[it.key()] = s;
  }
  return out;
}

std::map<std::string, std::int64_t> CountMap(const Json& o, const std::string& key, const std::string& what) {
  const Json& v = Get(o, key, what);
  if (!v.is_object()) WrongType(what, key, "an object", v);
  std::map<std::string, std::int64_t> out;
  for (auto it = v.begin(); it != v.end(); ++it) {
    out[it.key()] = GetInt(v, it.key(), what + " " + key, 0, std::numeric_limits<std::int64_t>::max());
  }
  return out;
}

}  // namespace

// ============================================================================= records

std::string TrialRecordToJsonLine(const PickTrialRecord& r) {
  const std::string where = "trial " + std::to_string(r.trial) + ": ";
  Json j = Json::object();
  j["trial"] = r.trial;
  j["seed"] = r.seed;  // stays an unsigned integer in the text: exact beyond 2^53
  j["policy"] = r.policy;
  j["part"] = r.part;
  j["part_id"] = r.part_id;
  j["picked_part_id"] = r.picked_part_id;
  j["gripper"] = r.gripper;
  j["success"] = r.success;
  j["cause"] = r.cause;
  j["message"] = r.message;
  j["cycle_time_s"] = Finite(r.cycle_time_s, where + "cycle_time_s");
  j["attempts"] = r.attempts;
  j["quality"] = Finite(r.quality, where + "quality");
  j["pen_point"] = OptionalVector<3>(r.pen_point_R, where + "pen_point");
  j["predicted_point"] = OptionalVector<3>(r.predicted_point_R, where + "predicted_point");
  j["true_point"] = OptionalVector<3>(r.true_point_R, where + "true_point");
  j["pen_pixel"] = OptionalVector<2>(r.pen_pixel, where + "pen_pixel");
  j["predicted_pixel"] = OptionalVector<2>(r.predicted_pixel, where + "predicted_pixel");
  Json phases = Json::array();
  for (const auto& [name, seconds] : r.phases) {
    phases.push_back(Json::array({name, Finite(seconds, where + "phases." + name)}));
  }
  j["phases"] = std::move(phases);
  j["image"] = r.image;
  return Dump(j, -1);
}

PickTrialRecord TrialRecordFromJson(const std::string& line) {
  const std::string what = "trial record";
  const Json j = ParseJson(line, what);
  if (!j.is_object()) throw std::runtime_error(what + ": expected a JSON object, got " + TypeName(j));
  constexpr std::int64_t kInt64Max = std::numeric_limits<std::int64_t>::max();
  constexpr std::int64_t kInt32Max = std::numeric_limits<std::int32_t>::max();
  PickTrialRecord r;
  r.trial = GetInt(j, "trial", what, 0, kInt64Max);
  r.seed = GetUnsigned(j, "seed", what);
  r.policy = GetString(j, "policy", what);
  r.part = GetString(j, "part", what);
  r.part_id = static_cast<std::int32_t>(GetInt(j, "part_id", what, std::numeric_limits<std::int32_t>::min(), kInt32Max));
  r.picked_part_id =
      static_cast<std::int32_t>(GetInt(j, "picked_part_id", what, std::numeric_limits<std::int32_t>::min(), kInt32Max));
  r.gripper = GetString(j, "gripper", what);
  r.success = GetBool(j, "success", what);
  r.cause = GetString(j, "cause", what);
  r.message = GetString(j, "message", what);
  r.cycle_time_s = GetDouble(j, "cycle_time_s", what);
  r.attempts = static_cast<int>(GetInt(j, "attempts", what, 0, kInt32Max));
  r.quality = GetDouble(j, "quality", what);
  r.pen_point_R = GetOptionalVector<3>(j, "pen_point", what);
  r.predicted_point_R = GetOptionalVector<3>(j, "predicted_point", what);
  r.true_point_R = GetOptionalVector<3>(j, "true_point", what);
  r.pen_pixel = GetOptionalVector<2>(j, "pen_pixel", what);
  r.predicted_pixel = GetOptionalVector<2>(j, "predicted_pixel", what);
  const Json& phases = Get(j, "phases", what);
  const std::string phase_type = "an array of [name, seconds] pairs";
  if (!phases.is_array()) WrongType(what, "phases", phase_type, phases);
  for (const Json& p : phases) {
    if (!p.is_array() || p.size() != 2 || !p[0].is_string() || !p[1].is_number()) {
      WrongType(what, "phases", phase_type, p);
    }
    r.phases.emplace_back(p[0].get<std::string>(), p[1].get<double>());
  }
  r.image = GetString(j, "image", what);
  return r;
}

std::vector<PickTrialRecord> ReadTrialsJsonl(const std::filesystem::path& file) {
  return ParseLog(ReadWhole(file), file).records;
}

// ============================================================================= TrialLog

TrialLog::TrialLog(const std::filesystem::path& dir, const std::string& policy, std::uint64_t base_seed)
    : dir_(dir), path_(dir / "trials.jsonl"), policy_(policy), base_seed_(base_seed) {
  std::error_code error;
  fs::create_directories(dir_, error);
  if (error || !fs::is_directory(dir_)) {
    throw std::runtime_error("cannot create the output folder " + dir_.string() +
                             (error ? ": " + error.message() : ": a file of that name exists"));
  }
  if (fs::exists(path_)) {
    ParsedLog log = ParseLog(ReadWhole(path_), path_);
    for (size_t i = 0; i < log.records.size(); ++i) {
      CheckBelongs(log.records[i], path_.string() + ":" + std::to_string(log.lines[i]));
    }
    if (log.dropped_last) {
      fs::resize_file(path_, log.good_end, error);
      if (error) throw std::runtime_error("cannot truncate " + path_.string() + ": " + error.message());
      dropped_truncated_line_ = true;
    }
    resumed_ = std::move(log.records);
    for (const auto& r : resumed_) MarkDone(r.trial);
  }
  file_ = std::fopen(path_.c_str(), "ab");
  if (file_ == nullptr) throw std::runtime_error("cannot open " + path_.string() + " for appending: " + std::strerror(errno));
}

TrialLog::~TrialLog() {
  if (file_ != nullptr) std::fclose(file_);
}

void TrialLog::CheckBelongs(const PickTrialRecord& r, const std::string& where) const {
  if (r.policy != policy_) {
    throw std::runtime_error(dir_.string() + " holds a run with policy " + r.policy + " (" + where + ", trial " +
                             std::to_string(r.trial) + "), not policy " + policy_ + " seed " +
                             std::to_string(base_seed_) + "; use another --out");
  }
  if (r.trial < 0) throw std::runtime_error(where + ": negative trial " + std::to_string(r.trial));
  const std::uint64_t expected = DeriveSeed(base_seed_, static_cast<std::uint64_t>(r.trial));
  if (r.seed != expected) {
    throw std::runtime_error(dir_.string() + " holds a run with policy " + r.policy + " and another seed (" + where +
                             ": trial " + std::to_string(r.trial) + " has seed " + std::to_string(r.seed) +
                             ", --seed " + std::to_string(base_seed_) + " gives " + std::to_string(expected) +
                             "); use another --out");
  }
}

bool TrialLog::Contains(std::int64_t trial) const {
  std::lock_guard<std::mutex> lock(mutex_);
  return trial >= 0 && trial < static_cast<std::int64_t>(done_.size()) && done_[static_cast<size_t>(trial)];
}

std::int64_t TrialLog::size() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return size_;
}

void TrialLog::MarkDone(std::int64_t trial) {
  if (trial >= static_cast<std::int64_t>(done_.size())) done_.resize(static_cast<size_t>(trial) + 1, false);
  done_[static_cast<size_t>(trial)] = true;
  ++size_;
}

void TrialLog::Append(const PickTrialRecord& record) {
  const std::string line = TrialRecordToJsonLine(record) + "\n";
  std::lock_guard<std::mutex> lock(mutex_);
  try {
    CheckBelongs(record, "new record");
  } catch (const std::runtime_error& e) {
    throw std::invalid_argument(std::string("TrialLog::Append: ") + e.what());
  }
  if (record.trial < static_cast<std::int64_t>(done_.size()) && done_[static_cast<size_t>(record.trial)]) {
    throw std::invalid_argument("TrialLog::Append: trial " + std::to_string(record.trial) + " is already in " +
                                path_.string());
  }
  // One fwrite of the whole line, then flush to the kernel and to the disk: a crash leaves at
  // most this line half-written, which the next open drops.
  if (std::fwrite(line.data(), 1, line.size(), file_) != line.size() || std::fflush(file_) != 0 ||
      ::fsync(::fileno(file_)) != 0) {
    throw std::runtime_error("cannot write to " + path_.string() + ": " + std::strerror(errno));
  }
  MarkDone(record.trial);
}

// ============================================================================= summary

void WilsonScoreInterval(std::int64_t successes, std::int64_t trials, double z, double* lo, double* hi) {
  if (trials < 0 || successes < 0 || successes > trials) {
    throw std::invalid_argument("WilsonScoreInterval: need 0 <= successes <= trials, got " + std::to_string(successes) +
                                " of " + std::to_string(trials));
  }
  if (!(z > 0.0) || !std::isfinite(z)) throw std::invalid_argument("WilsonScoreInterval: z must be positive");
  if (trials == 0) {
    *lo = 0.0;
    *hi = 1.0;
    return;
  }
  const double n = static_cast<double>(trials);
  const double p = static_cast<double>(successes) / n;
  const double z2 = z * z;
  const double denominator = 1.0 + z2 / n;
  const double center = (p + z2 / (2.0 * n)) / denominator;
  const double half = z / denominator * std::sqrt(p * (1.0 - p) / n + z2 / (4.0 * n * n));
  // At 0 or all successes the bound is exactly 0 or 1; the formula reaches it only up to round-off.
  *lo = successes == 0 ? 0.0 : std::max(0.0, center - half);
  *hi = successes == trials ? 1.0 : std::min(1.0, center + half);
}

PickSummary Summarize(const std::vector<PickTrialRecord>& records, const std::string& policy, std::uint64_t seed,
                      const std::string& version) {
  if (records.empty()) throw std::invalid_argument("Summarize: no trial records (policy " + policy + ")");
  PickSummary s;
  s.policy = policy;
  s.seed = seed;
  s.version = version;
  std::vector<double> times;
  times.reserve(records.size());
  double failed_time = 0.0;
  for (const PickTrialRecord& r : records) {
    if (r.policy != policy) {
      throw std::invalid_argument("Summarize: trial " + std::to_string(r.trial) + " has policy '" + r.policy +
                                  "', not '" + policy + "'");
    }
    if (!std::isfinite(r.cycle_time_s) || r.cycle_time_s < 0.0) {
      throw std::invalid_argument("Summarize: trial " + std::to_string(r.trial) + " has cycle_time_s " +
                                  std::to_string(r.cycle_time_s) + " (need a finite value >= 0)");
    }
    ++s.trials;
    times.push_back(r.cycle_time_s);
    s.total_cycle_time_s += r.cycle_time_s;
    RateStats& part = s.per_part[r.part];
    RateStats& gripper = s.per_gripper[r.gripper];
    ++part.trials;
    ++gripper.trials;
    ++s.grippers[r.gripper];
    if (r.success) {
      ++s.successes;
      ++part.successes;
      ++gripper.successes;
    } else {
      ++s.failures[r.cause];
      failed_time += r.cycle_time_s;
    }
  }
  for (auto* map : {&s.per_part, &s.per_gripper}) {
    for (auto& [name, stats] : *map) stats.success_rate = Rate(stats.successes, stats.trials);
  }
  const std::int64_t failures = s.trials - s.successes;
  s.success_rate = Rate(s.successes, s.trials);
  WilsonScoreInterval(s.successes, s.trials, kZ95, &s.success_rate_ci95_lo, &s.success_rate_ci95_hi);
  if (s.total_cycle_time_s > 0.0) {
    s.mpph = 3600.0 * static_cast<double>(s.successes) / s.total_cycle_time_s;
  } else if (s.successes > 0) {
    throw std::invalid_argument("Summarize: " + std::to_string(s.successes) +
                                " successful trials took 0 s in total: MPPH would be infinite");
  }
  s.mean_cycle_time_s = s.total_cycle_time_s / static_cast<double>(s.trials);
  s.cycle_time_p50_s = NearestRank(times, 50.0);
  s.cycle_time_p90_s = NearestRank(times, 90.0);
  if (failures > 0) {
    s.mtbf_picks = static_cast<double>(s.successes) / static_cast<double>(failures);
    s.mttr_s = failed_time / static_cast<double>(failures);
  } else {
    s.mtbf_picks = static_cast<double>(s.successes);
    s.mtbf_censored = true;
  }
  return s;
}

std::string SummaryToJson(const PickSummary& s) {
  Json j = Json::object();
  j["policy"] = s.policy;
  j["seed"] = s.seed;
  j["version"] = s.version;
  j["trials"] = s.trials;
  j["successes"] = s.successes;
  j["success_rate"] = Finite(s.success_rate, "summary success_rate");
  j["success_rate_ci95"] = Json::array({Finite(s.success_rate_ci95_lo, "summary success_rate_ci95[0]"),
                                        Finite(s.success_rate_ci95_hi, "summary success_rate_ci95[1]")});
  j["mpph"] = Finite(s.mpph, "summary mpph");
  j["mean_cycle_time_s"] = Finite(s.mean_cycle_time_s, "summary mean_cycle_time_s");
  j["cycle_time_p50_s"] = Finite(s.cycle_time_p50_s, "summary cycle_time_p50_s");
  j["cycle_time_p90_s"] = Finite(s.cycle_time_p90_s, "summary cycle_time_p90_s");
  j["total_cycle_time_s"] = Finite(s.total_cycle_time_s, "summary total_cycle_time_s");
  j["mtbf_picks"] = Finite(s.mtbf_picks, "summary mtbf_picks");
  j["mtbf_censored"] = s.mtbf_censored;
  j["mttr_s"] = s.mttr_s ? Json(Finite(*s.mttr_s, "summary mttr_s")) : Json(nullptr);
  Json per_part = Json::object();
  for (const auto& [name, stats] : s.per_part) per_part[name] = RateJson(stats);
  j["per_part"] = std::move(per_part);
  Json failures = Json::object();
  for (const auto& [cause, count] : s.failures) failures[cause] = count;
  j["failures"] = std::move(failures);
  Json grippers = Json::object();
  for (const auto& [name, count] : s.grippers) grippers[name] = count;
  j["grippers"] = std::move(grippers);
  Json per_gripper = Json::object();
  for (const auto& [name, stats] : s.per_gripper) per_gripper[name] = RateJson(stats);
  j["per_gripper"] = std::move(per_gripper);
  if (s.scenario) {
    j["scenario"] = Json{{"touch_ahead", s.scenario->touch_ahead},
                         {"view_height_m", Finite(s.scenario->view_height_m, "summary scenario.view_height_m")},
                         {"close_view_height_m",
                          Finite(s.scenario->close_view_height_m, "summary scenario.close_view_height_m")},
                         {"config", s.scenario->config}};
  }
  return Dump(j, 2);
}

PickSummary SummaryFromJson(const std::string& text) {
  const std::string what = "summary";
  const Json j = ParseJson(text, what);
  if (!j.is_object()) throw std::runtime_error(what + ": expected a JSON object, got " + TypeName(j));
  constexpr std::int64_t kMax = std::numeric_limits<std::int64_t>::max();
  PickSummary s;
  s.policy = GetString(j, "policy", what);
  s.seed = GetUnsigned(j, "seed", what);
  s.version = GetString(j, "version", what);
  s.trials = GetInt(j, "trials", what, 0, kMax);
  s.successes = GetInt(j, "successes", what, 0, s.trials);
  s.success_rate = GetDouble(j, "success_rate", what);
  const Json& ci = Get(j, "success_rate_ci95", what);
  if (!ci.is_array() || ci.size() != 2 || !ci[0].is_number() || !ci[1].is_number()) {
    WrongType(what, "success_rate_ci95", "an array [lo, hi] of numbers", ci);
  }
  s.success_rate_ci95_lo = ci[0].get<double>();
  s.success_rate_ci95_hi = ci[1].get<double>();
  s.mpph = GetDouble(j, "mpph", what);
  s.mean_cycle_time_s = GetDouble(j, "mean_cycle_time_s", what);
  s.cycle_time_p50_s = GetDouble(j, "cycle_time_p50_s", what);
  s.cycle_time_p90_s = GetDouble(j, "cycle_time_p90_s", what);
  s.total_cycle_time_s = GetDouble(j, "total_cycle_time_s", what);
  s.mtbf_picks = GetDouble(j, "mtbf_picks", what);
  s.mtbf_censored = GetBool(j, "mtbf_censored", what);
  const Json& mttr = Get(j, "mttr_s", what);
  if (!mttr.is_null()) s.mttr_s = NumberValue(mttr, what, "mttr_s");
  s.per_part = RateMap(j, "per_part", what);
  s.failures = CountMap(j, "failures", what);
  s.grippers = CountMap(j, "grippers", what);
  s.per_gripper = RateMap(j, "per_gripper", what);
  if (j.contains("scenario")) {
    const Json& scenario = j["scenario"];
    const std::string where = what + " scenario";
    if (!scenario.is_object()) WrongType(what, "scenario", "an object", scenario);
    PickScenario sc;
    sc.touch_ahead = GetBool(scenario, "touch_ahead", where);
    sc.view_height_m = GetDouble(scenario, "view_height_m", where);
    sc.close_view_height_m = GetDouble(scenario, "close_view_height_m", where);
    sc.config = GetString(scenario, "config", where);
    s.scenario = sc;
  }
  return s;
}

}  // namespace tracepick::diagrams
