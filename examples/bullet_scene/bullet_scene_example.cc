// Drops parts from the default catalogue into the bin (seeded), moves the eye-in-hand camera
// above the bin with the plant's servo, captures one camera frame and writes
//   <out>/depth.png      16-bit depth in millimetres (0 = no reading), the RealSense convention
//   <out>/part_ids.png   part ids colour-coded (black = background, grey = robot / cell)
//   <out>/color.png      the flat-shaded RGB image
// Usage: bullet_scene_example [--parts N] [--seed S] [--out DIR] [--noise]
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "tracepick/plants/bullet/bullet_plant.h"
#include "tracepick/plants/bullet/scene_generator.h"
#include "tracepick/plants/parts/part_catalogue.h"
#include "tracepick/systems/framework/context.h"
#include "tracepick/systems/motion/kinematics/joint_limits.h"
#include "tracepick/systems/motion/kinematics/ur_kinematics.h"

using namespace tracepick;

namespace {

cv::Vec3b IdColor(std::int32_t id) {
  if (id == 0) return {0, 0, 0};
  if (id < 0) return {90, 90, 90};
  // Golden-angle hues: neighbouring ids get distinct colours.
  const double h = std::fmod(id * 137.508, 360.0) / 60.0;
  const double x = 1.0 - std::abs(std::fmod(h, 2.0) - 1.0);
  double r = 0, g = 0, b = 0;
  switch (static_cast<int>(h)) {
    case 0: r = 1; g = x; break;
    case 1: r = x; g = 1; break;
    case 2: g = 1; b = x; break;
    case 3: g = x; b = 1; break;
    case 4: r = x; b = 1; break;
    default: r = 1; b = x; break;
  }
  return {static_cast<uchar>(255 * b), static_cast<uchar>(255 * g), static_cast<uchar>(255 * r)};  // BGR
}

}  // namespace

int main(int argc, char** argv) {
  int num_parts = 8;
  std::uint64_t seed = 1;
  std::string out = "bullet_scene_out";
  bool noise = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) throw std::invalid_argument(a + " needs a value");
      return argv[++i];
    };
    if (a == "--help" || a == "-h") {
      std::printf(
          "usage: %s [--parts N] [--seed S] [--out DIR] [--noise]\n"
          "Drops N catalogue parts into the bin (seeded), moves the eye-in-hand camera above it and writes\n"
          "DIR/depth.png (16-bit mm), DIR/part_ids.png (colour-coded) and DIR/color.png.\n"
          "  --noise   apply the RealSense depth noise model\n",
          argv[0]);
      return 0;
    } else if (a == "--parts") {
      num_parts = std::stoi(next());
    } else if (a == "--seed") {
      seed = std::stoull(next());
    } else if (a == "--out") {
      out = next();
    } else if (a == "--noise") {
      noise = true;
    } else {
      std::fprintf(stderr, "unknown argument '%s'\nusage: %s [--parts N] [--seed S] [--out DIR] [--noise]\n", a.c_str(), argv[0]);
      return 2;
    }
  }
  std::filesystem::create_directories(out);

  // 1. Drop the parts, one after another.
  bullet::BinSceneOptions options;
  options.num_parts = num_parts;
  options.seed = seed;
  const bullet::Scene scene = bullet::GenerateBinScene(parts::PartCatalogue::LoadDefault(), options);
  for (const auto& p : scene.parts) {
    const Eigen::Vector3d t = p.X_WP.translation();
    std::printf("part %d %-18s at [%.3f %.3f %.3f]\n", p.id, p.type->name.c_str(), t.x(), t.y(), t.z());
  }

  // 2. The plant; the camera (tcp_c) 0.6 m above the bin floor, looking down.
  bullet::SimCameraOptions camera;
  camera.noise.enabled = noise;
  camera.noise_seed = seed;
  const bullet::BulletPlant plant({}, scene, camera);
  auto context = plant.CreateDefaultContext();
  Eigen::Isometry3d X_RC = Eigen::Isometry3d::Identity();
  X_RC.linear() = Eigen::Vector3d(1, -1, -1).asDiagonal();  // z down, x along R's x
  X_RC.translation() = plant.config().bin.X_RB.translation() + Eigen::Vector3d(0, 0, 0.6);
  const plants::ArmVector q_home = plant.config().initial_q;
  const motion::UrKinematics kinematics;
  const motion::UrIkResult ik = kinematics.SolveTool(X_RC, plant.GetWorld(*context).robot_model().CalcFixedPose("tool0", "tcp_c"),
                                                     q_home, motion::JointLimits::Ur10Default());
  if (!ik.ok()) {
    std::fprintf(stderr, "no IK solution for the camera pose: %s\n", ik.reason());
    return 1;
  }
  // Move there with the servo (2 s of smooth joint motion), as a pick diagram would.
  const auto& q_port = plant.GetInputPort(plants::port_names::kJointPositionCommand);
  plant.GetInputPort(plants::port_names::kGripperCommand).FixValue(context.get(), plants::GripperCommand{});
  const systems::Event& update = plant.events().front();
  systems::DiscreteValues next = context->get_state().discrete;
  const int steps = 1000;
  for (int i = 1; i <= steps + 100; ++i) {
    const double s = i >= steps ? 1.0 : 0.5 - 0.5 * std::cos(M_PI * i / steps);
    q_port.FixValue(context.get(), Eigen::VectorXd(q_home + s * (ik.best().q - q_home)));
    const systems::EventStatus status = plant.RunDiscreteUpdate(update, *context, &next);
    if (!status.succeeded()) {
      std::fprintf(stderr, "step failed: %s\n", status.message().c_str());
      return 1;
    }
    context->SetDiscreteState(0, next.value(0));
  }

  // 3. Capture and write.
  const auto& frame = plant.GetOutputPort(plants::port_names::kCameraFrame).Eval<plants::CameraFrame>(*context);
  const int w = frame.depth.width(), h = frame.depth.height();
  cv::Mat depth_mm(h, w, CV_16UC1), ids(h, w, CV_8UC3), color(h, w, CV_8UC3);
  int valid = 0, on_parts = 0;
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      const float z = frame.depth.at(u, v);
      depth_mm.at<std::uint16_t>(v, u) = static_cast<std::uint16_t>(std::min(65535.0f, std::round(z * 1000.0f)));
      valid += z > 0.0f;
      const std::int32_t id = frame.cheat_part_ids->at(u, v);
      ids.at<cv::Vec3b>(v, u) = IdColor(id);
      on_parts += id > 0;
      const perception::Rgb c = frame.color->at(u, v);
      color.at<cv::Vec3b>(v, u) = cv::Vec3b(c.b, c.g, c.r);
    }
  }
  const std::string depth_path = out + "/depth.png", ids_path = out + "/part_ids.png", color_path = out + "/color.png";
  if (!cv::imwrite(depth_path, depth_mm) || !cv::imwrite(ids_path, ids) || !cv::imwrite(color_path, color)) {
    std::fprintf(stderr, "could not write the PNGs into '%s'\n", out.c_str());
    return 1;
  }
  const Eigen::Vector3d c = frame.X_RC.translation();
  std::printf("camera at [%.3f %.3f %.3f], %dx%d, %d valid depth pixels, %d on parts\n", c.x(), c.y(), c.z(), w, h, valid, on_parts);
  std::printf("wrote %s, %s, %s\n", depth_path.c_str(), ids_path.c_str(), color_path.c_str());
  // The smoke test's check: the camera sees the bin and some part.
  return valid > w * h / 2 && (scene.parts.empty() || on_parts > 0) ? 0 : 1;
}
