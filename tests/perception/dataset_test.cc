#include "tracepick/perception/dataset/dataset.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "scratch_dir.h"
#include "tracepick/perception/dataset/fcn_metrics.h"
#include "tracepick/perception/dataset/sample_builder.h"
#include "tracepick/perception/dataset/toy_dataset.h"
#include "tracepick/perception/image_io.h"
#include "tracepick/systems/framework/testing/expect_throws.h"

namespace tracepick::perception {
namespace {

namespace fs = std::filesystem;
using testing::ScratchDir;

ToyDatasetConfig SmallToy() {
  ToyDatasetConfig c;
  c.frames_per_part = 3;
  c.width = 200;
  c.height = 160;
  c.fx_px = 200;
  c.seed = 7;
  return c;
}

TEST(ToyDatasetTest, WritesTheThesisLayoutAndLoadsBack) {
  ScratchDir dir("toy_layout");
  const ToyDatasetSummary s = WriteToyDataset(dir.path(), SmallToy());
  EXPECT_EQ(s.frames, 6);
  EXPECT_GE(s.suction_labels, 6);
  EXPECT_EQ(s.suction_labels, s.grasp_labels);
  const std::string rec = dir / "box/rec_00";
  for (const char* f : {"Color/0000_image.png", "Depth/0000_depth.png", "Pose/0000_pose.txt",
                        "Label/0000_image.json", "camera.json"}) {
    EXPECT_TRUE(fs::is_regular_file(fs::path(rec) / f)) << f;
  }
  const LoadedDataset d = LoadDataset(dir.path(), BadSamplePolicy::kThrow);
  ASSERT_EQ(d.frames.size(), 6u);
  EXPECT_TRUE(d.skipped.empty());
  EXPECT_EQ(d.frames[0].part, "box");
  EXPECT_EQ(d.frames[3].part, "cylinder");
  EXPECT_EQ(d.frames[0].id, "0000");
  EXPECT_EQ(d.frames[0].Name(), "box/rec_00/0000");
  EXPECT_EQ(d.frames[0].labels.image_path, "..\\Color\\0000_image.png");
  ASSERT_TRUE(d.frames[0].X_RE.has_value());
  EXPECT_NEAR(d.frames[0].X_RE->translation().z(), 0.5, 1e-12);
  ASSERT_TRUE(d.frames[0].intrinsics.has_value());
  EXPECT_EQ(d.frames[0].intrinsics->fx(), 200.0);
  // Labels sit on flat tops: the depth at a suction label is above the table (0.5 m) and equals
  // its neighbours'.
  const DepthImage depth = LoadFrameDepth(d.frames[0]);
  for (const auto& shape : d.frames[0].labels.SuctionShapes()) {
    const int u = static_cast<int>(std::lround(shape.points[0].x()));
    const int v = static_cast<int>(std::lround(shape.points[0].y()));
    EXPECT_LT(depth(u, v), 0.49f);
    EXPECT_FLOAT_EQ(depth(u + 2, v), depth(u, v));
    EXPECT_FLOAT_EQ(depth(u, v - 2), depth(u, v));
  }
  // Deterministic: the same config writes the same bytes.
  ScratchDir again("toy_layout_again");
  WriteToyDataset(again.path(), SmallToy());
  EXPECT_EQ(HashDatasetFiles(d.frames),
            HashDatasetFiles(LoadDataset(again.path(), BadSamplePolicy::kThrow).frames));
  TRACEPICK_EXPECT_THROWS_MESSAGE(
      [] {
        ToyDatasetConfig bad;
        bad.parts = {"sphere"};
        bad.Validate();
      }(),
      std::invalid_argument, "unknown part 'sphere'");
}

void WriteText(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

std::string ReadText(const std::string& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(DatasetTest, LoaderSkipsAndReportsBadSamples) {
  ScratchDir dir("dataset_bad");
  ToyDatasetConfig c = SmallToy();
  c.frames_per_part = 6;
  c.parts = {"box"};
  WriteToyDataset(dir.path(), c);
  const std::string rec = dir / "box/rec_00";
  // 0000: malformed JSON; 0001: unknown label; 0002: missing color image; 0003: missing depth;
  // 0004: depth of the wrong size; 0005 stays good.
  WriteText(DatasetPaths::Label(rec, "0000"), "{\"version\": ");
  std::string j = ReadText(DatasetPaths::Label(rec, "0001"));
  j.replace(j.find("suction"), 8, "suctionX");
  WriteText(DatasetPaths::Label(rec, "0001"), j);
  fs::remove(DatasetPaths::Color(rec, "0002"));
  fs::remove(DatasetPaths::DepthPng(rec, "0003"));
  WriteDepthPng(DepthImage(10, 10, 0.5f), DatasetPaths::DepthPng(rec, "0004"));

  const LoadedDataset d = LoadDataset(dir.path());
  ASSERT_EQ(d.frames.size(), 1u);
  EXPECT_EQ(d.frames[0].id, "0005");
  ASSERT_EQ(d.skipped.size(), 5u);
  const std::vector<std::string> expected = {
      "0000_image.json: JSON: malformed",
      "0001_image.json: shapes[0].label: unknown label 'suctionX",
      "0002_image.json: imagePath: image '",
      "0003_image.json: depth: neither '",
      "0004_depth.png: depth image is 10 x 10 but"};
  for (size_t i = 0; i < expected.size(); ++i) {
    EXPECT_NE(d.skipped[i].file.find("Label/000" + std::to_string(i) + "_image.json"),
              std::string::npos) << d.skipped[i].file;
    EXPECT_NE(d.skipped[i].reason.find(expected[i]), std::string::npos)
        << d.skipped[i].reason << "\n  expected: " << expected[i];
  }
  TRACEPICK_EXPECT_THROWS_MESSAGE(LoadDataset(dir.path(), BadSamplePolicy::kThrow),
                                  std::runtime_error, "0000_image.json: JSON: malformed");
  TRACEPICK_EXPECT_THROWS_MESSAGE(LoadDataset(dir / "nowhere"), std::runtime_error,
                                  "nowhere: dataset folder does not exist");
  fs::create_directories(dir / "empty");
  TRACEPICK_EXPECT_THROWS_MESSAGE(LoadDataset(dir / "empty"), std::runtime_error,
                                  "no recording found");
}

TEST(DatasetTest, PoseFilesRoundTripAndRejectNonRotations) {
  ScratchDir dir("dataset_pose");
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  X.translation() = Eigen::Vector3d(0.1, -0.2, 0.9);
  WritePoseFile(X, dir / "p.txt");
  EXPECT_TRUE(ReadPoseFile(dir / "p.txt").isApprox(X, 1e-15));
  WriteText(dir / "bad.txt", "1 0 0 0\n0 2 0 0\n0 0 1 0\n0 0 0 1\n");
  TRACEPICK_EXPECT_THROWS_MESSAGE(ReadPoseFile(dir / "bad.txt"), std::runtime_error,
                                  "bad.txt: rows 0-2: the rotation part is not a rotation");
  WriteText(dir / "short.txt", "1 0 0 0\n0 1 0 0\n");
  TRACEPICK_EXPECT_THROWS_MESSAGE(ReadPoseFile(dir / "short.txt"), std::runtime_error,
                                  "short.txt: row 2: missing");
}

TEST(DatasetTest, SplitIsPerPartAndSeeded) {
  std::vector<DatasetFrame> frames(20);
  for (int i = 0; i < 20; ++i) {
    frames[i].part = i < 10 ? "a" : "b";
    frames[i].id = std::to_string(i);
  }
  const DatasetSplit s = SplitDataset(frames, 0.2, 0.1, 5);
  EXPECT_EQ(s.validation.size(), 4u);  // 2 per part
  EXPECT_EQ(s.test.size(), 2u);
  EXPECT_EQ(s.train.size(), 14u);
  const DatasetSplit t = SplitDataset(frames, 0.2, 0.1, 5);
  for (size_t i = 0; i < s.validation.size(); ++i) EXPECT_EQ(s.validation[i].id, t.validation[i].id);
  TRACEPICK_EXPECT_THROWS_MESSAGE(SplitDataset(frames, 0.8, 0.5, 1), std::invalid_argument,
                                  "sum to <= 1");
}

TEST(DatasetTest, SplitByRecordingKeepsEachSceneOnOneSide) {
  // Part a: 5 scenes of 3 views; part b: one scene of 4 views.
  std::vector<DatasetFrame> frames;
  for (int scene = 0; scene < 5; ++scene) {
    for (int view = 0; view < 3; ++view) {
      DatasetFrame f;
      f.part = "a";
      f.recording_dir = "data/a/scene_00" + std::to_string(scene);
      f.id = std::to_string(view);
      frames.push_back(f);
    }
  }
  for (int view = 0; view < 4; ++view) {
    DatasetFrame f;
    f.part = "b";
    f.recording_dir = "data/b/scene_000";
    f.id = std::to_string(view);
    frames.push_back(f);
  }
  const DatasetSplit s = SplitDataset(frames, 0.2, 0.2, 7, SplitUnit::kRecording);
  ASSERT_EQ(s.validation.size(), 3u);  // one scene of a: all its views
  ASSERT_EQ(s.test.size(), 3u);        // another one
  EXPECT_EQ(s.train.size(), 9u + 4u);  // the rest, and b's only scene whole
  std::set<std::string> train_scenes;
  for (const DatasetFrame& f : s.train) train_scenes.insert(f.recording_dir);
  for (const auto* side : {&s.validation, &s.test}) {
    for (const DatasetFrame& f : *side) {
      EXPECT_EQ(f.recording_dir, side->front().recording_dir);
      EXPECT_EQ(train_scenes.count(f.recording_dir), 0u) << f.recording_dir << " is on both sides";
    }
  }
  EXPECT_NE(s.validation.front().recording_dir, s.test.front().recording_dir);
  // Frames (the default) split the same data view by view.
  EXPECT_EQ(SplitDataset(frames, 0.2, 0.2, 7).validation.size(), 3u + 1u);  // round(0.2 * 15) + round(0.2 * 4)
  EXPECT_EQ(ParseSplitUnit("recording"), SplitUnit::kRecording);
  TRACEPICK_EXPECT_THROWS_MESSAGE(ParseSplitUnit("scene"), std::invalid_argument, "unknown split unit 'scene'");
}

TEST(SampleBuilderTest, TrainingCropsAreCentredOnTheLabels) {
  ScratchDir dir("sample_builder");
  WriteToyDataset(dir.path(), SmallToy());
  const LoadedDataset d = LoadDataset(dir.path(), BadSamplePolicy::kThrow);
  SampleBuilderConfig config;
  config.preprocess.crop_size = 64;
  const DatasetFrame& f = d.frames[0];
  const DepthImage depth = LoadFrameDepth(f);
  const auto suction = BuildTrainingSamples(f, depth, FcnTask::kSuction, config);
  ASSERT_EQ(suction.size(), f.labels.SuctionShapes().size());
  const FcnSample& s = suction[0];
  EXPECT_EQ(s.part, "box");
  EXPECT_EQ(s.name, "box/rec_00/0000#0");
  EXPECT_EQ(s.input.rows(), 64);
  ASSERT_EQ(s.targets.size(), 1u);
  ASSERT_GE(s.suction_discs.size(), 1u);
  // The centring label is at the crop centre pixel (32, 32) up to the rounding of its point.
  EXPECT_LE((s.suction_discs[0].head<2>() - Eigen::Vector2d(32, 32)).cwiseAbs().maxCoeff(), 0.5);
  EXPECT_EQ(s.targets[0](32, 32), 1.0f);
  EXPECT_TRUE(SuctionSuccess(FindBestPixel(s.targets[0]).uv, s.suction_discs));
  EXPECT_TRUE((s.input.array() >= 0.0f).all() && (s.input.array() <= 1.0f).all());

  const auto grasp = BuildTrainingSamples(f, depth, FcnTask::kGrasp, config);
  ASSERT_EQ(grasp.size(), f.labels.GraspShapes().size());
  ASSERT_EQ(grasp[0].targets.size(), 4u);
  ASSERT_GE(grasp[0].grasps.size(), 1u);
  EXPECT_EQ(grasp[0].targets[0](32, 32), 1.0f);
  // The label maps decode to the labelled grasp.
  GraspDecodeConfig decode;
  decode.max_width_px = config.grasp.max_width_px;
  decode.jaw_height_px = config.grasp.jaw_height_px;
  const auto& t = grasp[0].targets;
  const auto p = DecodeGrasp(t[0], t[1], t[2], &t[3], decode);
  EXPECT_TRUE(EvaluateGrasp(p.rect, grasp[0].grasps).position_success);
  EXPECT_NEAR(p.rect.AngleDifference(grasp[0].grasps[0]), 0.0, 1e-5);
  config.grasp_width_channel = false;
  EXPECT_EQ(BuildTrainingSamples(f, depth, FcnTask::kGrasp, config)[0].targets.size(), 3u);

  TRACEPICK_EXPECT_THROWS_MESSAGE(
      BuildTrainingSamples(f, DepthImage(5, 5, 0.5f), FcnTask::kSuction, config),
      std::invalid_argument, "depth image is 5 x 5");

  // Run time: a crop at a given pixel, also at the image corner.
  const RuntimeCrop r = BuildRuntimeSample(depth, {0, 0}, config);
  EXPECT_EQ(r.window.u0, -32);
  EXPECT_EQ(r.sample.input.rows(), 64);
  EXPECT_TRUE(r.sample.targets.empty());
  EXPECT_TRUE(r.sample.input.allFinite());

  // The whole dataset, with a broken depth file skipped and reported.
  std::vector<DatasetIssue> skipped;
  WriteText(d.frames[1].depth_path, "broken");
  const auto all = BuildDatasetSamples(d.frames, FcnTask::kSuction, config, &skipped);
  ASSERT_EQ(skipped.size(), 1u);
  EXPECT_NE(skipped[0].reason.find("0001_depth.png: cannot decode image"), std::string::npos)
      << skipped[0].reason;
  EXPECT_GE(all.size(), 5u);
}

// The whole dataset side end to end: toy data -> samples -> "oracle" predictions (the targets
// themselves) -> the evaluation contract, which must then report 100%.
TEST(SampleBuilderTest, JitteredCropsMoveOffTheirLabelsReproducibly) {
  ScratchDir dir("sample_builder_jitter");
  WriteToyDataset(dir.path(), SmallToy());
  const LoadedDataset d = LoadDataset(dir.path(), BadSamplePolicy::kThrow);
  const DatasetFrame& f = d.frames[0];
  const DepthImage depth = LoadFrameDepth(f);
  SampleBuilderConfig config;
  config.preprocess.crop_size = 64;
  config.center_jitter_px = 10.0;
  config.jitter_seed = 7;
  const auto a = BuildTrainingSamples(f, depth, FcnTask::kSuction, config);
  ASSERT_EQ(a.size(), f.labels.SuctionShapes().size());
  int moved = 0;
  for (const FcnSample& s : a) {
    // The centring label is still in the crop, within the jitter (plus rounding) of the centre.
    double nearest = 1e9;
    for (const auto& disc : s.suction_discs) {
      nearest = std::min(nearest, (disc.head<2>() - Eigen::Vector2d(32, 32)).cwiseAbs().maxCoeff());
    }
    EXPECT_LE(nearest, 10.0 + 1.0) << s.name;
    if (nearest > 1.5) ++moved;
  }
  EXPECT_GT(moved, 0);
  // The same seed gives the same crops; another seed other crops.
  const auto b = BuildTrainingSamples(f, depth, FcnTask::kSuction, config);
  for (size_t i = 0; i < a.size(); ++i) EXPECT_TRUE(a[i].input == b[i].input) << a[i].name;
  config.jitter_seed = 8;
  const auto c = BuildTrainingSamples(f, depth, FcnTask::kSuction, config);
  bool differs = false;
  for (size_t i = 0; i < a.size(); ++i) differs |= !(a[i].input == c[i].input);
  EXPECT_TRUE(differs);
  config.center_jitter_px = -1.0;
  TRACEPICK_EXPECT_THROWS_MESSAGE(BuildTrainingSamples(f, depth, FcnTask::kSuction, config),
                                  std::invalid_argument, "center_jitter_px must be finite and >= 0");
}

TEST(SampleBuilderTest, OraclePredictionsScorePerfectly) {
  ScratchDir dir("sample_oracle");
  ToyDatasetConfig toy = SmallToy();
  toy.depth_noise_sigma_m = 0.001;
  toy.hole_fraction = 0.02;
  WriteToyDataset(dir.path(), toy);
  const LoadedDataset d = LoadDataset(dir.path(), BadSamplePolicy::kThrow);
  SampleBuilderConfig config;
  config.preprocess.crop_size = 96;
  config.preprocess.holes = HoleFilling::kNearest;
  // GG-CNN's setting: quality only on the middle third, the best pixel of the smoothed map.
  config.grasp.center_third_only = true;
  FcnEvaluation eval;
  for (const FcnSample& s : BuildDatasetSamples(d.frames, FcnTask::kSuction, config, nullptr)) {
    EXPECT_TRUE(s.input.allFinite());
    eval.AddSuction(s.part, SuctionSuccess(FindBestPixel(s.targets[0]).uv, s.suction_discs));
  }
  GraspDecodeConfig decode;
  decode.max_width_px = config.grasp.max_width_px;
  decode.jaw_height_px = config.grasp.jaw_height_px;
  decode.quality_smoothing_sigma_px = 3.0;
  for (const FcnSample& s : BuildDatasetSamples(d.frames, FcnTask::kGrasp, config, nullptr)) {
    const auto& t = s.targets;
    eval.AddGrasp(s.part, EvaluateGrasp(DecodeGrasp(t[0], t[1], t[2], &t[3], decode).rect, s.grasps));
  }
  EXPECT_GE(eval.total().suction_samples, 6);
  EXPECT_EQ(eval.total().suction_samples, eval.total().grasp_samples);
  EXPECT_DOUBLE_EQ(*eval.total().suction_success_rate(), 1.0);
  EXPECT_DOUBLE_EQ(*eval.total().grasp_position_success_rate(), 1.0);
  EXPECT_DOUBLE_EQ(*eval.total().grasp_success_rate(), 1.0) << eval.ToTable();
  EXPECT_EQ(eval.per_part().size(), 2u);

  // The data hash follows the file contents.
  const std::string before = HashDatasetFiles(d.frames);
  EXPECT_EQ(before.size(), 16u);
  std::ofstream(d.frames[0].label_path, std::ios::app) << " ";
  EXPECT_NE(HashDatasetFiles(d.frames), before);
}

}  // namespace
}  // namespace tracepick::perception
