#include "detectors/obstacle_fusion.h"

#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>

namespace etasim {

DetectedObstacle MakeObstacle(const std::vector<Eigen::Vector3f>& points_C, const UserFrame& frame,
                              const cv::Mat& mask, bool moving) {
  DetectedObstacle o;
  o.moving = moving;
  o.points = int(points_C.size());
  o.box_min = Eigen::Vector3f::Constant(std::numeric_limits<float>::max());
  o.box_max = Eigen::Vector3f::Constant(-std::numeric_limits<float>::max());
  double best = std::numeric_limits<double>::infinity();
  for (const auto& p : points_C) {
    const Eigen::Vector3f g = frame.ToG(p);
    o.box_min = o.box_min.cwiseMin(g);
    o.box_max = o.box_max.cwiseMax(g);
    const double horizontal = std::hypot(g.x(), g.z());
    if (horizontal < best) {
      best = horizontal;
      o.bearing = std::atan2(g.x(), g.z());
    }
  }
  o.distance = std::isfinite(best) ? best : 0.0;
  o.mask = mask;
  o.rect = cv::boundingRect(mask);
  return o;
}

double BottomHeight(const DetectedObstacle& o, double ground_height, int image_rows) {
  if (o.rect.y + o.rect.height >= image_rows - 2) return 0.0;
  return std::max(0.0, ground_height - double(o.box_max.y()));  // y_G points down from the sensor
}

Warning FuseWarning(const Detections& d, const WarningOptions& opt) {
  struct Candidate {
    double distance;
    int priority;  // lower wins a tie
    Warning::Class cls;
    Warning::Direction direction;
    bool head_height = false;
  };
  std::vector<Candidate> c;
  for (const auto& o : d.obstacles)
    c.push_back({o.distance, o.moving ? 2 : 3,
                 o.moving ? Warning::Class::kMoving : Warning::Class::kStationary,
                 opt.DirectionOf(o.box_min.x(), o.box_max.x()),
                 o.bottom_height >= opt.head_height_min});
  if (d.drop) c.push_back({d.drop->distance, 0, Warning::Class::kDrop, Warning::Direction::kFront});
  if (d.stairs)
    c.push_back({d.stairs->distance, d.stairs->up ? 4 : 1,
                 d.stairs->up ? Warning::Class::kStairsUp : Warning::Class::kStairsDown,
                 Warning::Direction::kFront});
  if (d.blocked_at)
    c.push_back({*d.blocked_at, 5, Warning::Class::kBlocked, Warning::Direction::kFront});
  Warning w;
  const Candidate* best = nullptr;
  constexpr double kTie = 0.05;  // m: closer than this counts as the same distance
  for (const auto& k : c) {
    if (k.distance > opt.far_max) continue;
    if (!best || k.distance < best->distance - kTie ||
        (std::abs(k.distance - best->distance) <= kTie && k.priority < best->priority))
      best = &k;
  }
  if (!best) return w;
  w.cls = best->cls;
  w.direction = best->direction;
  w.distance = best->distance;
  w.level = opt.LevelOf(best->distance);
  w.head_height = best->head_height;
  return w;
}

}  // namespace etasim
