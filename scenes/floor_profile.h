#pragma once
// Height of the walking surface along the corridor: flat floors joined by stair flights.
// Geometry, walkers (falls) and evaluation (where is "down") all read the same profile.

#include <vector>

#include "scenes/scenario.h"

namespace etasim {

class FloorProfile {
 public:
  /// A horizontal strip of walking surface between y0 and y1 at height z.
  struct Strip {
    double y0, y1, z;
    bool stair_tread;  ///< true for the treads of a flight, false for floor.
  };

  FloorProfile() = default;
  /// Validates that flights fit in the corridor and do not overlap (InputError otherwise).
  static FloorProfile Build(double length, const std::vector<StairsSpec>& stairs,
                            const std::string& file);

  /// Walking surface height at y (clamped to the corridor).
  double HeightAt(double y) const;
  const std::vector<Strip>& strips() const { return strips_; }
  double min_level() const { return min_level_; }
  double max_level() const { return max_level_; }

 private:
  std::vector<Strip> strips_;  ///< sorted by y, contiguous over [0, length].
  double min_level_ = 0.0, max_level_ = 0.0;
};

}  // namespace etasim
