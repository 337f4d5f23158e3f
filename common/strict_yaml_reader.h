#pragma once

#include <set>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include <Eigen/Core>
#include <yaml-cpp/yaml.h>

namespace tracepick {

/// Reads config YAML strictly: an unknown key, a wrong type or a bad value is an error naming the
/// source (file), the key path and the problem, never a silently kept default. Header-only, so
/// only code that includes it needs yaml-cpp. Errors are std::invalid_argument
/// ("<source>: <key>: <what>").
class StrictYamlReader {
 public:
  explicit StrictYamlReader(std::string source) : source_(std::move(source)) {}
  const std::string& source() const { return source_; }

  [[noreturn]] void Fail(const std::string& key, const std::string& what) const {
    throw std::invalid_argument(source_ + ": " + key + ": " + what);
  }
  /// Rejects keys of mapping `n` (at `where`) that are not in `allowed`; an absent node is fine.
  void Keys(const YAML::Node& n, const std::string& where, const std::set<std::string>& allowed) const {
    if (!n) return;
    if (!n.IsMap()) Fail(where.empty() ? "(top level)" : where, "must be a mapping");
    for (const auto& kv : n) {
      const std::string k = kv.first.as<std::string>();
      if (!allowed.count(k)) {
        std::string list;
        for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
        Fail(where.empty() ? k : where + "." + k, "unknown key (known: " + list + ")");
      }
    }
  }
  /// Reads n[key] into *out when present (else leaves the default).
  template <typename T>
  void Get(const YAML::Node& n, const char* key, const std::string& where, T* out) const {
    if (!n || !n[key]) return;
    try {
      *out = n[key].as<T>();
    } catch (const YAML::Exception&) {
      Fail(where.empty() ? key : where + "." + key, "cannot read '" + YAML::Dump(n[key]) + "' as " + TypeName<T>());
    }
  }
  /// A node holding [x, y, z].
  Eigen::Vector3d Vec3(const YAML::Node& n, const std::string& key) const {
    std::vector<double> v;
    try {
      v = n.as<std::vector<double>>();
    } catch (const YAML::Exception&) {
      Fail(key, "expected [x, y, z]");
    }
    if (v.size() != 3) Fail(key, "expected 3 numbers, got " + std::to_string(v.size()) + " ([x, y, z])");
    return {v[0], v[1], v[2]};
  }
  /// Reads n[key] as [x, y, z] into *out when present.
  void GetVec3(const YAML::Node& n, const char* key, const std::string& where, Eigen::Vector3d* out) const {
    if (n && n[key]) *out = Vec3(n[key], where.empty() ? key : where + "." + key);
  }
  void Positive(double v, const std::string& key) const {
    if (!(v > 0)) Fail(key, std::to_string(v) + " must be > 0");
  }

 private:
  template <typename T>
  static const char* TypeName() {
    if constexpr (std::is_same_v<T, bool>) return "true/false";
    if constexpr (std::is_integral_v<T>) return "an integer";
    if constexpr (std::is_floating_point_v<T>) return "a number";
    if constexpr (std::is_same_v<T, std::string>) return "text";
    return "a list";
  }
  std::string source_;
};

}  // namespace tracepick
