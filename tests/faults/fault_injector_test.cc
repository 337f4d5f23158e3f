#include <gtest/gtest.h>

#include "tracepick/common/random_generator.h"
#include "tracepick/plants/camera_frame_splitter.h"
#include "tracepick/systems/faults/camera_fault_injector.h"
#include "tracepick/systems/faults/pen_fault_injector.h"
#include "tracepick/systems/framework/testing/expect_throws.h"
#include "tracepick/systems/framework/testing/port_harness.h"

namespace tracepick::faults {
namespace {

using systems::testing::PortHarness;

plants::CameraFrame Frame(double timestamp) {
  plants::CameraFrame frame;
  frame.depth = perception::DepthImage(64, 48, 0.5f);
  frame.intrinsics = perception::CameraIntrinsics(64, 48, 50.0, 50.0, 32.0, 24.0);
  frame.X_RC.translation() = Eigen::Vector3d(0.1, 0.2, 0.3);
  frame.timestamp = timestamp;
  return frame;
}

TEST(CameraFaultInjectorTest, PassesFramesThroughWithoutFaults) {
  CameraFaultInjector injector(CameraFaultConfig{});
  PortHarness h(injector);
  h.Fix(plants::port_names::kCameraFrame, Frame(1.0));
  const auto& out = h.Eval<plants::CameraFrame>(plants::port_names::kCameraFrame);
  EXPECT_EQ(out.depth.CountValid(), 64 * 48);
  EXPECT_EQ(out.timestamp, 1.0);
}

TEST(CameraFaultInjectorTest, DropsFramesButKeepsTheirPoseAndTime) {
  CameraFaultConfig config;
  config.drop_probability = 1.0;
  CameraFaultInjector injector(config);
  PortHarness h(injector);
  h.Fix(plants::port_names::kCameraFrame, Frame(2.0));
  const auto& out = h.Eval<plants::CameraFrame>(plants::port_names::kCameraFrame);
  EXPECT_EQ(out.depth.width(), 1);
  EXPECT_EQ(out.depth.CountValid(), 0);
  EXPECT_EQ(out.timestamp, 2.0);
  EXPECT_TRUE(out.X_RC.isApprox(Frame(2.0).X_RC));
}

// Holes: the same capture always gets the same holes; another seed gets other holes.
TEST(CameraFaultInjectorTest, HolesAreAFunctionOfSeedAndTimestamp) {
  CameraFaultConfig config;
  config.holes_probability = 1.0;
  config.holes_per_frame = 3;
  config.hole_radius_px = 5.0;
  CameraFaultInjector injector(config);
  auto valid_with_seed = [&](std::uint64_t seed, double timestamp) {
    PortHarness h(injector);
    RandomGenerator generator(seed);
    injector.SetRandomContext(&h.context(), &generator);
    h.Fix(plants::port_names::kCameraFrame, Frame(timestamp));
    return h.Eval<plants::CameraFrame>(plants::port_names::kCameraFrame).depth.data();
  };
  const auto a = valid_with_seed(1, 0.5);
  EXPECT_LT((a.array() > 0).count(), 64 * 48);
  EXPECT_EQ(a, valid_with_seed(1, 0.5));
  EXPECT_NE(a, valid_with_seed(2, 0.5));
}

TEST(CameraFaultInjectorTest, RejectsBadConfig) {
  CameraFaultConfig config;
  config.drop_probability = 1.5;
  TRACEPICK_EXPECT_THROWS_MESSAGE(CameraFaultInjector{config}, std::invalid_argument, "drop_probability");
  config = CameraFaultConfig{};
  config.hole_radius_px = 0.0;
  TRACEPICK_EXPECT_THROWS_MESSAGE(CameraFaultInjector{config}, std::invalid_argument, "hole_radius_px");
}

TEST(PenFaultInjectorTest, LosesTheTrackingOfSomeTouches) {
  PenFaultInjector always(1.0);
  PortHarness h(always);
  h.Fix(tracepen::pen_ports::kTouch, tracepen::PenTouch{0, 0.0, Eigen::Isometry3d::Identity()});
  h.Fix(tracepen::pen_ports::kTrackingValid, tracepen::PenTracking{true, "ok"});
  EXPECT_TRUE(h.Eval<tracepen::PenTracking>(tracepen::pen_ports::kTrackingValid).valid);  // no touch yet
  h.Fix(tracepen::pen_ports::kTouch, tracepen::PenTouch{1, 2.0, Eigen::Isometry3d::Identity()});
  const auto& lost = h.Eval<tracepen::PenTracking>(tracepen::pen_ports::kTrackingValid);
  EXPECT_FALSE(lost.valid);
  EXPECT_NE(lost.reason.find("injected"), std::string::npos);
  EXPECT_EQ(h.Eval<tracepen::PenTouch>(tracepen::pen_ports::kTouch).sequence, 1);

  PenFaultInjector never(0.0);
  PortHarness g(never);
  g.Fix(tracepen::pen_ports::kTouch, tracepen::PenTouch{1, 2.0, Eigen::Isometry3d::Identity()});
  g.Fix(tracepen::pen_ports::kTrackingValid, tracepen::PenTracking{true, "ok"});
  EXPECT_TRUE(g.Eval<tracepen::PenTracking>(tracepen::pen_ports::kTrackingValid).valid);
  TRACEPICK_EXPECT_THROWS_MESSAGE(PenFaultInjector{-0.1}, std::invalid_argument, "dropout_probability");
}

TEST(CameraFrameSplitterTest, SplitsTheFrame) {
  plants::CameraFrameSplitter splitter;
  PortHarness h(splitter);
  h.Fix(plants::port_names::kCameraFrame, Frame(3.0));
  EXPECT_EQ(h.Eval<perception::DepthImage>("depth").width(), 64);
  EXPECT_EQ(h.Eval<perception::CameraIntrinsics>("intrinsics").fx(), 50.0);
  EXPECT_TRUE(h.Eval<Eigen::Isometry3d>("X_RC").isApprox(Frame(3.0).X_RC));
}

}  // namespace
}  // namespace tracepick::faults
