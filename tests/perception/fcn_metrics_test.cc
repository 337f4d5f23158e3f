#include "tracepick/perception/dataset/fcn_metrics.h"

#include <cmath>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tracepick/systems/framework/testing/expect_throws.h"

namespace tracepick::perception {
namespace {

constexpr double kPi = 3.14159265358979323846;

TEST(FcnMetricsTest, BestPixelIsTheMaximum) {
  FloatImage q = FloatImage::Zero(20, 30);
  q(5, 17) = 0.9f;
  q(12, 3) = 0.8f;
  const BestPixel b = FindBestPixel(q);
  EXPECT_EQ(b.uv, Eigen::Vector2d(17, 5));  // (u, v) = (column, row)
  EXPECT_FLOAT_EQ(b.quality, 0.9f);
  q(1, 1) = 0.9f;  // a tie: the first in row-major order
  EXPECT_EQ(FindBestPixel(q).uv, Eigen::Vector2d(1, 1));
  q(2, 2) = NAN;
  TRACEPICK_EXPECT_THROWS_MESSAGE(FindBestPixel(q), std::invalid_argument,
                                  "quality nan at pixel (2, 2) is not finite");
}

TEST(FcnMetricsTest, SuctionSuccessIsInsideALabelDisc) {
  const std::vector<Eigen::Vector3d> discs = {{10, 10, 7.5}, {40, 5, 10}};
  // Hand-made quality maps with known best pixels.
  FloatImage inside = FloatImage::Zero(50, 50), edge = inside, outside = inside;
  inside(12, 14) = 1.0f;   // 4.47 px from (10, 10)
  edge(10, 17) = 1.0f;     // 7 px: still in the 7.5 px radius
  outside(10, 18) = 1.0f;  // 8 px: out
  EXPECT_TRUE(SuctionSuccess(FindBestPixel(inside).uv, discs));
  EXPECT_TRUE(SuctionSuccess(FindBestPixel(edge).uv, discs));
  EXPECT_FALSE(SuctionSuccess(FindBestPixel(outside).uv, discs));
  EXPECT_TRUE(SuctionSuccess({40, 15}, discs));  // the second disc, on its boundary
  EXPECT_FALSE(SuctionSuccess({0, 0}, {}));
}

struct GraspMaps {
  FloatImage q, s, c, w;
};

GraspMaps OnePeak(int u, int v, double theta, float width) {
  GraspMaps m{FloatImage::Zero(40, 40), FloatImage::Zero(40, 40), FloatImage::Zero(40, 40),
              FloatImage::Zero(40, 40)};
  m.q(v, u) = 1.0f;
  m.s(v, u) = static_cast<float>(std::sin(2 * theta));
  m.c(v, u) = static_cast<float>(std::cos(2 * theta));
  m.w(v, u) = width;
  return m;
}

TEST(FcnMetricsTest, GraspCriterionNeedsAngleAndIoU) {
  const auto label = GraspRectangle::FromContactPoints({10, 20}, {30, 20}, 10);  // theta 0
  GraspDecodeConfig decode;
  decode.max_width_px = 40;
  decode.jaw_height_px = 10;
  // Right place, width and angle: IoU 1.
  auto m = OnePeak(20, 20, 0.0, 0.5f);
  auto p = DecodeGrasp(m.q, m.s, m.c, &m.w, decode);
  EXPECT_EQ(p.rect.center, Eigen::Vector2d(20, 20));
  EXPECT_NEAR(p.rect.width, 20.0, 1e-6);
  auto o = EvaluateGrasp(p.rect, {label});
  EXPECT_TRUE(o.success);
  EXPECT_TRUE(o.position_success);
  EXPECT_NEAR(o.best_iou, 1.0, 1e-6);
  // 25 deg off: within 30 deg, the overlap stays above 0.25.
  m = OnePeak(20, 20, 25 * kPi / 180, 0.5f);
  o = EvaluateGrasp(DecodeGrasp(m.q, m.s, m.c, &m.w, decode).rect, {label});
  EXPECT_TRUE(o.success);
  // 35 deg off: the angle fails although the position is right.
  m = OnePeak(20, 20, -35 * kPi / 180, 0.5f);
  o = EvaluateGrasp(DecodeGrasp(m.q, m.s, m.c, &m.w, decode).rect, {label});
  EXPECT_FALSE(o.success);
  EXPECT_TRUE(o.position_success);
  EXPECT_EQ(o.best_iou, 0.0);
  // Right angle, shifted by 3/4 of the width along the jaw: IoU = 5 / 35 < 0.25.
  m = OnePeak(35, 20, 0.0, 0.5f);
  o = EvaluateGrasp(DecodeGrasp(m.q, m.s, m.c, &m.w, decode).rect, {label});
  EXPECT_FALSE(o.success);
  EXPECT_FALSE(o.position_success);
  EXPECT_NEAR(o.best_iou, 5.0 / 35.0, 1e-6);
  // Angles near +-90 deg are close (the wrap).
  const auto vertical = GraspRectangle::FromContactPoints({20, 10}, {20, 30}, 10);
  m = OnePeak(20, 20, kPi / 2 - 0.1, 0.5f);
  EXPECT_TRUE(EvaluateGrasp(DecodeGrasp(m.q, m.s, m.c, &m.w, decode).rect, {vertical}).success);
  // Without a width map the default width is used.
  decode.default_width_px = 20;
  m = OnePeak(20, 20, 0.0, 0.0f);
  EXPECT_TRUE(EvaluateGrasp(DecodeGrasp(m.q, m.s, m.c, nullptr, decode).rect, {label}).success);
  FloatImage small = FloatImage::Zero(3, 3);
  TRACEPICK_EXPECT_THROWS_MESSAGE(DecodeGrasp(m.q, small, m.c, nullptr, decode),
                                  std::invalid_argument, "sin 2 theta map is 3 x 3");
}

// A plateau (a full-rectangle label map, thesis style) has its raw maximum at its first pixel, a
// corner; smoothing as GG-CNN moves the best pixel to the centre.
TEST(FcnMetricsTest, SmoothingFindsThePlateauCentre) {
  GraspMaps m{FloatImage::Zero(40, 40), FloatImage::Zero(40, 40), FloatImage::Constant(40, 40, 1.0f),
              FloatImage::Zero(40, 40)};
  m.q.block(15, 10, 11, 21).setConstant(1.0f);  // v 15..25, u 10..30
  GraspDecodeConfig decode;
  EXPECT_EQ(DecodeGrasp(m.q, m.s, m.c, nullptr, decode).rect.center, Eigen::Vector2d(10, 15));
  decode.quality_smoothing_sigma_px = 3.0;
  const auto p = DecodeGrasp(m.q, m.s, m.c, nullptr, decode);
  EXPECT_EQ(p.rect.center, Eigen::Vector2d(20, 20));
  EXPECT_FLOAT_EQ(p.quality, 1.0f);  // reported from the raw map
  decode.quality_smoothing_sigma_px = -1.0;
  TRACEPICK_EXPECT_THROWS_MESSAGE(DecodeGrasp(m.q, m.s, m.c, nullptr, decode),
                                  std::invalid_argument, "quality_smoothing_sigma_px = -1");
}

TEST(FcnMetricsTest, PerPartTableAndJsonContract) {
  FcnEvaluation e;
  EXPECT_FALSE(e.total().suction_success_rate().has_value());  // no samples: no rate, no NaN
  e.AddSuction("housing", true);
  e.AddSuction("housing", true);
  e.AddSuction("housing", false);
  e.AddSuction("motor", true);
  GraspOutcome hit{true, true, 0.8}, near_miss{false, true, 0.1}, miss{};
  e.AddGrasp("motor", hit);
  e.AddGrasp("motor", near_miss);
  e.AddGrasp("motor", miss);
  e.AddGrasp("motor", hit);
  EXPECT_EQ(e.total().samples(), 8);
  EXPECT_DOUBLE_EQ(*e.total().suction_success_rate(), 0.75);
  EXPECT_DOUBLE_EQ(*e.total().grasp_success_rate(), 0.5);
  EXPECT_DOUBLE_EQ(*e.total().grasp_position_success_rate(), 0.75);
  EXPECT_NEAR(*e.per_part().at("housing").suction_success_rate(), 2.0 / 3.0, 1e-12);
  const auto j = nlohmann::json::parse(e.ToJson());
  EXPECT_EQ(j["samples"], 8);
  EXPECT_DOUBLE_EQ(j["suction_success_rate"].get<double>(), 0.75);
  EXPECT_DOUBLE_EQ(j["grasp_success_rate"].get<double>(), 0.5);
  EXPECT_DOUBLE_EQ(j["grasp_position_success_rate"].get<double>(), 0.75);
  EXPECT_EQ(j["per_part"]["housing"]["samples"], 3);
  EXPECT_TRUE(j["per_part"]["housing"]["grasp_success_rate"].is_null());
  EXPECT_DOUBLE_EQ(j["per_part"]["motor"]["suction_success_rate"].get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(j["per_part"]["motor"]["grasp_success_rate"].get<double>(), 0.5);
  const std::string table = e.ToTable();
  EXPECT_NE(table.find("housing"), std::string::npos) << table;
  EXPECT_NE(table.find("66.67%"), std::string::npos) << table;
  EXPECT_NE(table.find("total"), std::string::npos) << table;
}

}  // namespace
}  // namespace tracepick::perception
