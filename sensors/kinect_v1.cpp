#include "sensors/kinect_v1.h"

#include <cmath>

#include "sensors/accelerometer.h"
#include "sensors/player_mask.h"
#include "sensors/rgb_shader.h"

namespace etasim {
KinectV1::KinectV1(KinectOptions options, uint64_t seed)
    : options_(std::move(options)), seed_(seed) {
  options_.Validate();
  rays_ = std::make_shared<CameraRays>(options_.intrinsics);
}

GeometryPassOptions KinectV1::geometry_options() const {
  GeometryPassOptions g;
  g.projector_C = Eigen::Vector3d(options_.baseline, 0, 0);
  if (!options_.render_ir) {
    // Without an IR image the sun matters only where depth can be decoded.
    g.sun_min_depth = static_cast<float>(options_.min_range);
    g.sun_max_depth = static_cast<float>(options_.max_range);
  }
  return g;
}

CounterRng KinectV1::StreamFor(uint64_t frame_index, const char* channel) const {
  return CounterRng(seed_, HashString(channel), frame_index);
}

void KinectV1::CastGeometry(const RayCaster& caster, const Eigen::Isometry3d& X_WC,
                            GeometryBuffer& g) const {
  RunGeometryPass(caster, *rays_, X_WC, geometry_options(), g);
}

Frame KinectV1::Capture(const RayCaster& caster, const MountedCamera& camera,
                        const Eigen::Isometry3d& X_WB, double t, uint64_t frame_index) const {
  // One buffer per thread, reused: allocating (and zero-filling) its ~4 MB every frame cost
  // more than some of the stages that fill it. Every pass overwrites what it reads.
  thread_local GeometryBuffer g;
  CastGeometry(caster, camera.X_WC, g);
  Frame f;
  SensorFrame& obs = f.observed;
  obs.index = frame_index;
  obs.timestamp = t;
  obs.intrinsics = options_.intrinsics;
  ApplyKinectDepthModel(g, caster.scene().materials, options_,
                        StreamFor(frame_index, "kinect_v1/depth"), obs.depth,
                        options_.render_ir ? &obs.ir : nullptr);
  if (options_.render_rgb)
    ShadeRgb(g, caster.scene(), *rays_, camera.X_WC, StreamFor(frame_index, "kinect_v1/rgb"),
             obs.rgb);
  if (options_.render_player) {
    PlayerMaskOptions pm{options_.player_max_range, options_.player_edge_miss,
                         options_.player_min_pixels};
    ComputePlayerMask(g, caster.scene(), obs.depth, pm, StreamFor(frame_index, "kinect_v1/player"),
                      obs.player);
  }
  obs.accel =
      AccelerometerReading(camera, options_.accel_noise, StreamFor(frame_index, "kinect_v1/accel"));

  GroundTruth& gt = f.truth;
  CopyTruth(g, gt);
  gt.X_WC = camera.X_WC;
  gt.X_WB = X_WB;
  return f;
}

}  // namespace etasim
