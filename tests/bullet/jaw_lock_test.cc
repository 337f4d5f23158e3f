// The jaw's self-locking drive (GripperConfig::jaw_holding_force): loads cannot push the fingers
// away from their target, so the light fingers stay stable when the arm presses them onto parts.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "arm_motion.h"
#include "test_parts.h"
#include "tracepick/plants/bullet/cell_world.h"
#include "tracepick/plants/parts/part_catalogue.h"
#include "tracepick/systems/framework/testing/expect_throws.h"

namespace tracepick::bullet {
namespace {

using plants::ArmVector;
using plants::GripperCommand;
using testing::MakeBoxPart;
using testing::SolveIk;
using testing::ToolDown;
using testing::Wait;

GripperCommand OpenJaw() {
  GripperCommand open;
  open.outside_grip = true;
  open.distance_mm = 40;
  open.force_n = 10;
  open.speed_mm_s = 120;
  return open;
}

// A catalogue part at a pose recorded from a failing trial.
struct Placed {
  int id;
  const char* type;
  Eigen::Vector3d p;
  Eigen::Quaterniond q;  // w, x, y, z
};

std::vector<PartInstance> PartsAt(const std::vector<Placed>& placed) {
  const parts::PartCatalogue catalogue = parts::PartCatalogue::LoadDefault();
  std::vector<PartInstance> parts;
  for (const Placed& p : placed) {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.linear() = p.q.normalized().toRotationMatrix();
    X.translation() = p.p;
    parts.push_back(PartInstance{p.id, std::make_shared<const parts::PartType>(catalogue.Get(p.type)), X});
  }
  return parts;
}

double MaxFingerSpeed(const CellWorld& world) {
  // State layout (CellWorld::GetState): time, arm q (6), arm v (6), finger q (2), finger v (2).
  const Eigen::VectorXd x = world.GetState();
  return std::max(std::abs(x[15]), std::abs(x[16]));
}

// Issue #3, `tracepick simulate --policy fcn --trials 24 --seed 1`, trials 7, 15 and 23: on a
// suction approach with the jaw open, the arm drove the right finger's tip onto a housing lying in
// the bin and kept pressing (~500 N through a contact whose normal leans 2 degrees along the
// finger's axis). The backdrivable 50 g finger, held by its 10 N motor only, was squeezed sideways
// and shot out at 1.1 m/s: "unstable simulation at t = 5.245 s: joint 'finger_right_joint'". This
// is that cell at t = 5.150 s (the parts at rest, the arm at its pose), with the approach's joint
// velocity held. With jaw_holding_force = 0 (the old jaw) it blew up at t = 0.09 s here.
TEST(JawLockTest, AFingerPressedOntoAPartByTheArmStaysStable) {
  const std::vector<Placed> placed = {
      {1, "baseplate", {0.755223, 0.100076, 0.013500}, {0.000000, 0.739969, -0.672641, -0.000000}},
      {2, "housing", {0.546870, -0.099932, 0.030000}, {0.662440, 0.662440, -0.247332, -0.247332}},
      {3, "housing", {0.661255, 0.089651, 0.024302}, {0.001863, 0.990137, 0.129415, 0.053639}},
      {4, "housing", {0.934108, 0.092873, 0.030000}, {0.518637, -0.518637, -0.480641, 0.480641}},
      {5, "baseplate", {0.729178, -0.091506, 0.013500}, {-0.000000, -0.168117, 0.985767, 0.000000}},
      {6, "support_gearwheel", {0.639981, 0.144228, 0.031157}, {-0.401949, -0.021402, 0.183290, 0.896875}},
  };
  CellWorld world({}, PartsAt(placed));
  const ArmVector q0 = (ArmVector() << 2.646282, -1.477255, 2.352044, -2.447528, -1.560668, -1.175747).finished();
  const ArmVector v = (ArmVector() << 0.002178, 0.205834, 0.078414, -0.284270, -0.000004, 0.002178).finished();
  world.SetArmPositions(q0);
  world.SetJawWidth(0.04);
  world.SetGripperCommand(OpenJaw());

  double max_speed = 0.0, min_width = 1.0, max_width = 0.0;
  const double dt = world.config().servo.control_period;
  for (int i = 0; i < 100; ++i) {  // 0.2 s: contact at 0.05 s, then pressing
    world.SetArmCommand(q0 + v * (dt * i), v);
    ASSERT_NO_THROW(world.StepControlPeriod()) << "at t = " << world.time() << " s";
    max_speed = std::max(max_speed, MaxFingerSpeed(world));
    min_width = std::min(min_width, world.gripper_state().jaw_width_m);
    max_width = std::max(max_width, world.gripper_state().jaw_width_m);
  }
  // The arm was held up by the parts (its command went 30 mm lower)...
  EXPECT_GT(world.CalcFramePose("tcp").translation().z(), 0.030);
  // ...and the fingers stayed stable where the jaw holds them (the old jaw: 1.1 m/s after 6 mm
  // inwards). The fingers end up wedged over the housing with the arm's press on them: their end
  // stops give up to ~2 mm each under that load (the solver's compliance, not a blow-up; 1.7 mm
  // since the housing's collision shape has its cavity, 1 mm with the solid box before).
  EXPECT_LT(max_speed, 0.5);
  EXPECT_GT(min_width, 0.039);
  EXPECT_LT(max_width, 0.044);
}

// Found with the self-locking jaw's first version (which only stopped backdriving), `simulate
// --trials 24 --seed 2`, trial 9: the arm pressed the gripper into the pile (its command 64 mrad
// beyond where joint 3 was held up) while the jaw closed at 120 mm/s; a finger closing over a
// housing's sloped edge was flung inwards, ahead of its screw, at 2-3 m/s. This is that cell at
// the start of the grip, parts at rest. With jaw_holding_force = 0 it blew up at t = 0.16 s here.
TEST(JawLockTest, AClosingFingerWedgedOnAPartUnderTheArmsPressStaysStable) {
  const std::vector<Placed> placed = {
      {1, "housing", {0.592493, -0.110153, 0.056158}, {-0.227076, -0.615652, 0.041137, 0.753470}},
      {2, "housing", {0.549736, -0.134952, 0.030000}, {0.635772, 0.635776, -0.309503, -0.309501}},
      {3, "motor", {0.630390, 0.147665, 0.024000}, {0.694632, -0.694632, 0.132235, -0.132235}},
      {4, "housing", {0.779344, 0.131589, 0.019884}, {0.000000, 0.893619, 0.448826, 0.000000}},
      {5, "support_gearwheel", {0.700526, -0.094376, 0.012000}, {0.000000, 0.730229, -0.683202, 0.000000}},
      {6, "support_gearwheel", {0.732734, -0.128469, 0.016000}, {0.000001, -0.042432, 0.999099, 0.000002}},
  };
  CellWorld world({}, PartsAt(placed));
  world.SetArmPositions((ArmVector() << 2.744257, -1.457622, 2.227688, -2.393471, -1.592048, 1.453597).finished());
  world.SetJawWidth(0.039797);
  world.SetArmCommand((ArmVector() << 2.744261, -1.457574, 2.291768, -2.393439, -1.591972, 1.453268).finished());
  GripperCommand close = OpenJaw();
  close.distance_mm = 0;
  world.SetGripperCommand(close);
  double max_speed = 0.0;
  for (int i = 0; i < 300; ++i) {  // 0.6 s
    ASSERT_NO_THROW(world.StepControlPeriod()) << "at t = " << world.time() << " s";
    max_speed = std::max(max_speed, MaxFingerSpeed(world));
  }
  EXPECT_LT(max_speed, 0.5);  // the fingers' speed limit is 0.05 m/s; the old jaw: > 1.1 m/s
}

// A heavy box beside the open jaw, 5 mm from the right finger's outer face (fingers slide along
// the tool y axis = -W y; the right finger opens towards +W y).
struct SidePush {
  static constexpr double kBoxY = 0.55;
  std::unique_ptr<CellWorld> world;

  explicit SidePush(double jaw_holding_force) {
    CellConfig config;
    config.gripper.jaw_holding_force = jaw_holding_force;
    const Eigen::Vector3d size(0.04, 0.06, 0.04);  // clear of the pad at +45 mm in x
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.translation() = Eigen::Vector3d(0.35, kBoxY, size.z() / 2);
    // 2 kg at friction 0.8 on the table: ~16 N to slide it, beyond the jaw's 10 N.
    world = std::make_unique<CellWorld>(config, std::vector<PartInstance>{PartInstance{1, MakeBoxPart(size, 2.0, 0.8), X}});
    world->SetJawWidth(0.04);
    world->SetGripperCommand(OpenJaw());
    world->SetArmPositions(SolveIk(*world, "tcp", ToolDown({0.35, kBoxY - 0.065, 0.02})));
    Wait(world.get(), 0.1);
  }
  // Moves the tool 20 mm towards the box in 2 s (the finger's outer face 15 mm into where the box
  // was).
  void Push() { testing::MoveTo(world.get(), SolveIk(*world, "tcp", ToolDown({0.35, kBoxY - 0.045, 0.02})), 2.0, 0.2); }
  double box_y() const { return world->CalcPartPose(0).translation().y(); }
};

TEST(JawLockTest, ALoadCannotPushAnOpenFingerInward) {
  SidePush push(GripperConfig{}.jaw_holding_force);
  push.Push();
  EXPECT_GT(push.world->gripper_state().jaw_width_m, 0.0395);  // the finger held its place...
  EXPECT_GT(push.box_y() - SidePush::kBoxY, 0.01);              // ...and pushed the box away
  EXPECT_LT(MaxFingerSpeed(*push.world), 0.06);
}

TEST(JawLockTest, WithoutHoldingForceTheFingerIsBackdriven) {
  // The backdrivable jaw of before: the 10 N motor yields to the box's ~16 N of friction.
  SidePush push(0.0);
  push.Push();
  EXPECT_LT(push.world->gripper_state().jaw_width_m, 0.035);
  EXPECT_LT(push.box_y() - SidePush::kBoxY, 0.005);
}

TEST(JawLockTest, TheJawStillOpensAndClosesFreely) {
  CellWorld world;
  GripperCommand close = OpenJaw();
  close.distance_mm = 0;
  world.SetGripperCommand(close);
  Wait(&world, 0.6);
  EXPECT_LT(world.gripper_state().jaw_width_m, 0.001);
  world.SetGripperCommand(OpenJaw());
  Wait(&world, 0.6);
  EXPECT_NEAR(world.gripper_state().jaw_width_m, 0.04, 0.0005);
  // Teleporting the fingers (SetJawWidth, SetState) moves the lock with them: no snap back.
  world.SetJawWidth(0.01);
  Wait(&world, 0.01);
  EXPECT_LT(MaxFingerSpeed(world), 0.06);
}

TEST(JawLockTest, TheDrivePositionsAreStateAndRoundTripExactly) {
  CellWorld a;
  GripperCommand close = OpenJaw();
  close.distance_mm = 0;
  close.speed_mm_s = 30;
  a.SetGripperCommand(close);
  Wait(&a, 0.2);  // half-way closed, still moving
  const Eigen::VectorXd x = a.GetState();
  CellWorld b;
  b.SetState(x);
  const Eigen::VectorXd y = b.GetState();
  ASSERT_EQ(x.size(), y.size());
  EXPECT_EQ(std::memcmp(x.data(), y.data(), sizeof(double) * x.size()), 0);
  // The rebuilt world goes on closing (15 mm/s per finger; the drive does not hold the fingers
  // where the state was).
  Wait(&b, 1.2);
  EXPECT_LT(b.gripper_state().jaw_width_m, 0.001);
}

TEST(JawLockTest, RejectsAnInvalidHoldingForce) {
  for (double bad : {-1.0, std::nan("")}) {
    CellConfig config;
    config.gripper.jaw_holding_force = bad;
    TRACEPICK_EXPECT_THROWS_MESSAGE(CellWorld{config}, std::invalid_argument, "gripper.jaw_holding_force");
  }
}

}  // namespace
}  // namespace tracepick::bullet
