#pragma once
// What a detector reports for one frame (docs/ARCHITECTURE.md §5). Geometry is given in the
// gravity-aligned user frame G: origin at the sensor, y_G down along gravity, z_G forward
// (the optical axis made horizontal), x_G right. Image quantities are at full resolution.

#include <Eigen/Core>
#include <map>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "detectors/warning.h"

namespace etasim {

struct DetectedObstacle {
  bool moving = false;               ///< a person (player mask) or other moving thing
  Eigen::Vector3f box_min{0, 0, 0};  ///< axis-aligned box in G, m
  Eigen::Vector3f box_max{0, 0, 0};
  double distance = 0.0;       ///< m, horizontal (x_G, z_G) distance of its nearest point
  double bearing = 0.0;        ///< rad, atan2(x_G, z_G) of that point; + is to the right
  cv::Rect rect;               ///< bounding rectangle in the image
  cv::Mat mask;                ///< CV_8U, 255 on its pixels (full resolution)
  int points = 0;              ///< at the detector's processing resolution
  double bottom_height = 0.0;  ///< m above the floor of its lowest point
};

struct DetectedPlane {
  enum class Kind { kGround, kWall, kCeiling, kHorizontal, kOther };
  Kind kind = Kind::kOther;
  Eigen::Vector4f coefficients_C{0, 0, 1, 0};  ///< n . x + d = 0 in the camera frame, |n| = 1
  Eigen::Vector3f normal_G{0, -1, 0};          ///< unit normal in G, oriented towards the sensor
  double height = 0.0;  ///< m, signed height of the plane below the sensor (ground: ~1 m)
  int inliers = 0;
};

struct DetectedStairs {
  bool up = false;
  double distance = 0.0;  ///< m to the first step edge
  int steps = 0;          ///< distinct step levels seen
  double rise = 0.0;      ///< m, median rise between levels
};

struct DetectedDrop {
  double distance = 0.0;  ///< m to where the walking surface ends
  double depth = 0.0;     ///< m the surface beyond lies below the ground (inf: no surface)
};

struct Detections {
  double timestamp = 0.0;
  bool ground_found = false;
  Eigen::Vector3f up_C{0, -1, 0};  ///< unit up vector in the camera frame (from the accelerometer)
  std::vector<DetectedObstacle> obstacles;
  std::vector<DetectedPlane> planes;
  std::optional<DetectedStairs> stairs;
  std::optional<DetectedDrop> drop;
  /// m to a wall across the walking direction inside the front sector, if one is that close.
  std::optional<double> blocked_at;
  Warning warning;
  /// Per-pixel result at full resolution, CV_8U: 0 nothing / no depth, 1 ground, 2 wall,
  /// 3 other plane, 4 static obstacle, 5 moving obstacle, 6 stairs.
  cv::Mat labels;
  std::vector<std::pair<std::string, double>> timings_ms;  ///< stage name -> ms, in order
  double total_ms = 0.0;
};

enum PixelLabel : uint8_t {
  kLabelNone,
  kLabelGround,
  kLabelWall,
  kLabelPlane,
  kLabelObstacle,
  kLabelMoving,
  kLabelStairs
};

}  // namespace etasim
