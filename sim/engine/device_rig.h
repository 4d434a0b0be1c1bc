#pragma once
// From a scenario to a working device: sensor options, mount, rate, and the body that carries
// it for `render` and `detect` (standing at walker.start facing walker.goal, or walking there).

#include <Eigen/Geometry>
#include <memory>

#include "scenes/scenario.h"
#include "scenes/scene.h"
#include "sensors/body_mount.h"
#include "sensors/sensor_registry.h"

namespace etasim {

struct DeviceRig {
  SensorOptions sensor;  ///< the model's options (sensors/sensor_registry.h)
  BodyMountOptions mount;
  double rate = 10.0;  ///< Hz
};

/// Validated rig of the scenario's `device.sensor` (InputError at the key on bad values).
DeviceRig MakeDeviceRig(const Scenario& scenario);

/// A body that stands at `start` facing `goal`, or walks the straight line at `speed`.
class StraightWalk {
 public:
  StraightWalk(const Scenario& scenario, const Scene& scene, double speed, bool walking);
  Eigen::Isometry3d X_WB(double t) const;
  /// Gait phase (rad) and stride frequency (Hz, 0 when standing) at t.
  double Phase(double t) const;
  double StrideHz(double t) const;
  /// Camera pose and motion at t.
  MountedCamera Camera(const BodyMountOptions& mount, double t) const;

 private:
  Eigen::Vector2d start_, dir_;
  double length_, speed_, stride_;
  bool walking_;
  FloorProfile floor_;
};

}  // namespace etasim
