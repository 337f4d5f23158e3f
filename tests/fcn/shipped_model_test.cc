// The shipped models (models/fcn/suction.pt and grasp.pt, trained on `tracepick dataset generate`
// data, models/fcn/README.md): they load, their metadata says what they are, and on rendered pick
// views (the eye-in-hand camera 0.45 m straight above a part settled on the table, as the pick
// diagram takes it) the best suction candidate lies on the part's flat top near the touched pixel
// and the best grasp matches a geometric jaw label.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include <gtest/gtest.h>

#include "tracepick/common/random_generator.h"
#include "tracepick/perception/camera_intrinsics.h"
#include "tracepick/perception/fcn/fcn_model_file.h"
#include "tracepick/perception/fcn/fcn_predictor.h"
#include "tracepick/perception/labels/grasp_rectangle.h"
#include "tracepick/plants/bullet/cell_config.h"
#include "tracepick/plants/bullet/cell_render_meshes.h"
#include "tracepick/plants/bullet/scene_generator.h"
#include "tracepick/plants/parts/part_catalogue.h"
#include "tracepick/plants/rendering/depth_noise.h"
#include "tracepick/plants/rendering/depth_renderer.h"
#include "tracepick/plants/synthetic/dataset_generator.h"
#include "tracepick/plants/synthetic/grasp_labels.h"
#include "tracepick/systems/framework/testing/expect_throws.h"
#include "tracepick/systems/motion/kinematics/models_directory.h"

namespace tracepick::perception {
namespace {

constexpr std::int32_t kPartId = 1;

std::string SuctionModelPath() { return motion::FindModelFile("fcn/suction.pt"); }

TEST(ShippedModelTest, MetadataDescribesASuctionModelTrainedOnGeneratedData) {
  const LoadedFcnModel model = LoadFcnModel(SuctionModelPath());
  ASSERT_NE(model.network, nullptr);
  const FcnModelMetadata& m = model.metadata;
  EXPECT_EQ(m.format, "tracepick-fcn");
  EXPECT_EQ(m.task, FcnTask::kSuction);
  EXPECT_EQ(m.output_channels, 1);
  EXPECT_EQ(m.preprocess.crop_size, 156);  // the pick's crop (perception/fcn/fcn_predictor.h)
  EXPECT_FALSE(m.architecture.empty());
  EXPECT_FALSE(m.training_data_hash.empty());
  EXPECT_GE(m.best_epoch, 1);
  EXPECT_LE(m.best_epoch, m.epochs);
  EXPECT_GT(m.training_samples, 1000);
  EXPECT_GT(m.validation_samples, 100);
  EXPECT_TRUE(std::isfinite(m.best_validation_loss));
  EXPECT_GT(m.best_validation_loss, 0.0);
  EXPECT_LT(m.best_validation_loss, 0.05);
}

TEST(ShippedModelTest, IsRefusedAsAGraspModel) {
  // One output channel: the predictor needs 3 or 4 for grasps and says so.
  EXPECT_THROW(FcnPredictor::FromFiles("", SuctionModelPath()), std::exception);
}

// A part settled on the table, rendered from 0.45 m straight above the touched point with the
// D435i 640 x 480 depth intrinsics. The touched point is `offset` x the half extents of the part's
// bounding box in W away from its centre in x / y (so (0, -0.8) is 10 % of the width in from the -y
// side).
struct PickView {
  rendering::RenderOutput clean;
  CameraIntrinsics K{CameraIntrinsics::RealSenseD435iDepth640x480()};
  Eigen::Isometry3d X_WC{Eigen::Isometry3d::Identity()};
  double top_z{0.0};        ///< m, the part's top face in W (its highest point)
  Eigen::Vector2d roi;      ///< the touched pixel
  Eigen::Vector3d touched_W;
};

PickView RenderPickView(const std::string& part, const Eigen::Vector2d& offset) {
  const parts::PartCatalogue catalogue = parts::PartCatalogue::LoadDefault();
  const parts::PartType& type = catalogue.Get(part);
  const bullet::CellConfig config;
  const bullet::Scene scene = bullet::GenerateTableScene(type, Eigen::Vector2d(0.35, 0.55), 3, false, config);
  const Eigen::Isometry3d X_WP = scene.parts.at(0).X_WP;
  const Eigen::AlignedBox3d box_W = type.visual_mesh.Transformed(X_WP).Bounds();

  PickView view;
  view.top_z = box_W.max().z();
  const Eigen::Vector3d half = box_W.sizes() / 2;
  view.touched_W << box_W.center().x() + offset.x() * half.x(), box_W.center().y() + offset.y() * half.y(), view.top_z;
  // Optical axis down (OpenCV camera: z forward), 0.45 m above the touched point.
  view.X_WC.linear() = Eigen::Vector3d(1.0, -1.0, -1.0).asDiagonal();
  view.X_WC.translation() = view.touched_W + Eigen::Vector3d(0.0, 0.0, 0.45);

  rendering::RenderScene render_scene;
  render_scene.Add(bullet::TableRenderMesh(config.table));
  render_scene.Add(rendering::RenderMesh{type.visual_mesh, kPartId, type.color});
  Eigen::Isometry3d X_WT = Eigen::Isometry3d::Identity();  // the table mesh is centred, its top at z = 0
  X_WT.translation() = Eigen::Vector3d(config.table.centre_xy.x(), config.table.centre_xy.y(), -config.table.size.z() / 2);
  const rendering::DepthRenderer renderer(render_scene);
  renderer.Render({X_WT, X_WP}, view.X_WC, view.K, rendering::RenderOptions{}, &view.clean);
  view.roi = view.K.Project(view.X_WC.inverse() * view.touched_W).uv;
  return view;
}

// The candidate is on the part (id image), on its top face (the clean depth there is the top's)
// and close to the touched point.
void ExpectOnTheFlatTop(const PickView& view, const FcnPrediction& prediction) {
  ASSERT_TRUE(prediction.ok()) << prediction.message;
  ASSERT_TRUE(prediction.suction.found);
  const int u = static_cast<int>(std::lround(prediction.suction.u));
  const int v = static_cast<int>(std::lround(prediction.suction.v));
  ASSERT_TRUE(view.clean.depth.Contains(u, v)) << u << ", " << v;
  EXPECT_EQ(view.clean.labels(u, v), kPartId) << "candidate (" << u << ", " << v << ") is not on the part";
  const float z = view.clean.depth(u, v);
  ASSERT_GT(z, 0.0f);
  const Eigen::Vector3d p_W = view.X_WC * view.K.BackProject(u, v, z);
  EXPECT_NEAR(p_W.z(), view.top_z, 0.0015) << "candidate is not on the top face";
  // Every pixel of +- 5 px (~5.5 mm at 0.45 m) is part too: a pad M (10 mm) seals there.
  for (int dv = -5; dv <= 5; ++dv) {
    for (int du = -5; du <= 5; ++du) {
      ASSERT_EQ(view.clean.labels(u + du, v + dv), kPartId) << "candidate within 5 px of the part's edge";
    }
  }
  const double px = (prediction.suction.u - view.roi.x()) * (prediction.suction.u - view.roi.x()) +
                    (prediction.suction.v - view.roi.y()) * (prediction.suction.v - view.roi.y());
  EXPECT_LT(std::sqrt(px), 60.0) << "candidate far from the touched pixel";  // ~67 mm at 0.45 m
  EXPECT_GT(prediction.suction.quality, 0.5);  // confident (untrained nets give ~0)
}

void ExpectCandidateOnTheFlatTop(const PickView& view) {
  ASSERT_TRUE(view.K.Contains(view.roi.x(), view.roi.y()));
  ASSERT_EQ(view.clean.labels(static_cast<int>(std::lround(view.roi.x())), static_cast<int>(std::lround(view.roi.y()))),
            kPartId);
  const FcnPredictor predictor = FcnPredictor::FromFiles(SuctionModelPath(), "");
  ASSERT_TRUE(predictor.has_suction());
  ASSERT_FALSE(predictor.has_grasp());
  {
    SCOPED_TRACE("clean depth");
    ExpectOnTheFlatTop(view, predictor.Predict(view.clean.depth, view.roi));
    if (std::getenv("TRACEPICK_TEST_VERBOSE") != nullptr) {
      const FcnPrediction p = predictor.Predict(view.clean.depth, view.roi);
      std::printf("roi (%.1f, %.1f) candidate (%.1f, %.1f) q %.3f\n", view.roi.x(), view.roi.y(), p.suction.u,
                  p.suction.v, p.suction.quality);
    }
  }
  {
    // The Bullet plant's camera applies the RealSense noise model by default.
    SCOPED_TRACE("noisy depth");
    DepthImage noisy = view.clean.depth;
    RandomGenerator rng(11);
    rendering::ApplyDepthNoise(rendering::DepthNoiseParams{}, view.K, &rng, &noisy);
    ExpectOnTheFlatTop(view, predictor.Predict(noisy, view.roi));
  }
}

// The plate (190 x 140 x 5 mm) touched 10 % of its width inside its edge: about half of the 156 px crop is
// table, so a candidate anywhere in the crop would often miss the plate or sit on its edge.
TEST(ShippedModelTest, PutsTheCandidateOnTheFlatTopOfAPlateTouchedNearItsEdge) {
  ExpectCandidateOnTheFlatTop(RenderPickView("baseplate", Eigen::Vector2d(0.0, -0.8)));
}

// The housing (78 x 40 x 30 mm, flat top): it covers about a tenth of the crop.
TEST(ShippedModelTest, PutsTheCandidateOnTheFlatTopOfASmallHousing) {
  ExpectCandidateOnTheFlatTop(RenderPickView("housing", Eigen::Vector2d(0.3, 0.0)));
}

// ---- The shipped grasp model (models/fcn/grasp.pt) ----

std::string GraspModelPath() { return motion::FindModelFile("fcn/grasp.pt"); }

TEST(ShippedModelTest, GraspMetadataDescribesAGraspModelTrainedOnGeneratedData) {
  const LoadedFcnModel model = LoadFcnModel(GraspModelPath());
  ASSERT_NE(model.network, nullptr);
  const FcnModelMetadata& m = model.metadata;
  EXPECT_EQ(m.task, FcnTask::kGrasp);
  EXPECT_EQ(m.output_channels, 4);  // quality, sin 2 theta, cos 2 theta, width
  EXPECT_EQ(m.preprocess.crop_size, 156);
  EXPECT_GT(m.training_samples, 500);
  EXPECT_GT(m.validation_samples, 50);
  EXPECT_GE(m.best_epoch, 1);
  EXPECT_TRUE(std::isfinite(m.best_validation_loss));
  // Both models load into one predictor: they were trained with the same preprocessing.
  const FcnPredictor both = FcnPredictor::FromFiles(SuctionModelPath(), GraspModelPath());
  EXPECT_TRUE(both.has_suction());
  EXPECT_TRUE(both.has_grasp());
}

// The motor (Ø28 mm body, the part the 40 mm jaw fits best) on the table seen from 0.45 m above:
// the best grasp meets the GG-CNN criterion (angle within 30 deg, IoU > 0.25) against one of the
// geometric graspO labels of that view (plants/synthetic/grasp_labels.h).
TEST(ShippedModelTest, GraspCandidateOnAMotorMatchesAGeometricLabel) {
  const parts::PartCatalogue catalogue = parts::PartCatalogue::LoadDefault();
  const parts::PartType& motor = catalogue.Get("motor");
  const bullet::CellConfig config;
  const bullet::Scene scene = bullet::GenerateTableScene(motor, Eigen::Vector2d(0.35, 0.55), 5, false, config);
  const Eigen::Isometry3d X_WP = scene.parts.at(0).X_WP;
  const Eigen::AlignedBox3d box_W = motor.visual_mesh.Transformed(X_WP).Bounds();
  synthetic::GraspLabelParams jaw;
  jaw.candidates = 1500;
  const synthetic::PartGraspLabels grasps = synthetic::ComputeGraspLabels(motor, jaw);
  const synthetic::PartSuctionLabels no_suction{"motor", {}, {}};
  synthetic::GraspProjectionParams projection;
  projection.max_grasps = 1000;
  const synthetic::SceneLabeler labeler(config, {{kPartId, X_WP, &no_suction, &motor, &grasps}}, false, jaw,
                                        projection);
  const CameraIntrinsics K = CameraIntrinsics::RealSenseD435iDepth640x480();
  Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();
  X_WC.linear() = Eigen::Vector3d(1.0, -1.0, -1.0).asDiagonal();
  X_WC.translation() = Eigen::Vector3d(box_W.center().x(), box_W.center().y(), box_W.max().z() + 0.45);
  const synthetic::LabeledFrame frame = labeler.Label(X_WC, K, "0000", true, 7, synthetic::ProjectionParams{});
  std::vector<GraspRectangle> truth;
  for (const LabelMeShape& s : frame.labels.shapes) {
    if (s.label == LabelKind::kGraspO) truth.push_back(GraspRectangle::FromContactPoints(s.points[0], s.points[1], 20.0));
  }
  ASSERT_GT(truth.size(), 3u) << "the motor has free grasps in this view";

  const FcnPredictor predictor = FcnPredictor::FromFiles("", GraspModelPath());
  const FcnPrediction p = predictor.Predict(frame.depth, Eigen::Vector2d(K.cx(), K.cy()));
  ASSERT_TRUE(p.ok()) << p.message;
  ASSERT_TRUE(p.grasp.found);
  const GraspRectangle predicted{Eigen::Vector2d(p.grasp.u, p.grasp.v), p.grasp.theta, p.grasp.width_px, 20.0};
  bool matched = false;
  double best_iou = 0.0, best_angle = M_PI;
  for (const GraspRectangle& t : truth) {
    const double iou = predicted.IoU(t), angle = predicted.AngleDifference(t);
    best_iou = std::max(best_iou, iou);
    best_angle = std::min(best_angle, angle);
    matched |= iou > 0.25 && angle < 30.0 * M_PI / 180.0;
  }
  EXPECT_TRUE(matched) << "predicted (" << p.grasp.u << ", " << p.grasp.v << ") theta " << p.grasp.theta << " width "
                       << p.grasp.width_px << " px; best IoU " << best_iou << ", best angle " << best_angle;
}

}  // namespace
}  // namespace tracepick::perception
