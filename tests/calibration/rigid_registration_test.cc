#include "tracepick/perception/calibration/rigid_registration.h"

#include <cmath>
#include <fstream>

#include <gtest/gtest.h>

#include "tracepick/common/random_generator.h"
#include "tracepick/perception/calibration/calibration_files.h"
#include "tracepick/systems/framework/testing/expect_throws.h"

namespace tracepick::perception {
namespace {

Eigen::Isometry3d TrueXRP() {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = (Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(-0.3, Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  X.translation() = Eigen::Vector3d(1.2, -0.4, 0.35);
  return X;
}

struct Pairs {
  std::vector<Eigen::Vector3d> p_P, p_R;
};

// N points spread over a 0.5 m box in R, seen in P through the true transform, with noise.
Pairs MakePairs(int n, double sigma, std::uint64_t seed) {
  RandomGenerator rng(seed);
  const Eigen::Isometry3d X_PR = TrueXRP().inverse();
  Pairs out;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d p_R(0.4 + 0.5 * rng.Uniform(), -0.25 + 0.5 * rng.Uniform(), 0.05 + 0.3 * rng.Uniform());
    out.p_R.push_back(p_R);
    out.p_P.push_back(X_PR * p_R + sigma * Eigen::Vector3d(rng.Gaussian(), rng.Gaussian(), rng.Gaussian()));
  }
  return out;
}

TEST(RigidRegistrationTest, RecoversAKnownTransformExactlyFromNoiselessPoints) {
  const Pairs pairs = MakePairs(6, 0.0, 1);
  for (const RigidFit& fit : {FitThreePoint(pairs.p_P, pairs.p_R), FitLeastSquares(pairs.p_P, pairs.p_R)}) {
    EXPECT_LT(TranslationError(fit.X_RP, TrueXRP()), 1e-12) << fit.method;
    EXPECT_LT(RotationError(fit.X_RP, TrueXRP()), 1e-12) << fit.method;
    EXPECT_LT(fit.rms_m, 1e-12) << fit.method;
    ASSERT_EQ(fit.residuals_m.size(), 6u);
  }
  EXPECT_EQ(FitThreePoint(pairs.p_P, pairs.p_R).method, "three-point");
  EXPECT_EQ(FitLeastSquares(pairs.p_P, pairs.p_R).method, "lstsq");
}

TEST(RigidRegistrationTest, ThreePointEqualsLeastSquaresOnExactData) {
  const Pairs pairs = MakePairs(3, 0.0, 2);
  const RigidFit a = FitThreePoint(pairs.p_P, pairs.p_R), b = FitLeastSquares(pairs.p_P, pairs.p_R);
  EXPECT_TRUE(a.X_RP.matrix().isApprox(b.X_RP.matrix(), 1e-12));
}

TEST(RigidRegistrationTest, NoisyPointsGiveTheExpectedError) {
  // 1 mm per axis on the tracker side, 12 points over ~0.5 m: the least-squares transfer error
  // is ~ sigma * sqrt(3 * 6 / 12) ~ 1.2 mm RMS; the three-point fit (3 points only) is worse.
  const double sigma = 0.001;
  double sum_lsq = 0.0, sum_three = 0.0;
  const int trials = 50;
  for (int t = 0; t < trials; ++t) {
    const Pairs fit_pairs = MakePairs(12, sigma, 100 + t);
    const Pairs check = MakePairs(20, 0.0, 900 + t);  // held-out, noiseless truth
    const RigidFit lsq = FitLeastSquares(fit_pairs.p_P, fit_pairs.p_R);
    const RigidFit three = FitThreePoint(fit_pairs.p_P, fit_pairs.p_R);
    for (double e : TransferErrors(lsq.X_RP, check.p_P, check.p_R)) sum_lsq += e * e;
    for (double e : TransferErrors(three.X_RP, check.p_P, check.p_R)) sum_three += e * e;
    // The fit residual RMS estimates sigma * sqrt(3 (N - 6) / N) for least squares.
    EXPECT_GT(lsq.rms_m, 0.3 * sigma);
    EXPECT_LT(lsq.rms_m, 2.5 * sigma);
  }
  const double rms_lsq = std::sqrt(sum_lsq / (trials * 20)), rms_three = std::sqrt(sum_three / (trials * 20));
  EXPECT_LT(rms_lsq, 1.5e-3);
  EXPECT_GT(rms_lsq, 0.2e-3);
  EXPECT_GT(rms_three, rms_lsq);  // three points average less noise
}

TEST(RigidRegistrationTest, LeaveOneOutCatchesAnOutlierThatTheFitHides) {
  Pairs pairs = MakePairs(8, 0.0, 3);
  pairs.p_R[5] += Eigen::Vector3d(0.02, 0.0, 0.0);  // one bad robot reading
  const std::vector<double> loo = LeaveOneOutErrors(pairs.p_P, pairs.p_R);
  const RigidFit fit = FitLeastSquares(pairs.p_P, pairs.p_R);
  EXPECT_GT(loo[5], 0.015);
  EXPECT_LT(fit.residuals_m[5], loo[5]);  // the fit pulls towards the outlier
}

TEST(RigidRegistrationTest, DegenerateInputsAreRejected) {
  const Pairs pairs = MakePairs(4, 0.0, 4);
  std::vector<Eigen::Vector3d> two_P(pairs.p_P.begin(), pairs.p_P.begin() + 2), two_R(pairs.p_R.begin(), pairs.p_R.begin() + 2);
  TRACEPICK_EXPECT_THROWS_MESSAGE(FitLeastSquares(two_P, two_R), std::invalid_argument, "at least 3 point pairs, got 2");
  TRACEPICK_EXPECT_THROWS_MESSAGE(FitThreePoint(two_P, two_R), std::invalid_argument, "at least 3 point pairs, got 2");
  std::vector<Eigen::Vector3d> line_P, line_R;
  for (int i = 0; i < 4; ++i) {
    line_R.push_back(Eigen::Vector3d(0.5, 0.0, 0.1) + i * Eigen::Vector3d(0.1, 0.05, 0.0));
    line_P.push_back(TrueXRP().inverse() * line_R.back());
  }
  TRACEPICK_EXPECT_THROWS_MESSAGE(FitLeastSquares(line_P, line_R), std::invalid_argument, "collinear");
  TRACEPICK_EXPECT_THROWS_MESSAGE(FitThreePoint(line_P, line_R), std::invalid_argument, "collinear");
  Pairs repeated = pairs;
  repeated.p_P[2] = repeated.p_P[0];
  repeated.p_R[2] = repeated.p_R[0];
  TRACEPICK_EXPECT_THROWS_MESSAGE(FitLeastSquares(repeated.p_P, repeated.p_R), std::invalid_argument,
                                  "pairs 0 and 2 repeat the point");
  Pairs nan = pairs;
  nan.p_R[1].y() = std::nan("");
  TRACEPICK_EXPECT_THROWS_MESSAGE(FitLeastSquares(nan.p_P, nan.p_R), std::invalid_argument, "pair 1: p_R = (");
  Pairs uneven = pairs;
  uneven.p_R.pop_back();
  TRACEPICK_EXPECT_THROWS_MESSAGE(FitLeastSquares(uneven.p_P, uneven.p_R), std::invalid_argument,
                                  "4 tracker points p_P but 3 robot points");
}

TEST(CalibrationFilesTest, ReadsThePairCsvAndWritesTheContractJson) {
  const std::string csv = ::testing::TempDir() + "/pairs.csv";
  {
    std::ofstream out(csv);
    out << "r_x,r_y,r_z,p_x,p_y,p_z,note\n# comment\n1,2,3,4,5,6,a\n\n0.1,0.2,0.3,0.4,0.5,0.6,b\n";
  }
  const PointPairs pairs = ReadPointPairsCsv(csv);
  ASSERT_EQ(pairs.p_P.size(), 2u);
  EXPECT_EQ(pairs.p_P[0], Eigen::Vector3d(4, 5, 6));
  EXPECT_EQ(pairs.p_R[1], Eigen::Vector3d(0.1, 0.2, 0.3));

  const Pairs exact = MakePairs(5, 0.0, 5);
  const RigidFit fit = FitLeastSquares(exact.p_P, exact.p_R);
  const std::string json = ::testing::TempDir() + "/X_RP.json";
  WriteRigidFitJson(json, fit);
  EXPECT_TRUE(ReadPoseJson(json, "X_RP").matrix().isApprox(fit.X_RP.matrix(), 1e-12));
  std::ifstream in(json);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  for (const char* key : {"\"X_RP\"", "\"rms_m\"", "\"residuals_m\"", "\"method\": \"lstsq\""}) {
    EXPECT_NE(text.find(key), std::string::npos) << key << " in " << text;
  }
}

TEST(CalibrationFilesTest, BadCsvNamesFileLineAndColumn) {
  const std::string csv = ::testing::TempDir() + "/bad_pairs.csv";
  {
    std::ofstream out(csv);
    out << "p_x,p_y,p_z,r_x,r_y\n1,2,3,4,5\n";
  }
  TRACEPICK_EXPECT_THROWS_MESSAGE(ReadPointPairsCsv(csv), std::runtime_error, "bad_pairs.csv:1: the header has no column 'r_z'");
  {
    std::ofstream out(csv);
    out << "p_x,p_y,p_z,r_x,r_y,r_z\n1,2,3,4,5,6\n1,2,x3,4,5,6\n";
  }
  TRACEPICK_EXPECT_THROWS_MESSAGE(ReadPointPairsCsv(csv), std::runtime_error, "bad_pairs.csv:3: column 'p_z' = 'x3'");
  {
    std::ofstream out(csv);
    out << "p_x,p_y,p_z,r_x,r_y,r_z\n1,2,3,4,nan,6\n";
  }
  TRACEPICK_EXPECT_THROWS_MESSAGE(ReadPointPairsCsv(csv), std::runtime_error, "column 'r_y' = 'nan' is not a finite");
  TRACEPICK_EXPECT_THROWS_MESSAGE(ReadPointPairsCsv(::testing::TempDir() + "/missing.csv"), std::runtime_error,
                                  "missing.csv: cannot open");
}

}  // namespace
}  // namespace tracepick::perception
