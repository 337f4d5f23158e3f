// Synthetic dataset generation throughput (issue #6): labelled frames per second at 640 x 480 on
// one core, for a settled gearwheel on the table (the scene is simulated once, outside the loop;
// the physics settle costs ~0.1 s per scene, amortised over its views).
#include <filesystem>
#include <memory>
#include <vector>

#include <benchmark/benchmark.h>

#include "tracepick/perception/dataset/dataset.h"
#include "tracepick/perception/image_io.h"
#include "tracepick/plants/bullet/scene_generator.h"
#include "tracepick/plants/parts/part_catalogue.h"
#include "tracepick/plants/synthetic/dataset_generator.h"

namespace {

using namespace tracepick;

struct Fixture {
  parts::PartType type;
  synthetic::PartSuctionLabels labels;
  Eigen::Isometry3d X_WP;
  std::unique_ptr<synthetic::SceneLabeler> labeler;
  std::vector<Eigen::Isometry3d> views;
  perception::CameraIntrinsics K{perception::CameraIntrinsics::RealSenseD435iDepth640x480()};

  Fixture() : type(parts::PartCatalogue::LoadDefault().Get("gearwheel")) {
    labels = synthetic::ComputeSuctionLabels(type);
    X_WP = bullet::GenerateTableScene(type, {0.35, 0.55}, 1).parts.at(0).X_WP;
    labeler = std::make_unique<synthetic::SceneLabeler>(
        bullet::CellConfig{}, std::vector<synthetic::SceneLabeler::Part>{{1, X_WP, &labels, &type}});
    synthetic::GeneratorOptions o;
    o.views = 12;
    views = synthetic::DomeFor(o, X_WP.translation());
  }
};

Fixture& Get() {
  static Fixture f;
  return f;
}

// Render (depth, ids, color) + reproject and occlusion-check the labels; no disk.
void BM_DatasetLabelFrame(benchmark::State& state) {
  Fixture& f = Get();
  size_t i = 0, shapes = 0;
  for (auto _ : state) {
    const synthetic::LabeledFrame frame = f.labeler->Label(f.views[i++ % f.views.size()], f.K, "0000", false, 0, {});
    shapes += frame.labels.shapes.size();
    benchmark::DoNotOptimize(frame.depth.data().data());
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["labels/frame"] = static_cast<double>(shapes) / state.iterations();
}
BENCHMARK(BM_DatasetLabelFrame)->Unit(benchmark::kMillisecond);

// What `tracepick dataset generate` does per frame: render, label, and write Color PNG, 16-bit
// depth PNG, pose and LabelMe JSON (to the temp folder).
void BM_DatasetGenerate(benchmark::State& state) {
  Fixture& f = Get();
  const std::string rec = (std::filesystem::temp_directory_path() / "tracepick_bm_dataset").string();
  for (const char* sub : {"Color", "Depth", "Pose", "Label"}) std::filesystem::create_directories(rec + "/" + sub);
  size_t i = 0;
  for (auto _ : state) {
    const Eigen::Isometry3d& X_WC = f.views[i++ % f.views.size()];
    const synthetic::LabeledFrame frame = f.labeler->Label(X_WC, f.K, "0000", false, 0, {});
    perception::WriteColorImage(frame.color, perception::DatasetPaths::Color(rec, "0000"));
    perception::WriteDepthPng(frame.depth, perception::DatasetPaths::DepthPng(rec, "0000"));
    perception::WritePoseFile(X_WC, perception::DatasetPaths::Pose(rec, "0000"));
    perception::WriteLabelMe(frame.labels, perception::DatasetPaths::Label(rec, "0000"));
  }
  state.SetItemsProcessed(state.iterations());
  std::filesystem::remove_all(rec);
}
BENCHMARK(BM_DatasetGenerate)->Unit(benchmark::kMillisecond);

// Once per part: sampling 1000 candidates, seal tests for L/M/S, load and approach checks.
void BM_ComputeSuctionLabels(benchmark::State& state) {
  const parts::PartType& type = Get().type;
  for (auto _ : state) benchmark::DoNotOptimize(synthetic::ComputeSuctionLabels(type).points.size());
}
BENCHMARK(BM_ComputeSuctionLabels)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
