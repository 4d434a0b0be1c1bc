#include "sensors/ray_caster.h"

#include <gtest/gtest.h>

#include "scenes/person.h"
#include "test_support.h"

namespace etasim {
namespace {

TEST(RayCaster, HitsAWallAtItsDistanceWithLabels) {
  auto scene = test::WallScene(2.0);
  RayCaster caster(std::make_shared<SceneGeometry>(scene));
  const HitRecord h = caster.Cast({0, 0, 1}, {0, 1, 0}, 0, 100);
  ASSERT_TRUE(h.hit);
  EXPECT_NEAR(h.t, 2.0, 1e-5);
  EXPECT_EQ(h.cls, SemanticClass::kWall);
  EXPECT_EQ(h.instance, 1);
  EXPECT_NEAR(std::abs(h.normal_W.y()), 1.0, 1e-6);
  EXPECT_FALSE(caster.Cast({0, 0, 1}, {0, -1, 0}, 0, 100).hit);
  EXPECT_TRUE(caster.Occluded({0, 0, 1}, {0, 1, 0}, 0, 100));
  EXPECT_FALSE(caster.Occluded({0, 0, 1}, {0, 1, 0}, 0, 1.9f));
}

TEST(RayCaster, GlassHasItsOwnMask) {
  auto scene = test::WallScene(3.0);
  test::AddBox(*scene, {-1, 1.5f, 0}, {1, 1.51f, 2}, SemanticClass::kWindow, "glass");
  RayCaster caster(std::make_shared<SceneGeometry>(scene));
  EXPECT_NEAR(caster.Cast({0, 0, 1}, {0, 1, 0}, 0, 100, kMaskAll).t, 1.5, 1e-4);
  EXPECT_EQ(caster.Cast({0, 0, 1}, {0, 1, 0}, 0, 100, kMaskAll).cls, SemanticClass::kWindow);
  EXPECT_NEAR(caster.Cast({0, 0, 1}, {0, 1, 0}, 0, 100, kMaskOpaque).t, 3.0, 1e-4);
}

TEST(RayCaster, MovesPeopleWithoutRebuildingAndRotatesTheirNormals) {
  auto scene = test::EmptyScene();
  PersonSpec spec;
  spec.path = {{0.0, 2.0}, {0.0, 10.0}};
  spec.speed = 1.0;
  const InstanceId id = scene->AddInstance(SemanticClass::kPerson, "person_0", true);
  const MaterialId m = *scene->materials.Find("skin");
  scene->actors.push_back(std::make_unique<Person>(id, spec, scene->floor, m, m, m));
  auto geometry = std::make_shared<SceneGeometry>(scene);
  RayCaster caster(geometry);
  for (double t : {0.0, 1.5, 4.0}) {
    caster.SetTime(t);
    // Torso height; the torso's front is 0.11 m before its centre line.
    const HitRecord h = caster.Cast({0, 0, 1.2f}, {0, 1, 0}, 0, 100);
    ASSERT_TRUE(h.hit) << t;
    EXPECT_EQ(h.instance, id);
    EXPECT_EQ(h.cls, SemanticClass::kPerson);
    EXPECT_NEAR(h.t, 2.0 + t - 0.11, 0.03) << t;
    EXPECT_GT(std::abs(h.normal_W.y()), 0.9) << "torso front faces along the path";
  }
  // A second caster over the same geometry can stand at another time.
  RayCaster other(geometry);
  other.SetTime(0.0);
  EXPECT_NEAR(other.Cast({0, 0, 1.2f}, {0, 1, 0}, 0, 100).t, 1.89, 0.03);
  EXPECT_NEAR(caster.Cast({0, 0, 1.2f}, {0, 1, 0}, 0, 100).t, 5.89, 0.03);
}

TEST(RayCaster, EmbreeErrorsBecomeExceptions) {
  EmbreeDevice device;
  RTCScene s = rtcNewScene(device.get());
  rtcSetSceneBuildQuality(s, RTCBuildQuality(99));  // invalid argument
  EXPECT_THROW(device.Check("setting a bad build quality"), EmbreeError);
  EXPECT_NO_THROW(device.Check("nothing"));
  rtcReleaseScene(s);
}

}  // namespace
}  // namespace etasim
