#include "tracepick/examples/servo/servo_config.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

#include <yaml-cpp/yaml.h>

namespace tracepick::examples {
namespace {

std::string Number(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.9g", value);
  return buffer;
}

enum class Range { kAny, kPositive, kNonNegative, kPositiveOrInfinity, kFraction };

/// One settable number: its section ("" for top level), its name, where it lives in a
/// ServoConfig, and its range.
struct Field {
  const char* section;
  const char* name;
  double& (*ref)(ServoConfig&);
  Range range;

  std::string key() const { return *section ? std::string(section) + "." + name : std::string(name); }
};

const std::vector<Field>& Fields() {
  using C = ServoConfig;
  static const std::vector<Field> fields = {
      {"plant", "mass", [](C& c) -> double& { return c.plant.mass; }, Range::kPositive},
      {"plant", "stiffness", [](C& c) -> double& { return c.plant.stiffness; }, Range::kNonNegative},
      {"plant", "damping", [](C& c) -> double& { return c.plant.damping; }, Range::kNonNegative},
      {"plant", "initial_position", [](C& c) -> double& { return c.initial_position; }, Range::kAny},
      {"plant", "initial_velocity", [](C& c) -> double& { return c.initial_velocity; }, Range::kAny},
      {"controller", "kp", [](C& c) -> double& { return c.gains.kp; }, Range::kNonNegative},
      {"controller", "ki", [](C& c) -> double& { return c.gains.ki; }, Range::kNonNegative},
      {"controller", "kd", [](C& c) -> double& { return c.gains.kd; }, Range::kNonNegative},
      {"controller", "derivative_filter", [](C& c) -> double& { return c.gains.derivative_filter_s; },
       Range::kNonNegative},
      {"controller", "u_max", [](C& c) -> double& { return c.u_max; }, Range::kPositiveOrInfinity},
      {"", "period", [](C& c) -> double& { return c.period; }, Range::kPositive},
      {"", "setpoint", [](C& c) -> double& { return c.setpoint; }, Range::kAny},
      {"", "duration", [](C& c) -> double& { return c.duration; }, Range::kPositive},
      {"monte_carlo", "parameter_uncertainty", [](C& c) -> double& { return c.parameter_uncertainty; },
       Range::kFraction},
      {"monte_carlo", "max_overshoot_pct", [](C& c) -> double& { return c.max_overshoot_pct; },
       Range::kNonNegative},
  };
  return fields;
}

const char* const kSections[] = {"plant", "controller", "monte_carlo"};

/// "" if `value` is in range, else what is wrong with it.
std::string RangeProblem(Range range, double value) {
  const bool finite = std::isfinite(value);
  switch (range) {
    case Range::kAny: return finite ? "" : "must be finite, got " + Number(value);
    case Range::kPositive: return finite && value > 0.0 ? "" : "must be positive and finite, got " + Number(value);
    case Range::kNonNegative: return finite && value >= 0.0 ? "" : "must be finite and >= 0, got " + Number(value);
    case Range::kPositiveOrInfinity: return value > 0.0 ? "" : "must be positive (.inf for none), got " + Number(value);
    case Range::kFraction:
      return value >= 0.0 && value < 1.0 ? "" : "must be in [0, 1), got " + Number(value);
  }
  return "";
}

/// Relations between values; "" if fine, else "key: problem".
std::string CrossCheck(const ServoConfig& c) {
  if (c.duration < c.period) {
    return "duration: must be at least one period (" + Number(c.period) + " s), got " + Number(c.duration);
  }
  if (c.duration / c.period > 1e7) {
    return "duration: " + Number(c.duration) + " s is more than 1e7 periods of " + Number(c.period) + " s";
  }
  if (c.setpoint == c.initial_position) {
    return "setpoint: must differ from plant.initial_position (" + Number(c.initial_position) +
           "): the example measures a step response";
  }
  return "";
}

std::string Where(const std::string& source, const YAML::Node& node) {
  const YAML::Mark mark = node.Mark();
  return mark.is_null() ? source : source + ":" + std::to_string(mark.line + 1);
}

[[noreturn]] void Fail(const std::string& source, const YAML::Node& node, const std::string& problem) {
  throw std::runtime_error(Where(source, node) + ": " + problem);
}

std::string Describe(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Null: return "nothing";
    case YAML::NodeType::Sequence: return "a list";
    case YAML::NodeType::Map: return "a map";
    case YAML::NodeType::Scalar: return "'" + node.Scalar() + "'";
    default: return "an undefined value";
  }
}

double ParseNumber(const std::string& source, const std::string& key, const YAML::Node& node) {
  // A quoted scalar ("1.0") has the non-specific tag "!": it is a string, not a number.
  if (!node.IsScalar() || node.Tag() == "!") {
    Fail(source, node, "key '" + key + "': expected a number, got " +
                           (node.IsScalar() ? "the string \"" + node.Scalar() + "\"" : Describe(node)));
  }
  double value = 0.0;
  if (!YAML::convert<double>::decode(node, value)) {
    Fail(source, node, "key '" + key + "': expected a number, got " + Describe(node));
  }
  return value;
}

std::string KeysOf(const std::string& section) {
  std::string keys;
  for (const Field& f : Fields()) {
    if (section == f.section) keys += (keys.empty() ? "" : ", ") + std::string(f.name);
  }
  if (section.empty()) {
    for (const char* s : kSections) keys += ", " + std::string(s);
  }
  return keys;
}

void ParseMap(const std::string& source, const YAML::Node& map, const std::string& section, ServoConfig* config) {
  for (auto it = map.begin(); it != map.end(); ++it) {
    const YAML::Node& key_node = it->first;
    const YAML::Node& value = it->second;
    if (!key_node.IsScalar()) Fail(source, key_node, "keys must be plain names, got " + Describe(key_node));
    const std::string name = key_node.Scalar();
    const std::string key = section.empty() ? name : section + "." + name;
    bool is_section = false;
    if (section.empty()) {
      for (const char* s : kSections) is_section = is_section || name == s;
    }
    if (is_section) {
      if (value.IsNull()) continue;  // an empty section keeps its defaults
      if (!value.IsMap()) Fail(source, value, "key '" + key + "': expected a map of settings, got " + Describe(value));
      ParseMap(source, value, name, config);
      continue;
    }
    const Field* field = nullptr;
    for (const Field& f : Fields()) {
      if (section == f.section && name == f.name) field = &f;
    }
    if (field == nullptr) {
      Fail(source, key_node,
           "unknown key '" + key + "' (known keys" + (section.empty() ? "" : " in '" + section + "'") + ": " +
               KeysOf(section) + ")");
    }
    const double number = ParseNumber(source, key, value);
    const std::string problem = RangeProblem(field->range, number);
    if (!problem.empty()) Fail(source, value, "key '" + key + "': " + problem);
    field->ref(*config) = number;
  }
}

}  // namespace

ServoConfig ServoConfig::FromYaml(const std::string& yaml, const std::string& source) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml);
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(source + ":" + std::to_string(e.mark.line + 1) + ": invalid YAML: " + e.msg);
  }
  ServoConfig config;
  if (root.IsNull()) return config;  // an empty file: all defaults
  if (!root.IsMap()) Fail(source, root, "expected a map of settings at the top level, got " + Describe(root));
  try {
    ParseMap(source, root, "", &config);
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(source + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
  const std::string problem = CrossCheck(config);
  if (!problem.empty()) throw std::runtime_error(source + ": " + problem);
  return config;
}

ServoConfig ServoConfig::FromYamlFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open the config file");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw std::runtime_error(path + ": cannot read the config file");
  return FromYaml(text.str(), path);
}

void ServoConfig::Validate() const {
  ServoConfig copy = *this;  // Field::ref gives mutable access
  for (const Field& f : Fields()) {
    const std::string problem = RangeProblem(f.range, f.ref(copy));
    if (!problem.empty()) throw std::runtime_error("ServoConfig: key '" + f.key() + "': " + problem);
  }
  const std::string problem = CrossCheck(*this);
  if (!problem.empty()) throw std::runtime_error("ServoConfig: " + problem);
}

}  // namespace tracepick::examples
