// Antipodal jaw labels (graspO) from geometry: the pairs are antipodal within the friction cone
// and fit the 0-40 mm stroke; projected into a top-down view, only grasps whose fingers come down
// free are kept; the generator writes them as LabelMe lines `tracepick train --model grasp` reads.
#include "tracepick/plants/synthetic/grasp_labels.h"

#include <cmath>
#include <filesystem>

#include <unistd.h>

#include <gtest/gtest.h>

#include "tracepick/perception/dataset/dataset.h"
#include "tracepick/perception/dataset/sample_builder.h"
#include "tracepick/perception/labels/grasp_rectangle.h"
#include "tracepick/plants/parts/part_catalogue.h"
#include "tracepick/plants/parts/part_meshes.h"
#include "tracepick/plants/synthetic/dataset_generator.h"
#include "tracepick/systems/framework/testing/expect_throws.h"

namespace tracepick::synthetic {
namespace {
namespace fs = std::filesystem;

// Flips triangles so their normals point away from the centroid (the meshes here are convex).
TriangleMesh OutwardConvex(TriangleMesh mesh) {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& v : mesh.vertices) centre += v;
  centre /= static_cast<double>(mesh.vertices.size());
  for (Eigen::Vector3i& t : mesh.triangles) {
    const Eigen::Vector3d &a = mesh.vertices[t[0]], &b = mesh.vertices[t[1]], &c = mesh.vertices[t[2]];
    if ((b - a).cross(c - a).dot((a + b + c) / 3.0 - centre) < 0.0) std::swap(t[1], t[2]);
  }
  return mesh;
}

parts::PartType Prism(const std::string& name, TriangleMesh mesh, double friction) {
  parts::PartType type;
  type.name = name;
  type.visual_mesh = OutwardConvex(std::move(mesh));
  parts::CollisionPrimitive hull;
  hull.kind = parts::CollisionPrimitive::Kind::kConvexHull;
  hull.hull_points = type.visual_mesh.vertices;
  type.collision = {hull};
  type.mass = 0.05;
  type.principal_inertia = Eigen::Vector3d::Constant(1e-5);
  type.friction = friction;
  return type;
}

// A 30 x 60 x 20 mm block: only its 30 mm (x) and 20 mm (z) spans fit the stroke with clearance.
parts::PartType Block(double friction = 0.5) {
  return Prism("block", parts::BoxMesh(Eigen::Vector3d(0.030, 0.060, 0.020)), friction);
}

// Trapezoid cross-section in x-z, 60 mm along y: its +-x sides lean 15 deg inwards, so a grasp
// across them needs a friction cone of at least 15 deg.
parts::PartType Wedge(double friction) {
  const double h = 0.010, bottom = 0.015, top = bottom - 2 * h * std::tan(15.0 * M_PI / 180.0);
  TriangleMesh mesh;
  for (double y : {-0.03, 0.03}) {
    mesh.vertices.emplace_back(-bottom, y, -h);
    mesh.vertices.emplace_back(bottom, y, -h);
    mesh.vertices.emplace_back(top, y, h);
    mesh.vertices.emplace_back(-top, y, h);
  }
  // Two quads at y = -/+0.03 (0-3, 4-7) and the four sides between them.
  auto quad = [&](int a, int b, int c, int d) {
    mesh.triangles.emplace_back(a, b, c);
    mesh.triangles.emplace_back(a, c, d);
  };
  quad(0, 1, 2, 3);
  quad(4, 5, 6, 7);
  for (int i = 0; i < 4; ++i) quad(i, (i + 1) % 4, 4 + (i + 1) % 4, 4 + i);
  return Prism("wedge", mesh, friction);
}

int PairsAlong(const PartGraspLabels& labels, int axis) {
  int n = 0;
  for (const GraspPair& g : labels.pairs) n += std::abs(g.axis()[axis]) > 0.9;
  return n;
}

TEST(GraspLabelsTest, BlockPairsAreAntipodalAndFitTheStroke) {
  const GraspLabelParams params;
  const PartGraspLabels labels = ComputeGraspLabels(Block(), params);
  EXPECT_EQ(labels.part, "block");
  EXPECT_EQ(labels.sampled, params.candidates);
  ASSERT_GT(labels.pairs.size(), 20u);
  EXPECT_GT(PairsAlong(labels, 0), 5);  // across the 30 mm
  EXPECT_GT(PairsAlong(labels, 2), 5);  // across the 20 mm
  EXPECT_EQ(PairsAlong(labels, 1), 0);  // 60 mm: wider than the 40 mm stroke
  EXPECT_GT(labels.too_wide, 0);
  const double cone = params.friction_margin * std::atan(0.5);
  double previous = -1.0;
  for (const GraspPair& g : labels.pairs) {
    const Eigen::Vector3d d = g.axis();
    EXPECT_GE(-g.n1_P.dot(d), std::cos(cone) - 1e-9);  // inside both friction cones
    EXPECT_GE(g.n2_P.dot(d), std::cos(cone) - 1e-9);
    EXPECT_LE(g.width() + 2 * params.clearance, params.max_opening + 1e-12);
    EXPECT_GE(g.width(), 0.020 - 1e-9);  // the block's narrowest span
    // Both contacts on the block's surface.
    for (const Eigen::Vector3d& p : {g.p1_P, g.p2_P}) {
      const Eigen::Vector3d q = p.cwiseAbs().cwiseQuotient(Eigen::Vector3d(0.015, 0.030, 0.010));
      EXPECT_NEAR(q.maxCoeff(), 1.0, 1e-9);
    }
    EXPECT_GE(g.com_offset, previous);  // ranked, best first
    previous = g.com_offset;
  }
  // Deterministic for the seed.
  const PartGraspLabels again = ComputeGraspLabels(Block(), params);
  ASSERT_EQ(again.pairs.size(), labels.pairs.size());
  EXPECT_EQ(again.pairs.front().p1_P, labels.pairs.front().p1_P);
}

TEST(GraspLabelsTest, TheFrictionConeDecidesGraspsAcrossLeaningSides) {
  // 0.8 atan(0.5) = 21 deg > 15 deg: grasps across the leaning sides; 0.8 atan(0.3) = 13 deg:
  // none. The parallel top and bottom give grasps either way.
  const PartGraspLabels grippy = ComputeGraspLabels(Wedge(0.5));
  const PartGraspLabels slippery = ComputeGraspLabels(Wedge(0.3));
  EXPECT_GT(PairsAlong(grippy, 0), 3);
  EXPECT_EQ(PairsAlong(slippery, 0), 0);
  EXPECT_GT(slippery.outside_cone, 0);
  EXPECT_GT(PairsAlong(slippery, 2), 3);
  // The catalogue friction is used unless overridden.
  GraspLabelParams override_friction;
  override_friction.friction = 0.5;
  EXPECT_GT(PairsAlong(ComputeGraspLabels(Wedge(0.3), override_friction), 0), 3);
}

// The block on the table seen from 0.45 m straight above; optionally a second block (id 2)
// standing `gap` m from its +x side.
struct TopView {
  LabeledFrame frame;
  perception::CameraIntrinsics K{perception::CameraIntrinsics::RealSenseD435iDepth640x480()};
  Eigen::Isometry3d X_WC{Eigen::Isometry3d::Identity()};
};

TopView RenderBlock(const PartGraspLabels& labels, double gap) {
  static const parts::PartType block = Block();
  static const PartSuctionLabels no_suction{"block", {}, {}};
  Eigen::Isometry3d X_WP = Eigen::Isometry3d::Identity();
  X_WP.translation() = Eigen::Vector3d(0.35, 0.55, 0.010);
  std::vector<SceneLabeler::Part> parts{{1, X_WP, &no_suction, &block, &labels}};
  if (gap > 0) {
    Eigen::Isometry3d X_WO = X_WP;
    X_WO.translation().x() += 0.030 + gap;
    parts.push_back({2, X_WO, &no_suction, &block, nullptr});
  }
  GraspProjectionParams projection;
  projection.max_grasps = 1000;
  const SceneLabeler labeler(bullet::CellConfig{}, parts, false, GraspLabelParams{}, projection);
  TopView view;
  view.X_WC.linear() = Eigen::Vector3d(1.0, -1.0, -1.0).asDiagonal();
  view.X_WC.translation() = X_WP.translation() + Eigen::Vector3d(0.0, 0.0, 0.45);
  view.frame = labeler.Label(view.X_WC, view.K, "0000", false, 0, ProjectionParams{});
  return view;
}

TEST(GraspLabelsTest, TopDownViewKeepsGraspsWhoseFingersComeDownFree) {
  const PartGraspLabels labels = ComputeGraspLabels(Block());
  const TopView alone = RenderBlock(labels, 0.0);
  int across_x = 0;
  for (const perception::LabelMeShape& s : alone.frame.labels.shapes) {
    ASSERT_EQ(s.label, perception::LabelKind::kGraspO);
    ASSERT_EQ(s.points.size(), 2u);
    const perception::GraspRectangle r = perception::GraspRectangle::FromContactPoints(s.points[0], s.points[1], 20.0);
    // Only the 30 mm span lies across the view axis (the 20 mm one is vertical): image u
    // (W's x), 30 mm at ~0.45-0.46 m = ~26-27 px.
    EXPECT_LT(r.AngleDifference(perception::GraspRectangle{r.center, 0.0, r.width, 20.0}), 15.0 * M_PI / 180.0);
    EXPECT_NEAR(r.width, 0.030 * alone.K.fx() / 0.455, 2.0);
    // The jaw centre is over the block (ids are checked by the projection; here its depth).
    const int u = static_cast<int>(std::lround(r.center.x())), v = static_cast<int>(std::lround(r.center.y()));
    EXPECT_NEAR(alone.frame.depth(u, v), 0.44, 0.002);  // the top, 20 mm above the table
    ++across_x;
  }
  EXPECT_GT(across_x, 5);

  // A neighbour 5 mm from the +x side leaves no room for a 10 mm finger there: nothing is kept.
  const TopView crowded = RenderBlock(labels, 0.005);
  EXPECT_TRUE(crowded.frame.labels.shapes.empty()) << crowded.frame.labels.shapes.size() << " grasps kept";
  // 20 mm away the fingers fit again.
  const TopView spaced = RenderBlock(labels, 0.020);
  EXPECT_EQ(spaced.frame.labels.shapes.size(), alone.frame.labels.shapes.size());
}

TEST(GraspLabelsTest, TheMotorFitsTheJawAndTheBigPlatesDoNot) {
  const parts::PartCatalogue catalogue = parts::PartCatalogue::LoadDefault();
  GraspLabelParams params;
  params.candidates = 800;
  const PartGraspLabels motor = ComputeGraspLabels(catalogue.Get("motor"), params);
  EXPECT_GT(motor.pairs.size(), 10u);  // across the 28 mm body / flange
  for (const GraspPair& g : motor.pairs) EXPECT_LE(g.width(), 0.036 + 1e-9);
  // 190 x 140 mm: only through its 5 mm thickness (tilted up to 0.8 atan(0.45) = 19.6 deg in
  // the friction cone: <= 5.3 mm).
  const PartGraspLabels plate = ComputeGraspLabels(catalogue.Get("baseplate"), params);
  EXPECT_GT(plate.too_wide, 0);
  for (const GraspPair& g : plate.pairs) EXPECT_LT(g.width(), 0.005 / std::cos(0.8 * std::atan(0.45)) + 1e-4);
}

TEST(GraspLabelsTest, RejectsBadParamsAndImagesNamingTheField) {
  GraspLabelParams params;
  params.finger_width = 0.0;
  TRACEPICK_EXPECT_THROWS_MESSAGE(ComputeGraspLabels(Block(), params), std::invalid_argument,
                                  "GraspLabelParams: finger_width = 0 must be finite and > 0");
  params = GraspLabelParams{};
  params.friction_margin = 1.5;
  TRACEPICK_EXPECT_THROWS_MESSAGE(params.Validate(), std::invalid_argument, "friction_margin = 1.5 must be in (0, 1]");
  GraspProjectionParams projection;
  projection.max_grasps = -1;
  TRACEPICK_EXPECT_THROWS_MESSAGE(projection.Validate(), std::invalid_argument, "GraspProjectionParams: max_grasps = -1");
  const perception::CameraIntrinsics K(64, 48, 50, 50, 31.5, 23.5);
  TRACEPICK_EXPECT_THROWS_MESSAGE(
      ProjectGraspLabels(ComputeGraspLabels(Block()), GraspLabelParams{}, 1, Eigen::Isometry3d::Identity(),
                         Eigen::Isometry3d::Identity(), K, perception::DepthImage(32, 24), perception::LabelImage(64, 48)),
      std::invalid_argument, "ProjectGraspLabels: depth 32x24 and ids 64x48 must both be the intrinsics' 64x48");
}

TEST(GraspLabelsTest, GeneratedDatasetHasGraspLinesTheTrainerReads) {
  parts::PartCatalogue catalogue;
  catalogue.Add(parts::PartCatalogue::LoadDefault().Get("motor"));
  GeneratorOptions o;
  const std::string root = (fs::temp_directory_path() / ("tracepick_grasp_labels_" + std::to_string(::getpid()))).string();
  o.out = root;
  fs::remove_all(o.out);
  o.seed = 3;
  o.scenes = 1;
  o.views = 3;
  o.dome.zenith_min = 0.0;
  o.suction.candidates = 200;
  o.grasp.candidates = 600;
  const GeneratorSummary summary = GenerateDataset(catalogue, o);
  ASSERT_GT(summary.suction_labels.count("motor/graspO"), 0u);
  EXPECT_GT(summary.suction_labels.at("motor/graspO"), 0);
  const perception::LoadedDataset loaded = perception::LoadDataset(o.out, perception::BadSamplePolicy::kThrow);
  ASSERT_EQ(loaded.frames.size(), 3u);
  int samples = 0;
  for (const perception::DatasetFrame& f : loaded.frames) {
    const perception::DepthImage depth = perception::LoadFrameDepth(f);
    samples += static_cast<int>(
        perception::BuildTrainingSamples(f, depth, perception::FcnTask::kGrasp, perception::SampleBuilderConfig{}).size());
  }
  EXPECT_GT(samples, 0);
  // Off: no grasp lines.
  const std::string off = root + "_off";
  fs::remove_all(off);
  o.out = off;
  o.grasp_projection.max_grasps = 0;
  EXPECT_EQ(GenerateDataset(catalogue, o).suction_labels.count("motor/graspO"), 0u);
  fs::remove_all(off);
  fs::remove_all(root);
}

}  // namespace
}  // namespace tracepick::synthetic
