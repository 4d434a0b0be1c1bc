// The other channels of a frame: ground truth of moving people, accelerometer, player mask,
// RGB, and the body mounts.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "scenes/person.h"
#include "test_support.h"

namespace etasim {
namespace {

constexpr double kDeg = std::numbers::pi / 180;

std::shared_ptr<Scene> PersonWalkingAway(InstanceId* id, double speed = 1.0) {
  auto scene = test::EmptyScene();
  test::AddBox(*scene, {-10, -1, -0.1f}, {10, 30, 0}, SemanticClass::kFloor, "vinyl_grey");
  PersonSpec spec;
  spec.path = {{0.0, 2.0}, {0.0, 12.0}};
  spec.speed = speed;
  spec.start = 1.0;
  *id = scene->AddInstance(SemanticClass::kPerson, "person_0", true);
  const MaterialId skin = *scene->materials.Find("skin"),
                   shirt = *scene->materials.Find("cotton_blue");
  scene->actors.push_back(std::make_unique<Person>(*id, spec, scene->floor, skin, shirt, shirt));
  return scene;
}

TEST(GroundTruth, AWalkingPersonIsWhereTheyShouldBeAtTimeT) {
  InstanceId id = 0;
  auto scene = PersonWalkingAway(&id);
  const Eigen::Isometry3d X_WC = test::CameraLookingForward(1.2);
  for (double t : {0.0, 1.0, 2.5, 4.0}) {
    const Frame f = test::Capture(scene, X_WC, 1, t);
    const double y = 2.0 + std::max(0.0, t - 1.0);  // the person's centre line
    EXPECT_EQ(f.truth.instance.at<uint16_t>(240, 320), id) << "t = " << t;
    EXPECT_EQ(f.truth.cls.at<uint8_t>(240, 320), uint8_t(SemanticClass::kPerson));
    EXPECT_NEAR(f.truth.depth.at<float>(240, 320), y - 0.11, 0.05) << "torso front at t = " << t;
  }
}

TEST(PlayerMask, MarksVisiblePeopleInRangeAndNobodyFarAway) {
  InstanceId id = 0;
  auto scene = PersonWalkingAway(&id);
  const Eigen::Isometry3d X_WC = test::CameraLookingForward(1.0, -0.1);
  const Frame near = test::Capture(scene, X_WC, 1, 0.5);  // person at 2 m
  int person = 0, marked = 0, wrong = 0;
  for (int r = 0; r < 480; ++r)
    for (int c = 0; c < 640; ++c) {
      const bool is_person = near.truth.instance.at<uint16_t>(r, c) == id;
      const bool in_mask = near.observed.player.at<uint8_t>(r, c) != 0;
      person += is_person, marked += in_mask && is_person, wrong += in_mask && !is_person;
    }
  ASSERT_GT(person, 5000);
  EXPECT_GT(marked, 0.7 * person);
  EXPECT_LT(marked, person) << "outline pixels are missed";
  EXPECT_EQ(wrong, 0);
  const Frame far = test::Capture(scene, X_WC, 1, 5.0);  // person at 6 m
  EXPECT_EQ(cv::countNonZero(far.observed.player), 0);
}

TEST(Accelerometer, ReadsGravityInTheCameraFrameAtRest) {
  auto scene = test::WallScene(2.0);
  const Frame level = test::Capture(scene, test::CameraLookingForward(1.0));
  EXPECT_NEAR(level.observed.accel.x(), 0.0, 0.15);
  EXPECT_NEAR(level.observed.accel.y(), 9.81, 0.15);  // y is down in the camera frame
  EXPECT_NEAR(level.observed.accel.z(), 0.0, 0.15);
  const Frame down = test::Capture(scene, test::CameraLookingForward(1.0, -20 * kDeg));
  EXPECT_NEAR(down.observed.accel.y(), 9.81 * std::cos(20 * kDeg), 0.15);
  EXPECT_NEAR(down.observed.accel.z(), 9.81 * std::sin(20 * kDeg), 0.15)
      << "looking down: gravity has +z";
}

TEST(Accelerometer, GaitShakesTheSensor) {
  const BodyMountOptions belt = BodyMountOptions::ForKind(BodyMountOptions::Kind::kBelt);
  double lo = 1e9, hi = -1e9;
  for (int i = 0; i < 64; ++i) {
    const double phase = 2 * std::numbers::pi * i / 64;
    const MountedCamera c = MountCamera(belt, Eigen::Isometry3d::Identity(), phase, 0.9);
    lo = std::min(lo, c.accel_W.z()), hi = std::max(hi, c.accel_W.z());
    EXPECT_NEAR(c.X_WC.translation().z(), belt.height, belt.bounce + 1e-9);
  }
  // Vertical acceleration of a 2 cm bounce at two steps per stride: A (2 w)^2 = 2.6 m/s^2.
  EXPECT_NEAR(hi, belt.bounce * std::pow(2 * 2 * std::numbers::pi * 0.9, 2), 0.05);
  EXPECT_NEAR(lo, -hi, 1e-6);
  const MountedCamera still = MountCamera(belt, Eigen::Isometry3d::Identity(), 1.0, 0.0);
  EXPECT_EQ(still.accel_W, Eigen::Vector3d::Zero());
}

TEST(BodyMount, PitchLooksDownAndMountsHaveTheirHeights) {
  for (auto kind : {BodyMountOptions::Kind::kBelt, BodyMountOptions::Kind::kChest,
                    BodyMountOptions::Kind::kHead, BodyMountOptions::Kind::kWalker}) {
    const BodyMountOptions m = BodyMountOptions::ForKind(kind);
    EXPECT_NO_THROW(m.Validate());
    const Eigen::Isometry3d X = MountPose(m);
    EXPECT_NEAR(X.translation().z(), m.height, 1e-12);
    const Eigen::Vector3d optical_axis = X.linear().col(2);
    EXPECT_NEAR(std::asin(optical_axis.z()), m.pitch, 1e-9);
    EXPECT_LT(optical_axis.z(), 0) << "every mount looks somewhat down";
  }
  BodyMountOptions bad;
  bad.height = -1;
  EXPECT_THROW(bad.Validate(), std::invalid_argument);
}

TEST(Rgb, SunlitFloorIsBrighterThanShadedFloor) {
  auto scene = test::EmptyScene();
  test::AddBox(*scene, {-10, -1, -0.1f}, {10, 30, 0}, SemanticClass::kFloor, "vinyl_grey");
  // A 0.5 m wall out of view on the left; with the sun low from the left (40 deg) its shadow
  // covers the floor from x = -0.95 to -0.36 m.
  test::AddBox(*scene, {-1.0f, 0.0f, 0}, {-0.95f, 10.0f, 0.5f}, SemanticClass::kWall,
               "paint_white");
  scene->sun.irradiance = 800;
  scene->sun.to_sun = Eigen::Vector3d(-std::cos(0.7), 0, std::sin(0.7));
  const Eigen::Isometry3d X_WC = test::CameraLookingForward(1.0, -0.5);
  const Frame f = test::Capture(scene, X_WC);
  ASSERT_EQ(f.observed.rgb.type(), CV_8UC3);
  // Rows 400-440 see the floor ~1 m ahead: column 40 is at x = -0.64 m (shade), 600 at +0.64.
  const auto lum = [&](int c) {
    return cv::mean(f.observed.rgb(cv::Rect(c - 10, 400, 20, 40)))[1];
  };
  EXPECT_GT(lum(600), lum(40) + 20);
}

TEST(KinectOptions, ValidationNamesTheBadField) {
  KinectOptions o;
  o.max_range = -1;
  try {
    o.Validate();
    FAIL() << "expected an exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("max_range = -1"), std::string::npos) << e.what();
  }
  EXPECT_THROW(KinectV1(KinectOptions{.baseline = 0}, 1), std::invalid_argument);
}

}  // namespace
}  // namespace etasim
