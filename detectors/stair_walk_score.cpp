#include "detectors/stair_walk_score.h"

#include <cmath>

#include "scenes/floor_profile.h"

namespace etasim {

StairTruth TrueStairsAhead(const Scenario& s, const Eigen::Isometry3d& X_WC,
                           const PinholeIntrinsics& K) {
  StairTruth t;
  if (!s.corridor) return t;
  const FloorProfile floor = FloorProfile::Build(s.corridor->length, s.stairs, s.file);
  const Eigen::Vector3d c = X_WC.translation();
  for (const auto& f : s.stairs) {
    // scenes/corridor.cpp: going up the first nosing overhangs the first riser (at `at`)
    // towards the walker; going down the upper floor's nosing overhangs beyond `at`.
    const bool up = f.direction == StairsSpec::Direction::kUp;
    const double edge = up ? f.at - f.nosing : f.at + f.nosing;
    if (edge <= c.y() || (t.ahead && edge - c.y() >= t.distance)) continue;
    t = {true, up, edge - c.y(), up, false};
    const double level = floor.HeightAt(f.at - 1e-3), H = c.z() - floor.HeightAt(c.y());
    if (!up) t.treads_visible = f.run - f.rise * t.distance / H >= 0.2 * f.run;
    const Eigen::Vector3d p =
        X_WC.inverse() * Eigen::Vector3d(c.x(), edge, level + (up ? f.rise : 0.0));
    const double v = K.fy * p.y() / p.z() + K.cy;
    t.edge_in_view = p.z() > 0 && v >= 0 && v < K.height - 1;
  }
  return t;
}

void StairWalkScore::Add(const Detections& d, const StairTruth& truth) {
  const bool warned =
      d.warning.cls == Warning::Class::kStairsUp || d.warning.cls == Warning::Class::kStairsDown;
  if (truth.ahead && truth.distance >= min_distance && truth.distance <= max_distance) {
    if (visible_only && !truth.in_sight()) return;
    ++positives;
    if (!warned) return;
    const bool up = d.warning.cls == Warning::Class::kStairsUp;
    if (up != truth.up) {
      ++wrong_direction;
      return;
    }
    ++detected;
    const double e = std::abs(d.warning.distance - truth.distance);
    abs_error_sum += e;
    max_abs_error = std::max(max_abs_error, e);
  } else if (!truth.ahead || truth.distance > max_distance + 1.0) {
    ++negatives;
    false_alarms += warned;
  }
}

std::pair<StairWalkScore, StairWalkScore> StairWalkScore::Pair(double min_distance,
                                                               double max_distance) {
  StairWalkScore all, visible;
  all.min_distance = visible.min_distance = min_distance;
  all.max_distance = visible.max_distance = max_distance;
  visible.visible_only = true;
  return {all, visible};
}

nlohmann::json StairWalkScore::ToJson() const {
  return {{"window_m", {min_distance, max_distance}},
          {"visible_treads_only", visible_only},
          {"positives", positives},
          {"detected", detected},
          {"wrong_direction", wrong_direction},
          {"detection_rate", Rate()},
          {"mean_abs_distance_error_m", MeanAbsError()},
          {"max_abs_distance_error_m", max_abs_error},
          {"negatives", negatives},
          {"false_alarms", false_alarms}};
}

}  // namespace etasim
