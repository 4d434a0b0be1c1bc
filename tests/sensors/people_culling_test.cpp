// Primary packets skip the people query outside the image rectangle of the people's box: the
// geometry buffer must be the same, byte for byte, as when every packet queries them.
#include <gtest/gtest.h>

#include "sensors/geometry_buffer.h"
#include "test_support.h"

namespace etasim {
namespace {

// Renders with and without culling; returns the pixels showing the person (to show the test
// looked at one) and expects every array to be identical.
int CompareCulling(const std::shared_ptr<Scene>& scene, InstanceId person, double t,
                   const Eigen::Isometry3d& X_WC) {
  RayCaster caster(std::make_shared<SceneGeometry>(scene));
  caster.SetTime(t);
  const test::BufferPair r = test::RenderTwice(
      caster, X_WC, [](GeometryPassOptions& o) { o.cull_people = false; },
      [](GeometryPassOptions& o) { o.cull_people = true; });
  test::ExpectSameBuffers(r, "with culling");
  int shown = 0;
  for (InstanceId id : r.reference.instance) shown += id == person;
  return shown;
}

TEST(PeopleCulling, APersonInViewIsRenderedAsWithoutCulling) {
  auto scene = test::WallScene(6.0);
  const InstanceId person = test::AddWalkingPerson(*scene, 2.0, 5.0, 1.0);
  // The person walks away from the camera: near (filling much of the image), then far (small).
  for (double t : {0.0, 1.0, 2.5}) {
    const int shown = CompareCulling(scene, person, t, test::CameraLookingForward(1.0));
    EXPECT_GT(shown, 500) << "t = " << t;
  }
}

TEST(PeopleCulling, APersonBesideOrBehindTheCameraIsRenderedAsWithoutCulling) {
  auto scene = test::WallScene(6.0);
  const InstanceId person = test::AddWalkingPerson(*scene, -0.5, 5.0, 1.0);
  // At t = 0 the person stands right of a camera 0.4 m to its left, turned towards it: its box
  // reaches behind the camera plane while its front is in view at the edge of the image.
  const Eigen::Isometry3d beside = Eigen::Translation3d(-0.4, -0.55, 0) *
                                   Eigen::AngleAxisd(-0.6, Eigen::Vector3d::UnitZ()) *
                                   test::CameraLookingForward(1.0);
  EXPECT_GT(CompareCulling(scene, person, 0.0, beside), 200);
  // Turned away (the person entirely behind), and looking along the path as it walks off.
  const Eigen::Isometry3d away =
      Eigen::AngleAxisd(3.1416, Eigen::Vector3d::UnitZ()) * test::CameraLookingForward(1.0);
  EXPECT_EQ(CompareCulling(scene, person, 2.0, away), 0);
  EXPECT_GT(CompareCulling(scene, person, 1.5, test::CameraLookingForward(1.0)), 100);
}

}  // namespace
}  // namespace etasim
