#include "tracepick/plants/synthetic/dataset_generator.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "tracepick/perception/dataset/dataset.h"
#include "tracepick/plants/parts/part_meshes.h"
#include "tracepick/systems/framework/testing/expect_throws.h"

namespace tracepick::synthetic {
namespace {
namespace fs = std::filesystem;

std::string TempDir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("tracepick_synth_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  return dir.string();
}

std::string Slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

// The baseplate (the default catalogue's lightest flat part) and a 5 mm ball no pad L/M holds.
parts::PartCatalogue TestCatalogue() {
  parts::PartCatalogue catalogue;
  catalogue.Add(parts::PartCatalogue::LoadDefault().Get("baseplate"));
  parts::PartType ball;
  ball.name = "ball";
  ball.visual_mesh = parts::SphereMesh(0.005);
  parts::CollisionPrimitive sphere;
  sphere.kind = parts::CollisionPrimitive::Kind::kSphere;
  sphere.size = Eigen::Vector3d::Constant(0.005);
  ball.collision = {sphere};
  ball.mass = 0.004;
  ball.principal_inertia = Eigen::Vector3d::Constant(0.4 * 0.004 * 0.005 * 0.005);
  catalogue.Add(ball);
  return catalogue;
}

GeneratorOptions SmallOptions(const std::string& out) {
  GeneratorOptions o;
  o.out = out;
  o.seed = 5;
  o.scenes = 1;
  o.views = 3;
  o.intrinsics = perception::CameraIntrinsics(320, 240, 300, 300, 159.5, 119.5);
  o.suction.candidates = 300;
  return o;
}

TEST(DatasetGeneratorTest, WritesALoadableDeterministicResumableDataset) {
  const parts::PartCatalogue catalogue = TestCatalogue();
  const std::string a = TempDir("a"), b = TempDir("b");
  int last_done = 0, last_total = 0;
  const GeneratorSummary first =
      GenerateDataset(catalogue, SmallOptions(a), [&](int done, int total) { last_done = done, last_total = total; });
  EXPECT_EQ(first.frames_written, 6);
  EXPECT_EQ(last_done, 6);
  EXPECT_EQ(last_total, 6);
  // The ball is reported, not fatal.
  bool ball_reported = false;
  for (const std::string& p : first.problems) ball_reported |= p.rfind("ball: no suctionable point for pad L", 0) == 0;
  EXPECT_TRUE(ball_reported);
  EXPECT_GT(first.suction_labels.count("baseplate/suctionL"), 0u);

  // Readable by the dataset loader train / evaluate use, with intrinsics and poses.
  const perception::LoadedDataset loaded = perception::LoadDataset(a, perception::BadSamplePolicy::kThrow);
  ASSERT_EQ(loaded.frames.size(), 6u);
  int suction_shapes = 0;
  for (const perception::DatasetFrame& f : loaded.frames) {
    ASSERT_TRUE(f.intrinsics.has_value());
    EXPECT_EQ(f.intrinsics->width(), 320);
    ASSERT_TRUE(f.X_RE.has_value());
    EXPECT_GT(perception::LoadFrameDepth(f).data().maxCoeff(), 0.2f);
    if (f.part == "baseplate") suction_shapes += static_cast<int>(f.labels.SuctionShapes().size());
  }
  EXPECT_GT(suction_shapes, 0);

  // Same seed => identical files.
  GenerateDataset(catalogue, SmallOptions(b));
  for (const perception::DatasetFrame& f : loaded.frames) {
    const std::string rel = fs::relative(f.label_path, a).string();
    EXPECT_EQ(Slurp(f.label_path), Slurp((fs::path(b) / rel).string())) << rel;
    EXPECT_EQ(Slurp(f.depth_path), Slurp((fs::path(b) / fs::relative(f.depth_path, a)).string()));
  }

  // Resume: nothing to do; a removed frame is written again, identically.
  const GeneratorSummary again = GenerateDataset(catalogue, SmallOptions(a));
  EXPECT_EQ(again.frames_written, 0);
  EXPECT_EQ(again.frames_skipped, 6);
  const std::string label = loaded.frames[1].label_path;
  const std::string before = Slurp(label);
  fs::remove(label);
  const GeneratorSummary resumed = GenerateDataset(catalogue, SmallOptions(a));
  EXPECT_EQ(resumed.frames_written, 1);
  EXPECT_EQ(Slurp(label), before);
  fs::remove_all(a);
  fs::remove_all(b);
}

// A camera that cannot take every dome pose (an eye-in-hand camera the robot must carry there):
// the refused views are reported and written nowhere, the others as before.
TEST(DatasetGeneratorTest, ViewsTheCameraCannotTakeAreReportedAndLeftOut) {
  const parts::PartCatalogue catalogue = TestCatalogue();
  const std::string dir = TempDir("reach");
  GeneratorOptions options = SmallOptions(dir);
  options.parts = {"baseplate"};
  options.views = 4;
  std::vector<Eigen::Vector3d> asked;
  options.camera_reachable = [&asked](const Eigen::Isometry3d& X_WC, std::string* why) {
    asked.push_back(X_WC.translation());
    if (asked.size() % 2 == 0) return true;
    *why = "out of reach";
    return false;
  };
  const GeneratorSummary summary = GenerateDataset(catalogue, options);
  ASSERT_EQ(asked.size(), 4u);  // every dome pose was asked about, in order
  EXPECT_EQ(summary.views_unreachable, 2);
  EXPECT_EQ(summary.frames_written, 2);
  const std::string rec = (fs::path(dir) / "baseplate" / "scene_000").string();
  for (int v = 0; v < 4; ++v) {
    EXPECT_EQ(fs::exists(perception::DatasetPaths::Label(rec, "000" + std::to_string(v))), v % 2 == 1) << v;
  }
  int reported = 0;
  for (const std::string& p : summary.problems) reported += p == "baseplate/scene_000 view 0: out of reach" ||
                                                            p == "baseplate/scene_000 view 2: out of reach";
  EXPECT_EQ(reported, 2);
  // Without the filter the same seed writes the same reachable frames, and the other two.
  GeneratorOptions free_camera = SmallOptions(TempDir("free"));
  free_camera.parts = {"baseplate"};
  free_camera.views = 4;
  EXPECT_EQ(GenerateDataset(catalogue, free_camera).frames_written, 4);
  const std::string free_rec = (fs::path(free_camera.out) / "baseplate" / "scene_000").string();
  EXPECT_EQ(Slurp(perception::DatasetPaths::Label(rec, "0001")), Slurp(perception::DatasetPaths::Label(free_rec, "0001")));
  fs::remove_all(dir);
  fs::remove_all(free_camera.out);
}

TEST(DatasetGeneratorTest, BinScenesAreLabelledOnTheirParts) {
  const std::string dir = TempDir("bin");
  GeneratorOptions o = SmallOptions(dir);
  o.parts = {"baseplate", "housing"};
  o.views = 2;
  o.bin_scenes = 1;
  o.bin_parts = 3;
  const GeneratorSummary summary = GenerateDataset(parts::PartCatalogue::LoadDefault(), o);
  EXPECT_EQ(summary.frames_written, 2 * 2 + 2);
  const perception::LoadedDataset loaded = perception::LoadDataset(dir, perception::BadSamplePolicy::kThrow);
  int bin_frames = 0, bin_shapes = 0;
  for (const perception::DatasetFrame& f : loaded.frames) {
    if (f.part != "bin") continue;
    ++bin_frames;
    bin_shapes += static_cast<int>(f.labels.SuctionShapes().size());
  }
  EXPECT_EQ(bin_frames, 2);
  EXPECT_GT(bin_shapes, 0);
  EXPECT_GT(summary.suction_labels.count("bin/suctionL") + summary.suction_labels.count("bin/suctionM"), 0u);
  fs::remove_all(dir);
}

TEST(DatasetGeneratorTest, BadOptionsNameTheField) {
  const parts::PartCatalogue catalogue = TestCatalogue();
  GeneratorOptions o = SmallOptions(TempDir("bad"));
  o.views = 0;
  TRACEPICK_EXPECT_THROWS_MESSAGE(GenerateDataset(catalogue, o), std::invalid_argument, "views = 0");
  o = SmallOptions(TempDir("bad"));
  o.parts = {"flywheel"};
  TRACEPICK_EXPECT_THROWS_MESSAGE(GenerateDataset(catalogue, o), std::invalid_argument, "unknown part 'flywheel'");
  o = SmallOptions(TempDir("bad"));
  o.bin_scenes = -1;
  TRACEPICK_EXPECT_THROWS_MESSAGE(GenerateDataset(catalogue, o), std::invalid_argument, "bin_scenes = -1");
}

// Noise changes the saved depth but not the labels (occlusion is tested on the clean depth), and
// the same noise seed gives the same image.
TEST(DatasetGeneratorTest, DepthNoiseLeavesTheLabelsAlone) {
  const parts::PartType type = parts::PartCatalogue::LoadDefault().Get("baseplate");
  SuctionLabelParams sp;
  sp.candidates = 200;
  const PartSuctionLabels labels = ComputeSuctionLabels(type, sp);
  double lowest = 0.0;
  for (const Eigen::Vector3d& v : type.visual_mesh.vertices) lowest = std::min(lowest, v.z());
  const Eigen::Isometry3d X_WP(Eigen::Translation3d(0.35, 0.55, -lowest));
  const SceneLabeler labeler(bullet::CellConfig{}, {SceneLabeler::Part{1, X_WP, &labels, &type}});
  const GeneratorOptions o = SmallOptions("unused");
  const Eigen::Isometry3d X_WC = DomeFor(o, X_WP.translation()).at(1);
  const LabeledFrame clean = labeler.Label(X_WC, o.intrinsics, "0001", false, 9, {});
  const LabeledFrame noisy = labeler.Label(X_WC, o.intrinsics, "0001", true, 9, {});
  const LabeledFrame noisy_again = labeler.Label(X_WC, o.intrinsics, "0001", true, 9, {});
  ASSERT_FALSE(clean.labels.shapes.empty());
  EXPECT_EQ(clean.labels, noisy.labels);
  EXPECT_GT((clean.depth.data() - noisy.depth.data()).cwiseAbs().maxCoeff(), 1e-4f);
  EXPECT_EQ(noisy.depth.data(), noisy_again.depth.data());
  EXPECT_EQ(clean.labels.image_path, "..\\Color\\0001_image.png");
}

TEST(DatasetGeneratorTest, DomeForGivesTheRequestedViewsAroundTheCentre) {
  GeneratorOptions o = SmallOptions("unused");
  o.views = 10;
  const Eigen::Vector3d centre(0.35, 0.55, 0.01);
  const std::vector<Eigen::Isometry3d> poses = DomeFor(o, centre);
  ASSERT_EQ(poses.size(), 10u);
  for (const Eigen::Isometry3d& X : poses) {
    EXPECT_NEAR((X.translation() - centre).norm(), 0.45, 1e-9);
    EXPECT_NEAR(X.linear().col(2).dot((centre - X.translation()).normalized()), 1.0, 1e-9);
  }
}

}  // namespace
}  // namespace tracepick::synthetic
