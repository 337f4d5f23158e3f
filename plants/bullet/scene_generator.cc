#include "tracepick/plants/bullet/scene_generator.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "tracepick/common/random_generator.h"

namespace tracepick::bullet {
namespace {

double BoundingRadius(const parts::PartType& type) {
  double r = 0.0;
  for (const Eigen::Vector3d& v : type.visual_mesh.vertices) r = std::max(r, v.norm());
  return r;
}

Eigen::Quaterniond RandomRotation(RandomGenerator* rng) {
  // Uniform on SO(3): a normalised 4-D Gaussian.
  Eigen::Vector4d q;
  do {
    for (int i = 0; i < 4; ++i) q[i] = rng->Gaussian();
  } while (q.norm() < 1e-6);
  q.normalize();
  return Eigen::Quaterniond(q[0], q[1], q[2], q[3]);
}

bool AtRest(const CellWorld& world, int index, double speed, double angular_speed) {
  return world.CalcPartVelocity(index).norm() < speed && world.CalcPartAngularVelocity(index).norm() < angular_speed;
}

// Steps until every part in [first, world.num_parts()) rests for `rest_steps` control periods,
// or `max_time` passes.
void Settle(CellWorld* world, int first, const BinSceneOptions& o, double max_time) {
  const int periods = static_cast<int>(std::ceil(max_time / world->config().servo.control_period));
  int resting = 0;
  for (int k = 0; k < periods && resting < o.rest_steps; ++k) {
    world->StepControlPeriod();
    bool all = true;
    for (int i = first; i < world->num_parts() && all; ++i) all = AtRest(*world, i, o.rest_speed, o.rest_angular_speed);
    resting = all ? resting + 1 : 0;
  }
}

// Steps until every part sleeps, or `max_time` passes.
void WaitForSleep(CellWorld* world, double max_time) {
  const int periods = static_cast<int>(std::ceil(max_time / world->config().servo.control_period));
  for (int k = 0; k < periods; ++k) {
    bool all = true;
    for (int i = 0; i < world->num_parts() && all; ++i) all = world->IsPartAsleep(i);
    if (all) return;
    world->StepControlPeriod();
  }
}

Scene Collect(const CellWorld& world) {
  Scene scene;
  for (int i = 0; i < world.num_parts(); ++i) {
    PartInstance p = world.part(i);
    p.X_WP = world.CalcPartPose(i);
    p.asleep = world.IsPartAsleep(i);
    scene.parts.push_back(std::move(p));
  }
  return scene;
}

}  // namespace

Scene GenerateBinScene(const parts::PartCatalogue& catalogue, const BinSceneOptions& options, const CellConfig& config) {
  if (options.num_parts < 0) {
    throw std::invalid_argument("GenerateBinScene: num_parts = " + std::to_string(options.num_parts) + " must be >= 0");
  }
  std::vector<std::string> mix = options.mix.empty() ? catalogue.names() : options.mix;
  if (mix.empty() && options.num_parts > 0) throw std::invalid_argument("GenerateBinScene: the catalogue is empty");
  std::vector<std::shared_ptr<const parts::PartType>> types;
  const Eigen::Vector3d inner = config.bin.inner_size;
  for (const std::string& name : mix) {
    auto type = std::make_shared<const parts::PartType>(catalogue.Get(name));
    const double d = 2.0 * BoundingRadius(*type);
    if (d >= std::min(inner.x(), inner.y())) {
      throw std::invalid_argument("GenerateBinScene: part '" + name + "' (bounding diameter " + std::to_string(d * 1e3) +
                                  " mm) does not fit in the bin (inner " + std::to_string(inner.x() * 1e3) + " x " +
                                  std::to_string(inner.y() * 1e3) + " mm)");
    }
    types.push_back(std::move(type));
  }

  // The robot waits at initial_q while the parts fall: a fixed obstacle costs nothing to step.
  CellWorld world(config, {}, RobotMode::kFixedObstacle);
  RandomGenerator rng(options.seed);
  const Eigen::Isometry3d& X_RB = config.bin.X_RB;
  for (int n = 0; n < options.num_parts; ++n) {
    const auto& type = types[static_cast<size_t>(rng() % types.size())];
    const double r = BoundingRadius(*type);
    // Top of the pile (in B), so the part falls a short way onto it.
    double top = 0.0;
    for (int i = 0; i < world.num_parts(); ++i) {
      const double z = (X_RB.inverse() * world.CalcPartPose(i).translation()).z();
      top = std::max(top, z + BoundingRadius(*world.part(i).type));
    }
    const double x = (rng.Uniform() - 0.5) * (inner.x() - 2 * r);
    const double y = (rng.Uniform() - 0.5) * (inner.y() - 2 * r);
    const double z = std::max(top, 0.0) + r + options.drop_clearance;
    Eigen::Isometry3d X_BP = Eigen::Isometry3d::Identity();
    X_BP.linear() = RandomRotation(&rng).toRotationMatrix();
    X_BP.translation() = Eigen::Vector3d(x, y, z);
    const int index = world.AddPart(PartInstance{n + 1, type, X_RB * X_BP});
    Settle(&world, index, options, options.max_drop_time);
  }
  Settle(&world, 0, options, options.final_settle_time);
  if (!config.allow_sleeping || options.num_parts == 0 || !(options.sleep_time > 0.0)) return Collect(world);
  // The parts now rest; from rest (as a plant starts from the scene) a pile falls asleep in
  // about 2 s, while in the dropping world the last bumps keep it awake for seconds more.
  CellWorld rest(config, Collect(world).parts, RobotMode::kFixedObstacle);
  WaitForSleep(&rest, options.sleep_time);
  return Collect(rest);
}

Scene GenerateTableScene(const parts::PartType& type, const Eigen::Vector2d& xy, std::uint64_t seed, bool random_orientation,
                         const CellConfig& config) {
  auto shared = std::make_shared<const parts::PartType>(type);
  RandomGenerator rng(seed);
  Eigen::Isometry3d X_WP = Eigen::Isometry3d::Identity();
  if (random_orientation) X_WP.linear() = RandomRotation(&rng).toRotationMatrix();
  // Lowest point of the visual mesh in W, so the part starts 5 mm above the table.
  double lowest = 0.0;
  for (const Eigen::Vector3d& v : type.visual_mesh.vertices) lowest = std::min(lowest, (X_WP.linear() * v).z());
  X_WP.translation() = Eigen::Vector3d(xy.x(), xy.y(), -lowest + 0.005);
  CellWorld world(config, {PartInstance{1, shared, X_WP}});
  BinSceneOptions settle;
  Settle(&world, 0, settle, 2.0);
  return Collect(world);
}

std::vector<Eigen::Isometry3d> ScenePoses(const Scene& scene) {
  std::vector<Eigen::Isometry3d> out;
  for (const PartInstance& p : scene.parts) out.push_back(p.X_WP);
  return out;
}

}  // namespace tracepick::bullet
