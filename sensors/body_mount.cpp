#include "sensors/body_mount.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace etasim {

BodyMountOptions BodyMountOptions::ForKind(Kind kind) {
  BodyMountOptions m;
  m.kind = kind;
  constexpr double deg = std::numbers::pi / 180;
  switch (kind) {
    case Kind::kBelt:
      break;
    case Kind::kChest:
      m.height = 1.3, m.pitch = -20 * deg, m.forward = 0.15, m.bounce = 0.025, m.sway = 0.02;
      break;
    case Kind::kHead:
      m.height = 1.65, m.pitch = -25 * deg, m.forward = 0.1, m.bounce = 0.03, m.sway = 0.025;
      m.pitch_wobble = 0.035, m.roll_wobble = 0.03;
      break;
    case Kind::kWalker:
      m.height = 0.8, m.pitch = -35 * deg, m.forward = 0.5, m.bounce = 0.004, m.sway = 0.0;
      m.pitch_wobble = 0.005, m.roll_wobble = 0.004;
      break;
  }
  return m;
}

BodyMountOptions::Kind BodyMountOptions::KindFromName(const std::string& name) {
  if (name == "belt") return Kind::kBelt;
  if (name == "chest") return Kind::kChest;
  if (name == "head") return Kind::kHead;
  if (name == "walker") return Kind::kWalker;
  throw std::invalid_argument("mount '" + name + "' is not one of belt, chest, head, walker");
}

void BodyMountOptions::Validate() const {
  auto check = [](bool ok, const char* name, double v, const char* allowed) {
    if (!ok)
      throw std::invalid_argument(std::string(name) + " = " + std::to_string(v) + " (allowed " +
                                  allowed + ")");
  };
  check(std::isfinite(height) && height >= 0.1 && height <= 2.5, "height", height, "0.1..2.5 m");
  check(std::isfinite(pitch) && std::abs(pitch) <= std::numbers::pi / 2, "pitch", pitch,
        "-pi/2..pi/2 rad");
  check(std::isfinite(forward) && std::abs(forward) <= 1.0, "forward", forward, "-1..1 m");
  check(bounce >= 0 && bounce <= 0.2, "bounce", bounce, "0..0.2 m");
  check(sway >= 0 && sway <= 0.2, "sway", sway, "0..0.2 m");
  check(pitch_wobble >= 0 && pitch_wobble <= 0.3, "pitch_wobble", pitch_wobble, "0..0.3 rad");
  check(roll_wobble >= 0 && roll_wobble <= 0.3, "roll_wobble", roll_wobble, "0..0.3 rad");
}

Eigen::Isometry3d MountPose(const BodyMountOptions& m) {
  // Camera axes in body coordinates at zero pitch: x_C = x_B, y_C = -z_B, z_C = y_B.
  Eigen::Matrix3d R_BC0;
  R_BC0.col(0) = Eigen::Vector3d::UnitX();
  R_BC0.col(1) = -Eigen::Vector3d::UnitZ();
  R_BC0.col(2) = Eigen::Vector3d::UnitY();
  // Rotation by +pitch about camera x turns z_C towards -y_C (up): negative pitch looks down.
  const Eigen::Matrix3d R_pitch =
      Eigen::AngleAxisd(m.pitch, Eigen::Vector3d::UnitX()).toRotationMatrix();
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = R_BC0 * R_pitch;
  X.translation() = Eigen::Vector3d(0, m.forward, m.height);
  return X;
}

MountedCamera MountCamera(const BodyMountOptions& m, const Eigen::Isometry3d& X_WB, double phase,
                          double stride_hz) {
  const bool walking = stride_hz > 0;
  const double a = walking ? 1.0 : 0.0;
  // Bounce and pitch follow each step (two per stride); sway and roll follow the stride.
  const double z = a * m.bounce * std::cos(2 * phase);
  const double x = a * m.sway * std::sin(phase);
  const double pitch = a * m.pitch_wobble * std::sin(2 * phase);
  const double roll = a * m.roll_wobble * std::sin(phase);
  BodyMountOptions shaken = m;
  shaken.pitch += pitch;
  Eigen::Isometry3d X_BC = MountPose(shaken);
  X_BC.translation() += Eigen::Vector3d(x, 0, z);
  X_BC.linear() =
      Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitY()).toRotationMatrix() * X_BC.linear();
  MountedCamera out;
  out.X_WC = X_WB * X_BC;
  const double w = 2 * std::numbers::pi * stride_hz;  // rad/s of the phase
  // Second derivatives of the offsets above, in the body frame, rotated to world.
  const Eigen::Vector3d acc_B(-a * m.sway * w * w * std::sin(phase), 0,
                              -a * m.bounce * 4 * w * w * std::cos(2 * phase));
  out.accel_W = X_WB.linear() * acc_B;
  return out;
}

}  // namespace etasim
