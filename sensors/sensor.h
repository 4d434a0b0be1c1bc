#pragma once
// Interface of the device's sensors: a pure function of (scene at t, camera pose, seed, frame
// index). Models are built by name through sensors/sensor_registry.h, never directly.

#include <cstdint>
#include <string_view>

#include "sensors/body_mount.h"
#include "sensors/ray_caster.h"
#include "sensors/sensor_channels.h"
#include "sensors/sensor_frame.h"

namespace etasim {

class Sensor {
 public:
  virtual ~Sensor() = default;
  virtual std::string_view name() const = 0;
  /// Of the camera the frame's images are registered to (a stereo pair's left camera).
  virtual const PinholeIntrinsics& intrinsics() const = 0;
  virtual SensorChannels channels() const = 0;
  /// The frame seen from `camera` at time t. `caster` must already be posed at t (SetTime).
  /// Identical inputs give identical bytes, whatever the number of threads.
  virtual Frame Capture(const RayCaster& caster, const MountedCamera& camera,
                        const Eigen::Isometry3d& X_WB, double t, uint64_t frame_index) const = 0;
};

}  // namespace etasim
