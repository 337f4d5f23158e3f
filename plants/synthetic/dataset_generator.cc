#include "tracepick/plants/synthetic/dataset_generator.h"

#include <cmath>
#include <filesystem>
#include <iomanip>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "tracepick/common/fnv1a_hash.h"
#include "tracepick/common/random_generator.h"
#include "tracepick/perception/dataset/dataset.h"
#include "tracepick/perception/image_io.h"
#include "tracepick/plants/bullet/cell_render_meshes.h"
#include "tracepick/plants/bullet/scene_generator.h"
#include "tracepick/plants/parts/part_meshes.h"

namespace tracepick::synthetic {
namespace fs = std::filesystem;

namespace {

rendering::RenderScene MakeScene(const bullet::CellConfig& config, const std::vector<SceneLabeler::Part>& parts,
                                 bool with_bin) {
  rendering::RenderScene scene;
  scene.Add(bullet::TableRenderMesh(config.table));
  if (with_bin) scene.Add(bullet::BinRenderMesh(config.bin));
  for (const SceneLabeler::Part& p : parts) scene.Add(rendering::RenderMesh{p.type->visual_mesh, p.id, p.type->color});
  return scene;
}

std::string FrameId(int i) {
  std::ostringstream os;
  os << std::setw(4) << std::setfill('0') << i;
  return os.str();
}

// A stable per-name number for seeds, so a part's data does not depend on which other parts are
// generated.
std::uint64_t NameHash(const std::string& s) { return Fnv1a64(s); }

}  // namespace

void GeneratorOptions::Validate() const {
  std::ostringstream os;
  if (out.empty()) os << "out is empty; ";
  if (scenes < 1) os << "scenes = " << scenes << " must be >= 1; ";
  if (views < 1) os << "views = " << views << " must be >= 1; ";
  if (!table_xy.allFinite()) os << "table_xy is not finite; ";
  if (bin_scenes < 0) os << "bin_scenes = " << bin_scenes << " must be >= 0; ";
  if (bin_parts < 1) os << "bin_parts = " << bin_parts << " must be >= 1; ";
  if (!os.str().empty()) throw std::invalid_argument("GeneratorOptions: " + os.str());
  dome.Validate();
  bin_dome.Validate();
  suction.Validate();
  grasp.Validate();
  grasp_projection.Validate();
  if (projection.max_points_per_pad < 0 || !(projection.depth_tolerance > 0)) {
    throw std::invalid_argument("GeneratorOptions: projection: max_points_per_pad must be >= 0 and depth_tolerance > 0");
  }
}

std::vector<Eigen::Isometry3d> DomeFor(const DomeParams& params, int views, const Eigen::Vector3d& centre) {
  DomeParams dome = params;
  dome.centre = centre;
  dome.zenith_steps = std::max(1, static_cast<int>(std::lround(std::sqrt(views / 3.0))));
  if (views == 1) dome.zenith_steps = 1;
  dome.azimuth_steps = (views + dome.zenith_steps - 1) / dome.zenith_steps;
  std::vector<Eigen::Isometry3d> poses = DomePoses(dome);
  poses.resize(views);
  return poses;
}

std::vector<Eigen::Isometry3d> DomeFor(const GeneratorOptions& options, const Eigen::Vector3d& centre) {
  return DomeFor(options.dome, options.views, centre);
}

SceneLabeler::SceneLabeler(const bullet::CellConfig& config, std::vector<Part> parts, bool with_bin,
                           const GraspLabelParams& jaw, const GraspProjectionParams& grasp_projection)
    : parts_(std::move(parts)),
      jaw_(jaw),
      grasp_projection_(grasp_projection),
      renderer_(MakeScene(config, parts_, with_bin)) {
  Eigen::Isometry3d X_WT = Eigen::Isometry3d::Identity();
  X_WT.translation() = Eigen::Vector3d(config.table.centre_xy.x(), config.table.centre_xy.y(), -config.table.size.z() / 2);
  poses_.push_back(X_WT);
  if (with_bin) poses_.push_back(config.bin.X_RB);
  for (const Part& p : parts_) poses_.push_back(p.X_WP);
}

LabeledFrame SceneLabeler::Label(const Eigen::Isometry3d& X_WC, const perception::CameraIntrinsics& K,
                                 const std::string& id, bool noise, std::uint64_t noise_seed,
                                 const ProjectionParams& projection) const {
  rendering::RenderOutput rendered;
  renderer_.Render(poses_, X_WC, K, rendering::RenderOptions{}, &rendered);
  LabeledFrame frame;
  frame.labels.image_path = perception::DatasetPaths::LabelImagePath(id);
  frame.labels.image_width = K.width();
  frame.labels.image_height = K.height();
  // Labels from the clean depth: occlusion is geometry, not sensor noise.
  for (const Part& p : parts_) {
    std::vector<perception::LabelMeShape> shapes =
        ProjectSuctionLabels(*p.labels, p.id, p.X_WP, X_WC, K, rendered.depth, rendered.labels, projection);
    for (perception::LabelMeShape& s : shapes) frame.labels.shapes.push_back(std::move(s));
  }
  for (const Part& p : parts_) {
    if (p.grasps == nullptr || grasp_projection_.max_grasps == 0) continue;
    std::vector<perception::LabelMeShape> shapes = ProjectGraspLabels(
        *p.grasps, jaw_, p.id, p.X_WP, X_WC, K, rendered.depth, rendered.labels, grasp_projection_);
    for (perception::LabelMeShape& s : shapes) frame.labels.shapes.push_back(std::move(s));
  }
  if (noise) {
    RandomGenerator rng(noise_seed);
    rendering::ApplyDepthNoise(rendering::DepthNoiseParams{}, K, &rng, &rendered.depth);
  }
  frame.depth = std::move(rendered.depth);
  frame.color = std::move(rendered.color);
  return frame;
}

namespace {

struct Run {
  const GeneratorOptions& options;
  const std::function<void(int, int)>& progress;
  GeneratorSummary summary;
  int done{0};
  int total{0};

  void Advance(int n) {
    done += n;
    if (progress) progress(done, total);
  }

  // Whether every frame of the recording has its label file (then the scene is not simulated).
  bool Finished(const std::string& rec, int views) {
    int existing = 0;
    for (int v = 0; v < views; ++v) existing += fs::exists(perception::DatasetPaths::Label(rec, FrameId(v)));
    if (existing < views) return false;
    summary.frames_skipped += existing;
    Advance(existing);
    return true;
  }

  // Renders, labels and writes the frames of one recording that are not there yet. `what`
  // ("part/scene_NNN") names it in problems; `key` is the part name the label counts go to
  // (empty: the label's own part, for bins).
  void WriteRecording(const std::string& rec, const std::string& what, const SceneLabeler& labeler,
                      const std::vector<Eigen::Isometry3d>& views, std::uint64_t scene_seed, const std::string& key,
                      bool expect_labels) {
    for (const char* sub : {"Color", "Depth", "Pose", "Label"}) {
      std::error_code ec;
      fs::create_directories(fs::path(rec) / sub, ec);
      if (ec) throw std::runtime_error(rec + "/" + sub + ": cannot create folder: " + ec.message());
    }
    perception::WriteCameraFile(options.intrinsics, perception::DatasetPaths::Camera(rec));
    ++summary.scenes;
    int labelled_views = 0, written = 0;
    for (int v = 0; v < static_cast<int>(views.size()); ++v) {
      const std::string id = FrameId(v);
      if (fs::exists(perception::DatasetPaths::Label(rec, id))) {
        ++summary.frames_skipped;
        Advance(1);
        continue;
      }
      std::string why;
      if (options.camera_reachable && !options.camera_reachable(views[v], &why)) {
        summary.problems.push_back(what + " view " + std::to_string(v) + ": " + (why.empty() ? "unreachable" : why));
        ++summary.views_unreachable;
        Advance(1);
        continue;
      }
      const LabeledFrame frame = labeler.Label(views[v], options.intrinsics, id, options.noise,
                                               DeriveSeed(scene_seed, static_cast<std::uint64_t>(v)), options.projection);
      perception::WriteColorImage(frame.color, perception::DatasetPaths::Color(rec, id));
      perception::WriteDepthPng(frame.depth, perception::DatasetPaths::DepthPng(rec, id));
      // X_RE: the camera pose as the flange pose (X_EC = I), as the toy dataset does.
      perception::WritePoseFile(views[v], perception::DatasetPaths::Pose(rec, id));
      // Last: its existence marks the frame finished (resume).
      perception::WriteLabelMe(frame.labels, perception::DatasetPaths::Label(rec, id));
      ++summary.frames_written;
      ++written;
      if (!frame.labels.shapes.empty()) ++labelled_views;
      for (const perception::LabelMeShape& shape : frame.labels.shapes) {
        ++summary.suction_labels[key + "/" + perception::LabelKindName(shape.label)];
      }
      Advance(1);
    }
    if (expect_labels && written > 0 && labelled_views == 0) {
      summary.problems.push_back(what + ": no suction label visible in any new view");
    }
  }
};

std::string SceneName(int s) {
  std::ostringstream os;
  os << "scene_" << std::setw(3) << std::setfill('0') << s;
  return os.str();
}

}  // namespace

GeneratorSummary GenerateDataset(const parts::PartCatalogue& catalogue, const GeneratorOptions& options,
                                 const std::function<void(int, int)>& progress) {
  options.Validate();
  const std::vector<std::string> names = options.parts.empty() ? catalogue.names() : options.parts;
  for (const std::string& n : names) {
    if (!catalogue.Contains(n)) throw std::invalid_argument("GenerateDataset: parts: unknown part '" + n + "'");
  }
  Run run{options, progress, GeneratorSummary{}};
  run.total = static_cast<int>(names.size()) * options.scenes * options.views + options.bin_scenes * options.views;
  const bullet::CellConfig config;

  // Labels once per part, in P (seeded by the part's name, so adding parts changes nothing).
  std::map<std::string, PartSuctionLabels> labels;
  std::map<std::string, PartGraspLabels> grasps;
  std::map<std::string, std::shared_ptr<const parts::PartType>> types;
  const bool with_grasps = options.grasp_projection.max_grasps > 0;
  for (const std::string& name : names) {
    const parts::PartType& type = catalogue.Get(name);
    types[name] = std::make_shared<const parts::PartType>(type);
    if (with_grasps) {
      GraspLabelParams jaw = options.grasp;
      jaw.seed = DeriveSeed(options.seed, NameHash(name) + 1u);
      try {
        grasps[name] = ComputeGraspLabels(type, jaw);
        if (grasps[name].pairs.empty()) {
          run.summary.problems.push_back(name + ": no antipodal grasp fits the jaw (" +
                                         std::to_string(grasps[name].too_wide) + " of " +
                                         std::to_string(grasps[name].sampled) + " sampled spans too wide)");
        }
      } catch (const std::exception& e) {
        run.summary.problems.push_back(name + ": grasp labels failed: " + e.what());
        grasps[name] = PartGraspLabels{name, {}, 0, 0, 0};
      }
    }
    SuctionLabelParams suction = options.suction;
    suction.seed = DeriveSeed(options.seed, NameHash(name));
    try {
      labels[name] = ComputeSuctionLabels(type, suction);
    } catch (const std::exception& e) {
      run.summary.problems.push_back(name + ": suction labels failed: " + e.what());
      labels[name] = PartSuctionLabels{name, {}, {}};
      continue;
    }
    for (plants::PadSize pad : {plants::PadSize::kLarge, plants::PadSize::kMedium, plants::PadSize::kSmall}) {
      if (labels[name].CountFor(pad) == 0) {
        run.summary.problems.push_back(name + ": no suctionable point for pad " + plants::PadName(pad));
      }
    }
  }

  for (const std::string& name : names) {
    const PartSuctionLabels& part_labels = labels.at(name);
    for (int s = 0; s < options.scenes; ++s) {
      const std::string rec = (fs::path(options.out) / name / SceneName(s)).string();
      const std::string what = name + "/" + SceneName(s);
      if (run.Finished(rec, options.views)) continue;
      const std::uint64_t scene_seed = DeriveSeed(options.seed, NameHash(name) + 7919u * static_cast<std::uint64_t>(s + 1));
      bullet::Scene scene;
      try {
        scene = bullet::GenerateTableScene(*types.at(name), options.table_xy, scene_seed, true, config);
      } catch (const std::exception& e) {
        run.summary.problems.push_back(what + ": scene generation failed: " + e.what());
        run.Advance(options.views);
        continue;
      }
      const Eigen::Isometry3d X_WP = scene.parts.at(0).X_WP;
      const PartGraspLabels* part_grasps = with_grasps ? &grasps.at(name) : nullptr;
      const SceneLabeler labeler(config, {SceneLabeler::Part{1, X_WP, &part_labels, types.at(name).get(), part_grasps}},
                                 false, options.grasp, options.grasp_projection);
      run.WriteRecording(rec, what, labeler, DomeFor(options, X_WP.translation()), scene_seed, name,
                         !part_labels.points.empty());
    }
  }

  for (int s = 0; s < options.bin_scenes; ++s) {
    const std::string rec = (fs::path(options.out) / "bin" / SceneName(s)).string();
    const std::string what = "bin/" + SceneName(s);
    if (run.Finished(rec, options.views)) continue;
    const std::uint64_t scene_seed = DeriveSeed(options.seed, NameHash("bin") + 7919u * static_cast<std::uint64_t>(s + 1));
    bullet::BinSceneOptions bin;
    bin.num_parts = options.bin_parts;
    bin.mix = names;
    bin.seed = scene_seed;
    bullet::Scene scene;
    try {
      scene = bullet::GenerateBinScene(catalogue, bin, config);
    } catch (const std::exception& e) {
      run.summary.problems.push_back(what + ": scene generation failed: " + e.what());
      run.Advance(options.views);
      continue;
    }
    std::vector<SceneLabeler::Part> parts;
    for (const bullet::PartInstance& p : scene.parts) {
      parts.push_back(SceneLabeler::Part{p.id, p.X_WP, &labels.at(p.type->name), types.at(p.type->name).get(),
                                         with_grasps ? &grasps.at(p.type->name) : nullptr});
    }
    const SceneLabeler labeler(config, std::move(parts), /*with_bin=*/true, options.grasp, options.grasp_projection);
    run.WriteRecording(rec, what, labeler, DomeFor(options.bin_dome, options.views, config.bin.X_RB.translation()),
                       scene_seed, "bin", true);
  }
  return run.summary;
}

}  // namespace tracepick::synthetic
