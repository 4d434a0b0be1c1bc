// The stereo camera's failure modes, each against its analytic expectation: truth disparity and
// image shift on a textured wall, texture-less walls, dark corridors, sunlight (beside the
// Kinect's), determinism and rectification error.
#include "sensors/stereo_camera.h"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <opencv2/imgcodecs.hpp>

#include "sensors/sensor_registry.h"
#include "test_support.h"

namespace etasim {
namespace {

Frame CaptureStereo(const std::shared_ptr<Scene>& scene, const Eigen::Isometry3d& X_WC,
                    StereoOptions o = {}, uint64_t frame = 0, uint64_t seed = 3) {
  RayCaster caster(std::make_shared<SceneGeometry>(scene));
  const StereoCamera sensor(o, seed);
  return sensor.Capture(caster, test::AtRest(X_WC), Eigen::Isometry3d::Identity(), 0.0, frame);
}

// Where the right image matches the left patch [u0, u0+w) x [v0, v0+h): the (dx, dy) with
// right(u - dx, v + dy) ~ left(u, v) of least SAD, refined by a parabola along each axis.
Eigen::Vector2d BestShift(const cv::Mat& left, const cv::Mat& right, int u0, int v0, int w, int h,
                          int dx_max, int dy_max) {
  auto sad = [&](int dx, int dy) {
    double s = 0;
    for (int v = v0; v < v0 + h; ++v)
      for (int u = u0; u < u0 + w; ++u)
        s += std::abs(int(left.at<uint8_t>(v, u)) - int(right.at<uint8_t>(v + dy, u - dx)));
    return s;
  };
  int bx = 0, by = 0;
  double best = 1e300;
  for (int dy = -dy_max; dy <= dy_max; ++dy)
    for (int dx = 0; dx <= dx_max; ++dx)
      if (const double s = sad(dx, dy); s < best) best = s, bx = dx, by = dy;
  auto refine = [](double a, double b, double c) {
    return std::abs(a - 2 * b + c) > 0 ? 0.5 * (a - c) / (a - 2 * b + c) : 0;
  };
  const double fx = bx > 0 && bx < dx_max ? refine(sad(bx - 1, by), best, sad(bx + 1, by)) : 0;
  const double fy = std::abs(by) < dy_max ? refine(sad(bx, by - 1), best, sad(bx, by + 1)) : 0;
  return {bx + fx, by + fy};
}

// Linear signal of an 8-bit sRGB code (the camera's encoding undone).
double Linear(int dn) {
  const double s = dn / 255.0;
  return s <= 0.04045 ? s / 12.92 : std::pow((s + 0.055) / 1.055, 2.4);
}

struct PatchStats {
  double mean = 0;      ///< linear signal
  double temporal = 0;  ///< noise sigma, linear: frame-to-frame difference / sqrt 2
  double spatial =
      0;  ///< difference to the pixel kLag to the right / sqrt 2, linear: texture and noise
};
// Over the pixels of `mask` (and the pixels kLag to their right) of two frames of the same
// scene. Two pixels apart: the textures' cells span a few pixels, so direct neighbours differ
// little even on textured surfaces.
constexpr int kLag = 2;
PatchStats Stats(const cv::Mat& a, const cv::Mat& b, const cv::Mat& mask) {
  double n = 0, sum = 0, t2 = 0, s2 = 0;
  for (int v = 0; v < a.rows; ++v)
    for (int u = 0; u + kLag < a.cols; ++u) {
      if (!mask.at<uint8_t>(v, u) || !mask.at<uint8_t>(v, u + kLag)) continue;
      const double x = Linear(a.at<uint8_t>(v, u));
      sum += x, ++n;
      t2 += std::pow(x - Linear(b.at<uint8_t>(v, u)), 2);
      s2 += std::pow(Linear(a.at<uint8_t>(v, u + kLag)) - x, 2);
    }
  PatchStats st;
  if (n == 0) return st;
  st.mean = sum / n;
  st.temporal = std::sqrt(t2 / n / 2);
  st.spatial = std::sqrt(s2 / n / 2);
  return st;
}

cv::Mat CentreMask(int w, int h, int half) {
  cv::Mat m = cv::Mat::zeros(h, w, CV_8U);
  m(cv::Rect(w / 2 - half, h / 2 - half, 2 * half, 2 * half)).setTo(1);
  return m;
}

TEST(StereoCamera, DefaultsComeFromTheSeedsFieldOfViewAndBaseline) {
  const StereoOptions o;
  EXPECT_EQ(o.intrinsics.width, 640);
  EXPECT_NEAR(2 * std::atan(o.intrinsics.width / 2.0 / o.intrinsics.fx),
              63 * std::numbers::pi / 180, 1e-9);
  EXPECT_NEAR(2 * std::atan(o.intrinsics.height / 2.0 / o.intrinsics.fy),
              49 * std::numbers::pi / 180, 1e-9);
  EXPECT_NEAR(o.intrinsics.fx, 522.19, 0.01);
  EXPECT_NEAR(o.intrinsics.fy, 526.63, 0.01);
  EXPECT_DOUBLE_EQ(o.baseline, 0.063);
  EXPECT_EQ(o.AtTrialResolution(false).intrinsics.width, 320);
  EXPECT_EQ(o.AtTrialResolution(true).intrinsics.width, 640);
}

TEST(StereoCamera, TexturedWallHasTruthDisparityFxBOverZAndTheImagesShiftByIt) {
  for (double z : {1.5, 3.0}) {
    const Frame f = CaptureStereo(test::WallScene(z, "terrazzo"), test::CameraLookingForward(1.0));
    const StereoOptions o;
    const double d = o.intrinsics.fx * o.baseline / z;  // 21.9 px at 1.5 m, 11.0 px at 3 m
    ASSERT_EQ(f.truth.disparity.type(), CV_32F);
    EXPECT_NEAR(f.truth.disparity.at<float>(240, 320), d, 1e-3 * d);
    EXPECT_NEAR(f.truth.disparity.at<float>(100, 500), d, 1e-3 * d)
        << "a fronto-parallel wall: one disparity";
    EXPECT_TRUE(f.truth.depth.empty() == false && f.observed.depth.empty())
        << "a passive pair has no depth channel";
    EXPECT_DOUBLE_EQ(f.observed.stereo_baseline, 0.063);
    for (int row : {120, 240, 360}) {
      const Eigen::Vector2d s =
          BestShift(f.observed.left, f.observed.right, 300, row - 10, 41, 21, 40, 0);
      EXPECT_NEAR(s.x(), d, 0.35) << "z " << z << " row " << row;
    }
  }
}

TEST(StereoCamera, NoSurfaceHasNoTruthDisparity) {
  auto scene = test::EmptyScene();
  test::AddBox(*scene, {-0.5f, 2.0f, 0.5f}, {0.5f, 2.2f, 1.5f}, SemanticClass::kBox, "cardboard");
  const Frame f = CaptureStereo(scene, test::CameraLookingForward(1.0));
  EXPECT_TRUE(std::isnan(f.truth.disparity.at<float>(10, 10)));
  EXPECT_FALSE(std::isnan(f.truth.disparity.at<float>(240, 320)));
}

TEST(StereoCamera, TexturelessWallShowsOnlyNoiseWhileTexturedWallShowsTexture) {
  auto flat = test::EmptyScene();
  Material m;
  m.name = "test_flat_white";
  m.albedo = {0.8, 0.8, 0.8};  // texture none: nothing for a matcher to lock on to
  flat->materials.Add(m);
  test::AddBox(*flat, {-10, 2.0f, -5}, {10, 2.2f, 5}, SemanticClass::kWall, "test_flat_white");
  const auto textured = test::WallScene(2.0, "terrazzo");
  const cv::Mat mask = CentreMask(640, 480, 60);
  const Eigen::Isometry3d X = test::CameraLookingForward(1.0);
  const PatchStats f = Stats(CaptureStereo(flat, X, {}, 0).observed.left,
                             CaptureStereo(flat, X, {}, 1).observed.left, mask);
  const PatchStats t = Stats(CaptureStereo(textured, X, {}, 0).observed.left,
                             CaptureStereo(textured, X, {}, 1).observed.left, mask);
  ASSERT_GT(f.temporal, 0);
  EXPECT_LT(f.spatial, 1.15 * f.temporal) << "flat wall: neighbour differences are the noise alone";
  EXPECT_GT(t.spatial, 2 * t.temporal)
      << "textured wall: texture well above the noise (measured 2.8x)";
}

TEST(StereoCamera, DarkCorridorRunsOutOfExposureAndLosesSnr) {
  const Eigen::Isometry3d X = test::CameraLookingForward(1.0);
  const cv::Mat mask = CentreMask(640, 480, 60);
  auto stats = [&](double indoor) {
    auto scene = test::WallScene(2.0, "paint_white");
    scene->indoor_light = indoor;
    return Stats(CaptureStereo(scene, X, {}, 0).observed.left,
                 CaptureStereo(scene, X, {}, 1).observed.left, mask);
  };
  const StereoOptions o;
  const PatchStats bright = stats(0.6), dark = stats(0.05), darker = stats(0.005);
  const double snr_bright = bright.mean / bright.temporal, snr_dark = dark.mean / dark.temporal;
  // Auto exposure brings the wall to middle grey: 0.18 of the 4500 e- well, SNR ~ 28.
  EXPECT_NEAR(bright.mean, o.exposure_target, 0.02);
  EXPECT_GT(snr_bright, 20);
  // At 0.05 the longest exposure collects 0.05 * 0.55 (wall) * 0.797 (luma) * 6000 = 131 e-:
  // gain restores the grey level, not the SNR (~11).
  const double e_dark = 0.05 * 0.55 * 0.797 * o.max_exposure;
  const double expected = e_dark / std::sqrt(e_dark + o.read_noise * o.read_noise);
  EXPECT_NEAR(snr_dark, expected, 0.3 * expected);
  EXPECT_LT(snr_dark, 0.5 * snr_bright);
  EXPECT_NEAR(dark.mean, o.exposure_target, 0.03);
  EXPECT_LT(darker.mean, 0.5 * o.exposure_target) << "beyond the largest gain the image darkens";
}

// A room lit through a 1 m gap in the ceiling: the sun falls on a strip of floor (y 2..3 m).
TEST(StereoCamera, SunPatchSaturatesOnlyWhereTheSunHitsAndTheShadeKeepsTexture) {
  auto scene = test::EmptyScene();
  test::AddBox(*scene, {-10, -1, -0.1f}, {10, 30, 0}, SemanticClass::kFloor, "concrete");
  test::AddBox(*scene, {-10, 6.0f, 0}, {10, 6.2f, 5}, SemanticClass::kWall, "terrazzo");
  test::AddBox(*scene, {-10, -1, 2.5f}, {10, 2.5f, 2.6f}, SemanticClass::kCeiling, "ceiling_tile");
  test::AddBox(*scene, {-10, 3.5f, 2.5f}, {10, 30, 2.6f}, SemanticClass::kCeiling, "ceiling_tile");
  scene->sun.irradiance = 1000;
  scene->sun.to_sun = Eigen::Vector3d(0, 0.2, 1).normalized();  // the gap lights floor y 2.0..3.0
  const Eigen::Isometry3d X = test::CameraLookingForward(1.0, -0.35);
  const StereoOptions o;
  const Frame f = CaptureStereo(scene, X, o, 0), g = CaptureStereo(scene, X, o, 1);
  cv::Mat lit = cv::Mat::zeros(480, 640, CV_8U), shade = lit.clone(), wall = lit.clone();
  for (int v = 0; v < 480; ++v)
    for (int u = 0; u < 640; ++u) {
      const float z = f.truth.depth.at<float>(v, u);
      if (!std::isfinite(z)) continue;
      const Eigen::Vector3d p = X * o.intrinsics.Unproject(u, v, z);
      const bool floor = f.truth.cls.at<uint8_t>(v, u) == uint8_t(SemanticClass::kFloor);
      if (floor && p.y() > 2.1 && p.y() < 2.9) lit.at<uint8_t>(v, u) = 1;
      if (!floor || p.y() < 1.9 || p.y() > 3.1) shade.at<uint8_t>(v, u) = 1;
      if (f.truth.cls.at<uint8_t>(v, u) == uint8_t(SemanticClass::kWall))
        wall.at<uint8_t>(v, u) = 1;
    }
  ASSERT_GT(cv::countNonZero(lit), 5000);
  ASSERT_GT(cv::countNonZero(wall), 5000);
  cv::Mat saturated = f.observed.left >= 254;
  saturated = saturated / 255;
  const double lit_sat = double(cv::countNonZero(saturated & lit)) / cv::countNonZero(lit);
  const double shade_sat = double(cv::countNonZero(saturated & shade)) / cv::countNonZero(shade);
  EXPECT_GT(lit_sat, 0.95) << "direct sun is ~200x the indoor light: it clips";
  EXPECT_LT(shade_sat, 0.01) << "the median-metered exposure keeps the room";
  const PatchStats w = Stats(f.observed.left, g.observed.left, wall);
  EXPECT_GT(w.spatial, 2 * w.temporal) << "the shaded wall keeps its texture (measured 2.7x)";
}

// Open ground in full sun (what a belt device meets outdoors): the Kinect's pattern drowns
// beyond ~3 m, while the passive pair exposes for the sun and sees the texture there.
TEST(StereoCamera, FullSunKeepsTextureWhereTheKinectLosesItsPattern) {
  auto scene = test::EmptyScene();
  test::AddBox(*scene, {-10, -1, -0.1f}, {10, 30, 0}, SemanticClass::kFloor, "terrazzo");
  scene->sun.irradiance = 1000;
  const double el = 40 * std::numbers::pi / 180;
  scene->sun.to_sun = Eigen::Vector3d(-std::cos(el), 0, std::sin(el));
  const Eigen::Isometry3d X = test::CameraLookingForward(1.0, -0.35);
  auto far_floor = [](const GroundTruth& t) {
    cv::Mat m = cv::Mat::zeros(t.depth.size(), CV_8U);
    for (int v = 0; v < m.rows; ++v)
      for (int u = 0; u < m.cols; ++u) {
        const float z = t.depth.at<float>(v, u);
        m.at<uint8_t>(v, u) =
            t.cls.at<uint8_t>(v, u) == uint8_t(SemanticClass::kFloor) && z > 3.0f && z < 3.9f;
      }
    return m;
  };
  const Frame kinect = test::Capture(scene, X, 5);
  const cv::Mat kmask = far_floor(kinect.truth);
  ASSERT_GT(cv::countNonZero(kmask), 2000);
  int valid = 0;
  for (int v = 0; v < 480; ++v)
    for (int u = 0; u < 640; ++u)
      valid += kmask.at<uint8_t>(v, u) && std::isfinite(kinect.observed.depth.at<float>(v, u));
  const double kinect_valid = double(valid) / cv::countNonZero(kmask);

  const Frame f = CaptureStereo(scene, X, {}, 0), g = CaptureStereo(scene, X, {}, 1);
  const cv::Mat smask = far_floor(f.truth);
  ASSERT_GT(cv::countNonZero(smask), 2000);
  cv::Mat saturated = f.observed.left >= 254;
  const double sat = double(cv::countNonZero((saturated / 255) & smask)) / cv::countNonZero(smask);
  const PatchStats s = Stats(f.observed.left, g.observed.left, smask);
  EXPECT_LT(kinect_valid, 0.3) << "the Kinect's speckle drowns in sunlight beyond 3 m";
  EXPECT_LT(sat, 0.02) << "the stereo camera exposes for the sun";
  EXPECT_GT(s.spatial, 2 * s.temporal) << "and keeps the floor's texture (measured 3.3x)";
}

TEST(StereoCamera, SameInputsGiveTheSameBytesOnOneAndTwoThreads) {
  auto scene = test::WallScene(3.0, "terrazzo");
  test::AddBox(*scene, {-0.3f, 1.5f, 0}, {0.3f, 1.8f, 1.2f}, SemanticClass::kBox, "cardboard");
  scene->sun.irradiance = 600;
  scene->sun.to_sun = Eigen::Vector3d(-1, -1, 1).normalized();
  const Eigen::Isometry3d X = test::CameraLookingForward(1.0, -0.2);
  auto same = [](const cv::Mat& a, const cv::Mat& b) {
    return a.size() == b.size() && a.type() == b.type() &&
           std::memcmp(a.data, b.data, a.total() * a.elemSize()) == 0;
  };
  Frame one, two;
  {
    tbb::global_control c(tbb::global_control::max_allowed_parallelism, 1);
    one = CaptureStereo(scene, X, {}, 7);
  }
  {
    tbb::global_control c(tbb::global_control::max_allowed_parallelism, 2);
    two = CaptureStereo(scene, X, {}, 7);
  }
  const Frame again = CaptureStereo(scene, X, {}, 7);
  const Frame& two_c = two;
  for (const Frame* f : {&two_c, &again}) {
    EXPECT_TRUE(same(one.observed.left, f->observed.left));
    EXPECT_TRUE(same(one.observed.right, f->observed.right));
    EXPECT_TRUE(same(one.truth.depth, f->truth.depth));
    EXPECT_TRUE(same(one.truth.disparity, f->truth.disparity));
    EXPECT_EQ(one.observed.accel, f->observed.accel);
  }
  EXPECT_FALSE(same(one.observed.left, CaptureStereo(scene, X, {}, 8).observed.left))
      << "noise differs per frame";
  EXPECT_FALSE(same(one.observed.left, one.observed.right)) << "left and right streams differ";
}

TEST(StereoCamera, RectificationErrorMovesCorrespondingRowsByFTimesTheAngle) {
  const auto scene = test::WallScene(2.0, "terrazzo");
  const Eigen::Isometry3d X = test::CameraLookingForward(1.0);
  StereoOptions o;
  const double d = o.intrinsics.fx * o.baseline / 2.0;
  const Eigen::Vector2d ideal =
      BestShift(CaptureStereo(scene, X, o).observed.left, CaptureStereo(scene, X, o).observed.right,
                300, 220, 41, 41, 30, 6);
  EXPECT_NEAR(ideal.y(), 0.0, 0.25);
  EXPECT_NEAR(ideal.x(), d, 0.35);
  o.rectification_error = 0.005;  // 5 mrad: 526.6 px * 0.005 = 2.6 rows
  const Frame f = CaptureStereo(scene, X, o);
  const Eigen::Vector2d s = BestShift(f.observed.left, f.observed.right, 300, 220, 41, 41, 30, 6);
  EXPECT_NEAR(s.y(), o.intrinsics.fy * std::tan(0.005), 0.4);
  EXPECT_NEAR(f.truth.disparity.at<float>(240, 320), d, 1e-3 * d) << "truth is the left camera's";
}

TEST(StereoCamera, ScenarioSelectsTheModelWithItsKeys) {
  const DeviceRig rig =
      MakeDeviceRig(ParseScenario("device:\n  sensor: {model: stereo_camera, baseline: 0.08, "
                                  "rectification_error_deg: 0.1, max_gain: 4}\n",
                                  "s.yaml"));
  ASSERT_EQ(ModelName(rig.sensor), "stereo_camera");
  const auto& o = std::get<StereoOptions>(rig.sensor);
  EXPECT_DOUBLE_EQ(o.baseline, 0.08);
  EXPECT_NEAR(o.rectification_error, 0.1 * std::numbers::pi / 180, 1e-12);
  EXPECT_DOUBLE_EQ(o.max_gain, 4);
  EXPECT_TRUE(ChannelsOf(rig.sensor).stereo);
  EXPECT_FALSE(ChannelsOf(rig.sensor).depth);
  EXPECT_EQ(DescribeSensor(rig.sensor)["baseline_m"].get<double>(), 0.08);
  const std::string msg = InputErrorOf([] {
    (void)MakeDeviceRig(
        ParseScenario("device:\n  sensor: {model: stereo_camera, baseline: 2}\n", "s.yaml"));
  });
  EXPECT_TRUE(Contains(msg, "s.yaml:2: device.sensor.baseline")) << msg;
  EXPECT_TRUE(Contains(msg, "0.01..1")) << msg;
}

TEST(StereoCamera, RenderWritesLeftRightAndKittiDisparityFolders) {
  const std::string dir = test::TempDir("stereo_render");
  const std::string yaml = dir + "/s.yaml";
  {
    std::ofstream(yaml) << "name: stereo\nworld: {corridor: {length: 12, width: 2.4}}\n"
                           "device:\n  sensor: {model: stereo_camera, baseline: 0.063}\n";
  }
  std::string out;
  ASSERT_EQ(test::RunEtasim("render " + yaml + " -n 2 -q --out " + dir + "/out", &out), 0) << out;
  for (const char* sub : {"left", "right", "disparity_truth", "truth/depth"})
    EXPECT_EQ(test::List(dir + "/out/" + sub).size(), 2u) << sub;
  EXPECT_FALSE(std::filesystem::exists(dir + "/out/depth")) << "no depth channel, no depth folder";
  EXPECT_TRUE(Contains(test::ReadFile(dir + "/out/left.txt"), " left/0.000000.png"));
  for (const char* p : {"left", "right", "disparity_truth"})
    EXPECT_TRUE(std::filesystem::exists(dir + "/out/preview/" + std::string(p) + "_0000.png")) << p;
  const cv::Mat left = cv::imread(dir + "/out/left/0.000000.png", cv::IMREAD_UNCHANGED);
  const cv::Mat disp = cv::imread(dir + "/out/disparity_truth/0.000000.png", cv::IMREAD_UNCHANGED);
  ASSERT_EQ(left.type(), CV_8U);
  ASSERT_EQ(disp.type(), CV_16U);
  // KITTI: disparity * 256. The corridor floor straight below the image centre is 1-10 m away.
  const double d = disp.at<uint16_t>(400, 320) / 256.0;
  EXPECT_GT(d, 3.0);
  EXPECT_LT(d, 40.0);
}

}  // namespace
}  // namespace etasim
