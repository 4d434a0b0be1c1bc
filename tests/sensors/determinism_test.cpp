// A frame is a pure function of (scene at t, pose, seed, frame index): same inputs give the
// same bytes whatever the thread count or the order frames are rendered in.
#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include <cstring>

#include "scenes/scenario_loader.h"
#include "sim/engine/device_rig.h"
#include "test_support.h"

namespace etasim {
namespace {

bool SameBytes(const cv::Mat& a, const cv::Mat& b) {
  return a.size == b.size && a.type() == b.type() &&
         std::memcmp(a.data, b.data, a.total() * a.elemSize()) == 0;
}

struct DefaultRig {
  Scenario s = DefaultScenario();
  std::shared_ptr<Scene> scene = std::make_shared<Scene>(BuildScene(s));
  std::shared_ptr<SceneGeometry> geometry = std::make_shared<SceneGeometry>(scene);
  DeviceRig rig = MakeDeviceRig(s);
  Frame Render(uint64_t seed, uint64_t frame, int threads) const {
    Frame f;
    tbb::task_arena arena(threads);
    arena.execute([&] {
      RayCaster caster(geometry);
      const double t = 3.0 + frame * 0.1;
      caster.SetTime(t);
      const StraightWalk body(s, *scene, 0.8, true);
      f = KinectV1(std::get<KinectOptions>(rig.sensor), seed)
              .Capture(caster, body.Camera(rig.mount, t), body.X_WB(t), t, frame);
    });
    return f;
  }
};

TEST(Determinism, SameSeedSameBytesSerialEqualsParallel) {
  const DefaultRig r;
  const Frame a = r.Render(7, 3, 1), b = r.Render(7, 3, 2);
  EXPECT_TRUE(SameBytes(a.observed.depth, b.observed.depth));
  EXPECT_TRUE(SameBytes(a.observed.ir, b.observed.ir));
  EXPECT_TRUE(SameBytes(a.observed.rgb, b.observed.rgb));
  EXPECT_TRUE(SameBytes(a.observed.player, b.observed.player));
  EXPECT_TRUE(SameBytes(a.truth.instance, b.truth.instance));
  EXPECT_EQ(a.observed.accel, b.observed.accel);
}

TEST(Determinism, AnotherSeedGivesOtherNoise) {
  const DefaultRig r;
  const Frame a = r.Render(7, 3, 2), b = r.Render(8, 3, 2);
  int differ = 0, valid = 0;
  for (int i = 0; i < 480 * 640; ++i) {
    const float x = a.observed.depth.ptr<float>()[i], y = b.observed.depth.ptr<float>()[i];
    if (std::isfinite(x) || std::isfinite(y)) ++valid, differ += !(x == y);
  }
  EXPECT_GT(differ, valid / 10);
  EXPECT_TRUE(SameBytes(a.truth.depth, b.truth.depth)) << "ground truth has no noise";
}

TEST(Determinism, FramesDoNotDependOnRenderOrder) {
  const DefaultRig r;
  const Frame f2_first = r.Render(7, 2, 2);
  (void)r.Render(7, 0, 2);
  (void)r.Render(7, 1, 2);
  const Frame f2_last = r.Render(7, 2, 2);
  EXPECT_TRUE(SameBytes(f2_first.observed.depth, f2_last.observed.depth));
  const Frame f1 = r.Render(7, 1, 2);
  EXPECT_FALSE(SameBytes(f1.observed.depth, f2_last.observed.depth))
      << "each frame has its own noise";
}

}  // namespace
}  // namespace etasim
