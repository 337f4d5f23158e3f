#pragma once

#include <cstdint>
#include <ostream>
#include <string>

namespace CLI {
class App;
}

namespace tracepick::apps {

struct CalibrateTracePenOptions {
  std::string pairs;              ///< CSV with p_x,p_y,p_z,r_x,r_y,r_z (m)
  std::string method{"lstsq"};    ///< three-point | lstsq
  std::string out;                ///< JSON: X_RP, rms_m, residuals_m, method
};

struct CalibrateHandEyeOptions {
  bool simulate{false};           ///< run the simulated ChArUco procedure
  std::string samples;            ///< or: JSON list of {"X_RE": 4x4, "X_CB": 4x4} (recorded)
  std::string method{"tsai"};     ///< the X_EC written: tsai | park | horaud | andreff | daniilidis
  std::uint64_t seed{1};
  std::string out;                ///< JSON: X_EC, method, samples, per-method results
};

struct CalibrateOptions {
  CalibrateTracePenOptions tracepen;
  CalibrateHandEyeOptions hand_eye;
};

/// Adds `calibrate` with the subcommands `tracepen` (pen-to-robot X_RP from point pairs) and
/// `hand-eye` (eye-in-hand X_EC with cv::calibrateHandEye, all five methods reported).
CLI::App* AddCalibrateCommand(CLI::App* parent, CalibrateOptions* options);

/// Runs whichever subcommand was parsed; returns the exit status (0). Throws std::runtime_error
/// (or std::invalid_argument) naming the file / field / value for bad input.
int RunCalibrate(const CLI::App& calibrate, const CalibrateOptions& options, std::ostream& out);

}  // namespace tracepick::apps
