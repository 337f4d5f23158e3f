#include "tracepick/systems/primitives/vector_log.h"

#include <iomanip>
#include <sstream>

#include <gtest/gtest.h>

#include "primitives_test_util.h"
#include "tracepick/systems/framework/testing/port_harness.h"

namespace tracepick::systems {
namespace {

using testing::VectorNear;

TEST(VectorLogTest, RecordsTimesAndSamples) {
  VectorLog log(2);
  EXPECT_EQ(log.size(), 2);
  EXPECT_EQ(log.num_samples(), 0);
  EXPECT_EQ(log.data().cols(), 0);
  log.Append(0.0, Eigen::Vector2d(1, 2));
  log.Append(0.5, Eigen::Vector2d(3, 4));
  log.Append(1.0, Eigen::Vector2d(5, 6));
  ASSERT_EQ(log.num_samples(), 3);
  EXPECT_EQ(log.times(), (std::vector<double>{0.0, 0.5, 1.0}));
  EXPECT_TRUE(VectorNear(log.sample(1), Eigen::Vector2d(3, 4)));
  const Eigen::MatrixXd data = log.data();
  ASSERT_EQ(data.rows(), 2);
  ASSERT_EQ(data.cols(), 3);
  Eigen::MatrixXd expected(2, 3);
  expected << 1, 3, 5, 2, 4, 6;
  EXPECT_TRUE(data.isApprox(expected)) << data;
}

TEST(VectorLogTest, GrowsWithoutReallocatingPerSample) {
  VectorLog log(3);
  log.Append(0.0, Eigen::Vector3d::Zero());
  EXPECT_GE(log.times().capacity(), static_cast<size_t>(VectorLog::kInitialCapacity));
  int reallocations = 0;
  const double* storage = log.data().data();
  for (int i = 1; i < 20000; ++i) {
    log.Append(i, Eigen::Vector3d::Constant(i));
    if (log.data().data() != storage) {
      ++reallocations;
      storage = log.data().data();
    }
  }
  EXPECT_LE(reallocations, 6);  // geometric growth from 1024: 2048, 4096, ..., 32768
  EXPECT_EQ(log.num_samples(), 20000);
  EXPECT_TRUE(VectorNear(log.sample(12345), Eigen::Vector3d::Constant(12345)));
}

TEST(VectorLogTest, ClearKeepsCapacity) {
  VectorLog log(1);
  log.Reserve(5000);
  for (int i = 0; i < 10; ++i) log.Append(i, Eigen::VectorXd::Constant(1, i));
  const size_t capacity = log.times().capacity();
  EXPECT_GE(capacity, 5000u);
  log.Clear();
  EXPECT_EQ(log.num_samples(), 0);
  EXPECT_EQ(log.times().capacity(), capacity);
  log.Append(7.0, Eigen::VectorXd::Constant(1, 70));
  EXPECT_EQ(log.num_samples(), 1);
  EXPECT_EQ(log.sample(0)[0], 70);
}

TEST(VectorLogTest, WritesCsvWithDefaultNames) {
  VectorLog log(2);
  log.Append(0.0, Eigen::Vector2d(1, -2));
  log.Append(0.1, Eigen::Vector2d(0.5, 3));
  std::ostringstream out;
  log.WriteCsv(out);
  EXPECT_EQ(out.str(), "time,x0,x1\n0,1,-2\n0.10000000000000001,0.5,3\n");
}

TEST(VectorLogTest, WritesCsvWithGivenNamesAndKeepsStreamFormatting) {
  VectorLog log(1);
  log.Append(2.0, Eigen::VectorXd::Constant(1, 1.0 / 3.0));
  std::ostringstream out;
  out << std::fixed << std::setprecision(2);
  log.WriteCsv(out, {"gripper"});
  out << 1.23456;
  EXPECT_EQ(out.str(), "time,gripper\n2,0.33333333333333331\n1.23");
  // Full precision reads back exactly.
  std::istringstream in(out.str().substr(out.str().find(',', 13) + 1));
  double value = 0;
  in >> value;
  EXPECT_EQ(value, 1.0 / 3.0);
}

TEST(VectorLogTest, RejectsMisuse) {
  EXPECT_TRUE(test::ThrowsLogicError([] { VectorLog log(-1); }, {"VectorLog", "size must be >= 0, got -1"}));
  VectorLog log(2);
  EXPECT_TRUE(test::ThrowsLogicError([&] { log.Append(0.0, Eigen::Vector3d::Zero()); },
                                     {"VectorLog::Append", "size 2", "size 3"}));
  EXPECT_TRUE(test::ThrowsLogicError([&] { log.sample(0); }, {"VectorLog::sample", "index 0", "0 samples"}));
  std::ostringstream out;
  EXPECT_TRUE(test::ThrowsLogicError([&] { log.WriteCsv(out, {"only one"}); },
                                     {"VectorLog::WriteCsv", "1 column names", "2 values"}));
}

}  // namespace
}  // namespace tracepick::systems
