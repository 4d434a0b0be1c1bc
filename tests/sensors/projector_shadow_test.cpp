// The image-space (epipolar) projector shadows against the reference: one Embree occlusion ray
// per hit towards the projector.
#include <gtest/gtest.h>

#include "scenes/scenario_loader.h"
#include "sim/engine/device_rig.h"
#include "test_support.h"

namespace etasim {
namespace {

double Disagreement(const std::shared_ptr<Scene>& scene, const Eigen::Isometry3d& X_WC, double t,
                    int* shadowed) {
  RayCaster caster(std::make_shared<SceneGeometry>(scene));
  caster.SetTime(t);
  const test::BufferPair r = test::RenderTwice(
      caster, X_WC, [](GeometryPassOptions& o) { o.shadows = GeometryPassOptions::Shadows::kRays; },
      [](GeometryPassOptions& o) { o.shadows = GeometryPassOptions::Shadows::kEpipolar; });
  const GeometryBuffer &a = r.reference, &b = r.candidate;
  int differ = 0, hits = 0;
  *shadowed = 0;
  for (size_t p = 0; p < a.size(); ++p) {
    if (a.range[p] <= 0) continue;
    ++hits;
    *shadowed += a.shadowed[p];
    differ += a.shadowed[p] != b.shadowed[p];
  }
  return double(differ) / hits;
}

TEST(ProjectorShadows, EpipolarScanAgreesWithShadowRaysOnABoxBeforeAWall) {
  auto scene = test::WallScene(3.0);
  test::AddBox(*scene, {-0.2f, 1.5f, 0.5f}, {0.2f, 1.8f, 1.5f}, SemanticClass::kBox, "cardboard");
  int shadowed = 0;
  EXPECT_LT(Disagreement(scene, test::CameraLookingForward(1.0), 0, &shadowed), 0.002);
  EXPECT_GT(shadowed, 3000);
}

TEST(ProjectorShadows, EpipolarScanAgreesWithShadowRaysOnTheDefaultScenario) {
  const Scenario s = DefaultScenario();
  auto scene = std::make_shared<Scene>(BuildScene(s));
  const DeviceRig rig = MakeDeviceRig(s);
  for (double t : {0.0, 8.0}) {
    const StraightWalk body(s, *scene, 0.8, true);
    int shadowed = 0;
    EXPECT_LT(Disagreement(scene, body.Camera(rig.mount, t).X_WC, t, &shadowed), 0.005)
        << "t = " << t;
    EXPECT_GT(shadowed, 100) << "t = " << t;
  }
}

}  // namespace
}  // namespace etasim

namespace etasim {
namespace {

// The coarse-to-fine sun sampling against one sun ray per pixel.
TEST(SunSampling, AdaptiveSamplingAgreesWithOneRayPerPixel) {
  const Scenario s = DefaultScenario();
  auto scene = std::make_shared<Scene>(BuildScene(s));
  const DeviceRig rig = MakeDeviceRig(s);
  RayCaster caster(std::make_shared<SceneGeometry>(scene));
  for (double t : {0.0, 6.0}) {
    caster.SetTime(t);
    const Eigen::Isometry3d X_WC = StraightWalk(s, *scene, 0.8, true).Camera(rig.mount, t).X_WC;
    const test::BufferPair r = test::RenderTwice(
        caster, X_WC, [](GeometryPassOptions& o) { o.adaptive_sun = false; },
        [](GeometryPassOptions& o) { o.adaptive_sun = true; });
    const GeometryBuffer &a = r.reference, &b = r.candidate;
    int lit = 0, differ = 0;
    for (size_t p = 0; p < a.size(); ++p) {
      lit += a.sun[p] > 0;
      differ += (a.sun[p] > 0) != (b.sun[p] > 0);
      if (a.sun[p] > 0 && b.sun[p] > 0) {
        EXPECT_FLOAT_EQ(a.sun[p], b.sun[p]);
      }
    }
    EXPECT_GT(lit, 10000) << "the default scenario has sun patches";
    EXPECT_LT(differ, 0.002 * a.size()) << "t = " << t;
  }
}

}  // namespace
}  // namespace etasim
