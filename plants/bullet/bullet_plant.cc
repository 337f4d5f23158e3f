#include "tracepick/plants/bullet/bullet_plant.h"

#include <cmath>
#include <cstring>
#include <stdexcept>
#include <utility>

#include "tracepick/common/random_generator.h"
#include "tracepick/plants/bullet/cell_render_meshes.h"

namespace tracepick::bullet {

using plants::ArmVector;
using systems::Context;
using systems::EventStatus;

// The per-context world. Copying it (when the framework clones a context's cache) gives an empty
// cache: every context builds its own world on first use, so no two contexts share one.
struct BulletPlant::WorldCache {
  WorldCache() = default;
  WorldCache(const WorldCache&) {}
  WorldCache& operator=(const WorldCache&) {
    world.reset();
    mirror.resize(0);
    return *this;
  }
  std::shared_ptr<CellWorld> world;
  Eigen::VectorXd mirror;  // the state the world holds (bit for bit)
};

BulletPlant::BulletPlant(CellConfig config, Scene scene, SimCameraOptions camera)
    : LeafSystem("bullet_plant"), config_(std::move(config)), scene_(std::move(scene)), camera_(std::move(camera)) {
  // A prototype world checks the URDF, parts and bin now and gives the initial state.
  CellWorld prototype(config_, scene_.parts);
  config_ = prototype.config();  // with the URDF path resolved
  initial_state_ = prototype.GetState();

  // The render scene: robot links, table, bin, parts (poses in this order at render time).
  rendering::RenderScene render;
  for (const motion::RobotLink& link : prototype.robot_model().links()) {
    rendering::RenderMesh mesh = LinkRenderMesh(link);
    if (mesh.mesh.empty()) continue;
    render.Add(std::move(mesh));
    render_links_.push_back(link.name);
  }
  render.Add(TableRenderMesh(config_.table));
  render.Add(BinRenderMesh(config_.bin));
  for (const PartInstance& p : scene_.parts) render.Add(rendering::RenderMesh{p.type->visual_mesh, p.id, p.type->color});
  renderer_ = std::make_unique<rendering::DepthRenderer>(std::move(render));

  using namespace plants::port_names;
  q_cmd_port_ = DeclareVectorInputPort(kJointPositionCommand, plants::kArmJointCount).get_index();
  v_cmd_port_ = DeclareVectorInputPort(kJointVelocityCommand, plants::kArmJointCount, systems::InputPortOptions{false}).get_index();
  gripper_cmd_port_ = DeclareAbstractInputPort<plants::GripperCommand>(kGripperCommand).get_index();

  DeclareDiscreteState(initial_state_);
  world_cache_ = DeclareCacheEntry("bullet world", WorldCache{}, [](const Context&, WorldCache*) {}, {nothing_ticket()});
  DeclarePeriodicDiscreteUpdateEvent(config_.servo.control_period, 0.0, &BulletPlant::Update);

  const std::vector<systems::DependencyTicket> state_only{discrete_state_ticket()};
  DeclareVectorOutputPort(kJointPosition, plants::kArmJointCount, &BulletPlant::CalcJointPosition, state_only);
  DeclareVectorOutputPort(kJointVelocity, plants::kArmJointCount, &BulletPlant::CalcJointVelocity, state_only);
  DeclareAbstractOutputPort(kGripperState, &BulletPlant::CalcGripperState, state_only);
  for (const auto& [port, frame] : {std::pair{kXRTcp, "tcp"}, std::pair{kXRTcpS, "tcp_s"}, std::pair{kXRTcpC, "tcp_c"}}) {
    const std::string f = frame;
    DeclareAbstractOutputPort<Eigen::Isometry3d>(
        port, Eigen::Isometry3d::Identity(),
        [this, f](const Context& c, Eigen::Isometry3d* X) { *X = SyncedWorld(c).CalcFramePose(f); }, state_only);
  }
  DeclareAbstractOutputPort(kCameraFrame, &BulletPlant::CalcCameraFrame, state_only);
  DeclareAbstractOutputPort(kGeometryPoses, &BulletPlant::CalcGeometryPoses, state_only);
  DeclareAbstractOutputPort(kCheatPartPoses, &BulletPlant::CalcPartPoses, state_only);
}

BulletPlant::~BulletPlant() = default;

CellWorld& BulletPlant::SyncedWorld(const Context& context) const {
  WorldCache& cache = get_mutable_cache_value(context, world_cache_).get_mutable_value<WorldCache>();
  const Eigen::VectorXd& x = context.get_discrete_state(0);
  const bool in_sync = cache.world && cache.mirror.size() == x.size() &&
                       std::memcmp(cache.mirror.data(), x.data(), sizeof(double) * x.size()) == 0;
  if (!in_sync) {
    cache.world = std::make_shared<CellWorld>(config_, scene_.parts);
    cache.world->SetState(x);
    cache.mirror = x;
  }
  return *cache.world;
}

const CellWorld& BulletPlant::GetWorld(const Context& context) const { return SyncedWorld(context); }

void BulletPlant::SetWorldState(Context* context, const Eigen::VectorXd& state) const {
  if (state.size() != initial_state_.size()) {
    throw std::invalid_argument("BulletPlant::SetWorldState: state has " + std::to_string(state.size()) +
                                " values, this plant's has " + std::to_string(initial_state_.size()));
  }
  context->SetDiscreteState(0, state);
}

EventStatus BulletPlant::Update(const Context& context, systems::DiscreteValues* next) const {
  CellWorld& world = SyncedWorld(context);
  const Eigen::VectorXd& q = get_input_port(q_cmd_port_).Eval(context);
  const Eigen::VectorXd v =
      get_input_port(v_cmd_port_).HasValue(context) ? get_input_port(v_cmd_port_).Eval(context) : Eigen::VectorXd::Zero(6);
  const auto& gripper = get_input_port(gripper_cmd_port_).Eval<plants::GripperCommand>(context);
  try {
    world.SetArmCommand(ArmVector(q), ArmVector(v));
    world.SetGripperCommand(gripper);
    world.StepControlPeriod();
  } catch (const std::exception& e) {
    // The world no longer mirrors the state: the next use rebuilds it from the (unchanged) state.
    get_mutable_cache_value(context, world_cache_).get_mutable_value<WorldCache>().mirror.resize(0);
    return EventStatus::Failed(e.what());
  }
  WorldCache& cache = get_mutable_cache_value(context, world_cache_).get_mutable_value<WorldCache>();
  Eigen::VectorXd& x = next->get_mutable_value(0);
  world.GetState(&x);
  cache.mirror = x;
  return EventStatus::Succeeded();
}

void BulletPlant::CalcJointPosition(const Context& context, Eigen::VectorXd* y) const {
  *y = SyncedWorld(context).joint_positions();
}
void BulletPlant::CalcJointVelocity(const Context& context, Eigen::VectorXd* y) const {
  *y = SyncedWorld(context).joint_velocities();
}
void BulletPlant::CalcGripperState(const Context& context, plants::GripperState* y) const {
  *y = SyncedWorld(context).gripper_state();
}
void BulletPlant::CalcGeometryPoses(const Context& context, plants::GeometryPoses* y) const {
  *y = SyncedWorld(context).CalcGeometryPoses();
}
void BulletPlant::CalcPartPoses(const Context& context, plants::PartPoses* y) const {
  *y = SyncedWorld(context).CalcPartPoses();
}

void BulletPlant::CalcCameraFrame(const Context& context, plants::CameraFrame* y) const {
  const CellWorld& world = SyncedWorld(context);
  std::vector<Eigen::Isometry3d> X_WG;
  X_WG.reserve(renderer_->scene().size());
  for (const std::string& link : render_links_) X_WG.push_back(world.CalcFramePose(link));
  const TableConfig& t = config_.table;
  X_WG.emplace_back(Eigen::Translation3d(t.centre_xy.x(), t.centre_xy.y(), -t.size.z() / 2));
  X_WG.push_back(config_.bin.X_RB);
  for (int i = 0; i < world.num_parts(); ++i) X_WG.push_back(world.CalcPartPose(i));

  const Eigen::Isometry3d X_RC = world.CalcFramePose("tcp_c");
  rendering::RenderOutput out;
  renderer_->Render(X_WG, X_RC, camera_.intrinsics, camera_.render, &out);
  if (camera_.noise.enabled) {
    const auto step = static_cast<std::uint64_t>(std::llround(world.time() / config_.servo.control_period));
    RandomGenerator rng(DeriveSeed(camera_.noise_seed, step));
    rendering::ApplyDepthNoise(camera_.noise, camera_.intrinsics, &rng, &out.depth);
  }
  y->depth = std::move(out.depth);
  y->intrinsics = camera_.intrinsics;
  y->X_RC = X_RC;
  y->timestamp = world.time();
  if (camera_.render.color) {
    y->color = std::move(out.color);
  } else {
    y->color.reset();
  }
  if (camera_.render.labels) {
    y->cheat_part_ids = std::move(out.labels);
  } else {
    y->cheat_part_ids.reset();
  }
}

}  // namespace tracepick::bullet
