#include "tracepick/apps/tracepick/calibrate_command.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <stdexcept>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "tracepick/apps/tracepick/command_util.h"
#include "tracepick/perception/calibration/calibration_files.h"
#include "tracepick/perception/calibration/hand_eye_calibration.h"
#include "tracepick/perception/calibration/rigid_registration.h"
#include "tracepick/perception/camera_projection.h"
#include "tracepick/systems/tracepen/hand_eye_simulation.h"

namespace tracepick::apps {
namespace {

nlohmann::json PoseRows(const Eigen::Isometry3d& X) { return nlohmann::json::parse(perception::PoseToJsonRows(X)); }

Eigen::Isometry3d PoseFromJson(const std::string& where, const nlohmann::json& j) {
  if (!j.is_array() || j.size() != 4) throw std::runtime_error(where + ": must be a 4x4 row-major nested list");
  Eigen::Isometry3d X;
  for (int r = 0; r < 4; ++r) {
    if (!j[r].is_array() || j[r].size() != 4) throw std::runtime_error(where + ": row " + std::to_string(r) + " must have 4 numbers");
    for (int c = 0; c < 4; ++c) {
      if (!j[r][c].is_number()) throw std::runtime_error(where + "[" + std::to_string(r) + "][" + std::to_string(c) + "] is not a number");
      X.matrix()(r, c) = j[r][c].get<double>();
    }
  }
  try {
    perception::CheckRigidTransform("calibrate hand-eye", where.c_str(), X);
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(e.what());
  }
  return X;
}

std::filesystem::path OutputPath(const std::string& out) {
  const std::filesystem::path path = out;
  if (path.has_parent_path()) EnsureDirectory(path.parent_path());
  return path;
}

int RunTracePen(const CalibrateTracePenOptions& o, std::ostream& out) {
  const perception::PointPairs pairs = perception::ReadPointPairsCsv(o.pairs);
  perception::RigidFit fit;
  try {
    fit = o.method == "three-point" ? perception::FitThreePoint(pairs.p_P, pairs.p_R)
                                    : perception::FitLeastSquares(pairs.p_P, pairs.p_R);
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(o.pairs + ": " + e.what());
  }
  perception::WriteRigidFitJson(OutputPath(o.out).string(), fit);
  out << std::setprecision(4) << "calibrate tracepen: " << fit.method << " on " << pairs.p_P.size()
      << " pairs, rms " << fit.rms_m * 1e3 << " mm\n";
  for (size_t i = 0; i < fit.residuals_m.size(); ++i) {
    const bool held_out = fit.method == "three-point" && i >= 3;
    out << "  pair " << i << ": residual " << fit.residuals_m[i] * 1e3 << " mm" << (held_out ? " (held out)" : "") << "\n";
  }
  if (fit.method == "lstsq" && pairs.p_P.size() >= 4) {
    // A small fit residual does not prove accuracy: show each pair's error when left out.
    try {
      const std::vector<double> loo = perception::LeaveOneOutErrors(pairs.p_P, pairs.p_R);
      double sum = 0.0;
      for (double e : loo) sum += e * e;
      out << "  leave-one-out check: rms " << std::sqrt(sum / loo.size()) * 1e3 << " mm, max "
          << *std::max_element(loo.begin(), loo.end()) * 1e3 << " mm\n";
    } catch (const std::invalid_argument& e) {
      out << "  leave-one-out check skipped: " << e.what() << "\n";
    }
  } else if (fit.method == "three-point" && pairs.p_P.size() == 3) {
    out << "  no held-out pair: add rows beyond the first three to check the calibration\n";
  }
  out << "  wrote " << o.out << "\n";
  return 0;
}

int RunHandEye(const CalibrateHandEyeOptions& o, std::ostream& out) {
  const perception::HandEyeMethod chosen = perception::ParseHandEyeMethod(o.method);
  nlohmann::json j;
  nlohmann::json methods = nlohmann::json::object();
  Eigen::Isometry3d X_EC;
  if (o.simulate) {
    tracepen::HandEyeSimConfig config;
    config.X_EC = tracepen::DefaultSimulatedXEC();
    config.seed = o.seed;
    const tracepen::HandEyeSimResult r = tracepen::SimulateHandEyeCalibration(config);
    out << std::setprecision(4) << "calibrate hand-eye (simulated ChArUco " << config.board.squares_x << "x"
        << config.board.squares_y << ", " << r.used << " of " << r.samples.size() << " views detected)\n";
    for (const auto& m : r.methods) {
      out << "  " << std::setw(10) << perception::HandEyeMethodName(m.method) << ": translation error "
          << m.translation_error_m * 1e3 << " mm, rotation error " << m.rotation_error_rad * 180 / M_PI << " deg\n";
      methods[perception::HandEyeMethodName(m.method)] = {{"X_EC", PoseRows(m.X_EC)},
                                                          {"translation_error_m", m.translation_error_m},
                                                          {"rotation_error_deg", m.rotation_error_rad * 180 / M_PI}};
      if (m.method == chosen) X_EC = m.X_EC;
    }
    j["samples"] = r.used;
    j["X_EC_true"] = PoseRows(config.X_EC);
  } else {
    std::ifstream in(o.samples);
    if (!in) throw std::runtime_error(o.samples + ": cannot open the hand-eye samples");
    nlohmann::json samples;
    try {
      in >> samples;
    } catch (const std::exception& e) {
      throw std::runtime_error(o.samples + ": not JSON: " + e.what());
    }
    if (!samples.is_array()) throw std::runtime_error(o.samples + ": expected a list of {\"X_RE\": 4x4, \"X_CB\": 4x4}");
    std::vector<Eigen::Isometry3d> X_RE, X_CB;
    for (size_t i = 0; i < samples.size(); ++i) {
      const std::string where = o.samples + ": sample " + std::to_string(i);
      if (!samples[i].contains("X_RE") || !samples[i].contains("X_CB")) throw std::runtime_error(where + " needs X_RE and X_CB");
      X_RE.push_back(PoseFromJson(where + " X_RE", samples[i]["X_RE"]));
      X_CB.push_back(PoseFromJson(where + " X_CB", samples[i]["X_CB"]));
    }
    out << "calibrate hand-eye: " << X_RE.size() << " samples from " << o.samples << "\n";
    for (perception::HandEyeMethod m : perception::AllHandEyeMethods()) {
      const Eigen::Isometry3d X = perception::CalibrateHandEye(X_RE, X_CB, m);
      methods[perception::HandEyeMethodName(m)] = {{"X_EC", PoseRows(X)}};
      if (m == chosen) X_EC = X;
    }
    // Spread between the methods: a large one says the samples are poor.
    for (perception::HandEyeMethod m : perception::AllHandEyeMethods()) {
      const Eigen::Isometry3d X = PoseFromJson("X_EC", methods[perception::HandEyeMethodName(m)]["X_EC"]);
      out << "  " << std::setw(10) << perception::HandEyeMethodName(m) << ": differs from " << o.method << " by "
          << perception::TranslationError(X, X_EC) * 1e3 << " mm, " << perception::RotationError(X, X_EC) * 180 / M_PI
          << " deg\n";
    }
    j["samples"] = X_RE.size();
  }
  j["X_EC"] = PoseRows(X_EC);
  j["method"] = o.method;
  j["methods"] = methods;
  WriteTextFile(OutputPath(o.out), j.dump(2) + "\n");
  out << "  wrote X_EC (" << o.method << ") to " << o.out << "\n";
  return 0;
}

}  // namespace

CLI::App* AddCalibrateCommand(CLI::App* parent, CalibrateOptions* options) {
  CLI::App* calibrate = parent->add_subcommand("calibrate", "Calibrate the TracePen (X_RP) or the eye-in-hand camera (X_EC)");
  calibrate->require_subcommand(1);
  CLI::App* pen = calibrate->add_subcommand(
      "tracepen", "Pen-to-robot calibration X_RP from point pairs (thesis 3.3.1 three-point method or least squares)");
  pen->add_option("--pairs", options->tracepen.pairs,
                  "CSV with a header and columns p_x,p_y,p_z,r_x,r_y,r_z (m): the same point in P and in R")
      ->type_name("FILE.csv")
      ->required();
  pen->add_option("--method", options->tracepen.method, "three-point (first three rows; more rows are a held-out check) or lstsq")
      ->check(CLI::IsMember({"three-point", "lstsq"}))
      ->capture_default_str();
  pen->add_option("--out", options->tracepen.out, "JSON with X_RP (4x4 row-major), rms_m, residuals_m, method")
      ->type_name("FILE.json")
      ->required();
  CLI::App* he = calibrate->add_subcommand("hand-eye", "Eye-in-hand camera calibration X_EC (cv::calibrateHandEye, five methods)");
  auto* sim = he->add_flag("--simulate", options->hand_eye.simulate,
                           "Render a ChArUco board at the thesis strategy's 15 poses and detect it (reports errors vs truth)");
  auto* samples = he->add_option("--samples", options->hand_eye.samples,
                                 "Recorded samples: JSON list of {\"X_RE\": 4x4, \"X_CB\": 4x4} (flange in R, board in camera)")
                      ->type_name("FILE.json");
  sim->excludes(samples);
  samples->excludes(sim);
  he->add_option("--method", options->hand_eye.method, "The X_EC written: tsai, park, horaud, andreff or daniilidis")
      ->check(CLI::IsMember({"tsai", "park", "horaud", "andreff", "daniilidis"}))
      ->capture_default_str();
  he->add_option("--seed", options->hand_eye.seed, "Seed of the simulation")->capture_default_str();
  he->add_option("--out", options->hand_eye.out, "JSON with X_EC (4x4 row-major), method and every method's result")
      ->type_name("FILE.json")
      ->required();
  return calibrate;
}

int RunCalibrate(const CLI::App& calibrate, const CalibrateOptions& options, std::ostream& out) {
  if (calibrate.got_subcommand("tracepen")) return RunTracePen(options.tracepen, out);
  if (!options.hand_eye.simulate && options.hand_eye.samples.empty()) {
    throw std::runtime_error("calibrate hand-eye: give --simulate or --samples FILE.json");
  }
  return RunHandEye(options.hand_eye, out);
}

}  // namespace tracepick::apps
