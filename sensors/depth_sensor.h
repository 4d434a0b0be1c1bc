#pragma once
// Interface of depth sensors: a pure function of (scene at t, camera pose, seed, frame index).

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>

#include "sensors/body_mount.h"
#include "sensors/ray_caster.h"
#include "sensors/sensor_frame.h"

namespace etasim {

class DepthSensor {
 public:
  virtual ~DepthSensor() = default;
  virtual std::string_view name() const = 0;
  virtual const PinholeIntrinsics& intrinsics() const = 0;
  /// The frame seen from `camera` at time t. `caster` must already be posed at t (SetTime).
  /// Identical inputs give identical bytes, whatever the number of threads.
  virtual Frame Capture(const RayCaster& caster, const MountedCamera& camera, const Eigen::Isometry3d& X_WB,
                        double t, uint64_t frame_index) const = 0;
};

}  // namespace etasim
