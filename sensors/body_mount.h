#pragma once
// Where the camera sits on the body, and how gait shakes it. Body frame B: origin on the floor
// between the feet, x right, y forward (walking direction), z up. Camera frame C: OpenCV.

#include <Eigen/Geometry>
#include <string>

namespace etasim {

struct BodyMountOptions {
  enum class Kind { kBelt, kChest, kHead, kWalker };
  Kind kind = Kind::kBelt;
  /** Camera height above the floor, m. Belt default 1.0: seed 000 requires the ground plane
      0.8-1.2 m below a belt-worn Kinect. @pre 0.1..2.5 */
  double height = 1.0;
  /** Pitch about the camera x axis, rad; negative looks down. @pre -pi/2..pi/2 */
  double pitch = -0.1745;
  /** Camera ahead of the body origin, m (a belt buckle sits ~0.12 m in front of the spine). */
  double forward = 0.12;
  // Gait-induced motion (peak amplitudes). Vertical bounce of the trunk is ~2-5 cm per step
  // (Winter 2009; Zijlstra & Hof 1997 for the pelvis); the head is stabilised in pitch but
  // sways more laterally; a wheeled walker barely moves.
  double bounce = 0.02;         ///< m, vertical, at twice the stride frequency.
  double sway = 0.015;          ///< m, lateral, at the stride frequency.
  double pitch_wobble = 0.026;  ///< rad, at twice the stride frequency.
  double roll_wobble = 0.026;   ///< rad, at the stride frequency.

  /// Defaults of a mount kind: belt (1.0 m, -10 deg), chest (1.3 m, -20 deg),
  /// head (1.65 m, -25 deg, helmet), walker (0.8 m, -35 deg, basket looking down, seed 004).
  static BodyMountOptions ForKind(Kind kind);
  static Kind KindFromName(const std::string& name);  ///< belt | chest | head | walker
  /// Throws std::invalid_argument naming the first bad field.
  void Validate() const;
};

/// Pose and motion of the camera for a body at X_WB, at gait phase `phase` (rad, one stride per
/// 2 pi) when walking with stride frequency `stride_hz` (0 = standing still).
struct MountedCamera {
  Eigen::Isometry3d X_WC;
  Eigen::Vector3d accel_W;  ///< linear acceleration of the camera in the world, m/s^2.
};

MountedCamera MountCamera(const BodyMountOptions& mount, const Eigen::Isometry3d& X_WB,
                          double phase, double stride_hz);

/// X_BC of a camera at rest on the mount: z forward along body y, x right, pitched.
Eigen::Isometry3d MountPose(const BodyMountOptions& mount);

}  // namespace etasim
