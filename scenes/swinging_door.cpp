#include "scenes/swinging_door.h"

#include <cmath>
#include <numbers>

namespace etasim {

SwingingDoor::SwingingDoor(InstanceId id, TriangleMesh leaf, MaterialId material,
                           Eigen::Isometry3f X_W_hinge, double open, double period, double width)
    : Actor(id, SemanticClass::kDoor),
      X_W_hinge_(X_W_hinge),
      open_(open),
      period_(period),
      width_(width) {
  parts_.push_back({"leaf", std::move(leaf), material});
}

double SwingingDoor::AngleAt(double t) const {
  return open_ * 0.5 * (1.0 - std::cos(2.0 * std::numbers::pi * t / period_));
}

void SwingingDoor::PartPoses(double t, std::vector<Eigen::Isometry3f>& X_WP) const {
  X_WP.assign(1, X_W_hinge_ * Eigen::Isometry3f(
                                  Eigen::AngleAxisf(float(AngleAt(t)), Eigen::Vector3f::UnitZ())));
}

Footprint SwingingDoor::FootprintAt(double t) const {
  // The leaf's midpoint with half its width: a coarse disc; trials use the mesh for contact.
  const Eigen::Isometry3f X = X_W_hinge_ * Eigen::Isometry3f(Eigen::AngleAxisf(
                                               float(AngleAt(t)), Eigen::Vector3f::UnitZ()));
  const Eigen::Vector3f mid = X * Eigen::Vector3f(float(width_ / 2), 0, 0);
  Footprint f;
  f.center = mid.head<2>().cast<double>();
  f.radius = width_ / 2;
  f.bottom = X.translation().z();
  f.top = f.bottom + 2.0;
  return f;
}

}  // namespace etasim
