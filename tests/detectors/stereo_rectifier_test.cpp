// The raw stereo pair and its rectification (detectors/stereo_rectifier.h): the checkerboard rig
// is the camera's true geometry, the device-setup calibration recovers it, and matching a raw
// pair with a 0.5 deg mount error is clearly worse than matching it after the calibration's
// rectification, which is close to the ideal rig.
#include "detectors/stereo_rectifier.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>
#include <opencv2/calib3d.hpp>

#include "detectors/disparity_metrics.h"
#include "detectors/stereo_matcher.h"
#include "detectors/stereo_path_finder.h"
#include "sensors/stereo_camera.h"
#include "test_support.h"

namespace etasim {
namespace {

constexpr double kDeg = std::numbers::pi / 180;

/// A raw rig whose only error is its right camera pitched by `pitch` (rad): its left camera is
/// then exactly the ideal rig's, so both share the left image and the truth.
StereoOptions PitchedRig(double pitch) {
  StereoOptions o;
  o.raw = true;
  o.right_yaw = o.right_roll = 0;
  o.right_pitch = pitch;
  o.right_offset_y = o.right_offset_z = 0;
  return o;
}

/// A textured room: terrazzo floor, wall 4 m ahead, a concrete box at 2 m.
std::shared_ptr<Scene> TexturedRoom() {
  auto scene = test::EmptyScene();
  test::AddBox(*scene, {-10, -1, -0.1f}, {10, 30, 0}, SemanticClass::kFloor, "terrazzo");
  test::AddBox(*scene, {-10, 4.0f, 0}, {10, 4.2f, 5}, SemanticClass::kWall, "terrazzo");
  test::AddBox(*scene, {-0.4f, 2.0f, 0}, {0.3f, 2.5f, 1.2f}, SemanticClass::kBox, "concrete");
  return scene;
}

Frame Capture(const StereoOptions& o, const std::shared_ptr<Scene>& scene) {
  RayCaster caster(std::make_shared<SceneGeometry>(scene));
  const StereoCamera camera(o, 7);
  return camera.Capture(caster, test::AtRest(test::CameraLookingForward(1.0, -0.15)),
                        Eigen::Isometry3d::Identity(), 0.0, 0);
}

float Bilinear(const cv::Mat& m, double u, double v) {
  const int u0 = int(std::floor(u)), v0 = int(std::floor(v));
  if (u0 < 0 || v0 < 0 || u0 + 1 >= m.cols || v0 + 1 >= m.rows)
    return std::numeric_limits<float>::quiet_NaN();
  const double a = u - u0, b = v - v0;
  // Across a depth edge the mean of two surfaces is on neither: the nearest pixel's depth then.
  const float c[4] = {m.at<float>(v0, u0), m.at<float>(v0, u0 + 1), m.at<float>(v0 + 1, u0),
                      m.at<float>(v0 + 1, u0 + 1)};
  const auto [lo, hi] = std::minmax({c[0], c[1], c[2], c[3]});
  if (!(hi <= 1.02f * lo)) return m.at<float>(int(std::lround(v)), int(std::lround(u)));
  return float((1 - a) * (1 - b) * m.at<float>(v0, u0) + a * (1 - b) * m.at<float>(v0, u0 + 1) +
               (1 - a) * b * m.at<float>(v0 + 1, u0) + a * b * m.at<float>(v0 + 1, u0 + 1));
}

/// The true disparity of the rectified LEFT image: each rectified pixel's source in the raw left
/// image (the calibration's map), the scene point there (true depth, the true lens), that point
/// in the raw right image (the true right camera), and where the calibration's rectification
/// puts it in the rectified right image. Exact whatever the calibration's own errors.
cv::Mat RectifiedTruth(const StereoCalibration& c, const StereoOptions& rig, const cv::Mat& depth) {
  cv::Mat mx, my;
  cv::initUndistortRectifyMap(c.K1, c.D1, c.R1, c.P1, c.image_size, CV_32FC1, mx, my);
  const PinholeIntrinsics& K = rig.intrinsics;
  const Eigen::Isometry3d X_RL = rig.RightInLeft().inverse();
  cv::Mat out(c.image_size, CV_32F, cv::Scalar(std::numeric_limits<float>::quiet_NaN()));
  std::vector<cv::Point2f> raw_right;
  std::vector<cv::Point> at;
  for (int v = 0; v < out.rows; ++v)
    for (int u = 0; u < out.cols; ++u) {
      const double ur = mx.at<float>(v, u), vr = my.at<float>(v, u);
      const float z = Bilinear(depth, ur, vr);
      if (!(z > 0)) continue;
      const auto ideal = rig.distortion.Undistort({(ur - K.cx) / K.fx, (vr - K.cy) / K.fy});
      if (!ideal) continue;
      const Eigen::Vector3d p_R = X_RL * (Eigen::Vector3d(ideal->x(), ideal->y(), 1.0) * z);
      const Eigen::Vector2d q = rig.distortion.Distort(p_R.head<2>() / p_R.z());
      raw_right.emplace_back(float(K.fx * q.x() + K.cx), float(K.fy * q.y() + K.cy));
      at.emplace_back(u, v);
    }
  std::vector<cv::Point2f> rect_right;
  cv::undistortPoints(raw_right, rect_right, c.K2, c.D2, c.R2, c.P2);
  for (size_t i = 0; i < at.size(); ++i) out.at<float>(at[i]) = float(at[i].x - rect_right[i].x);
  return out;
}

TEST(StereoRectifier, CheckerboardRigIsTheCamerasTrueGeometry) {
  StereoOptions o;
  o.raw = true;  // the default mount errors: yaw, pitch, roll and both offsets non-zero
  const SyntheticStereoRig rig = CheckerboardRigOf(o);
  const StereoCamera camera(o, 1);
  const Eigen::Isometry3d X_LR = camera.RightPose(Eigen::Isometry3d::Identity());
  for (const Eigen::Vector3d& p_L :
       {Eigen::Vector3d(0.3, -0.2, 1.5), Eigen::Vector3d(-1, 0.5, 4)}) {
    const Eigen::Vector3d p_R = X_LR.inverse() * p_L;
    const cv::Vec3d cv_R = rig.R() * cv::Vec3d(p_L.x(), p_L.y(), p_L.z()) + rig.T();
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(cv_R[k], p_R[k], 1e-12) << k;
  }
  EXPECT_NEAR(cv::norm(rig.right_rotation_error), std::hypot(0.3, 0.5, 0.2) * kDeg, 1e-4);
}

TEST(StereoRectifier, TheDefaultCameraDeliversARectifiedPairAndNeedsNoCalibration) {
  const StereoOptions o;
  EXPECT_FALSE(o.raw);
  EXPECT_EQ(DeviceRectifier(SensorOptions(o)), nullptr);
  const Eigen::Isometry3d X = StereoCamera(o, 1).RightPose(Eigen::Isometry3d::Identity());
  EXPECT_TRUE(X.linear().isIdentity(0));
  EXPECT_EQ(X.translation(), Eigen::Vector3d(o.baseline, 0, 0));
}

TEST(StereoRectifier, DeviceSetupRecoversBaselineAndFocalWithinOnePercentOnce) {
  StereoOptions o;  // the plausible rig of the defaults, with a barrel lens
  o.raw = true;
  o.distortion = {-0.15, 0.02};
  const auto t0 = std::chrono::steady_clock::now();
  const auto rectifier = DeviceRectifier(SensorOptions(o));
  const double first = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ASSERT_NE(rectifier, nullptr);
  const auto t1 = std::chrono::steady_clock::now();
  EXPECT_EQ(DeviceRectifier(SensorOptions(o)), rectifier) << "once per rig";
  const double again = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
  const StereoCalibration& c = rectifier->calibration();
  const double baseline = o.RightInLeft().translation().norm();
  std::printf(
      "device setup: calibration %.2f s (again %.6f s), rms %.3f px, baseline %.5f m "
      "(truth %.5f), fx %.2f fy %.2f px (truth %.2f %.2f), k1 %.4f k2 %.4f\n",
      first, again, c.rms, c.Baseline(), baseline, c.K1.at<double>(0, 0), c.K1.at<double>(1, 1),
      o.intrinsics.fx, o.intrinsics.fy, c.D1.at<double>(0), c.D1.at<double>(1));
  EXPECT_LT(std::abs(c.Baseline() - baseline), 0.01 * baseline);
  for (const cv::Mat* K : {&c.K1, &c.K2}) {
    EXPECT_LT(std::abs(K->at<double>(0, 0) - o.intrinsics.fx), 0.01 * o.intrinsics.fx);
    EXPECT_LT(std::abs(K->at<double>(1, 1) - o.intrinsics.fy), 0.01 * o.intrinsics.fy);
  }
  EXPECT_NEAR(c.D1.at<double>(0), -0.15, 0.03) << "the lens's k1";
  EXPECT_LT(c.rms, 0.5);
  EXPECT_LT(again, 0.01);
  // Deterministic: a fresh calibration of the same rig is the same numbers.
  const RigCalibration fresh = CalibrateRig(o);
  EXPECT_EQ(cv::norm(fresh.calib.P1, c.P1, cv::NORM_INF), 0.0);
  EXPECT_EQ(cv::norm(fresh.calib.R2, c.R2, cv::NORM_INF), 0.0);
}

TEST(StereoRectifier, RawPairMatchesClearlyWorseThanAfterTheCalibrationsRectification) {
  const auto scene = TexturedRoom();
  const StereoOptions ideal_rig;
  const StereoOptions raw_rig = PitchedRig(0.5 * kDeg);
  // The plausible rig of the defaults (yaw, pitch, roll, offsets) with a barrel lens.
  StereoOptions lens_rig;
  lens_rig.raw = true;
  lens_rig.distortion = {-0.15, 0.02};
  const Frame ideal = Capture(ideal_rig, scene);
  const Frame raw = Capture(raw_rig, scene);
  const Frame lens = Capture(lens_rig, scene);
  ASSERT_TRUE(raw.observed.stereo_raw);
  ASSERT_FALSE(ideal.observed.stereo_raw);
  // The left cameras coincide: one left image, one truth, for the ideal and the raw pair.
  ASSERT_EQ(cv::norm(ideal.observed.left, raw.observed.left, cv::NORM_INF), 0.0);

  // Each pair rectified by its device-setup calibration, with the truth of its rectified frame.
  struct Rectified {
    cv::Mat left, right, truth;
  };
  auto rectify = [](const StereoOptions& rig, const Frame& f) {
    const auto rectifier = DeviceRectifier(SensorOptions(rig));
    Rectified r;
    rectifier->Rectify(f.observed.left, f.observed.right, &r.left, &r.right);
    r.truth = RectifiedTruth(rectifier->calibration(), rig, f.truth.depth);
    return r;
  };
  const Rectified raw_rect = rectify(raw_rig, raw), lens_rect = rectify(lens_rig, lens);

  for (const char* matcher : {"sgbm", "seed003"}) {
    auto metrics = [&](const cv::Mat& l, const cv::Mat& r, const cv::Mat& truth) {
      return CompareDisparity(MakeStereoMatcher(matcher)->Match(l, r), truth);
    };
    const DisparityMetrics m_ideal =
        metrics(ideal.observed.left, ideal.observed.right, ideal.truth.disparity);
    const DisparityMetrics m_raw =
        metrics(raw.observed.left, raw.observed.right, raw.truth.disparity);
    const DisparityMetrics m_rect = metrics(raw_rect.left, raw_rect.right, raw_rect.truth);
    const DisparityMetrics m_lens = metrics(lens_rect.left, lens_rect.right, lens_rect.truth);
    std::printf(
        "%s: bad>1px / bad>2px / coverage\n"
        "  ideal rig                          %.3f / %.3f / %.3f\n"
        "  raw pair, right pitched 0.5 deg    %.3f / %.3f / %.3f\n"
        "  the same, rectified                %.3f / %.3f / %.3f\n"
        "  default mount errors + k1 -0.15, rectified %.3f / %.3f / %.3f\n",
        matcher, m_ideal.bad1, m_ideal.bad2, m_ideal.coverage, m_raw.bad1, m_raw.bad2,
        m_raw.coverage, m_rect.bad1, m_rect.bad2, m_rect.coverage, m_lens.bad1, m_lens.bad2,
        m_lens.coverage);
    if (std::string(matcher) != "sgbm") continue;  // the seed's matcher: reported only
    EXPECT_GT(m_raw.bad2, 2 * m_rect.bad2 + 0.05) << "the raw pair is clearly worse";
    EXPECT_LT(m_rect.bad2, m_ideal.bad2 + 0.03) << "rectified is close to the ideal rig";
    EXPECT_LT(m_rect.bad1, m_ideal.bad1 + 0.05);
    EXPECT_GT(m_rect.coverage, 0.8 * m_ideal.coverage);
    EXPECT_LT(m_lens.bad2, m_ideal.bad2 + 0.05) << "distortion is removed too";
  }
}

TEST(StereoRectifier, StereoPathFinderRectifiesARawPairAndRefusesOneWithoutCalibration) {
  const auto scene = TexturedRoom();
  const StereoOptions raw_rig = PitchedRig(0.5 * kDeg);
  const Frame ideal = Capture(StereoOptions{}, scene);
  const Frame raw = Capture(raw_rig, scene);
  DeviceMounting mount{1.0, SensorChannels{.stereo = true}, "stereo_camera",
                       DeviceRectifier(SensorOptions(raw_rig))};
  const Detections on_raw =
      MakeDetector("stereo_path_finder", nullptr, mount)->Detect(raw.observed);
  const Detections on_ideal =
      MakeDetector("stereo_path_finder", nullptr, mount)->Detect(ideal.observed);
  EXPECT_EQ(on_raw.warning.cls, on_ideal.warning.cls);
  EXPECT_EQ(on_raw.warning.direction, on_ideal.warning.direction);
  EXPECT_NEAR(on_raw.warning.distance, on_ideal.warning.distance,
              0.15 * on_ideal.warning.distance + 0.05);
  bool rectified = false;
  for (const auto& [stage, ms] : on_raw.timings_ms) rectified |= stage == "rectify";
  EXPECT_TRUE(rectified) << "the raw pair went through the rectifier";
  mount.stereo_rectifier = nullptr;
  const std::string msg = InputErrorOf(
      [&] { (void)MakeDetector("stereo_path_finder", nullptr, mount)->Detect(raw.observed); });
  EXPECT_NE(msg.find("raw (not rectified)"), std::string::npos) << msg;
  EXPECT_NE(msg.find("--calib"), std::string::npos) << msg;
}

TEST(StereoRectifier, RawOptionsAreCheckedInOneLine) {
  StereoOptions o;
  o.distortion.k1 = -0.1;  // without raw: true
  EXPECT_THROW(o.Validate(), std::invalid_argument);
  o.raw = true;
  EXPECT_NO_THROW(o.Validate());
  o.distortion.k1 = -0.9;  // folds back before the image corners
  try {
    o.Validate();
    ADD_FAILURE() << "accepted k1 = -0.9";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("radial_k1"), std::string::npos) << e.what();
  }
  o.distortion = {};
  o.rectification_error = 0.001;
  EXPECT_THROW(o.Validate(), std::invalid_argument);
}

}  // namespace
}  // namespace etasim
