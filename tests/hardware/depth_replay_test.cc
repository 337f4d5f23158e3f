#include "tracepick/plants/hardware/depth_replay.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "tracepick/perception/image_io.h"
#include "tracepick/systems/framework/testing/expect_throws.h"

namespace tracepick::hardware {
namespace {

class DepthReplayTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("tracepick_replay_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir_);
    for (int i = 0; i < 2; ++i) {
      perception::DepthImage d(6, 4, 0.0f);
      d.set(2, 1, 0.5f + 0.25f * i);  // 500 / 750 mm
      perception::WriteDepthPng(d, (dir_ / ("f" + std::to_string(i) + ".png")).string());
    }
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string Index(const std::string& body) {
    const std::string path = (dir_ / "frames.yaml").string();
    std::ofstream(path) << body;
    return path;
  }
  std::filesystem::path dir_;
};

constexpr const char* kIndex = R"(intrinsics: {width: 6, height: 4, fx: 5.0, fy: 5.0, cx: 2.5, cy: 1.5}
loop: false
frames:
  - {depth: f0.png, X_RC: [0.1, 0.2, 0.9, 0.0, 1.0, 0.0, 0.0]}
  - {depth: f1.png, X_RC: [0.3, 0.2, 0.9, 1.0, 0.0, 0.0, 0.0]}
)";

TEST_F(DepthReplayTest, ReplaysFramesInOrderWithTheirPosesAndHoldsTheLast) {
  DepthReplaySource replay(Index(kIndex));
  EXPECT_EQ(replay.num_frames(), 2);
  DepthCapture a = replay.Capture();
  EXPECT_FLOAT_EQ(a.depth.at(2, 1), 0.5f);
  EXPECT_DOUBLE_EQ(a.intrinsics.fx(), 5.0);
  ASSERT_TRUE(a.X_RC.has_value());
  EXPECT_TRUE(a.X_RC->translation().isApprox(Eigen::Vector3d(0.1, 0.2, 0.9)));
  EXPECT_TRUE(a.X_RC->linear().isApprox(Eigen::Vector3d(1, -1, -1).asDiagonal().toDenseMatrix()));  // 180 deg about x
  DepthCapture b = replay.Capture();
  EXPECT_FLOAT_EQ(b.depth.at(2, 1), 0.75f);
  EXPECT_FLOAT_EQ(replay.Capture().depth.at(2, 1), 0.75f);  // loop: false
}

TEST_F(DepthReplayTest, LoopsWhenAsked) {
  std::string body = kIndex;
  body.replace(body.find("loop: false"), 11, "loop: true ");
  DepthReplaySource replay(Index(body));
  replay.Capture();
  replay.Capture();
  EXPECT_FLOAT_EQ(replay.Capture().depth.at(2, 1), 0.5f);
}

TEST_F(DepthReplayTest, BadIndexesNameTheFrameAndField) {
  TRACEPICK_EXPECT_THROWS_MESSAGE(DepthReplaySource(Index("frames: []")), std::invalid_argument, "the index has no 'intrinsics'");
  std::string bad_q = kIndex;
  bad_q.replace(bad_q.find("0.0, 1.0, 0.0, 0.0]"), 19, "0.0, 2.0, 0.0, 0.0]");
  TRACEPICK_EXPECT_THROWS_MESSAGE(DepthReplaySource(Index(bad_q)), std::invalid_argument, "frame 0 X_RC quaternion has norm 2");
  std::string short_pose = kIndex;
  short_pose.replace(short_pose.find("[0.3, 0.2, 0.9, "), 16, "[");
  TRACEPICK_EXPECT_THROWS_MESSAGE(DepthReplaySource(Index(short_pose)), std::invalid_argument,
                                  "frame 1 X_RC has 4 numbers, expected 7");
  std::string wrong_size = kIndex;
  wrong_size.replace(wrong_size.find("width: 6"), 8, "width: 8");
  DepthReplaySource replay(Index(wrong_size));
  TRACEPICK_EXPECT_THROWS_MESSAGE(replay.Capture(), std::runtime_error, "is 6x4, the intrinsics say 8x4");
}

TEST_F(DepthReplayTest, AFrameWithoutAPoseLeavesItToThePlantAndTheIntrinsicsAreKnownUpFront) {
  DepthReplaySource replay(Index("intrinsics: {width: 6, height: 4, fx: 5.0, fy: 5.0, cx: 2.5, cy: 1.5}\nframes:\n  - {depth: f0.png}\n"));
  ASSERT_TRUE(replay.intrinsics().has_value());
  EXPECT_EQ(replay.intrinsics()->width(), 6);
  const DepthCapture c = replay.Capture();
  EXPECT_FALSE(c.X_RC.has_value());  // the plant uses FK of the measured joints
  EXPECT_FLOAT_EQ(c.depth.at(2, 1), 0.5f);
}

}  // namespace
}  // namespace tracepick::hardware
