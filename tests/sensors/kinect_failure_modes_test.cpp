// The failure modes of the Kinect v1 model: projector shadows, sunlight, range, dark, grazing
// and glass surfaces, each against its analytic expectation.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "test_support.h"

namespace etasim {
namespace {

double ValidFraction(const cv::Mat& depth, const cv::Mat& mask) {
  int valid = 0, total = 0;
  for (int r = 0; r < depth.rows; ++r)
    for (int c = 0; c < depth.cols; ++c)
      if (mask.at<uint8_t>(r, c)) ++total, valid += std::isfinite(depth.at<float>(r, c));
  return total ? double(valid) / total : 0.0;
}

TEST(ProjectorShadow, BoxBeforeWallLeavesABandOnItsLeftOnly) {
  const double z1 = 1.5, z2 = 3.0;
  auto scene = test::WallScene(z2);
  const InstanceId box =
      test::AddBox(*scene, {-0.2f, float(z1), 0.5f}, {0.2f, float(z1) + 0.3f, 1.5f},
                   SemanticClass::kBox, "cardboard");
  const Frame f = test::Capture(scene, test::CameraLookingForward(1.0), 5);
  const KinectOptions o;
  const double expected = o.intrinsics.fx * o.baseline * (1 / z1 - 1 / z2);  // 14.5 px
  for (int row : {200, 240, 280}) {
    int left = -1, right = -1;
    for (int c = 0; c < 640; ++c)
      if (f.truth.instance.at<uint16_t>(row, c) == box) right = c, left = left < 0 ? c : left;
    ASSERT_GT(left, 0);
    auto invalid = [&](int c) { return !std::isfinite(f.observed.depth.at<float>(row, c)); };
    int band_left = 0, band_right = 0;
    for (int c = left - 1; c >= 0 && invalid(c); --c) ++band_left;
    for (int c = right + 1; c < 640 && invalid(c); ++c) ++band_right;
    EXPECT_NEAR(band_left, expected, 0.3 * expected) << "row " << row;
    EXPECT_LE(band_right, 3) << "row " << row;
    EXPECT_NEAR(f.truth.depth.at<float>(row, left - 5), z2, 1e-3)
        << "truth sees the wall in the shadow";
  }
}

// A sunlit floor (no walls or ceiling) with a tall wall on the left that shades a strip of it.
struct SunlitFloor {
  std::shared_ptr<Scene> scene;
  Eigen::Isometry3d X_WC;
  explicit SunlitFloor(double irradiance) {
    scene = test::EmptyScene();
    test::AddBox(*scene, {-10, -1, -0.1f}, {10, 30, 0}, SemanticClass::kFloor, "vinyl_grey");
    test::AddBox(*scene, {-3.0f, 2.0f, 0}, {-2.9f, 3.2f, 6}, SemanticClass::kWall, "paint_white");
    scene->sun.irradiance = irradiance;
    const double el = 40 * std::numbers::pi / 180;
    scene->sun.to_sun = Eigen::Vector3d(-std::cos(el), 0, std::sin(el));  // from the left (-x)
    X_WC = test::CameraLookingForward(1.0, -0.35);
  }
};

TEST(Sunlight, ValidFractionOfSunlitFloorFallsWithIrradianceWhileShadeKeepsDepth) {
  const KinectV1 sensor(KinectOptions{}, 9);
  auto masks = [&](const SunlitFloor& s, cv::Mat* lit_far, cv::Mat* shade) {
    RayCaster caster(std::make_shared<SceneGeometry>(s.scene));
    GeometryBuffer g;
    sensor.CastGeometry(caster, s.X_WC, g);
    *lit_far = cv::Mat::zeros(480, 640, CV_8U);
    *shade = cv::Mat::zeros(480, 640, CV_8U);
    for (int r = 0; r < 480; ++r)
      for (int c = 0; c < 640; ++c) {
        const size_t p = size_t(r) * 640 + c;
        if (g.cls[p] != uint8_t(SemanticClass::kFloor)) continue;
        if (g.sun[p] > 0 && g.range[p] > 3.0 && g.depth[p] < 3.9) lit_far->at<uint8_t>(r, c) = 1;
        if (g.sun[p] == 0 && g.range[p] > 1.8 && g.range[p] < 3.0) shade->at<uint8_t>(r, c) = 1;
      }
  };
  cv::Mat lit, shade;
  masks(SunlitFloor(1000.0), &lit, &shade);  // which floor pixels the sun reaches
  ASSERT_GT(cv::countNonZero(lit), 2000);
  ASSERT_GT(cv::countNonZero(shade), 2000);
  double previous = 1.0;
  double dark_shade = 0, full_sun_far = 1, full_sun_shade = 0;
  for (double e : {0.0, 100.0, 250.0, 500.0, 1000.0}) {
    SunlitFloor s(e);
    const Frame f = test::Capture(s.scene, s.X_WC, 9);
    const double v = ValidFraction(f.observed.depth, lit);
    EXPECT_LE(v, previous + 0.01) << "irradiance " << e;
    previous = v;
    if (e == 0.0) {
      EXPECT_GT(v, 0.8) << "without sun the floor beyond 3 m is mostly valid";
      dark_shade = ValidFraction(f.observed.depth, shade);
    }
    if (e == 1000.0) {
      full_sun_far = v;
      full_sun_shade = ValidFraction(f.observed.depth, shade);
    }
  }
  EXPECT_LT(full_sun_far, 0.05) << "full sun: sunlit floor beyond 3 m is (nearly) gone";
  EXPECT_GT(full_sun_shade, 0.95 * dark_shade) << "shaded floor keeps its depth";
}

TEST(Dropout, OutOfRangeSurfacesReturnNothing) {
  auto center = [](double z) {
    const Frame f = test::Capture(test::WallScene(z), test::CameraLookingForward(1.0), 2);
    return ValidFraction(f.observed.depth, cv::Mat::ones(480, 640, CV_8U));
  };
  EXPECT_GT(center(2.0), 0.95);
  EXPECT_LT(center(0.6), 0.01) << "closer than min_range 0.8 m";
  EXPECT_LT(center(5.0), 0.01) << "farther than max_range 4.0 m";
}

TEST(Dropout, BlackSurfacesReturnTooLittleSignal) {
  const cv::Mat all = cv::Mat::ones(480, 640, CV_8U);
  const double white = ValidFraction(
      test::Capture(test::WallScene(2.5, "paint_white"), test::CameraLookingForward(1.0))
          .observed.depth,
      all);
  const double black = ValidFraction(
      test::Capture(test::WallScene(2.5, "black_velvet"), test::CameraLookingForward(1.0))
          .observed.depth,
      all);
  EXPECT_GT(white, 0.95);
  EXPECT_LT(black, 0.05);
}

TEST(Dropout, GrazingSurfacesBreakUp) {
  // A white wall 2.5 m ahead, turned about the vertical through the optical axis so the rays
  // meet it at `incidence`.
  auto valid_at = [](double incidence_deg) {
    auto scene = test::EmptyScene();
    TriangleMesh wall = MakeBox({-3, -0.05f, -3}, {3, 0.05f, 3});
    wall.Transform(PlanarPose(0, 2.5f, 1.0f, float(incidence_deg * std::numbers::pi / 180)));
    const InstanceId id = scene->AddInstance(SemanticClass::kWall, "wall");
    scene->AddMesh(wall, id, SemanticClass::kWall, *scene->materials.Find("paint_white"));
    const Frame f = test::Capture(scene, test::CameraLookingForward(1.0), 4);
    cv::Mat center = cv::Mat::zeros(480, 640, CV_8U);
    center(cv::Rect(300, 200, 40, 80)) = 1;
    return ValidFraction(f.observed.depth, center);
  };
  EXPECT_GT(valid_at(0), 0.97);
  EXPECT_GT(valid_at(45), 0.97);
  EXPECT_GT(valid_at(70), 0.9);
  EXPECT_LT(valid_at(87), 0.15);
  EXPECT_LT(valid_at(87), valid_at(80));
}

TEST(Glass, ThePatternPassesGlassAndTheSensorSeesWhatIsBehind) {
  auto scene = test::WallScene(2.5);
  test::AddBox(*scene, {-3, 1.5f, -2}, {3, 1.51f, 4}, SemanticClass::kWindow, "glass");
  const Frame f = test::Capture(scene, test::CameraLookingForward(1.0), 6);
  int behind = 0, n = 0;
  for (int r = 200; r < 280; ++r)
    for (int c = 280; c < 360; ++c) {
      ++n;
      const float z = f.observed.depth.at<float>(r, c);
      if (std::isfinite(z) && std::abs(z - 2.5) < 0.05) ++behind;
      EXPECT_NEAR(f.truth.depth.at<float>(r, c), 1.5, 1e-3);
      EXPECT_EQ(f.truth.cls.at<uint8_t>(r, c), uint8_t(SemanticClass::kWindow));
    }
  EXPECT_GT(behind, 0.9 * n) << "observed depth is the wall behind the glass";
}

}  // namespace
}  // namespace etasim
