#include "detectors/walker_depth_column.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "detectors/obstacle_fusion.h"
#include "detectors/stage_timer.h"
#include "detectors/user_frame.h"

namespace etasim {

const OptionTable<WalkerDepthColumnOptions>& WalkerDepthColumnOptions::Table() {
  using O = WalkerDepthColumnOptions;
  static const auto t =
      OptionTable<O>()
          .Number("column_fraction", &O::column_fraction, "", {0, 1, true},
                  "width of the centre band, fraction of the image width")
          .Number("min_valid_fraction", &O::min_valid_fraction, "", {0, 1, true},
                  "a row needs this fraction of the band with depth, else it is an error row")
          .Integer("difference", &O::difference, "rows", Range::Between(1, 200),
                   "rows between the two values of a slope")
          .Number("obstacle_slope", &O::obstacle_slope, "m/rad", Range::Between(-100, 100),
                  "a slope below this (depth decreasing or flat) is an obstacle")
          .Number("drop_slope", &O::drop_slope, "m/rad", {0, 1000, true},
                  "a slope above this (depth jumping) is a drop")
          .Number("max_depth", &O::max_depth, "m", {0, 10, true},
                  "averaged depths beyond this are ignored")
          .Number("sensor_height", &O::sensor_height, "m", Range::Between(0.1, 2.5),
                  "sensor above the floor, for the depth of a drop (default: the mount's)")
          .Choice<WalkerDistance>(
              "distance", &O::distance, WalkerDistanceNames(),
              "horizontal from the sensor, or camera_z: the averaged depth as seed 004 prints it")
          .Section<WarningOptions>("warning", &O::warning, WarningOptions::Table(),
                                   "quantisation of the warning")
          .Rule([](const O& o) {
            return Need(o.drop_slope > o.obstacle_slope, "drop_slope", o.drop_slope,
                        "> obstacle_slope = " + FormatValue(o.obstacle_slope));
          });
  return t;
}

std::unique_ptr<Detector> WalkerDepthColumn::Make(YamlMap* m, const DeviceMounting& mount) {
  WalkerDepthColumnOptions o;
  o.sensor_height = mount.sensor_height;
  if (m) WalkerDepthColumnOptions::Table().Read(*m, o);
  return std::make_unique<WalkerDepthColumn>(o);
}

WalkerDepthColumn::WalkerDepthColumn(WalkerDepthColumnOptions options)
    : options_(std::move(options)) {
  options_.Validate();
}

Detections WalkerDepthColumn::Detect(const SensorFrame& f) {
  const WalkerDepthColumnOptions& o = options_;
  Detections d;
  StageTimer timer(d);
  d.timestamp = f.timestamp;
  const UserFrame uf = UserFrame::FromAccelerometer(f.accel);
  d.up_C = uf.up_C;
  const PinholeIntrinsics& K = f.intrinsics;
  const int W = f.depth.cols, H = f.depth.rows;
  d.labels = cv::Mat::zeros(H, W, CV_8U);
  const int band = std::max(1, int(std::lround(o.column_fraction * W)));
  const int u0 = std::clamp(int(std::lround(K.cx - band / 2.0)), 0, W - band), u1 = u0 + band;
  const double uc = 0.5 * (u0 + u1 - 1);

  // Averaged depth per row, bottom row first; error rows (too few pixels with depth) dropped.
  struct Row {
    int v;
    double depth;
  };
  std::vector<Row> rows;
  rows.reserve(size_t(H));
  const int min_valid = std::max(1, int(std::ceil(o.min_valid_fraction * band)));
  for (int v = H - 1; v >= 0; --v) {
    const float* z = f.depth.ptr<float>(v);
    double sum = 0;
    int n = 0;
    for (int u = u0; u < u1; ++u)
      if (std::isfinite(z[u]) && z[u] > 0) sum += z[u], ++n;  // NaN and the Kinect's 0: no depth
    if (n >= min_valid && sum / n <= o.max_depth) rows.push_back({v, sum / n});
  }
  // The band centre of row v at depth z in the gravity frame, and its horizontal distance.
  auto point_G = [&](const Row& r) {
    const Eigen::Vector3f p_C(float((uc - K.cx) / K.fx * r.depth),
                              float((r.v - K.cy) / K.fy * r.depth), float(r.depth));
    return uf.ToG(p_C);
  };
  auto horizontal = [&](const Row& r) {
    const Eigen::Vector3f g = point_G(r);
    return double(std::hypot(g.x(), g.z()));
  };

  // Bottom to top: the first slope out of the floor's band decides (Algorithm 1, lines 4-10).
  const size_t step = size_t(o.difference);
  for (size_t i = 0; i + step < rows.size(); ++i) {
    const Row &a = rows[i], &b = rows[i + step];  // b is `step` valid rows higher up
    const double slope = (b.depth - a.depth) / (double(a.v - b.v) / K.fy);
    if (slope < o.obstacle_slope) {
      // "We iterate through the array of averaged values beyond the detected anomaly to find
      // the minimum distance value" (section IV-B; Algorithm 1's getMinimumDepthInRange).
      size_t best = i;
      for (size_t k = i; k < rows.size(); ++k)
        if (rows[k].depth < rows[best].depth) best = k;
      // The obstacle's rows: from the anomaly to the minimum (its face as the band sees it).
      cv::Mat mask = cv::Mat::zeros(H, W, CV_8U);
      std::vector<Eigen::Vector3f> pts;
      for (size_t k = i; k <= best; ++k) {
        const int v = rows[k].v;
        mask(cv::Rect(u0, v, band, 1)) = 255;
        d.labels(cv::Rect(u0, v, band, 1)) = uint8_t(kLabelObstacle);
        for (double u : {double(u0), double(u1 - 1)})
          pts.push_back(uf.ToG({float((u - K.cx) / K.fx * rows[k].depth),
                                float((v - K.cy) / K.fy * rows[k].depth), float(rows[k].depth)}));
      }
      DetectedObstacle ob;
      ob.box_min = ob.box_max = pts.front();
      for (const auto& p : pts)
        ob.box_min = ob.box_min.cwiseMin(p), ob.box_max = ob.box_max.cwiseMax(p);
      ob.distance =
          o.distance == WalkerDistance::kCameraZ ? rows[best].depth : horizontal(rows[best]);
      const Eigen::Vector3f g = point_G(rows[best]);
      ob.bearing = std::atan2(g.x(), g.z());
      ob.mask = mask;
      ob.rect = cv::Rect(u0, rows[best].v, band, rows[i].v - rows[best].v + 1);  // rows run upwards
      ob.points = int(best - i + 1);
      d.obstacles.push_back(std::move(ob));
      break;
    }
    if (slope > o.drop_slope) {
      // "We report the distance just before the jump as the distance to the missing floor."
      // The jump itself is the largest step between neighbours inside the slope's window.
      size_t j = i;
      for (size_t k = i; k < i + step; ++k)
        if (rows[k + 1].depth - rows[k].depth > rows[j + 1].depth - rows[j].depth) j = k;
      DetectedDrop drop;
      drop.distance = horizontal(rows[j]);
      drop.depth = std::max(0.0, double(point_G(rows[j + 1]).y()) - o.sensor_height);
      d.drop = drop;
      break;
    }
  }
  d.warning = FuseWarning(d, o.warning);
  timer.Lap("depth_column");
  timer.Finish();
  return d;
}

}  // namespace etasim
