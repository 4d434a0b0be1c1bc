// The small stages of the detectors, each against its analytic answer.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "detectors/obstacle_fusion.h"
#include "detectors/organized_cloud.h"
#include "detectors/user_frame.h"
#include "detectors/warning.h"

namespace etasim {
namespace {

const float kNaN = std::numeric_limits<float>::quiet_NaN();

TEST(UserFrame, LevelAndPitchedCamerasFromTheAccelerometer) {
  const UserFrame level = UserFrame::FromAccelerometer({0, 9.81, 0});
  EXPECT_TRUE(level.up_C.isApprox(Eigen::Vector3f(0, -1, 0), 1e-6f));
  EXPECT_TRUE(level.ToG({0, 0, 2}).isApprox(Eigen::Vector3f(0, 0, 2), 1e-6f));
  // Pitched down 20 deg: a point on the optical axis 2 m away is 2 cos 20 ahead, 2 sin 20 down.
  const double a = 20 * std::numbers::pi / 180;
  const UserFrame down = UserFrame::FromAccelerometer({0, 9.81 * std::cos(a), 9.81 * std::sin(a)});
  const Eigen::Vector3f g = down.ToG({0, 0, 2});
  EXPECT_NEAR(g.z(), 2 * std::cos(a), 1e-5);
  EXPECT_NEAR(g.y(), 2 * std::sin(a), 1e-5);
  EXPECT_NEAR(g.x(), 0, 1e-6);
  EXPECT_NEAR(down.Up({0, 0, 2}), -2 * std::sin(a), 1e-5);
  // A useless reading falls back to level rather than to garbage.
  EXPECT_TRUE(UserFrame::FromAccelerometer({0, 0, 0}).up_C.isApprox(Eigen::Vector3f(0, -1, 0)));
}

TEST(OrganizedCloud, BlockMeanOfValidPixelsAndIsolatedHoleFilling) {
  cv::Mat d(4, 4, CV_32F, cv::Scalar(2.0f));
  d.at<float>(0, 0) = 1.0f;
  d.at<float>(0, 1) = kNaN;
  d.at<float>(2, 2) = d.at<float>(2, 3) = d.at<float>(3, 2) = d.at<float>(3, 3) = kNaN;
  const cv::Mat s = DownsampleDepth(d, 2);
  ASSERT_EQ(s.size(), cv::Size(2, 2));
  EXPECT_FLOAT_EQ(s.at<float>(0, 0), (1 + 2 + 2) / 3.0f);
  EXPECT_TRUE(std::isnan(s.at<float>(1, 1)));
  cv::Mat h(3, 3, CV_32F, cv::Scalar(3.0f));
  h.at<float>(1, 1) = kNaN;
  FillIsolatedHoles(h);
  EXPECT_FLOAT_EQ(h.at<float>(1, 1), 3.0f);
  const PinholeIntrinsics K = PinholeIntrinsics{}.Downsampled(2);
  cv::Mat z(K.height, K.width, CV_32F, cv::Scalar(2.0f));
  z.at<float>(10, 20) = kNaN;
  const auto cloud = ToOrganizedCloud(z, K);
  EXPECT_EQ(cloud->width, 320u);
  EXPECT_FALSE(cloud->is_dense);
  EXPECT_TRUE(std::isnan(cloud->at(20, 10).x));
  EXPECT_NEAR(cloud->at(0, 0).x, (0 - K.cx) / K.fx * 2, 1e-6);
}

TEST(Warning, QuantisationOfDistanceAndDirection) {
  const WarningOptions w;
  EXPECT_EQ(w.LevelOf(0.5), Warning::Level::kNear);
  EXPECT_EQ(w.LevelOf(1.5), Warning::Level::kMedium);
  EXPECT_EQ(w.LevelOf(3.0), Warning::Level::kFar);
  EXPECT_EQ(w.DirectionOf(-0.2, 0.1), Warning::Direction::kFront);
  EXPECT_EQ(w.DirectionOf(-1.0, -0.4), Warning::Direction::kLeft);
  EXPECT_EQ(w.DirectionOf(0.5, 0.9), Warning::Direction::kRight);
  EXPECT_EQ(w.DirectionOf(-0.9, 0.9), Warning::Direction::kFront) << "spans the walking corridor";
  WarningOptions bad;
  bad.medium_max = 0.5;
  EXPECT_THROW(bad.Validate(), std::invalid_argument);
}

TEST(Fusion, NearestWinsAndAFallOutranksATie) {
  Detections d;
  DetectedObstacle far_box, side_bin;
  far_box.distance = 2.5, far_box.box_min = {-0.2f, 0, 2.5f}, far_box.box_max = {0.2f, 1, 2.9f};
  side_bin.distance = 1.6, side_bin.box_min = {0.6f, 0, 1.6f}, side_bin.box_max = {0.9f, 1, 2.0f};
  d.obstacles = {far_box, side_bin};
  Warning w = FuseWarning(d, {});
  EXPECT_EQ(w.cls, Warning::Class::kStationary);
  EXPECT_EQ(w.direction, Warning::Direction::kRight);
  EXPECT_DOUBLE_EQ(w.distance, 1.6);
  d.drop = DetectedDrop{1.62, 0.5};
  EXPECT_EQ(FuseWarning(d, {}).cls, Warning::Class::kDrop) << "within 5 cm: the fall wins";
  d.drop = DetectedDrop{5.0, 0.5};
  EXPECT_EQ(FuseWarning(d, {}).cls, Warning::Class::kStationary)
      << "beyond far_max nothing is said";
  EXPECT_EQ(FuseWarning(Detections{}, {}).cls, Warning::Class::kNone);
}

}  // namespace
}  // namespace etasim
