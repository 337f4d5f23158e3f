#include "tracepick/systems/tracepen/replay_pen_source.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

namespace tracepick::tracepen {
namespace {

[[noreturn]] void Fail(const std::string& where, const std::string& what) { throw std::runtime_error(where + ": " + what); }

Eigen::Quaterniond CheckedQuaternion(const std::string& where, double w, double x, double y, double z) {
  const Eigen::Quaterniond q(w, x, y, z);
  if (!q.coeffs().allFinite() || std::abs(q.norm() - 1.0) > 1e-3) {
    std::ostringstream s;
    s << "quaternion (w, x, y, z) = (" << w << ", " << x << ", " << y << ", " << z << ") is not a unit quaternion";
    Fail(where, s.str());
  }
  return q.normalized();
}

PenSample MakeSample(const std::string& where, double t, const Eigen::Vector3d& p, const Eigen::Quaterniond& q,
                     bool button, bool valid) {
  if (!std::isfinite(t)) Fail(where, "time is not finite");
  if (!p.allFinite()) Fail(where, "position is not finite");
  PenSample s;
  s.time = t;
  s.X_PT = Eigen::Isometry3d::Identity();
  s.X_PT.linear() = q.toRotationMatrix();
  s.X_PT.translation() = p;
  s.button = button;
  s.valid = valid;
  return s;
}

double ParseNumber(const std::string& where, const std::string& field, const std::string& cell) {
  size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(cell, &used);
  } catch (const std::exception&) {
    used = std::string::npos;
  }
  if (used != cell.size() || cell.empty() || !std::isfinite(v)) Fail(where, "field '" + field + "' = '" + cell + "' is not a finite number");
  return v;
}

}  // namespace

std::vector<PenSample> ReadPenRecording(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open the pen recording");
  std::vector<PenSample> samples;
  std::string line;
  int line_no = 0;
  bool json = false, decided = false;
  std::map<std::string, int> columns;
  while (std::getline(in, line)) {
    ++line_no;
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    const std::string where = path + ":" + std::to_string(line_no);
    if (!decided) {
      decided = true;
      json = line[first] == '{';
      if (!json) {
        std::istringstream s(line);
        std::string cell;
        int i = 0;
        while (std::getline(s, cell, ',')) {
          cell.erase(0, cell.find_first_not_of(" \t\r"));
          cell.erase(cell.find_last_not_of(" \t\r") + 1);
          columns[cell] = i++;
        }
        for (const char* c : {"t", "x", "y", "z", "qw", "qx", "qy", "qz"}) {
          if (!columns.count(c)) Fail(where, std::string("the CSV header has no column '") + c + "' (need t,x,y,z,qw,qx,qy,qz)");
        }
        continue;
      }
    }
    PenSample sample;
    if (json) {
      nlohmann::json j;
      try {
        j = nlohmann::json::parse(line);
      } catch (const std::exception& e) {
        Fail(where, std::string("not a JSON object: ") + e.what());
      }
      const auto number = [&](const nlohmann::json& v, const std::string& name) {
        if (!v.is_number()) Fail(where, "field '" + name + "' must be a number");
        return v.get<double>();
      };
      if (!j.contains("t")) Fail(where, "missing field 't'");
      if (!j.contains("p") || !j["p"].is_array() || j["p"].size() != 3) Fail(where, "field 'p' must be [x, y, z]");
      if (!j.contains("q") || !j["q"].is_array() || j["q"].size() != 4) Fail(where, "field 'q' must be [w, x, y, z]");
      const Eigen::Vector3d p(number(j["p"][0], "p"), number(j["p"][1], "p"), number(j["p"][2], "p"));
      const Eigen::Quaterniond q = CheckedQuaternion(where, number(j["q"][0], "q"), number(j["q"][1], "q"),
                                                     number(j["q"][2], "q"), number(j["q"][3], "q"));
      const bool button = j.value("button", false), valid = j.value("valid", true);
      sample = MakeSample(where, number(j["t"], "t"), p, q, button, valid);
    } else {
      std::vector<std::string> cells;
      std::istringstream s(line);
      std::string cell;
      while (std::getline(s, cell, ',')) {
        cell.erase(0, cell.find_first_not_of(" \t\r"));
        cell.erase(cell.find_last_not_of(" \t\r") + 1);
        cells.push_back(cell);
      }
      const auto get = [&](const std::string& name) {
        const int i = columns.at(name);
        if (i >= static_cast<int>(cells.size())) Fail(where, "the row has no column '" + name + "'");
        return ParseNumber(where, name, cells[i]);
      };
      const auto flag = [&](const std::string& name, bool fallback) {
        return columns.count(name) ? get(name) != 0.0 : fallback;
      };
      const Eigen::Quaterniond q = CheckedQuaternion(where, get("qw"), get("qx"), get("qy"), get("qz"));
      sample = MakeSample(where, get("t"), Eigen::Vector3d(get("x"), get("y"), get("z")), q, flag("button", false),
                          flag("valid", true));
    }
    if (!samples.empty() && !(sample.time > samples.back().time)) {
      Fail(where, "time " + std::to_string(sample.time) + " does not increase (previous " +
                      std::to_string(samples.back().time) + ")");
    }
    samples.push_back(sample);
  }
  if (samples.empty()) throw std::runtime_error(path + ": the pen recording has no samples");
  return samples;
}

ReplayPenSource::ReplayPenSource(std::vector<PenSample> samples, double timeout_s)
    : samples_(std::move(samples)), timeout_s_(timeout_s) {
  if (samples_.empty()) throw std::invalid_argument("ReplayPenSource: no samples");
  if (!(timeout_s > 0.0)) throw std::invalid_argument("ReplayPenSource: timeout_s must be > 0, got " + std::to_string(timeout_s));
  std::int64_t presses = 0;
  for (size_t i = 0; i < samples_.size(); ++i) {
    if (i > 0 && !(samples_[i].time > samples_[i - 1].time)) {
      throw std::invalid_argument("ReplayPenSource: sample " + std::to_string(i) + " time " +
                                  std::to_string(samples_[i].time) + " does not increase");
    }
    if (samples_[i].button && (i == 0 || !samples_[i - 1].button)) ++presses;
    presses_.push_back(presses);
  }
  DeclareAbstractOutputPort(pen_ports::kXPT, &ReplayPenSource::CalcXPT, {time_ticket()});
  DeclareAbstractOutputPort(pen_ports::kTouch, &ReplayPenSource::CalcTouch, {time_ticket()});
  DeclareAbstractOutputPort(pen_ports::kTrackingValid, &ReplayPenSource::CalcTracking, {time_ticket()});
}

int ReplayPenSource::Find(double t) const {
  const auto it = std::upper_bound(samples_.begin(), samples_.end(), t,
                                   [](double time, const PenSample& s) { return time < s.time; });
  return static_cast<int>(it - samples_.begin()) - 1;
}

void ReplayPenSource::CalcXPT(const systems::Context& context, Eigen::Isometry3d* X_PT) const {
  const int i = Find(context.get_time());
  *X_PT = i < 0 ? Eigen::Isometry3d::Identity() : samples_[i].X_PT;
}

void ReplayPenSource::CalcTouch(const systems::Context& context, PenTouch* touch) const {
  int i = Find(context.get_time());
  *touch = PenTouch{};
  if (i < 0 || presses_[i] == 0) return;
  // Walk back to the rising edge of the last press.
  while (i > 0 && presses_[i - 1] == presses_[i]) --i;
  *touch = PenTouch{presses_[i], samples_[i].time, samples_[i].X_PT};
}

void ReplayPenSource::CalcTracking(const systems::Context& context, PenTracking* tracking) const {
  const double t = context.get_time();
  const int i = Find(t);
  if (i < 0) {
    *tracking = {false, "replay: before the first sample (t = " + std::to_string(samples_.front().time) + " s)"};
  } else if (t - samples_[i].time > timeout_s_) {
    *tracking = {false, "replay: no sample for " + std::to_string(t - samples_[i].time) + " s (timeout " +
                            std::to_string(timeout_s_) + " s)"};
  } else if (!samples_[i].valid) {
    *tracking = {false, "replay: the tracker lost the pen"};
  } else {
    *tracking = {true, "ok"};
  }
}

}  // namespace tracepick::tracepen
