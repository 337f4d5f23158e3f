// The gripper physics on the thesis parts of the default catalogue (thesis table 3.1).
#include <cmath>
#include <memory>

#include <gtest/gtest.h>

#include "arm_motion.h"
#include "tracepick/plants/bullet/cell_world.h"
#include "tracepick/plants/bullet/suction_seal.h"
#include "tracepick/plants/parts/part_catalogue.h"

namespace tracepick::bullet {
namespace {

using plants::GripperCommand;
using plants::PadSize;
using testing::MoveTo;
using testing::SolveIk;
using testing::ToolDown;
using testing::Wait;

const Eigen::Vector2d kSpot(0.35, 0.55);

const parts::PartCatalogue& Catalogue() {
  static const parts::PartCatalogue catalogue = parts::PartCatalogue::LoadDefault();
  return catalogue;
}

Eigen::Matrix3d Flip() { return Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix(); }

// A world with `name` resting on the table at kSpot with rotation R_WP (dropped from 2 mm).
std::unique_ptr<CellWorld> OnTable(const std::string& name, const Eigen::Matrix3d& R_WP) {
  auto type = std::make_shared<const parts::PartType>(Catalogue().Get(name));
  double lowest = 0.0;
  for (const Eigen::Vector3d& v : type->visual_mesh.vertices) lowest = std::min(lowest, (R_WP * v).z());
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = R_WP;
  X.translation() = Eigen::Vector3d(kSpot.x(), kSpot.y(), -lowest + 0.002);
  auto world = std::make_unique<CellWorld>(CellConfig{}, std::vector<PartInstance>{PartInstance{1, type, X}});
  Wait(world.get(), 0.3);
  return world;
}

double TopZ(const CellWorld& world) {
  double top = -1.0;
  for (const Eigen::Vector3d& v : world.part(0).type->visual_mesh.vertices) top = std::max(top, (world.CalcPartPose(0) * v).z());
  return top;
}

// The height of the part's surface under the pad at xy (found by a seal probe from 5 cm above), or
// the part's top where the probe finds no sealing surface.
double SurfaceZ(const CellWorld& world, const Eigen::Vector2d& xy, double diameter) {
  plants::SuctionSealParams probe;
  probe.search_distance = 0.05;
  const double top = TopZ(world);
  const plants::SuctionSealResult r = plants::TestSuctionSeal(world.part(0).type->visual_mesh, world.CalcPartPose(0),
                                                              ToolDown({xy.x(), xy.y(), top + 0.04}), diameter, probe);
  return r.sealed ? r.contact_point_W.z() : top;
}

// The pad 0.5 mm above the part's surface at kSpot + offset; vacuum on; then, sealed, pressed
// `press` metres on (the arm overshooting a seal); lift 0.15 m.
double VacuumLift(CellWorld* world, const Eigen::Vector2d& offset, PadSize pad, plants::GripperState* seen,
                  double press = 0.0) {
  const double z0 = world->CalcPartPose(0).translation().z();
  const Eigen::Vector2d xy = kSpot + offset;
  const Eigen::Vector3d p(xy.x(), xy.y(), SurfaceZ(*world, xy, plants::PadDiameter(pad)) + 0.0005);
  world->SetArmPositions(SolveIk(*world, "tcp_s", ToolDown(p)));
  // For failure messages: what the seal test says at the pad pose.
  const plants::SuctionSealResult seal = plants::TestSuctionSeal(world->part(0).type->visual_mesh, world->CalcPartPose(0),
                                                                 world->CalcFramePose("tcp_s"), plants::PadDiameter(pad));
  SCOPED_TRACE("seal test at the pad: " + seal.reason);
  GripperCommand on;
  on.activate_module = true;
  on.pad = pad;
  world->SetGripperCommand(on);
  Wait(world, 0.1);
  *seen = world->gripper_state();
  if (press > 0.0) MoveTo(world, SolveIk(*world, "tcp_s", ToolDown(p - Eigen::Vector3d(0, 0, press))), 0.1, 0.1);
  MoveTo(world, SolveIk(*world, "tcp_s", ToolDown(p + Eigen::Vector3d(0, 0, 0.15))), 1.0, 0.3);
  return world->CalcPartPose(0).translation().z() - z0;
}

// Housing with its closed top up: the face a 30 mm pad seals on from above.
Eigen::Matrix3d HousingTopUp() {
  const parts::PartType& housing = Catalogue().Get("housing");
  for (const Eigen::Matrix3d& R : {Eigen::Matrix3d(Eigen::Matrix3d::Identity()), Flip()}) {
    Eigen::Isometry3d X_WP = Eigen::Isometry3d::Identity();
    X_WP.linear() = R;
    double top = -1;
    for (const Eigen::Vector3d& v : housing.visual_mesh.vertices) top = std::max(top, (R * v).z());
    if (plants::TestSuctionSeal(housing.visual_mesh, X_WP, ToolDown({0, 0, top}), 0.03).sealed) return R;
  }
  ADD_FAILURE() << "the housing has no face that seals from above";
  return Eigen::Matrix3d::Identity();
}

TEST(ThesisPartsTest, TheLargePadLiftsEachFlatPartFromItsTopFace) {
  struct Case {
    const char* name;
    Eigen::Matrix3d R;
    Eigen::Vector2d offset;  // pad centre from the part centre
  };
  const Case cases[] = {{"housing", HousingTopUp(), {0, 0}},
                        {"gearwheel", Eigen::Matrix3d::Identity(), {0.031, 0}},  // between bore and teeth
                        {"support_gearwheel", Eigen::Matrix3d::Identity(), {0.03, 0}},
                        {"baseplate", Eigen::Matrix3d::Identity(), {0, 0}}};
  for (const Case& c : cases) {
    auto world = OnTable(c.name, c.R);
    plants::GripperState seen;
    const double rise = VacuumLift(world.get(), c.offset, PadSize::kLarge, &seen);
    EXPECT_TRUE(seen.sealed) << c.name;
    EXPECT_GT(rise, 0.14) << c.name;
    EXPECT_TRUE(world->gripper_state().part_attached) << c.name;
  }
}

// The motor standing on its body, flange and shaft up.
Eigen::Matrix3d MotorShaftUp() {
  const Eigen::Vector3d* top = nullptr;
  for (const Eigen::Vector3d& v : Catalogue().Get("motor").visual_mesh.vertices) {
    if (top == nullptr || v.z() > top->z()) top = &v;
  }
  // The highest point is not on the shaft: turn over.
  return top->head<2>().norm() > 0.004 ? Flip() : Eigen::Matrix3d(Eigen::Matrix3d::Identity());
}

TEST(ThesisPartsTest, TheMediumPadLiftsTheMotorBesideItsShaft) {
  // The 10 mm pad on the flange next to the shaft.
  auto world = OnTable("motor", MotorShaftUp());
  EXPECT_NEAR(TopZ(*world), 0.045, 0.002);
  plants::GripperState seen;
  const double rise = VacuumLift(world.get(), {0.008, 0.0}, PadSize::kMedium, &seen);
  EXPECT_TRUE(seen.sealed);
  EXPECT_GT(rise, 0.14);
}

// Each pad's cup has its own shape (models/ur10: the plant mounts the commanded one). Sent down
// beside the motor's shaft (6 mm tall, 2.5 mm radius) onto its flange, 8 mm from the axis, the
// 10 mm and the 6 mm cup reach the flange and seal; the 30 mm cup sent the same way lands on the
// shaft. (Every pad once had the 30 mm cup's shape: then no pad reached such a flange.) The 10 mm
// pad lifts the motor; the 6 mm one peels off as the lift loads it: the motor's weight 8 mm off
// the pad, 0.016 N m, is more than its peel limit (2.3 N x 3 mm = 0.007 N m).
TEST(ThesisPartsTest, SmallCupsGoDownBesideTheMotorShaftWhereTheLargeOneLandsOnIt) {
  for (const PadSize pad : {PadSize::kMedium, PadSize::kSmall, PadSize::kLarge}) {
    SCOPED_TRACE(plants::PadName(pad));
    auto world = OnTable("motor", MotorShaftUp());
    const double flange = TopZ(*world) - 0.006;
    const Eigen::Vector2d xy = kSpot + Eigen::Vector2d(0.008, 0.0);
    GripperCommand command;
    command.pad = pad;
    command.activate_module = pad != PadSize::kLarge;
    world->SetGripperCommand(command);
    world->SetArmPositions(SolveIk(*world, "tcp_s", ToolDown({xy.x(), xy.y(), flange + 0.02})));
    Wait(world.get(), 0.1);
    MoveTo(world.get(), SolveIk(*world, "tcp_s", ToolDown({xy.x(), xy.y(), flange + 0.0005})), 0.6, 0.1);
    const double tip = world->CalcFramePose("tcp_s").translation().z() - flange;
    if (pad == PadSize::kLarge) {
      EXPECT_GT(tip, 0.005);  // on the shaft's end
      continue;
    }
    EXPECT_LT(tip, 0.0015);
    EXPECT_TRUE(world->gripper_state().sealed);
    const double z0 = world->CalcPartPose(0).translation().z();
    MoveTo(world.get(), SolveIk(*world, "tcp_s", ToolDown({xy.x(), xy.y(), flange + 0.15})), 1.0, 0.3);
    const double rise = world->CalcPartPose(0).translation().z() - z0;
    if (pad == PadSize::kMedium) {
      EXPECT_GT(rise, 0.14);
    } else {
      EXPECT_LT(rise, 0.01);
      EXPECT_FALSE(world->gripper_state().part_attached);
    }
  }
}

TEST(ThesisPartsTest, TheVacuumFailsOnTheGearwheelTeeth) {
  auto world = OnTable("gearwheel", Eigen::Matrix3d::Identity());
  plants::GripperState seen;
  // The large pad centred on the tooth ring (tip radius 65 mm): the rim crosses tooth gaps.
  const double rise = VacuumLift(world.get(), {0.062, 0.0}, PadSize::kLarge, &seen);
  EXPECT_FALSE(seen.sealed);
  EXPECT_LT(rise, 0.01);
}

TEST(ThesisPartsTest, APadFarFromTheCentreOfMassPeelsOff) {
  // The PA6 gear (0.33 kg, 3.2 N) at 40 mm: a moment of 0.13 N m, more than the 10 mm pad holds
  // (6.3 N x 5 mm = 0.03 N m), though the pad holds its weight (6.3 N > 3.2 N) straight on.
  auto world = OnTable("gearwheel", Eigen::Matrix3d::Identity());
  plants::GripperState seen;
  const double rise = VacuumLift(world.get(), {0.040, 0.0}, PadSize::kMedium, &seen);
  EXPECT_TRUE(seen.sealed);  // it sealed on the flat face
  EXPECT_LT(rise, 0.01);     // and peeled off when the load came on
  EXPECT_FALSE(world->gripper_state().part_attached);
}

// A sealed pad pressed on by the arm, off the centre of a part lying flat: the floor carries the
// moment of the press, not the seal, and the part lifts (its weight, 0.7 N at 30 mm, is within
// the 10 mm pad's peel limit, 0.03 N m). Three rigid attachment points took an arbitrary share of
// that moment and peeled such parts (housings in 100 pick trials: 10/14 -> 13/14 with the fix).
TEST(ThesisPartsTest, APadPressedOnAFlatPartOffItsCentreStillLiftsIt) {
  auto world = OnTable("housing", HousingTopUp());
  plants::GripperState seen;
  const double rise = VacuumLift(world.get(), {0.03, 0.0}, PadSize::kMedium, &seen, 0.002);
  EXPECT_TRUE(seen.sealed);
  EXPECT_TRUE(world->gripper_state().part_attached);
  // Held as sealed, level: not peeled and sealed again askew (a rise short of the lift's 0.15 m).
  EXPECT_NEAR(rise, 0.15, 0.003);
}

// Jaw around the part at tcp height z, 10 N, then lift 0.15 m.
double JawLift(CellWorld* world, double z) {
  const double z0 = world->CalcPartPose(0).translation().z();
  world->SetArmPositions(SolveIk(*world, "tcp", ToolDown({kSpot.x(), kSpot.y(), z})));
  GripperCommand close;
  close.outside_grip = true;
  close.distance_mm = 0;
  close.force_n = 10;
  world->SetGripperCommand(close);
  Wait(world, 0.6);
  EXPECT_TRUE(world->gripper_state().object_detected);
  MoveTo(world, SolveIk(*world, "tcp", ToolDown({kSpot.x(), kSpot.y(), z + 0.15})), 1.0, 0.3);
  return world->CalcPartPose(0).translation().z() - z0;
}

TEST(ThesisPartsTest, TheJawLiftsTheHousingAndTheMotor) {
  {
    // Housing on its 40 x 30 end, the 30 mm side across the jaw (P x up, P y along R x).
    Eigen::Matrix3d R;
    R << 0, 1, 0,  //
        0, 0, 1,   //
        1, 0, 0;
    auto world = OnTable("housing", R);
    EXPECT_GT(JawLift(world.get(), 0.045), 0.14);
    EXPECT_NEAR(world->gripper_state().jaw_width_m, 0.030, 0.002);
  }
  {
    auto world = OnTable("motor", Eigen::Matrix3d::Identity());
    EXPECT_GT(JawLift(world.get(), 0.02), 0.14);
    EXPECT_NEAR(world->gripper_state().jaw_width_m, 0.028, 0.002);
  }
}

}  // namespace
}  // namespace tracepick::bullet
