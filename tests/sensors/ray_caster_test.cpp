#include "sensors/ray_caster.h"

#include <gtest/gtest.h>

#include <limits>
#include <stdexcept>

#include "test_support.h"

namespace etasim {
namespace {

using test::AddWalkingPerson;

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
  const InstanceId id = AddWalkingPerson(*scene, 2.0, 10.0, 1.0);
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

// Queries run on the static BVH, then on the people bounded by the static answer: the nearer
// surface must win either way round, in single rays and in packets.
TEST(RayCaster, TheNearerOfAPersonAndAWallWinsInRaysAndPackets) {
  for (const float wall : {1.5f, 5.0f}) {
    auto scene = test::WallScene(wall);
    AddWalkingPerson(*scene, 3.0, 3.5, 0.1);
    RayCaster caster(std::make_shared<SceneGeometry>(scene));
    caster.SetTime(0.0);
    const bool person_first = wall > 3.0f;
    const HitRecord h = caster.Cast({0, 0, 1.2f}, {0, 1, 0}, 0, 100);
    ASSERT_TRUE(h.hit) << wall;
    EXPECT_EQ(h.cls, person_first ? SemanticClass::kPerson : SemanticClass::kWall) << wall;
    EXPECT_NEAR(h.t, person_first ? 3.0 - 0.11 : wall, 0.03) << wall;
    // Occlusion up to just before the person: only the near wall blocks it.
    EXPECT_EQ(caster.Occluded({0, 0, 1.2f}, {0, 1, 0}, 0, 2.5f), !person_first) << wall;
    EXPECT_TRUE(caster.Occluded({0, 0, 1.2f}, {0, 1, 0}, 0, 100)) << wall;

    alignas(64) RTCRayHit16 rh;
    alignas(64) RTCRay16 shadow;
    alignas(64) int valid[16];
    for (int i = 0; i < 16; ++i) {
      valid[i] = -1;
      rh.ray.org_x[i] = 0.01f * (i - 8), rh.ray.org_y[i] = 0, rh.ray.org_z[i] = 1.2f;
      rh.ray.dir_x[i] = 0, rh.ray.dir_y[i] = 1, rh.ray.dir_z[i] = 0;
      rh.ray.tnear[i] = 0, rh.ray.tfar[i] = 100, rh.ray.mask[i] = kMaskAll, rh.ray.flags[i] = 0,
      rh.ray.time[i] = 0;
      rh.ray.id[i] = unsigned(i);
      rh.hit.geomID[i] = rh.hit.instID[0][i] = RTC_INVALID_GEOMETRY_ID;
      shadow.org_x[i] = rh.ray.org_x[i], shadow.org_y[i] = 0, shadow.org_z[i] = 1.2f;
      shadow.dir_x[i] = 0, shadow.dir_y[i] = 1, shadow.dir_z[i] = 0;
      shadow.tnear[i] = 0, shadow.tfar[i] = i < 8 ? 2.5f : 100.0f, shadow.mask[i] = kMaskOpaque,
      shadow.flags[i] = 0;
      shadow.time[i] = 0, shadow.id[i] = unsigned(i);
    }
    caster.Intersect16(valid, rh);
    caster.Occluded16(valid, shadow);
    for (int i = 0; i < 16; ++i) {
      const HitRecord p = caster.Decode(rh, i);
      ASSERT_TRUE(p.hit) << wall << " lane " << i;
      EXPECT_EQ(p.cls, h.cls) << wall << " lane " << i;
      EXPECT_NEAR(p.t, h.t, 0.03) << wall << " lane " << i;
      EXPECT_EQ(shadow.tfar[i] < 0, i < 8 ? !person_first : true) << wall << " lane " << i;
    }
  }
}

TEST(RayCaster, RefusesTriangleIndicesBeyondTheVertices) {
  // The glTF loader refuses such meshes; the caster must not read past its vertices either.
  for (const int bad : {8, -1, std::numeric_limits<int>::min()}) {  // the wall box has 8 vertices
    auto scene = test::WallScene(2.0);
    scene->static_meshes.front().mesh.triangles.emplace_back(0, 1, bad);
    EXPECT_THROW(SceneGeometry geometry(scene), std::invalid_argument) << bad;
  }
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
