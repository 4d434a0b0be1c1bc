#include "sim/engine/device_rig.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "scenes/input_error.h"
#include "scenes/person.h"
#include "scenes/yaml_reader.h"

namespace etasim {

DeviceRig MakeDeviceRig(const Scenario& s) {
  DeviceRig rig;
  const SensorSpec& spec = s.device.sensor;
  rig.mount = BodyMountOptions::ForKind(BodyMountOptions::KindFromName(spec.mount));
  if (spec.height) rig.mount.height = *spec.height;
  if (spec.pitch) rig.mount.pitch = *spec.pitch;
  rig.rate = spec.rate;
  YamlMap keys(spec.node, s.device.file, "device.sensor");
  for (const auto& k : SharedSensorKeys()) keys.Ignore(k);
  rig.sensor = ReadSensorOptions(spec.model, keys);
  try {
    rig.mount.Validate();
  } catch (const std::invalid_argument& e) {
    ThrowInputError(s.device.file, spec.line, "device.sensor", e.what());
  }
  return rig;
}

StraightWalk::StraightWalk(const Scenario& s, const Scene& scene, double speed, bool walking)
    : start_(s.walker.start[0], s.walker.start[1]),
      speed_(speed),
      walking_(walking),
      floor_(scene.floor) {
  const Eigen::Vector2d goal(s.walker.goal[0], s.walker.goal[1]);
  length_ = (goal - start_).norm();
  dir_ = (goal - start_) / length_;
  stride_ = StrideLength(speed, 1.75);
}

Eigen::Isometry3d StraightWalk::X_WB(double t) const {
  const double s = walking_ ? std::min(speed_ * std::max(0.0, t), length_) : 0.0;
  const Eigen::Vector2d p = start_ + s * dir_;
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(p.x(), p.y(), floor_.HeightAt(p.y()));
  X.rotate(Eigen::AngleAxisd(std::atan2(-dir_.x(), dir_.y()), Eigen::Vector3d::UnitZ()));
  return X;
}

double StraightWalk::Phase(double t) const {
  if (!walking_) return 0.0;
  const double s = std::min(speed_ * std::max(0.0, t), length_);
  return 2 * std::numbers::pi * s / stride_;
}

double StraightWalk::StrideHz(double t) const {
  return walking_ && speed_ * t < length_ ? speed_ / stride_ : 0.0;
}

MountedCamera StraightWalk::Camera(const BodyMountOptions& mount, double t) const {
  return MountCamera(mount, X_WB(t), Phase(t), StrideHz(t));
}

}  // namespace etasim
