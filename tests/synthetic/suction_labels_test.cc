#include "tracepick/plants/synthetic/suction_labels.h"

#include <cmath>

#include <gtest/gtest.h>

#include "tracepick/perception/camera_projection.h"
#include "tracepick/plants/bullet/suction_seal.h"
#include "tracepick/plants/parts/part_catalogue.h"
#include "tracepick/plants/synthetic/dataset_generator.h"
#include "tracepick/systems/framework/testing/expect_throws.h"

namespace tracepick::synthetic {
namespace {

using plants::PadSize;

const parts::PartCatalogue& Catalogue() {
  static const parts::PartCatalogue catalogue = parts::PartCatalogue::LoadDefault();
  return catalogue;
}

const PartSuctionLabels& GearwheelLabels() {
  static const PartSuctionLabels labels = [] {
    SuctionLabelParams p;
    p.candidates = 1500;
    return ComputeSuctionLabels(Catalogue().Get("gearwheel"), p);
  }();
  return labels;
}

double Radius(const Eigen::Vector3d& p) { return p.head<2>().norm(); }

TEST(SuctionLabelsTest, EveryLabelSealsHoldsAndAvoidsTheTeeth) {
  const parts::PartType& gear = Catalogue().Get("gearwheel");
  const PartSuctionLabels& labels = GearwheelLabels();
  ASSERT_GT(labels.CountFor(PadSize::kLarge), 3);
  // The 10 mm pad holds its 3.2 N straight on (6.3 N) but not the peel moment anywhere off the
  // bore (3.2 N x >= 20 mm against 6.3 N x 5 mm); the 6 mm pad holds less than its weight.
  EXPECT_EQ(labels.CountFor(PadSize::kMedium), 0);
  EXPECT_EQ(labels.CountFor(PadSize::kSmall), 0);
  double previous = -1.0;
  for (const SuctionPoint& s : labels.points) {
    EXPECT_LE(s.load_ratio, 0.8);
    EXPECT_GE(s.load_ratio, previous);  // ranked, best first
    previous = s.load_ratio;
    // The same seal test the plant attaches by, at the label (pad axis = -normal).
    Eigen::Isometry3d X_PD = Eigen::Isometry3d::Identity();
    X_PD.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), -s.n_P).toRotationMatrix();
    X_PD.translation() = s.p_P;
    EXPECT_TRUE(plants::TestSuctionSeal(gear.visual_mesh, Eigen::Isometry3d::Identity(), X_PD, 0.03).sealed);
    // The flat faces of the gear (normal along P's symmetry axis), and well inside the tooth
    // ring (root radius ~58 mm, pad radius 15 mm).
    const double axial = std::max({std::abs(s.n_P.x()), std::abs(s.n_P.y()), std::abs(s.n_P.z())});
    EXPECT_GT(axial, 0.99);
  }
  int on_teeth = 0;
  for (const RejectedPoint& r : labels.rejected) on_teeth += r.pad == PadSize::kLarge && Radius(r.p_P) > 0.06;
  EXPECT_GT(on_teeth, 10);
}

TEST(SuctionLabelsTest, SameSeedSameLabels) {
  SuctionLabelParams p;
  p.candidates = 60;
  const PartSuctionLabels a = ComputeSuctionLabels(Catalogue().Get("housing"), p);
  const PartSuctionLabels b = ComputeSuctionLabels(Catalogue().Get("housing"), p);
  ASSERT_EQ(a.points.size(), b.points.size());
  ASSERT_FALSE(a.points.empty());
  for (size_t i = 0; i < a.points.size(); ++i) EXPECT_EQ(a.points[i].p_P, b.points[i].p_P);
}

TEST(SuctionLabelsTest, BadParametersNameTheField) {
  SuctionLabelParams p;
  p.load_margin = 1.5;
  TRACEPICK_EXPECT_THROWS_MESSAGE(ComputeSuctionLabels(Catalogue().Get("housing"), p), std::invalid_argument,
                                  "load_margin = 1.5");
  p = SuctionLabelParams{};
  p.candidates = 0;
  TRACEPICK_EXPECT_THROWS_MESSAGE(ComputeSuctionLabels(Catalogue().Get("housing"), p), std::invalid_argument,
                                  "candidates = 0");
}

// Eq. A.1-A.4 both ways: every projected label lands on a pixel where the renderer shows the
// gear at the label's depth, and back-projecting that pixel's depth gives the label's 3D point.
TEST(SuctionLabelsTest, ProjectedLabelsLandWhereTheRendererShowsThePart) {
  const parts::PartType& gear = Catalogue().Get("gearwheel");
  const PartSuctionLabels& labels = GearwheelLabels();
  Eigen::Isometry3d X_WP = Eigen::Isometry3d::Identity();
  // Flat on the table: P's symmetry axis (the one the flat-face normals follow) along W's z.
  const Eigen::Vector3d axis = labels.points.at(0).n_P.cwiseAbs();
  int k = 0;
  axis.maxCoeff(&k);
  X_WP.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::Unit(k), Eigen::Vector3d::UnitZ()).toRotationMatrix();
  double lowest = 0.0;
  for (const Eigen::Vector3d& v : gear.visual_mesh.vertices) lowest = std::min(lowest, (X_WP.linear() * v).z());
  X_WP.translation() = Eigen::Vector3d(0.35, 0.55, -lowest);
  const SceneLabeler labeler(bullet::CellConfig{}, {SceneLabeler::Part{1, X_WP, &labels, &gear}});
  DomeParams dome;
  dome.centre = X_WP.translation();
  dome.zenith_max = 40.0 * M_PI / 180.0;
  dome.zenith_steps = 2;
  dome.azimuth_steps = 3;
  const perception::CameraIntrinsics K(320, 240, 300, 300, 159.5, 119.5);
  ProjectionParams projection;
  projection.max_points_per_pad = 1000;
  int checked = 0;
  for (const Eigen::Isometry3d& X_WC : DomePoses(dome)) {
    const LabeledFrame frame = labeler.Label(X_WC, K, "0000", false, 0, projection);
    for (const perception::LabelMeShape& s : frame.labels.shapes) {
      EXPECT_EQ(s.label, perception::LabelKind::kSuctionL);
      const Eigen::Vector2d uv = s.points.at(0);
      const int u = static_cast<int>(std::lround(uv.x())), v = static_cast<int>(std::lround(uv.y()));
      const double z = frame.depth(u, v);
      ASSERT_GT(z, 0.0);
      const Eigen::Vector3d p_W = perception::PixelToRobotPoint(uv.x(), uv.y(), z, X_WC, K);
      // Some label point of the gear lies within rounding (~1.5 mm/px at 0.45 m) of it, on the
      // top face (the bottom face's labels are hidden by the table).
      double best = 1.0;
      for (const SuctionPoint& sp : labels.points) best = std::min(best, (X_WP * sp.p_P - p_W).norm());
      EXPECT_LT(best, 0.004);
      EXPECT_GT(p_W.z(), X_WP.translation().z());
      ++checked;
    }
  }
  EXPECT_GT(checked, 10);
  // From under the table every label is occluded.
  Eigen::Isometry3d below = Eigen::Isometry3d::Identity();
  below.linear() = Eigen::Vector3d(1, -1, -1).asDiagonal();
  below.linear() = below.linear() * Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();  // looks up
  below.translation() = X_WP.translation() - Eigen::Vector3d(0, 0, 0.4);
  EXPECT_TRUE(labeler.Label(below, K, "0000", false, 0, projection).labels.shapes.empty());
}

TEST(SuctionLabelsTest, ProjectionRefusesImagesOfTheWrongSize) {
  const perception::CameraIntrinsics K(320, 240, 300, 300, 159.5, 119.5);
  TRACEPICK_EXPECT_THROWS_MESSAGE(
      ProjectSuctionLabels(GearwheelLabels(), 1, Eigen::Isometry3d::Identity(), Eigen::Isometry3d::Identity(), K,
                           perception::DepthImage(10, 10), perception::LabelImage(320, 240)),
      std::invalid_argument, "depth 10x10");
}

}  // namespace
}  // namespace tracepick::synthetic
