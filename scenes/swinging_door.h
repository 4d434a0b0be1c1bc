#pragma once
// A door leaf that opens and closes periodically: seed 000's other moving obstacle
// ("human or opening door").

#include "scenes/scene.h"

namespace etasim {

class SwingingDoor final : public Actor {
 public:
  /// `leaf` is the closed leaf in the hinge frame (along +x); X_W_hinge places the hinge;
  /// the leaf turns about +z from 0 to `open` rad and back every `period` s.
  SwingingDoor(InstanceId id, TriangleMesh leaf, MaterialId material, Eigen::Isometry3f X_W_hinge,
               double open, double period, double width);

  double AngleAt(double t) const;
  void PartPoses(double t, std::vector<Eigen::Isometry3f>& X_WP) const override;
  Footprint FootprintAt(double t) const override;

 private:
  Eigen::Isometry3f X_W_hinge_;
  double open_, period_, width_;
};

}  // namespace etasim
