#include "tracepick/plants/hardware/aravis_camera.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <string>
#include <thread>

#include "tracepick/systems/framework/testing/expect_throws.h"
#include "tracepick/systems/framework/testing/port_harness.h"

namespace tracepick::hardware {
namespace {

constexpr const char* kFakeCamera = "/usr/bin/arv-fake-gv-camera-0.8";

/// Aravis's fake GigE Vision camera on 127.0.0.1 as a child process of the test, for the whole
/// suite (starting it takes about a second).
class FakeCameraEnvironment {
 public:
  static bool Available() { return access(kFakeCamera, X_OK) == 0; }
  static void Start() {
    if (pid_ > 0 || !Available()) return;
    pid_ = fork();
    if (pid_ == 0) {
      // Quiet child; it serves until the test process kills it.
      freopen("/dev/null", "w", stdout);
      freopen("/dev/null", "w", stderr);
      execl(kFakeCamera, kFakeCamera, "-i", "127.0.0.1", "-s", "TP01", static_cast<char*>(nullptr));
      _exit(127);
    }
  }
  static void Stop() {
    if (pid_ > 0) {
      kill(pid_, SIGTERM);
      waitpid(pid_, nullptr, 0);
      pid_ = -1;
    }
  }
  static pid_t pid_;
};
pid_t FakeCameraEnvironment::pid_ = -1;

class AravisCameraTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { FakeCameraEnvironment::Start(); }
  static void TearDownTestSuite() { FakeCameraEnvironment::Stop(); }
  void SetUp() override {
    if (!FakeCameraEnvironment::Available())
      GTEST_SKIP() << kFakeCamera << " is missing: install the Debian package aravis-tools to run the camera tests";
  }
  // The fake camera needs a moment to open its socket: retry opening for up to 5 s.
  std::shared_ptr<AravisCamera> Open() {
    for (int i = 0;; ++i) {
      try {
        return std::make_shared<AravisCamera>("127.0.0.1", 2.0);
      } catch (const CameraError&) {
        if (i >= 50) throw;
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
      }
    }
  }
};

TEST_F(AravisCameraTest, GrabsFramesFromTheFakeGigEVisionCamera) {
  auto camera = Open();
  EXPECT_FALSE(camera->model_name().empty());
  const perception::ColorImage a = camera->Grab();
  EXPECT_EQ(a.width(), 512);  // the fake camera's default region
  EXPECT_EQ(a.height(), 512);
  // Mono8 replicated into RGB, and the fake pattern is not blank.
  bool varied = false;
  for (int u = 0; u < a.width(); ++u) {
    const auto p = a.at(u, 100);
    EXPECT_EQ(p.r, p.g);
    EXPECT_EQ(p.g, p.b);
    varied = varied || !(p == a.at(0, 100));
  }
  EXPECT_TRUE(varied);
}

TEST_F(AravisCameraTest, CameraBlockOutputsTheGrabbedImage) {
  GenICamCameraBlock block(Open(), 0.1);
  systems::testing::PortHarness h(block);
  EXPECT_EQ(h.Eval<perception::ColorImage>("image").width(), 1);
  ASSERT_TRUE(h.UnrestrictedUpdate().succeeded());
  EXPECT_EQ(h.Eval<perception::ColorImage>("image").width(), 512);
}

TEST(AravisCameraErrorTest, UnknownDeviceIsAClearError) {
  TRACEPICK_EXPECT_THROWS_MESSAGE(AravisCamera("no-such-camera-xyz", 0.2), CameraError,
                                  "Aravis camera 'no-such-camera-xyz': cannot open");
}

}  // namespace
}  // namespace tracepick::hardware
