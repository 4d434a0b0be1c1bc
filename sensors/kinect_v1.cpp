#include "sensors/kinect_v1.h"

#include <cmath>

#include "sensors/player_mask.h"
#include "sensors/rgb_shader.h"

namespace etasim {
KinectV1::KinectV1(KinectOptions options, uint64_t seed) : options_(std::move(options)), seed_(seed) {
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

void KinectV1::CastGeometry(const RayCaster& caster, const Eigen::Isometry3d& X_WC, GeometryBuffer& g) const {
  RunGeometryPass(caster, *rays_, X_WC, geometry_options(), g);
}

Frame KinectV1::Capture(const RayCaster& caster, const MountedCamera& camera, const Eigen::Isometry3d& X_WB, double t,
                        uint64_t frame_index) const {
  // One buffer per thread, reused: allocating (and zero-filling) its ~4 MB every frame cost
  // more than some of the stages that fill it. Every pass overwrites what it reads.
  thread_local GeometryBuffer g;
  CastGeometry(caster, camera.X_WC, g);
  Frame f;
  SensorFrame& obs = f.observed;
  obs.index = frame_index;
  obs.timestamp = t;
  obs.intrinsics = options_.intrinsics;
  ApplyKinectDepthModel(g, caster.scene().materials, options_, StreamFor(frame_index, "kinect_v1/depth"), obs.depth,
                        options_.render_ir ? &obs.ir : nullptr);
  if (options_.render_rgb) ShadeRgb(g, caster.scene(), *rays_, camera.X_WC, StreamFor(frame_index, "kinect_v1/rgb"), obs.rgb);
  if (options_.render_player) {
    PlayerMaskOptions pm{options_.player_max_range, options_.player_edge_miss, options_.player_min_pixels};
    ComputePlayerMask(g, caster.scene(), obs.depth, pm, StreamFor(frame_index, "kinect_v1/player"), obs.player);
  }
  // Accelerometer: gravity minus the camera's own acceleration, in the camera frame.
  const Eigen::Vector3d g_W(0, 0, -9.81);
  const Eigen::Matrix3d R_CW = camera.X_WC.linear().transpose();
  const CounterRng acc = StreamFor(frame_index, "kinect_v1/accel");
  obs.accel = R_CW * (g_W - camera.accel_W) +
              options_.accel_noise * Eigen::Vector3d(acc.Gaussian(0), acc.Gaussian(1), acc.Gaussian(2));

  GroundTruth& gt = f.truth;
  const int w = g.width, h = g.height;
  gt.depth = cv::Mat(h, w, CV_32F, g.gt_depth.data()).clone();
  gt.instance = cv::Mat(h, w, CV_16U, g.instance.data()).clone();
  gt.cls = cv::Mat(h, w, CV_8U, g.cls.data()).clone();
  static_assert(sizeof(Eigen::Vector3f) == 3 * sizeof(float), "normal_C must be packed xyz floats");
  gt.normal = cv::Mat(h, w, CV_32FC3, g.normal_C.data()).clone();
  gt.X_WC = camera.X_WC;
  gt.X_WB = X_WB;
  return f;
}

}  // namespace etasim
