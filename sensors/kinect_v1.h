#pragma once
// Microsoft Kinect v1 (structured light): depth with the device's failure modes, IR, RGB,
// accelerometer and player mask. The model is documented in sensors/README.md.

#include <memory>

#include "sensors/camera_rays.h"
#include "sensors/geometry_buffer.h"
#include "sensors/kinect_depth_model.h"
#include "sensors/kinect_options.h"
#include "sensors/sensor.h"

namespace etasim {

class KinectV1 final : public Sensor {
 public:
  /// Validates `options` (std::invalid_argument naming the bad field). `seed` keys all noise.
  KinectV1(KinectOptions options, uint64_t seed);

  std::string_view name() const override { return "kinect_v1"; }
  const PinholeIntrinsics& intrinsics() const override { return options_.intrinsics; }
  SensorChannels channels() const override { return options_.Channels(); }
  const KinectOptions& options() const { return options_; }

  Frame Capture(const RayCaster& caster, const MountedCamera& camera, const Eigen::Isometry3d& X_WB,
                double t, uint64_t frame_index) const override;

  /// The same frame split in its stages, for tests and benchmarks: clean geometry first,
  /// then the observation of it.
  void CastGeometry(const RayCaster& caster, const Eigen::Isometry3d& X_WC,
                    GeometryBuffer& g) const;
  GeometryPassOptions geometry_options() const;
  const CameraRays& rays() const { return *rays_; }
  CounterRng StreamFor(uint64_t frame_index, const char* channel) const;

 private:
  KinectOptions options_;
  uint64_t seed_;
  std::shared_ptr<const CameraRays> rays_;
};

}  // namespace etasim
