#include "tracepick/perception/calibration/calibration_files.h"

#include <array>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "tracepick/perception/camera_projection.h"

namespace tracepick::perception {
namespace {

std::vector<std::string> SplitCsv(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  std::istringstream s(line);
  while (std::getline(s, cell, ',')) {
    const auto b = cell.find_first_not_of(" \t\r");
    const auto e = cell.find_last_not_of(" \t\r");
    out.push_back(b == std::string::npos ? std::string() : cell.substr(b, e - b + 1));
  }
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

nlohmann::json PoseRows(const Eigen::Isometry3d& X) {
  nlohmann::json rows = nlohmann::json::array();
  for (int r = 0; r < 4; ++r) {
    nlohmann::json row = nlohmann::json::array();
    for (int c = 0; c < 4; ++c) row.push_back(X.matrix()(r, c));
    rows.push_back(row);
  }
  return rows;
}

}  // namespace

PointPairs ReadPointPairsCsv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open the point-pair CSV");
  static const std::array<const char*, 6> kColumns = {"p_x", "p_y", "p_z", "r_x", "r_y", "r_z"};
  std::array<int, 6> index{};
  std::string line;
  int line_no = 0;
  bool have_header = false;
  PointPairs pairs;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.find_first_not_of(" \t\r") == std::string::npos || line[line.find_first_not_of(" \t")] == '#') continue;
    const std::vector<std::string> cells = SplitCsv(line);
    if (!have_header) {
      std::map<std::string, int> names;
      for (size_t i = 0; i < cells.size(); ++i) names[cells[i]] = static_cast<int>(i);
      for (size_t k = 0; k < kColumns.size(); ++k) {
        const auto it = names.find(kColumns[k]);
        if (it == names.end()) {
          throw std::runtime_error(path + ":" + std::to_string(line_no) + ": the header has no column '" + kColumns[k] +
                                   "' (expected p_x,p_y,p_z,r_x,r_y,r_z, metres), got '" + line + "'");
        }
        index[k] = it->second;
      }
      have_header = true;
      continue;
    }
    double v[6];
    for (size_t k = 0; k < kColumns.size(); ++k) {
      if (index[k] >= static_cast<int>(cells.size())) {
        throw std::runtime_error(path + ":" + std::to_string(line_no) + ": the row has " + std::to_string(cells.size()) +
                                 " cells, column '" + kColumns[k] + "' is missing");
      }
      const std::string& cell = cells[index[k]];
      size_t used = 0;
      bool ok = !cell.empty();
      try {
        if (ok) v[k] = std::stod(cell, &used);
      } catch (const std::exception&) {
        ok = false;
      }
      if (!ok || used != cell.size() || !std::isfinite(v[k])) {
        throw std::runtime_error(path + ":" + std::to_string(line_no) + ": column '" + kColumns[k] + "' = '" + cell +
                                 "' is not a finite number");
      }
    }
    pairs.p_P.emplace_back(v[0], v[1], v[2]);
    pairs.p_R.emplace_back(v[3], v[4], v[5]);
  }
  if (!have_header) throw std::runtime_error(path + ": empty file, expected a header p_x,p_y,p_z,r_x,r_y,r_z");
  return pairs;
}

void WriteRigidFitJson(const std::string& path, const RigidFit& fit) {
  nlohmann::json j;
  j["X_RP"] = PoseRows(fit.X_RP);
  j["rms_m"] = fit.rms_m;
  j["residuals_m"] = fit.residuals_m;
  j["method"] = fit.method;
  std::ofstream out(path);
  if (!out) throw std::runtime_error(path + ": cannot write the calibration JSON");
  out << j.dump(2) << "\n";
  if (!out) throw std::runtime_error(path + ": write failed");
}

Eigen::Isometry3d ReadPoseJson(const std::string& path, const std::string& field) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open");
  nlohmann::json j;
  try {
    in >> j;
  } catch (const std::exception& e) {
    throw std::runtime_error(path + ": not JSON: " + e.what());
  }
  if (!j.contains(field) || !j[field].is_array() || j[field].size() != 4) {
    throw std::runtime_error(path + ": field '" + field + "' must be a 4x4 row-major nested list");
  }
  Eigen::Isometry3d X;
  for (int r = 0; r < 4; ++r) {
    const auto& row = j[field][r];
    if (!row.is_array() || row.size() != 4) {
      throw std::runtime_error(path + ": field '" + field + "' row " + std::to_string(r) + " must have 4 numbers");
    }
    for (int c = 0; c < 4; ++c) {
      if (!row[c].is_number()) {
        throw std::runtime_error(path + ": field '" + field + "'[" + std::to_string(r) + "][" + std::to_string(c) +
                                 "] is not a number");
      }
      X.matrix()(r, c) = row[c].get<double>();
    }
  }
  if ((X.matrix().row(3) - Eigen::RowVector4d(0, 0, 0, 1)).cwiseAbs().maxCoeff() > 1e-9) {
    throw std::runtime_error(path + ": field '" + field + "' last row must be [0, 0, 0, 1]");
  }
  try {
    CheckRigidTransform(path.c_str(), field.c_str(), X);
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(e.what());
  }
  return X;
}

std::string PoseToJsonRows(const Eigen::Isometry3d& X) { return PoseRows(X).dump(); }

}  // namespace tracepick::perception
