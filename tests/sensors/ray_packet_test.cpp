// Every packet etasim hands Embree has all 16 lanes written (sensors/ray_packet.h). With packet
// checking on, new packets are poisoned with NaN and every 16-wide query checks each lane, so
// a fill site that leaves a lane unwritten throws here on any CPU. The renders run on the
// baseline (AVX2) path where the CPU has it: there Embree itself reads inactive lanes.
#include "sensors/ray_packet.h"

#include <gtest/gtest.h>

#include <limits>

#include "scenes/isa_path.h"
#include "scenes/scenario_loader.h"
#include "sim/engine/device_rig.h"
#include "test_support.h"

namespace etasim {
namespace {

class PacketChecks : public ::testing::Test {
 protected:
  void SetUp() override {
    saved_ = ActiveIsa();
    if (CpuIsa() >= IsaPath::kAvx2) SetActiveIsa(IsaPath::kAvx2);
    CheckPackets(true);
  }
  void TearDown() override {
    CheckPackets(false);
    SetActiveIsa(saved_);
  }
  IsaPath saved_ = IsaPath::kSse2;
};

TEST_F(PacketChecks, AnUnwrittenLaneIsCaught) {
  alignas(64) RTCRay16 r;
  PoisonPacket(r);
  alignas(64) int valid[16];
  for (int i = 0; i < 16; ++i) valid[i] = i < 5 ? -1 : 0;
  for (int i = 0; i < 5; ++i) {
    r.org_x[i] = r.org_y[i] = r.org_z[i] = 0, r.dir_x[i] = r.dir_y[i] = 0, r.dir_z[i] = 1;
    r.tnear[i] = 0, r.tfar[i] = 10, r.mask[i] = 1, r.time[i] = 0;
  }
  EXPECT_TRUE(Contains(PacketProblem(valid, r), "lane 5: inactive but not written"));
  for (int i = 5; i < 16; ++i) SetInactiveLane(r, i);
  EXPECT_EQ(PacketProblem(valid, r), "");
  r.tnear[2] = std::numeric_limits<float>::quiet_NaN();
  EXPECT_TRUE(Contains(PacketProblem(valid, r), "lane 2: active with tnear"));
  // And the ray caster refuses such a packet before Embree sees it.
  auto scene = test::WallScene(2.0);
  RayCaster caster(std::make_shared<SceneGeometry>(scene, 1));
  EXPECT_THROW(caster.Occluded16(valid, r), std::logic_error);
}

// The default corridor has everything every fill site handles: sun (adaptive and per pixel),
// glass, projector shadows as rays and epipolar, a person; an image size that is no multiple
// of the 4x4 tile puts inactive lanes into the primary packets too.
TEST_F(PacketChecks, EveryFillSiteWritesEveryLane) {
  const test::DefaultCorridor d;
  const DeviceRig& rig = d.rig;
  const StraightWalk& body = d.body;
  RayCaster caster(std::make_shared<SceneGeometry>(d.scene, 1));
  for (const bool odd_size : {false, true}) {
    KinectOptions o = std::get<KinectOptions>(rig.sensor);
    if (odd_size)
      o.intrinsics.width = 322, o.intrinsics.height = 242, o.intrinsics.cx = 161,
      o.intrinsics.cy = 121;
    const KinectV1 kinect(o, 1);
    for (double t : {3.0, 9.0}) {
      caster.SetTime(t);
      const MountedCamera cam = body.Camera(rig.mount, t);
      EXPECT_NO_THROW((void)kinect.Capture(caster, cam, body.X_WB(t), t, 0)) << "t = " << t;
      GeometryBuffer g;
      for (int variant = 0; variant < 3; ++variant) {
        GeometryPassOptions opt = kinect.geometry_options();
        if (variant == 1) opt.shadows = GeometryPassOptions::Shadows::kRays;
        if (variant == 2) opt.adaptive_sun = false;
        EXPECT_NO_THROW(RunGeometryPass(caster, kinect.rays(), cam.X_WC, opt, g))
            << "variant " << variant;
      }
      std::vector<float> raw;
      EXPECT_NO_THROW(
          RunRawCast(caster, kinect.rays(), cam.X_WC, kinect.geometry_options().projector_C, raw));
    }
  }
}

}  // namespace
}  // namespace etasim
