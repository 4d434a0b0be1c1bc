#pragma once
// What distance seed 004's two walker detectors report (detectors/walker_depth_column.h,
// walker_pointcloud.h). Seed 004 prints raw depth in its Table I: approach 1 the averaged
// depth value of the column (section IV-B), approach 2 "the minimum z value, which we consider
// to be the distance" (section IV-C), both along the optical axis of a camera "angled towards
// the floor" (section III). etasim's warnings carry the horizontal distance from the sensor
// (detectors/warning.h), which the walker acts on; `camera_z` reports what the seed's software
// printed, so Table I can be compared like for like (`etasim reproduce detection`).
//
// On a tilted camera the nearest camera z of an obstacle is where it is highest in view: the top
// image row on a wall (short of the horizontal distance), the nosing of a flight's first riser
// (beyond it, being low). Table I's errors have one sign per approach for wall, stairwell and
// item, and its approaches differ by 10-15 cm on the same obstacles, which the two algorithms
// as described do not do on one set-up (here they agree within about 1 cm); the seed gives
// neither its camera's pitch and height nor the point its tape measured from, so its figure is
// not reproduced by fitting them (tests/detectors/walker_detectors_test.cpp WalkerBiasShape).

#include <string>
#include <utility>
#include <vector>

namespace etasim {

enum class WalkerDistance {
  kHorizontal,  ///< horizontal distance from the sensor, gravity from the accelerometer
  kCameraZ,     ///< depth along the tilted optical axis, as seed 004 prints it
};

/// The option values, as `distance:` takes them.
inline std::vector<std::pair<std::string, WalkerDistance>> WalkerDistanceNames() {
  return {{"horizontal", WalkerDistance::kHorizontal}, {"camera_z", WalkerDistance::kCameraZ}};
}

}  // namespace etasim
