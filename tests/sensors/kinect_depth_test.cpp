// The Kinect v1 depth model against analytic truth: flat walls at known distances.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <vector>

#include "sensors/kinect_depth_model.h"
#include "test_support.h"

namespace etasim {
namespace {

// Valid observed depths in the central (2 half + 1)^2 patch.
std::vector<double> Patch(const cv::Mat& depth, int half) {
  std::vector<double> v;
  for (int r = depth.rows / 2 - half; r <= depth.rows / 2 + half; ++r)
    for (int c = depth.cols / 2 - half; c <= depth.cols / 2 + half; ++c)
      if (std::isfinite(depth.at<float>(r, c))) v.push_back(depth.at<float>(r, c));
  return v;
}

double Median(std::vector<double> v) {
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

double StdDev(const std::vector<double>& v) {
  double m = 0, s = 0;
  for (double x : v) m += x;
  m /= double(v.size());
  for (double x : v) s += (x - m) * (x - m);
  return std::sqrt(s / double(v.size()));
}

class WallAt : public ::testing::TestWithParam<double> {};

TEST_P(WallAt, MedianWithinOneQuantisationStepAndNoiseAsNguyen2012) {
  const double z = GetParam();
  const KinectOptions o;
  const double step = z * z / (o.subpixel_steps * o.intrinsics.fx * o.baseline);
  std::vector<double> all;
  for (uint64_t frame = 0; frame < 4; ++frame) {
    const Frame f =
        test::Capture(test::WallScene(z), test::CameraLookingForward(1.0), 7, 0.0, frame);
    const auto v = Patch(f.observed.depth, 60);
    EXPECT_GT(v.size(), 0.98 * 121 * 121) << "a white wall in range is fully valid";
    all.insert(all.end(), v.begin(), v.end());
    EXPECT_NEAR(f.truth.depth.at<float>(240, 320), z, 1e-4) << "ground truth is exact";
  }
  EXPECT_NEAR(Median(all), z, step);
  const double sigma = StdDev(all), expected = NguyenAxialSigma(o, z, 0.0);
  EXPECT_NEAR(sigma, expected, 0.3 * expected) << "z = " << z;
}

INSTANTIATE_TEST_SUITE_P(Distances, WallAt, ::testing::Values(1.0, 2.0, 3.0, 3.8));

TEST(KinectDepth, NoiseGrowsWithDistanceAsNguyen2012) {
  auto sigma_at = [](double z) {
    std::vector<double> all;
    for (uint64_t frame = 0; frame < 4; ++frame) {
      const auto v =
          Patch(test::Capture(test::WallScene(z), test::CameraLookingForward(1.0), 3, 0.0, frame)
                    .observed.depth,
                60);
      all.insert(all.end(), v.begin(), v.end());
    }
    return StdDev(all);
  };
  const KinectOptions o;
  const double ratio = sigma_at(3.0) / sigma_at(2.0);
  const double expected = NguyenAxialSigma(o, 3.0, 0) / NguyenAxialSigma(o, 2.0, 0);  // 2.3
  EXPECT_NEAR(ratio, expected, 0.3 * expected);
}

TEST(KinectDepth, OutputDepthsLieOnTheEighthPixelDisparityLadder) {
  const KinectOptions o;
  for (double z : {2.0, 3.0}) {
    const Frame f = test::Capture(test::WallScene(z + 0.013), test::CameraLookingForward(1.0), 11);
    std::set<float> distinct;
    for (double d : Patch(f.observed.depth, 100)) distinct.insert(float(d));
    ASSERT_GE(distinct.size(), 3u);
    const double fb8 = o.subpixel_steps * o.intrinsics.fx * o.baseline;
    for (float d : distinct) {
      const double k = fb8 / d;
      EXPECT_NEAR(k, std::round(k), 1e-3) << d << " is not on the ladder";
    }
    // Consecutive distinct depths step by z^2 / (8 f b).
    const double step = z * z / fb8;
    std::vector<float> sorted(distinct.begin(), distinct.end());
    for (size_t i = 1; i < sorted.size(); ++i)
      if (std::abs(sorted[i] - z) < 3 * step) {
        EXPECT_NEAR(sorted[i] - sorted[i - 1], step, 0.05 * step);
      }
  }
}

TEST(KinectDepth, LadderDepthMatchesTheFormula) {
  const KinectOptions o;
  EXPECT_NEAR(LadderDepth(o, 174), 2.0, 1e-9);  // 8 * 580 * 0.075 / 174
}

}  // namespace
}  // namespace etasim
