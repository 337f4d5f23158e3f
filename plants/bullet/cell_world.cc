#include "tracepick/plants/bullet/cell_world.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <sstream>
#include <stdexcept>

#include <BulletCollision/BroadphaseCollision/btDbvtBroadphase.h>
#include <BulletCollision/CollisionDispatch/btCollisionDispatcher.h>
#include <BulletCollision/CollisionDispatch/btDefaultCollisionConfiguration.h>
#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletCollision/CollisionShapes/btCompoundShape.h>
#include <BulletCollision/CollisionShapes/btConvexHullShape.h>
#include <BulletCollision/CollisionShapes/btCylinderShape.h>
#include <BulletCollision/CollisionShapes/btSphereShape.h>
#include <BulletDynamics/Dynamics/btRigidBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyPoint2Point.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

#include "tracepick/plants/bullet/multibody_builder.h"
#include "tracepick/plants/bullet/one_sided_joint_rows.h"
#include "tracepick/plants/bullet/suction_seal.h"
#include "tracepick/systems/motion/kinematics/models_directory.h"

namespace tracepick::bullet {
namespace {

using plants::ArmVector;
using plants::kArmJointCount;

// State layout (see state_size()).
constexpr int kTime = 0;
constexpr int kArmQ = 1;
constexpr int kArmV = kArmQ + kArmJointCount;
constexpr int kFingerQ = kArmV + kArmJointCount;  // 2
constexpr int kFingerV = kFingerQ + 2;             // 2
constexpr int kSensors = kFingerV + 2;             // jaw force, object detected, sealed, vacuum level
constexpr int kAttach = kSensors + 4;              // attached part index (-1), holding force (N), then 24
constexpr int kAttachFrames = kAttach + 2;         // 3 x (pivot in pad link K, pivot in part P)
constexpr int kCommand = kAttachFrames + 18;       // the held gripper command (8 fields)
constexpr int kJawLock = kCommand + 8;             // per finger, the self-locking drive's position
constexpr int kPartsBegin = kJawLock + 2;
constexpr int kPartStride = 20;  // position 3, rotation 9 (row-major), v 3, w 3, activation state and timer
// Cap of the centre attachment point's impulse, x holding force x dt (see CheckBreak).
constexpr double kAttachmentImpulseFactor = 10.0;
// How far (m) the pad's lip may lift off the part before the seal opens (see CheckBreak).
constexpr double kPeelLipLift = 0.0005;
// Friction coefficient of the pad's rubber lip on a part (for the seal's shear limit).
constexpr double kPadFriction = 1.0;

std::string Fmt(double x) {
  std::ostringstream out;
  out << x;
  return out.str();
}

// Link colliders and rigid bodies carry no user data of ours except this tag, so contact
// queries can tell what they touch.
enum class BodyKind { kRobot, kStatic, kPart };

void PutMatrix(const btMatrix3x3& R, double* out) {
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) out[3 * i + j] = R[i][j];
  }
}
btMatrix3x3 GetMatrix(const double* in) {
  return btMatrix3x3(in[0], in[1], in[2], in[3], in[4], in[5], in[6], in[7], in[8]);
}
void PutVector(const btVector3& v, double* out) {
  out[0] = v.x();
  out[1] = v.y();
  out[2] = v.z();
}
btVector3 GetVector(const double* in) { return btVector3(in[0], in[1], in[2]); }

// A jaw finger's drive: a velocity motor whose impulse towards the target is capped at the
// commanded force, but whose impulse against the finger overrunning the screw (moving towards the
// target faster than commanded, e.g. flung by a contact) is capped at the screw's holding force.
// (btMultiBodyJointMotor only has one symmetric cap.)
class JawDriveMotor final : public OneSidedJointMotor {
 public:
  using OneSidedJointMotor::OneSidedJointMotor;
  /// direction: sign of (target - q); 0 at the target (both caps = drive).
  void SetCaps(double drive_impulse, double hold_impulse, int direction) {
    setMaxAppliedImpulse(drive_impulse);  // what the jaw sensors compare against
    lower_ = direction > 0 ? -hold_impulse : -drive_impulse;
    upper_ = direction < 0 ? hold_impulse : drive_impulse;
  }

 private:
  void BoundRow(btMultiBodySolverConstraint& row) const override {
    row.m_lowerLimit = lower_;
    row.m_upperLimit = upper_;
  }
  double lower_ = 0.0, upper_ = 0.0;
};

// Bullet's multibody world with one change: a step in which no awake body touches anything and
// the pad holds nothing (the arm moving over a sleeping pile: most of a pick cycle) solves its
// rows with CellConfig::free_motion_solver_iterations. Such a step has only the arm's servo and
// jaw rows. Any contact or a held part gets CellConfig::solver_iterations (15 or 20 iterations
// for every step broke the medium-pad motor lift test). Contacts are known here: Bullet runs the
// collision detection of the step before its constraint solve.
class CellDynamicsWorld : public btMultiBodyDynamicsWorld {
 public:
  using btMultiBodyDynamicsWorld::btMultiBodyDynamicsWorld;

  // Set by CellWorld::Impl::Build from CellConfig.
  int full_iterations{0};
  int free_iterations{0};
  bool pad_attached{false};  // the vacuum pad holds a part (a jaw's part counts by its contacts)
  int last_iterations{0};

  void solveConstraints(btContactSolverInfo& info) override {
    last_iterations = pad_attached || AnyAwakeContact() ? full_iterations : free_iterations;
    info.m_numIterations = last_iterations;
    btMultiBodyDynamicsWorld::solveConstraints(info);
  }

 private:
  // A manifold point lies within the contact margin, so a contact about to happen counts too.
  bool AnyAwakeContact() {
    btDispatcher* dispatcher = getDispatcher();
    for (int i = 0, n = dispatcher->getNumManifolds(); i < n; ++i) {
      const btPersistentManifold* m = dispatcher->getManifoldByIndexInternal(i);
      if (m->getNumContacts() > 0 && (m->getBody0()->isActive() || m->getBody1()->isActive())) return true;
    }
    return false;
  }
};

}  // namespace

struct CellWorld::Impl {
  CellConfig config;
  motion::RobotModel robot;
  MultiBodyModel arm;

  // Bullet world (declaration order = construction order; destroyed in reverse).
  btDefaultCollisionConfiguration collision_config;
  btCollisionDispatcher dispatcher{&collision_config};
  btDbvtBroadphase broadphase;
  btMultiBodyConstraintSolver solver;
  std::unique_ptr<CellDynamicsWorld> world;

  RobotMode robot_mode = RobotMode::kSimulated;
  bool robot_fixed = false;  // kFixedObstacle, once construction has posed the robot
  std::vector<std::unique_ptr<btMultiBodyLinkCollider>> colliders;
  std::vector<std::unique_ptr<btCollisionObject>> robot_obstacles;  // kFixedObstacle: per link shape
  std::vector<std::unique_ptr<btMultiBodyConstraint>> constraints;  // motors and limits
  std::vector<OneSidedJointMotor*> motors;                       // per Bullet link
  // Self-locking jaw drive: per finger, a limit constraint that keeps the finger between its drive
  // position and its target (see UpdateJawLock).
  OneSidedJointLimit* jaw_locks[2] = {nullptr, nullptr};
  JawDriveMotor* jaw_drives[2] = {nullptr, nullptr};  // = motors[finger_links[k]]
  double jaw_lock_q[2] = {0.0, 0.0};  // where each finger's drive holds it (m)
  int arm_links[kArmJointCount];
  int finger_links[2];
  int pad_link = -1;  // Bullet link that carries tcp_s
  double finger_stroke = 0.02;

  // Static cell.
  std::vector<std::unique_ptr<btCollisionShape>> static_shapes;
  std::vector<std::unique_ptr<btRigidBody>> static_bodies;

  // Parts.
  struct Part {
    PartInstance instance;
    std::unique_ptr<btCompoundShape> shape;
    std::vector<std::unique_ptr<btCollisionShape>> children;
    std::unique_ptr<btRigidBody> body;
  };
  std::vector<Part> parts;

  // Commands and controller state.
  ArmVector q_cmd = ArmVector::Zero();
  ArmVector v_ff = ArmVector::Zero();
  plants::GripperCommand gripper_command;
  double time = 0.0;

  // Sensors (written each control period / physics step).
  double jaw_force = 0.0;
  bool object_detected = false;
  bool sealed = false;
  double vacuum_level = 0.0;

  // Vacuum attachment: three point-to-point constraints on the pad face (the pad centre and two
  // points 10 mm from it) hold the part rigidly. (btMultiBodyFixedConstraint would do it with one
  // constraint, but its rotation rows against a btRigidBody did not hold a part at rest here.)
  int attached = -1;
  double holding_force = 0.0;
  std::vector<std::unique_ptr<btMultiBodyPoint2Point>> attachment;
  btVector3 pivots_A[3], pivots_B[3];  // in the pad link frame K and the part frame P

  Impl(CellConfig c, RobotMode mode)
      : config(std::move(c)), robot(LoadRobot(config)), arm(BuildMultiBody(robot, Source())), robot_mode(mode) {}
  // Takes everything out of the world before the members holding it go, also when the
  // CellWorld constructor threw half way (its destructor then never runs).
  ~Impl();

  static motion::RobotModel LoadRobot(CellConfig& c) {
    if (c.urdf_path.empty()) c.urdf_path = motion::FindModelFile("ur10/ur10.urdf");
    return motion::RobotModel::FromUrdfFile(c.urdf_path);
  }
  std::string Source() const { return "URDF '" + config.urdf_path + "'"; }

  btMultiBody& mb() { return *arm.body; }
  const btMultiBody& mb() const { return *arm.body; }

  void Build();
  void AddRobotDynamics();
  void AddRobotObstacles();
  void RequireSimulatedRobot(const char* what) const;
  void BuildStatic();
  void AddPartBody(Part* part);
  void UpdateColliders();
  void MountPad(plants::PadSize pad);
  void ControlUpdate();
  void PhysicsStep();
  void TryAttach();
  void Attach(int index, const btVector3& pivot_W);
  void SetAttachmentCaps();
  void AddAttachment(int index);
  void Detach();
  void CheckBreak();
  void CheckStability() const;
  void UpdateJawSensors();
  void UpdateJawLock();       // ratchets the drive positions, then ApplyJawLock
  void ApplyJawLock();        // the limits from the drive positions and the target
  void ResetJawLock();        // the drives hold the fingers where they are (after a teleport)
  double JawTarget() const { return std::clamp(gripper_command.distance_mm * 1e-3 / 2.0, 0.0, finger_stroke); }
  // A finger's speed: half the jaw speed, capped by the URDF finger velocity (m/s).
  double FingerSpeed(int link) const {
    const double speed = gripper_command.speed_mm_s * 1e-3 / 2.0;
    const double limit = arm.joints[link].velocity_limit;
    return std::isfinite(limit) ? std::min(speed, limit) : speed;
  }
  double HoldingForce() const {
    if (!gripper_command.activate_module) return 0.0;
    const double r = plants::PadDiameter(gripper_command.pad) / 2.0;
    return gripper_command.module_strength / 255.0 * M_PI * r * r * config.gripper.max_pressure_difference;
  }
};

void CellWorld::Impl::Build() {
  for (const auto& [field, value] : {std::pair<const char*, int>{"solver_iterations", config.solver_iterations},
                                     {"free_motion_solver_iterations", config.free_motion_solver_iterations}}) {
    if (value < 1) throw std::invalid_argument(std::string("CellConfig: ") + field + " " + std::to_string(value) + " < 1");
  }
  world = std::make_unique<CellDynamicsWorld>(&dispatcher, &broadphase, &solver, &collision_config);
  world->setGravity(ToBt(config.gravity));
  world->full_iterations = config.solver_iterations;
  world->free_iterations = config.free_motion_solver_iterations;
  // (The iteration count is set per step: CellDynamicsWorld::solveConstraints.)
  btContactSolverInfo& info = world->getSolverInfo();
  // Deterministic order of constraint rows (no randomisation).
  info.m_solverMode &= ~SOLVER_RANDMIZE_ORDER;
  // Static and sleeping bodies keep their AABBs: a settled bin then costs (almost) nothing.
  world->setForceUpdateAllAabbs(false);

  // Which Bullet links are the arm joints and the fingers.
  int arm_found = 0;
  const std::string left = "finger_left_joint", right = "finger_right_joint";
  finger_links[0] = finger_links[1] = -1;
  for (int i = 0; i < static_cast<int>(arm.joints.size()); ++i) {
    const MultiBodyJoint& j = arm.joints[i];
    if (j.name == left) {
      finger_links[0] = i;
    } else if (j.name == right) {
      finger_links[1] = i;
    } else if (arm_found < kArmJointCount && !j.mimic) {
      arm_links[arm_found++] = i;
    }
  }
  if (arm_found < kArmJointCount) {
    throw std::runtime_error(Source() + ": has " + std::to_string(arm_found) + " arm joints; the plant needs " +
                             std::to_string(kArmJointCount));
  }
  if (finger_links[0] < 0 || finger_links[1] < 0) {
    throw std::runtime_error(Source() + ": has no prismatic joints '" + left + "' and '" + right +
                             "' (the parallel jaw's fingers)");
  }
  for (const char* frame : {"tcp", "tcp_s", "tcp_c"}) {
    if (!robot.HasLink(frame)) throw std::runtime_error(Source() + ": has no frame (link) '" + std::string(frame) + "'");
  }
  pad_link = arm.frames.at("tcp_s").bullet_link;
  finger_stroke = std::min(arm.joints[finger_links[0]].upper, arm.joints[finger_links[1]].upper);

  if (!(config.gripper.jaw_holding_force >= 0.0) || !std::isfinite(config.gripper.jaw_holding_force)) {
    throw std::invalid_argument("CellConfig: gripper.jaw_holding_force " + Fmt(config.gripper.jaw_holding_force) +
                                " N must be finite and >= 0");
  }
  motors.assign(arm.joints.size(), nullptr);
  if (robot_mode == RobotMode::kSimulated) AddRobotDynamics();
  BuildStatic();
}

// The arm and gripper as the servoed multibody: link colliders, joint motors and limits.
void CellWorld::Impl::AddRobotDynamics() {
  world->addMultiBody(arm.body.get());
  for (int b = 0; b <= mb().getNumLinks(); ++b) {
    if (!arm.link_shapes[b]) continue;
    auto collider = std::make_unique<btMultiBodyLinkCollider>(arm.body.get(), b - 1);
    collider->setCollisionShape(arm.link_shapes[b].get());
    collider->setWorldTransform(ToBt(arm.CalcBulletLinkPose(b - 1)));
    collider->setFriction(1.0);
    collider->setUserIndex(static_cast<int>(BodyKind::kRobot));
    const bool is_base = b == 0;
    world->addCollisionObject(collider.get(), is_base ? int(btBroadphaseProxy::StaticFilter) : int(btBroadphaseProxy::DefaultFilter),
                              is_base ? int(btBroadphaseProxy::AllFilter ^ btBroadphaseProxy::StaticFilter)
                                      : int(btBroadphaseProxy::AllFilter));
    if (is_base) {
      collider->setCollisionFlags(collider->getCollisionFlags() | btCollisionObject::CF_STATIC_OBJECT);
      mb().setBaseCollider(collider.get());
    } else {
      mb().getLink(b - 1).m_collider = collider.get();
    }
    colliders.push_back(std::move(collider));
  }

  // One velocity motor per joint (torque-limited), and limit constraints where limits are finite.
  for (int i = 0; i < static_cast<int>(arm.joints.size()); ++i) {
    const MultiBodyJoint& j = arm.joints[i];
    const bool finger = i == finger_links[0] || i == finger_links[1];
    std::unique_ptr<OneSidedJointMotor> motor;
    if (finger) {
      auto drive = std::make_unique<JawDriveMotor>(arm.body.get(), i);
      jaw_drives[i == finger_links[0] ? 0 : 1] = drive.get();
      motor = std::move(drive);
    } else {
      motor = std::make_unique<OneSidedJointMotor>(arm.body.get(), i);
    }
    motors[i] = motor.get();
    world->addMultiBodyConstraint(motor.get());
    constraints.push_back(std::move(motor));
    // A self-locking jaw's limits (UpdateJawLock) lie within the stroke: they are its end stops.
    const bool locked_finger = finger && config.gripper.jaw_holding_force > 0.0;
    if (std::isfinite(j.lower) && std::isfinite(j.upper) && !locked_finger) {
      auto limit = std::make_unique<OneSidedJointLimit>(arm.body.get(), i, j.lower, j.upper);
      world->addMultiBodyConstraint(limit.get());
      constraints.push_back(std::move(limit));
    }
  }
  for (int k = 0; k < 2; ++k) {
    if (auto* col = mb().getLink(finger_links[k]).m_collider) col->setFriction(config.gripper.finger_friction);
    const int i = finger_links[k];
    auto lock = std::make_unique<OneSidedJointLimit>(arm.body.get(), i, 0.0, finger_stroke);
    jaw_locks[k] = lock.get();
    lock->setMaxAppliedImpulse(config.gripper.jaw_holding_force * config.time_step);
    world->addMultiBodyConstraint(lock.get());
    constraints.push_back(std::move(lock));
  }
}

// The robot at its current pose as static collision objects (RobotMode::kFixedObstacle), friction
// 1 like the arm's links (the fingers too). Asleep like the bin: tested against awake parts only.
void CellWorld::Impl::AddRobotObstacles() {
  for (int b = 0; b <= mb().getNumLinks(); ++b) {
    if (!arm.link_shapes[b]) continue;
    auto obstacle = std::make_unique<btCollisionObject>();
    obstacle->setCollisionShape(arm.link_shapes[b].get());
    obstacle->setWorldTransform(ToBt(arm.CalcBulletLinkPose(b - 1)));
    obstacle->setFriction(1.0);
    obstacle->setUserIndex(static_cast<int>(BodyKind::kRobot));
    obstacle->setCollisionFlags(obstacle->getCollisionFlags() | btCollisionObject::CF_STATIC_OBJECT);
    obstacle->setActivationState(ISLAND_SLEEPING);
    world->addCollisionObject(obstacle.get(), int(btBroadphaseProxy::StaticFilter),
                              int(btBroadphaseProxy::AllFilter ^ btBroadphaseProxy::StaticFilter));
    robot_obstacles.push_back(std::move(obstacle));
  }
  robot_fixed = true;
}

void CellWorld::Impl::RequireSimulatedRobot(const char* what) const {
  if (robot_fixed) {
    throw std::logic_error(std::string("CellWorld::") + what + ": the robot is a fixed obstacle in this world (RobotMode::kFixedObstacle)");
  }
}

void CellWorld::Impl::BuildStatic() {
  auto add_box = [&](const Eigen::Vector3d& size, const Eigen::Isometry3d& X_WG, double friction) {
    auto shape = std::make_unique<btBoxShape>(ToBt(Eigen::Vector3d(size / 2.0)));
    shape->setMargin(kPrimitiveMargin);
    shape->initializePolyhedralFeatures();
    btRigidBody::btRigidBodyConstructionInfo ci(0.0, nullptr, shape.get());
    ci.m_startWorldTransform = ToBt(X_WG);
    ci.m_friction = friction;
    auto body = std::make_unique<btRigidBody>(ci);
    body->setUserIndex(static_cast<int>(BodyKind::kStatic));
    // Bullet leaves static bodies "active" (it only updates the activation of moving ones), which
    // made it test every sleeping part against the bin and table each step. Asleep, a static body
    // is still tested against every awake body.
    body->setActivationState(ISLAND_SLEEPING);
    world->addRigidBody(body.get());
    static_shapes.push_back(std::move(shape));
    static_bodies.push_back(std::move(body));
  };
  const TableConfig& t = config.table;
  add_box(t.size, Eigen::Isometry3d(Eigen::Translation3d(t.centre_xy.x(), t.centre_xy.y(), -t.size.z() / 2)),
          config.bin.friction);
  const BinConfig& b = config.bin;
  const double w = b.wall_thickness;
  const Eigen::Vector3d in = b.inner_size;
  if (!(in.minCoeff() > 0.0) || !(w > 0.0) || !in.allFinite() || !std::isfinite(w)) {
    throw std::invalid_argument("BinConfig: inner_size and wall_thickness must be positive and finite");
  }
  // Floor below the inner floor surface, walls around it up to the wall height.
  add_box({in.x() + 2 * w, in.y() + 2 * w, w}, b.X_RB * Eigen::Translation3d(0, 0, -w / 2), b.friction);
  add_box({w, in.y() + 2 * w, in.z()}, b.X_RB * Eigen::Translation3d(in.x() / 2 + w / 2, 0, in.z() / 2), b.friction);
  add_box({w, in.y() + 2 * w, in.z()}, b.X_RB * Eigen::Translation3d(-in.x() / 2 - w / 2, 0, in.z() / 2), b.friction);
  add_box({in.x(), w, in.z()}, b.X_RB * Eigen::Translation3d(0, in.y() / 2 + w / 2, in.z() / 2), b.friction);
  add_box({in.x(), w, in.z()}, b.X_RB * Eigen::Translation3d(0, -in.y() / 2 - w / 2, in.z() / 2), b.friction);
}

void CellWorld::Impl::AddPartBody(Part* part) {
  const parts::PartType& type = *part->instance.type;
  part->shape = std::make_unique<btCompoundShape>(/*enableDynamicAabbTree=*/false);
  for (const parts::CollisionPrimitive& p : type.collision) {
    std::unique_ptr<btCollisionShape> child;
    switch (p.kind) {
      case parts::CollisionPrimitive::Kind::kBox: {
        auto box = std::make_unique<btBoxShape>(ToBt(Eigen::Vector3d(p.size / 2.0)));
        box->setMargin(kPrimitiveMargin);
        box->initializePolyhedralFeatures();
        child = std::move(box);
        break;
      }
      case parts::CollisionPrimitive::Kind::kCylinder:
        if (config.polyhedral_part_cylinders) {
          child = MakeCylinderHull(p.size.x(), p.size.z(), kPrimitiveMargin);
        } else {
          child = std::make_unique<btCylinderShapeZ>(btVector3(p.size.x(), p.size.y(), p.size.z() / 2.0));
          child->setMargin(kPrimitiveMargin);
        }
        break;
      case parts::CollisionPrimitive::Kind::kSphere:
        child = std::make_unique<btSphereShape>(p.size.x());
        break;
      case parts::CollisionPrimitive::Kind::kConvexHull:
        // Hull margins lie outside the points: keep them small (a part rests this much high).
        // Polyhedral clipping on a part's many-vertex hull is slow (the baseplate's: ~10x the
        // whole step): GJK contacts unless configured.
        child = MakeHull(p.hull_points, kPrimitiveMargin, config.polyhedral_part_cylinders);
        break;
    }
    part->shape->addChildShape(ToBt(p.X_PG), child.get());
    part->children.push_back(std::move(child));
  }
  btRigidBody::btRigidBodyConstructionInfo ci(type.mass, nullptr, part->shape.get(), ToBt(type.principal_inertia));
  ci.m_startWorldTransform = ToBt(part->instance.X_WP);
  ci.m_friction = type.friction;
  ci.m_restitution = type.restitution;
  part->body = std::make_unique<btRigidBody>(ci);
  part->body->setUserIndex(static_cast<int>(BodyKind::kPart));
  // A part at rest for a while sleeps (costs nothing) until something touches it. Bullet's default
  // thresholds (0.8 m/s, 1 rad/s) would put slowly sliding parts to sleep: use small ones. The
  // activation state and timer are part of the state vector, so sleeping stays deterministic.
  part->body->setSleepingThresholds(config.sleep_linear_speed, config.sleep_angular_speed);
  if (!config.allow_sleeping) {
    part->body->setActivationState(DISABLE_DEACTIVATION);
  } else if (part->instance.asleep) {
    part->body->setActivationState(ISLAND_SLEEPING);
  }
  world->addRigidBody(part->body.get());
}

void CellWorld::Impl::UpdateColliders() {
  btAlignedObjectArray<btQuaternion> world_to_local;
  btAlignedObjectArray<btVector3> local_origin;
  mb().updateCollisionObjectWorldTransforms(world_to_local, local_origin);
}

// The commanded pad's cup on the gripper (an instant change: the modular gripper's cups are
// not changed by the robot here). Its colliders' AABBs follow at once.
void CellWorld::Impl::MountPad(plants::PadSize pad) {
  if (!arm.MountPad(pad)) return;
  for (const auto& collider : colliders) world->updateSingleAabb(collider.get());
}

// The UR-like servo (and the jaw and vacuum controllers) at the control rate.
void CellWorld::Impl::ControlUpdate() {
  if (robot_mode != RobotMode::kSimulated) return;  // no servo, no gripper
  const double dt = config.time_step;
  for (int k = 0; k < kArmJointCount; ++k) {
    const int i = arm_links[k];
    const MultiBodyJoint& j = arm.joints[i];
    const double q = mb().getJointPos(i);
    double v = v_ff[k] + config.servo.position_gain * (q_cmd[k] - q);
    if (std::isfinite(j.velocity_limit)) v = std::clamp(v, -j.velocity_limit, j.velocity_limit);
    motors[i]->setVelocityTarget(v);
    motors[i]->setMaxAppliedImpulse(std::isfinite(j.effort_limit) ? j.effort_limit * dt : 1e6 * dt);
  }
  // Jaw: each finger moves to half the commanded opening at half the jaw speed, pushing with at
  // most the commanded force (a force-limited electric jaw: a part is held only by friction).
  const double target = JawTarget();
  for (int k = 0; k < 2; ++k) {
    const int i = finger_links[k];
    const double speed = FingerSpeed(i);
    const double error = target - mb().getJointPos(i);
    const double v = std::clamp(config.gripper.jaw_position_gain * error, -speed, speed);
    motors[i]->setVelocityTarget(v);
    const int direction = error > 1e-6 ? 1 : (error < -1e-6 ? -1 : 0);
    jaw_drives[k]->SetCaps(gripper_command.force_n * dt, config.gripper.jaw_holding_force * dt, direction);
  }
  UpdateJawLock();
  // Vacuum.
  if (!gripper_command.activate_module) {
    if (attached >= 0) Detach();
  } else if (attached < 0) {
    TryAttach();
  } else {
    holding_force = HoldingForce();
    SetAttachmentCaps();
  }
  sealed = attached >= 0;
  vacuum_level = sealed ? gripper_command.module_strength / 255.0 : 0.0;
}

// An electric parallel jaw's lead screw is self-locking: the motor moves the fingers (with at most
// the commanded force), but a load on a finger can neither drive it back nor pull it ahead of the
// screw, up to the screw's holding force. The drive position s of each finger ratchets towards the
// target as the finger advances (never back), and a unilateral limit capped at jaw_holding_force
// keeps the finger between s and where the screw can take it this control period (the jaw speed,
// x 1.5 so the limit never brakes the motor). (Backdrivable 50 g fingers held only by a 10 N
// motor were squeezed sideways by the arm pressing a finger tip onto a part and blew up, and a
// closing finger wedged on a part's edge was shot inwards at 3 m/s: issue #3.)
void CellWorld::Impl::UpdateJawLock() {
  const double target = JawTarget();
  for (int k = 0; k < 2; ++k) {
    const double q = std::clamp(mb().getJointPos(finger_links[k]), 0.0, finger_stroke);
    double& s = jaw_lock_q[k];
    if (target < s) {
      s = std::max(target, std::min(s, q));  // closing: follows the finger inwards only
    } else if (target > s) {
      s = std::min(target, std::max(s, q));  // opening: outwards only
    }
  }
  ApplyJawLock();
}

void CellWorld::Impl::ApplyJawLock() {
  if (robot_mode != RobotMode::kSimulated) return;
  const double target = JawTarget();
  for (int k = 0; k < 2; ++k) {
    const double s = jaw_lock_q[k];
    const double reach = 1.5 * FingerSpeed(finger_links[k]) * config.servo.control_period;
    const double ahead = target < s ? std::max(target, s - reach) : std::min(target, s + reach);
    jaw_locks[k]->setLowerBound(std::min(s, ahead));
    jaw_locks[k]->setUpperBound(std::max(s, ahead));
  }
}

void CellWorld::Impl::ResetJawLock() {
  for (int k = 0; k < 2; ++k) jaw_lock_q[k] = std::clamp(mb().getJointPos(finger_links[k]), 0.0, finger_stroke);
  ApplyJawLock();
}

void CellWorld::Impl::TryAttach() {
  const Eigen::Isometry3d X_WD = arm.CalcLinkPose("tcp_s");
  const double diameter = plants::PadDiameter(gripper_command.pad);
  const btVector3 tip = ToBt(Eigen::Vector3d(X_WD.translation()));
  plants::SuctionSealParams params;
  for (int i = 0; i < static_cast<int>(parts.size()); ++i) {
    btVector3 lo, hi;
    parts[i].body->getAabb(lo, hi);
    const btVector3 pad(params.search_distance, params.search_distance, params.search_distance);
    lo -= pad;
    hi += pad;
    if (tip.x() < lo.x() || tip.y() < lo.y() || tip.z() < lo.z() || tip.x() > hi.x() || tip.y() > hi.y() || tip.z() > hi.z()) {
      continue;
    }
    const Eigen::Isometry3d X_WP = ToEigen(parts[i].body->getWorldTransform());
    const plants::SuctionSealResult seal =
        plants::TestSuctionSeal(parts[i].instance.type->visual_mesh, X_WP, X_WD, diameter, params);
    if (!seal.sealed) continue;
    // "Touching": the rim point nearest the surface lies on it (pressed in, or within 2 mm in
    // front of the lip; a tilted face is reached by the near side of the rim first).
    const double ahead = (seal.contact_point_W - X_WD.translation()).dot(X_WD.linear().col(2)) -
                         diameter / 2.0 * std::sin(seal.axis_angle);
    if (ahead > 0.002) continue;
    Attach(i, tip);
    return;
  }
}

void CellWorld::Impl::Attach(int index, const btVector3& pivot_W) {
  btRigidBody* body = parts[index].body.get();
  const btTransform X_WK = ToBt(arm.CalcBulletLinkPose(pad_link));
  const Eigen::Isometry3d X_WD = arm.CalcLinkPose("tcp_s");
  const btVector3 x_W = ToBt(Eigen::Vector3d(X_WD.linear().col(0))), y_W = ToBt(Eigen::Vector3d(X_WD.linear().col(1)));
  const double r = plants::PadDiameter(gripper_command.pad) / 2.0;
  const btVector3 points_W[3] = {pivot_W, pivot_W + r * x_W, pivot_W + r * y_W};
  for (int k = 0; k < 3; ++k) {
    pivots_A[k] = X_WK.inverse() * points_W[k];
    pivots_B[k] = body->getWorldTransform().inverse() * points_W[k];
  }
  holding_force = HoldingForce();
  AddAttachment(index);
}

void CellWorld::Impl::AddAttachment(int index) {
  btRigidBody* body = parts[index].body.get();
  body->activate(true);
  for (int k = 0; k < 3; ++k) {
    attachment.push_back(std::make_unique<btMultiBodyPoint2Point>(arm.body.get(), pad_link, body, pivots_A[k], pivots_B[k]));
    world->addMultiBodyConstraint(attachment.back().get());
  }
  SetAttachmentCaps();
  // The pad and the part it holds no longer collide (the seal, not contact, carries the load).
  body->setIgnoreCollisionCheck(mb().getLink(pad_link).m_collider, true);
  attached = index;
  world->pad_attached = true;
}

void CellWorld::Impl::Detach() {
  if (attached < 0) return;
  for (auto& c : attachment) world->removeMultiBodyConstraint(c.get());
  parts[attached].body->setIgnoreCollisionCheck(mb().getLink(pad_link).m_collider, false);
  attachment.clear();
  attached = -1;
  world->pad_attached = false;
  holding_force = 0.0;
}

// The centre point carries the load (capped well above the holding force, so the solver reports
// the load instead of silently limiting it); the two points on the rim, a pad radius out along the
// pad's x and y, carry the moment, and only up to the peel limit F r: a larger moment turns the
// part on the lip (a pad, a bellows most of all, does not clamp like a vice). A part pressed flat
// onto the floor off the pad's centre then lets the floor take the moment, as it does in reality;
// three rigid points let the solver load them with any share of it (the contact problem is
// statically indeterminate) and peeled pressed parts that no real pad would lose.
void CellWorld::Impl::SetAttachmentCaps() {
  const double dt = config.time_step;
  for (std::size_t k = 0; k < attachment.size(); ++k) {
    attachment[k]->setMaxAppliedImpulse((k == 0 ? kAttachmentImpulseFactor : 1.0) * holding_force * dt);
  }
}

// The seal breaks when the load it carried in the last step exceeds what the vacuum holds. With
// F the holding force, T the tension along the pad axis (pulling the part off the pad; negative
// when the arm presses the part onto something), C = max(0, -T) the compression:
//   pull-off  T > F;
//   peeling   the lip lifts more than kPeelLipLift off the part: the rim points (capped at F,
//             SetAttachmentCaps) let a moment beyond the peel limit F r turn the part on the lip;
//   sliding   the force across the axis > mu (F + C), mu = kPadFriction (rubber lip).
// Compression never breaks the seal: a pad pressed onto a part holds.
void CellWorld::Impl::CheckBreak() {
  if (attached < 0) return;
  const btTransform X_WK = ToBt(arm.CalcBulletLinkPose(pad_link));
  const btTransform& X_WP = parts[attached].body->getWorldTransform();
  const btVector3 axis = ToBt(Eigen::Vector3d(arm.CalcLinkPose("tcp_s").linear().col(2)));  // out of the pad
  btVector3 force(0, 0, 0);
  btVector3 gap[3];  // where each point of the part is relative to its point on the pad
  for (int k = 0; k < 3; ++k) {
    btMultiBodyPoint2Point& c = *attachment[k];
    // The impulse the constraint applies to hold the part (positive along -axis when it hangs).
    force += btVector3(c.getAppliedImpulse(0), c.getAppliedImpulse(1), c.getAppliedImpulse(2)) / config.time_step;
    gap[k] = X_WP * pivots_B[k] - X_WK * pivots_A[k];
  }
  const double tension = -force.dot(axis);
  const double compression = std::max(0.0, -tension);
  const double shear = (force + tension * axis).length();
  // The part turned on the pad: the rim points moved along the axis relative to the centre.
  const double lip_lift = std::max(std::abs((gap[1] - gap[0]).dot(axis)), std::abs((gap[2] - gap[0]).dot(axis)));
  if (tension > holding_force || lip_lift > kPeelLipLift || shear > kPadFriction * (holding_force + compression)) {
    Detach();
  }
}

void CellWorld::Impl::UpdateJawSensors() {
  if (robot_mode != RobotMode::kSimulated) return;
  const double target = JawTarget();
  double force = 0.0;
  bool stalled = true;
  for (int k = 0; k < 2; ++k) {
    const int i = finger_links[k];
    force += std::abs(motors[i]->getAppliedImpulse(0)) / config.time_step / 2.0;
    const double q = mb().getJointPos(i);
    const bool short_of_target = std::abs(target - q) > config.gripper.jaw_stall_distance;
    // Stalled on an object: short of the target while pushing with (nearly) the full force.
    const bool pushing = std::abs(motors[i]->getAppliedImpulse(0)) >= 0.9 * motors[i]->getMaxAppliedImpulse();
    stalled = stalled && short_of_target && pushing;
  }
  jaw_force = force;
  object_detected = stalled;
}

void CellWorld::Impl::CheckStability() const {
  const StabilityConfig& s = config.stability;
  auto fail = [&](const std::string& what) {
    throw std::runtime_error("CellWorld: unstable simulation at t = " + Fmt(time) + " s: " + what);
  };
  for (int i = 0; i < static_cast<int>(arm.joints.size()); ++i) {
    const MultiBodyJoint& j = arm.joints[i];
    const double q = mb().getJointPos(i), v = mb().getJointVel(i);
    if (!std::isfinite(q) || !std::isfinite(v)) fail("joint '" + j.name + "' is not finite (q " + Fmt(q) + ", v " + Fmt(v) + ")");
    // Contacts knock the light fingers about: only a speed far beyond the limit is a blow-up.
    const double bound = std::isfinite(j.velocity_limit) ? s.max_joint_speed_factor * j.velocity_limit + 1.0 : 100.0;
    if (std::abs(v) > bound) fail("joint '" + j.name + "' speed " + Fmt(std::abs(v)) + " exceeds " + Fmt(bound));
  }
  for (const Part& p : parts) {
    auto name = [&p] { return "part " + std::to_string(p.instance.id) + " ('" + p.instance.type->name + "')"; };
    const btTransform& X = p.body->getWorldTransform();
    const btVector3 v = p.body->getLinearVelocity(), w = p.body->getAngularVelocity();
    const double all = X.getOrigin().x() + X.getOrigin().y() + X.getOrigin().z() + v.x() + v.y() + v.z() + w.x() + w.y() + w.z();
    if (!std::isfinite(all)) fail(name() + " has a non-finite pose or velocity");
    if (v.length() > s.max_part_speed) fail(name() + " speed " + Fmt(v.length()) + " m/s exceeds " + Fmt(s.max_part_speed) + " m/s");
    if (w.length() > s.max_part_angular_speed) {
      fail(name() + " angular speed " + Fmt(w.length()) + " rad/s exceeds " + Fmt(s.max_part_angular_speed) + " rad/s");
    }
  }
}

void CellWorld::Impl::PhysicsStep() {
  world->stepSimulation(config.time_step, 0, config.time_step);
  time += config.time_step;
  CheckStability();
  CheckBreak();
  UpdateJawSensors();
}

// ------------------------------------------------------------------ CellWorld

CellWorld::CellWorld(CellConfig config, std::vector<PartInstance> parts, RobotMode robot)
    : impl_(std::make_unique<Impl>(std::move(config), robot)) {
  impl_->Build();
  for (PartInstance& p : parts) AddPart(std::move(p));
  impl_->q_cmd = impl_->config.initial_q;
  SetArmPositions(impl_->config.initial_q);
  SetJawWidth(impl_->config.initial_jaw_width);
  impl_->gripper_command.distance_mm = static_cast<int>(std::lround(impl_->config.initial_jaw_width * 1e3));
  impl_->ControlUpdate();  // motors hold from the first physics step on
  if (robot == RobotMode::kFixedObstacle) impl_->AddRobotObstacles();
}

CellWorld::Impl::~Impl() {
  if (!world) return;
  Detach();
  for (auto& p : parts) world->removeRigidBody(p.body.get());
  for (auto& b : static_bodies) world->removeRigidBody(b.get());
  for (auto& c : constraints) world->removeMultiBodyConstraint(c.get());
  for (auto& c : colliders) world->removeCollisionObject(c.get());
  for (auto& o : robot_obstacles) world->removeCollisionObject(o.get());
  if (robot_mode == RobotMode::kSimulated) world->removeMultiBody(arm.body.get());
  world.reset();
}

CellWorld::~CellWorld() = default;

const CellConfig& CellWorld::config() const { return impl_->config; }
RobotMode CellWorld::robot_mode() const { return impl_->robot_mode; }
double CellWorld::time() const { return impl_->time; }
int CellWorld::num_parts() const { return static_cast<int>(impl_->parts.size()); }

const PartInstance& CellWorld::part(int index) const {
  if (index < 0 || index >= num_parts()) {
    throw std::out_of_range("CellWorld::part: index " + std::to_string(index) + " is outside [0, " +
                            std::to_string(num_parts()) + ")");
  }
  return impl_->parts[index].instance;
}

int CellWorld::AddPart(PartInstance part) {
  if (!part.type) throw std::invalid_argument("CellWorld::AddPart: part " + std::to_string(part.id) + " has no type");
  part.type->Validate();
  if (part.id < 1) {
    throw std::invalid_argument("CellWorld::AddPart: part id " + std::to_string(part.id) + " ('" + part.type->name +
                                "') must be >= 1 (0 is the background label)");
  }
  for (const auto& p : impl_->parts) {
    if (p.instance.id == part.id) throw std::invalid_argument("CellWorld::AddPart: part id " + std::to_string(part.id) + " is used twice");
  }
  if (!part.X_WP.matrix().allFinite()) {
    throw std::invalid_argument("CellWorld::AddPart: part " + std::to_string(part.id) + " has a non-finite pose");
  }
  impl_->parts.emplace_back();
  impl_->parts.back().instance = std::move(part);
  impl_->AddPartBody(&impl_->parts.back());
  return num_parts() - 1;
}

Eigen::Isometry3d CellWorld::CalcPartPose(int index) const {
  part(index);
  return ToEigen(impl_->parts[index].body->getWorldTransform());
}
Eigen::Vector3d CellWorld::CalcPartVelocity(int index) const {
  part(index);
  return ToEigen(impl_->parts[index].body->getLinearVelocity());
}
Eigen::Vector3d CellWorld::CalcPartAngularVelocity(int index) const {
  part(index);
  return ToEigen(impl_->parts[index].body->getAngularVelocity());
}

int CellWorld::last_solver_iterations() const { return impl_->world->last_iterations; }

bool CellWorld::IsPartAsleep(int index) const {
  part(index);
  return impl_->parts[index].body->getActivationState() == ISLAND_SLEEPING;
}

void CellWorld::SetPartPose(int index, const Eigen::Isometry3d& X_WP) {
  part(index);
  btRigidBody& body = *impl_->parts[index].body;
  body.setWorldTransform(ToBt(X_WP));
  body.setInterpolationWorldTransform(body.getWorldTransform());
  body.setLinearVelocity(btVector3(0, 0, 0));
  body.setAngularVelocity(btVector3(0, 0, 0));
  body.setInterpolationLinearVelocity(btVector3(0, 0, 0));
  body.setInterpolationAngularVelocity(btVector3(0, 0, 0));
  body.updateInertiaTensor();
  body.activate(true);
  impl_->world->updateSingleAabb(&body);
}

plants::PartPoses CellWorld::CalcPartPoses() const {
  plants::PartPoses out;
  out.reserve(impl_->parts.size());
  for (int i = 0; i < num_parts(); ++i) {
    out.push_back(plants::PartPose{impl_->parts[i].instance.id, impl_->parts[i].instance.type->name, CalcPartPose(i)});
  }
  return out;
}

ArmVector CellWorld::joint_positions() const {
  ArmVector q;
  for (int k = 0; k < kArmJointCount; ++k) q[k] = impl_->mb().getJointPos(impl_->arm_links[k]);
  return q;
}
ArmVector CellWorld::joint_velocities() const {
  ArmVector v;
  for (int k = 0; k < kArmJointCount; ++k) v[k] = impl_->mb().getJointVel(impl_->arm_links[k]);
  return v;
}
ArmVector CellWorld::lower_limits() const {
  ArmVector x;
  for (int k = 0; k < kArmJointCount; ++k) x[k] = impl_->arm.joints[impl_->arm_links[k]].lower;
  return x;
}
ArmVector CellWorld::upper_limits() const {
  ArmVector x;
  for (int k = 0; k < kArmJointCount; ++k) x[k] = impl_->arm.joints[impl_->arm_links[k]].upper;
  return x;
}
ArmVector CellWorld::velocity_limits() const {
  ArmVector x;
  for (int k = 0; k < kArmJointCount; ++k) x[k] = impl_->arm.joints[impl_->arm_links[k]].velocity_limit;
  return x;
}

void CellWorld::SetArmPositions(const ArmVector& q) {
  impl_->RequireSimulatedRobot("SetArmPositions");
  SetArmCommand(q);
  for (int k = 0; k < kArmJointCount; ++k) {
    impl_->mb().setJointPos(impl_->arm_links[k], impl_->q_cmd[k]);
    impl_->mb().setJointVel(impl_->arm_links[k], 0.0);
  }
  impl_->UpdateColliders();
}

void CellWorld::SetJawWidth(double width) {
  impl_->RequireSimulatedRobot("SetJawWidth");
  if (!std::isfinite(width)) throw std::invalid_argument("CellWorld::SetJawWidth: width " + Fmt(width) + " is not finite");
  const double q = std::clamp(width / 2.0, 0.0, impl_->finger_stroke);
  for (int k = 0; k < 2; ++k) {
    impl_->mb().setJointPos(impl_->finger_links[k], q);
    impl_->mb().setJointVel(impl_->finger_links[k], 0.0);
  }
  impl_->UpdateColliders();
  impl_->ResetJawLock();
}

Eigen::Isometry3d CellWorld::CalcFramePose(const std::string& frame) const { return impl_->arm.CalcLinkPose(frame); }

plants::GeometryPoses CellWorld::CalcGeometryPoses() const {
  plants::GeometryPoses out;
  for (const motion::RobotLink& link : impl_->robot.links()) out.push_back({link.name, CalcFramePose(link.name)});
  const TableConfig& t = impl_->config.table;
  out.push_back({"table", Eigen::Isometry3d(Eigen::Translation3d(t.centre_xy.x(), t.centre_xy.y(), -t.size.z() / 2))});
  out.push_back({"bin", impl_->config.bin.X_RB});
  for (int i = 0; i < num_parts(); ++i) out.push_back({"part_" + std::to_string(impl_->parts[i].instance.id), CalcPartPose(i)});
  return out;
}

const motion::RobotModel& CellWorld::robot_model() const { return impl_->robot; }

void CellWorld::SetArmCommand(const ArmVector& q, const ArmVector& v_feed_forward) {
  impl_->RequireSimulatedRobot("SetArmCommand");
  for (int k = 0; k < kArmJointCount; ++k) {
    const std::string& name = impl_->arm.joints[impl_->arm_links[k]].name;
    if (!std::isfinite(q[k])) {
      throw std::invalid_argument("CellWorld: joint position command " + std::to_string(k) + " ('" + name + "') is " + Fmt(q[k]));
    }
    if (!std::isfinite(v_feed_forward[k])) {
      throw std::invalid_argument("CellWorld: joint velocity command " + std::to_string(k) + " ('" + name + "') is " +
                                  Fmt(v_feed_forward[k]));
    }
  }
  const ArmVector lo = lower_limits(), hi = upper_limits();
  impl_->q_cmd = q.cwiseMax(lo).cwiseMin(hi);
  impl_->v_ff = v_feed_forward;
}

void CellWorld::SetGripperCommand(const plants::GripperCommand& command) {
  impl_->RequireSimulatedRobot("SetGripperCommand");
  command.Validate();
  impl_->gripper_command = command;
  impl_->MountPad(command.pad);
}
const plants::GripperCommand& CellWorld::gripper_command() const { return impl_->gripper_command; }

void CellWorld::StepControlPeriod() {
  impl_->ControlUpdate();
  const int n = steps_per_control_period();
  for (int i = 0; i < n; ++i) impl_->PhysicsStep();
}

void CellWorld::StepPhysics() { impl_->PhysicsStep(); }

int CellWorld::steps_per_control_period() const {
  return std::max(1, static_cast<int>(std::lround(impl_->config.servo.control_period / impl_->config.time_step)));
}

plants::GripperState CellWorld::gripper_state() const {
  const Impl& m = *impl_;
  plants::GripperState s;
  s.jaw_width_m = m.mb().getJointPos(m.finger_links[0]) + m.mb().getJointPos(m.finger_links[1]);
  s.jaw_force_n = m.jaw_force;
  s.object_detected = m.object_detected;
  s.vacuum_on = m.gripper_command.activate_module;
  s.sealed = m.sealed;
  s.vacuum_level = m.vacuum_level;
  s.part_attached = m.attached >= 0;
  s.attached_part_id = m.attached >= 0 ? m.parts[m.attached].instance.id : 0;
  s.pad = m.gripper_command.pad;
  return s;
}

double CellWorld::vacuum_holding_force() const { return impl_->attached >= 0 ? impl_->holding_force : impl_->HoldingForce(); }

int CellWorld::state_size() const { return kPartsBegin + kPartStride * num_parts(); }

Eigen::VectorXd CellWorld::GetState() const {
  Eigen::VectorXd x;
  GetState(&x);
  return x;
}

void CellWorld::GetState(Eigen::VectorXd* state) const {
  const Impl& m = *impl_;
  state->resize(state_size());
  double* x = state->data();
  x[kTime] = m.time;
  for (int k = 0; k < kArmJointCount; ++k) {
    x[kArmQ + k] = m.mb().getJointPos(m.arm_links[k]);
    x[kArmV + k] = m.mb().getJointVel(m.arm_links[k]);
  }
  for (int k = 0; k < 2; ++k) {
    x[kFingerQ + k] = m.mb().getJointPos(m.finger_links[k]);
    x[kFingerV + k] = m.mb().getJointVel(m.finger_links[k]);
  }
  x[kSensors + 0] = m.jaw_force;
  x[kSensors + 1] = m.object_detected ? 1.0 : 0.0;
  x[kSensors + 2] = m.sealed ? 1.0 : 0.0;
  x[kSensors + 3] = m.vacuum_level;
  x[kAttach + 0] = m.attached;
  x[kAttach + 1] = m.holding_force;
  double* a = x + kAttachFrames;
  std::fill(a, a + 18, 0.0);
  if (m.attached >= 0) {
    for (int k = 0; k < 3; ++k) {
      PutVector(m.pivots_A[k], a + 6 * k);
      PutVector(m.pivots_B[k], a + 6 * k + 3);
    }
  }
  const plants::GripperCommand& g = m.gripper_command;
  double* c = x + kCommand;
  c[0] = g.inside_grip;
  c[1] = g.outside_grip;
  c[2] = g.speed_mm_s;
  c[3] = g.force_n;
  c[4] = g.distance_mm;
  c[5] = g.activate_module;
  c[6] = g.module_strength;
  c[7] = static_cast<int>(g.pad);
  x[kJawLock + 0] = m.jaw_lock_q[0];
  x[kJawLock + 1] = m.jaw_lock_q[1];
  for (int i = 0; i < num_parts(); ++i) {
    double* p = x + kPartsBegin + kPartStride * i;
    const btRigidBody& body = *m.parts[i].body;
    PutVector(body.getWorldTransform().getOrigin(), p);
    PutMatrix(body.getWorldTransform().getBasis(), p + 3);
    PutVector(body.getLinearVelocity(), p + 12);
    PutVector(body.getAngularVelocity(), p + 15);
    p[18] = body.getActivationState();
    p[19] = body.getDeactivationTime();
  }
}

void CellWorld::SetState(const Eigen::VectorXd& state) {
  Impl& m = *impl_;
  if (state.size() != state_size()) {
    throw std::invalid_argument("CellWorld::SetState: state has " + std::to_string(state.size()) + " values, expected " +
                                std::to_string(state_size()) + " for " + std::to_string(num_parts()) + " parts");
  }
  for (Eigen::Index i = 0; i < state.size(); ++i) {
    if (!std::isfinite(state[i])) throw std::invalid_argument("CellWorld::SetState: value " + std::to_string(i) + " is " + Fmt(state[i]));
  }
  const double* x = state.data();
  if (m.robot_fixed) {
    // The obstacle does not change: the robot's entries (pose, sensors, attachment, gripper
    // command, jaw drives) must be the ones it has.
    const Eigen::VectorXd now = GetState();
    for (int i = kArmQ; i < kPartsBegin; ++i) {
      if (x[i] != now[i]) m.RequireSimulatedRobot(("SetState (value " + std::to_string(i) + " would change the robot)").c_str());
    }
  }
  m.time = x[kTime];
  for (int k = 0; k < kArmJointCount; ++k) {
    m.mb().setJointPos(m.arm_links[k], x[kArmQ + k]);
    m.mb().setJointVel(m.arm_links[k], x[kArmV + k]);
  }
  for (int k = 0; k < 2; ++k) {
    m.mb().setJointPos(m.finger_links[k], x[kFingerQ + k]);
    m.mb().setJointVel(m.finger_links[k], x[kFingerV + k]);
  }
  m.UpdateColliders();
  // The servo holds where the state is until the next command.
  for (int k = 0; k < kArmJointCount; ++k) m.q_cmd[k] = x[kArmQ + k];
  m.v_ff.setZero();
  plants::GripperCommand g;
  const double* c = x + kCommand;
  g.inside_grip = c[0] != 0.0;
  g.outside_grip = c[1] != 0.0;
  g.speed_mm_s = static_cast<int>(c[2]);
  g.force_n = static_cast<int>(c[3]);
  g.distance_mm = static_cast<int>(c[4]);
  g.activate_module = c[5] != 0.0;
  g.module_strength = static_cast<int>(c[6]);
  g.pad = static_cast<plants::PadSize>(static_cast<int>(c[7]));
  g.Validate();
  m.gripper_command = g;
  if (!m.robot_fixed) m.MountPad(g.pad);
  for (int k = 0; k < 2; ++k) m.jaw_lock_q[k] = x[kJawLock + k];  // exact: the state round-trips
  m.ApplyJawLock();
  m.jaw_force = x[kSensors + 0];
  m.object_detected = x[kSensors + 1] != 0.0;
  m.sealed = x[kSensors + 2] != 0.0;
  m.vacuum_level = x[kSensors + 3];
  for (int i = 0; i < num_parts(); ++i) {
    const double* p = x + kPartsBegin + kPartStride * i;
    btRigidBody& body = *m.parts[i].body;
    body.setWorldTransform(btTransform(GetMatrix(p + 3), GetVector(p)));
    body.setInterpolationWorldTransform(body.getWorldTransform());
    body.setLinearVelocity(GetVector(p + 12));
    body.setAngularVelocity(GetVector(p + 15));
    body.setInterpolationLinearVelocity(body.getLinearVelocity());
    body.setInterpolationAngularVelocity(body.getAngularVelocity());
    body.updateInertiaTensor();
    body.forceActivationState(static_cast<int>(p[18]));
    body.setDeactivationTime(p[19]);
    // A sleeping body's AABB is not recomputed while stepping (setForceUpdateAllAabbs(false)).
    m.world->updateSingleAabb(&body);
  }
  m.Detach();
  const int attached = static_cast<int>(x[kAttach + 0]);
  if (attached >= num_parts()) throw std::invalid_argument("CellWorld::SetState: attached part index " + std::to_string(attached) + " is out of range");
  if (attached >= 0) {
    const double* a = x + kAttachFrames;
    for (int k = 0; k < 3; ++k) {
      m.pivots_A[k] = GetVector(a + 6 * k);
      m.pivots_B[k] = GetVector(a + 6 * k + 3);
    }
    m.holding_force = x[kAttach + 1];
    m.AddAttachment(attached);
  }
}

}  // namespace tracepick::bullet
