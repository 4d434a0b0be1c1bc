#pragma once
// A walking person: an articulated body (head, torso, arms, legs) that follows a polyline at
// its speed from its start time, with a walking cycle tied to the distance travelled.

#include "scenes/scene.h"

namespace etasim {

/// Body dimensions for a 1.75 m adult (scaled with height), from anthropometric tables
/// (Winter, "Biomechanics and Motor Control of Human Movement", segment lengths as fractions
/// of height: thigh 0.245 H, shank 0.246 H, upper arm 0.186 H, forearm+hand 0.254 H).
/// Stride length (m per gait cycle, two steps) at walking speed v (m/s) for body height H (m):
/// ~1.4 m at 1.3 m/s for 1.75 m (Grieve & Gear 1966 speed-stride relation, linearised).
double StrideLength(double speed, double height);

class Person final : public Actor {
 public:
  Person(InstanceId id, const PersonSpec& spec, const FloorProfile& floor, MaterialId skin,
         MaterialId shirt, MaterialId trousers);

  void PartPoses(double t, std::vector<Eigen::Isometry3f>& X_WP) const override;
  Footprint FootprintAt(double t) const override;

  /// Position on the floor (x, y) and heading (rad, atan2 convention of PlanarPose) at time t.
  Eigen::Vector3d PlanarStateAt(double t) const;
  /// Distance walked along the path at time t.
  double DistanceAt(double t) const;
  const PersonSpec& spec() const { return spec_; }

 private:
  PersonSpec spec_;
  FloorProfile floor_;              ///< a copy: the scene that built the person may move
  std::vector<double> cumulative_;  ///< path length at each vertex.
  double total_length_ = 0.0;
  double stride_ = 1.4;  ///< m per gait cycle.
};

}  // namespace etasim
