// The AVX-512 kernel for static tiles (sensors/static_tile_avx512.h) must write the same bytes
// as the scalar lane loop, in every array of the geometry buffer, on a scene with everything
// the kernel hands back to the loop: image edges, glass (the corridor's windows), a person,
// stairs, and the sun preparation of both.
#include <gtest/gtest.h>

#include "scenes/scenario_loader.h"
#include "sensors/geometry_buffer.h"
#include "sensors/static_tile_avx512.h"
#include "test_support.h"

namespace etasim {
namespace {

Eigen::Isometry3d Standing(double x, double y, double yaw, double pitch) {
  return Eigen::Translation3d(x, y, 0) * Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
         test::CameraLookingForward(1.0, pitch);
}

TEST(StaticTile, TheKernelWritesWhatTheScalarLoopWrites) {
  if (!StaticTileKernelAvailable()) {
    GTEST_SKIP() << "this CPU has no AVX-512: only the scalar loop runs";
  }
  auto scene = std::make_shared<Scene>(BuildScene(DefaultScenario()));
  RayCaster caster(std::make_shared<SceneGeometry>(scene));
  // The person walks from y = 20 towards the start from t = 3 s; at t = 10 s it is near y = 11.
  caster.SetTime(10.0);
  struct View {
    const char* name;
    Eigen::Isometry3d X_WC;
    double min_glass_pixels;  // how much of the window the view must show
  };
  const View views[] = {
      {"down the corridor at the person", Standing(0.0, 6.0, 0.0, -0.17), 0},
      {"at the sunlit windows", Standing(0.6, 8.0, 1.2, -0.1), 2000},
      {"at the stairs", Standing(0.0, 21.5, 0.0, -0.5), 0},
      {"at the floor, pitched down", Standing(-0.3, 3.0, -0.4, -0.8), 0},
  };
  const auto reference = [](GeometryPassOptions& o) { o.simd_tiles = false; };
  const auto candidate = [](GeometryPassOptions& o) { o.simd_tiles = true; };
  for (const View& v : views) {
    const test::BufferPair r = test::RenderTwice(caster, v.X_WC, reference, candidate);
    test::ExpectSameBuffers(r, std::string("looking ") + v.name);
    // The view shows what it is meant to (a test of the kernel, not of an empty image).
    int surfaces = 0, sunlit = 0, glass = 0;
    for (size_t p = 0; p < r.reference.size(); ++p) {
      surfaces += r.reference.range[p] > 0;
      sunlit += r.reference.sun[p] > 0;
      glass += scene->materials.at(r.reference.gt_material[p]).IsGlass();
    }
    EXPECT_GT(surfaces, int(r.reference.size() / 2)) << v.name;
    EXPECT_GE(glass, v.min_glass_pixels) << v.name;
    if (v.min_glass_pixels > 0) {
      EXPECT_GT(sunlit, 100) << v.name;
    }
  }
}

}  // namespace
}  // namespace etasim
