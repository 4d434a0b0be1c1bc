#include "detectors/stair_rgbd.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "detectors/user_frame.h"

namespace etasim {
namespace {

using Clock = std::chrono::steady_clock;

struct BandPoint {
  float height;    // m above the floor (above the sensor until the floor is known)
  float distance;  // m, horizontal from the sensor
  float lateral;   // m, x_G
  int pixel;       // index into the full-resolution image
};

struct Level {
  double height = 0;  // m above the floor (- below)
  int points = 0;
  double near = 0, far = 0;  // m, 5th and 95th percentile of its points' distances
};

// The value at fraction q of `v` (sorted in place).
double Quantile(std::vector<float>& v, double q) {
  if (v.empty()) return 0;
  const size_t k = std::min(v.size() - 1, size_t(q * double(v.size())));
  std::nth_element(v.begin(), v.begin() + long(k), v.end());
  return v[k];
}

// Histogram of heights in [lo, lo + n bin).
std::vector<int> Histogram(const std::vector<BandPoint>& pts, double lo, double bin, int n) {
  std::vector<int> h(size_t(n), 0);
  for (const auto& p : pts) {
    const int b = int(std::floor((p.height - lo) / bin));
    if (b >= 0 && b < n) ++h[size_t(b)];
  }
  return h;
}

// Horizontal levels among heights in [lo, hi): peaks of the height histogram (the sum over
// +-level_half_width) with enough points, standing out from the bins 3-6 cm away (a riser or
// a person spreads over heights), whose points reach min_tread_depth along the walk. Heights
// are refined to their points' mean.
std::vector<Level> FindLevels(const std::vector<BandPoint>& pts, double lo, double hi, double scale,
                              const StairRgbdOptions& o) {
  const double bin = o.bin, half = o.level_half_width;
  const int hw = std::max(0, int(std::lround(half / bin)));
  const int n = int(std::ceil((hi - lo) / bin));
  const auto hist = Histogram(pts, lo, bin, n);
  std::vector<int> sums(size_t(n), 0);
  for (int b = 0; b < n; ++b)
    for (int k = std::max(0, b - hw); k <= std::min(n - 1, b + hw); ++k)
      sums[size_t(b)] += hist[size_t(k)];
  const int side0 = int(std::lround(0.03 / bin)), side1 = int(std::lround(0.06 / bin));
  std::vector<Level> levels;
  for (int b = 0; b < n; ++b) {
    const int s = sums[size_t(b)];
    if (s * scale < o.min_level_points) continue;
    bool peak = true;
    for (int k = std::max(0, b - side0); k <= std::min(n - 1, b + side0) && peak; ++k)
      peak = sums[size_t(k)] < s || (sums[size_t(k)] == s && k >= b);
    if (!peak) continue;
    double side = 0;
    int side_bins = 0;
    for (int k = side0; k <= side1; ++k)
      for (int j : {b - k, b + k})
        if (j >= 0 && j < n) side += hist[size_t(j)], ++side_bins;
    const double density = double(s) / (2 * hw + 1), around = side_bins ? side / side_bins : 0;
    if (density < o.level_prominence * around) continue;
    const double c = lo + (b + 0.5) * bin;
    // The level's largest run along the walk without a gap of 0.2 m: a shoe or a box top at
    // a tread's height elsewhere in the band is not that tread.
    std::vector<std::pair<float, float>> at;  // distance, height
    for (const auto& p : pts)
      if (std::abs(p.height - c) <= half) at.push_back({p.distance, p.height});
    std::sort(at.begin(), at.end());
    size_t run0 = 0, run1 = 0;
    for (size_t i = 0, start = 0; i <= at.size(); ++i)
      if (i == at.size() || (i > start && at[i].first > at[i - 1].first + 0.2f)) {
        if (i - start > run1 - run0) run0 = start, run1 = i;
        start = i;
      }
    if ((run1 - run0) * scale < o.min_level_points) continue;
    std::vector<float> dist;
    double sum = 0;
    for (size_t i = run0; i < run1; ++i) dist.push_back(at[i].first), sum += at[i].second;
    Level l;
    l.height = sum / double(dist.size()), l.points = int(dist.size());
    l.near = Quantile(dist, 0.05), l.far = Quantile(dist, 0.95);
    if (l.far - l.near >= o.min_tread_depth) levels.push_back(l);
  }
  return levels;
}

// Consecutive step levels from the floor on one side (sign +1 up, -1 down): the first within
// the rise range, the k-th within tolerance of k rises, each starting farther away. Returns
// them in order with the rise.
std::vector<Level> StepSequence(const std::vector<Level>& levels, int sign,
                                const StairRgbdOptions& o, double& rise) {
  std::vector<Level> side;
  for (const auto& l : levels)
    if (sign * l.height > 0) side.push_back(l);
  std::sort(side.begin(), side.end(),
            [&](const Level& a, const Level& b) { return sign * a.height < sign * b.height; });
  std::vector<Level> seq;
  for (const auto& first : side) {
    const double r0 = sign * first.height;
    if (r0 < o.step_min_rise || r0 > o.step_max_rise) continue;
    std::vector<Level> s = {first};
    double r = r0;
    for (int k = 2;; ++k) {
      const Level* next = nullptr;
      for (const auto& l : side)
        if (std::abs(sign * l.height - k * r) <= o.rise_tolerance * r &&
            l.near >= s.back().near - 0.1 && (!next || l.points > next->points))
          next = &l;
      if (!next) break;
      s.push_back(*next);
      r = sign * next->height / k;  // the mean rise so far, from the highest level
    }
    if (s.size() > seq.size()) seq = s, rise = r;
  }
  return seq;
}

}  // namespace

const OptionTable<StairRgbdOptions>& StairRgbdOptions::Table() {
  using S = StairRgbdOptions;
  const Range dist = {0, 10, true}, rise = {0, 1, true};
  static const auto t =
      OptionTable<S>()
          .Integer("depth_step", &S::depth_step, "px", Range::Between(1, 8),
                   "read every n-th depth pixel")
          .Number("band_half_width", &S::band_half_width, "m", {0, 3, true},
                  "walking band: lateral half width")
          .Number("min_distance", &S::min_distance, "m", Range::Between(0, 10),
                  "walking band: nearest point")
          .Number("max_distance", &S::max_distance, "m", dist, "walking band: farthest point")
          .Number("floor_search", &S::floor_search, "m", {0, 1, true},
                  "floor: within this of the mount height")
          .Number("bin", &S::bin, "m", {0, 0.1, true}, "height histogram bin")
          .Number("level_half_width", &S::level_half_width, "m", {0, 0.1, true},
                  "half thickness of a level")
          .Integer("min_level_points", &S::min_level_points, "points", Range::Between(1, 1e7),
                   "points of a level")
          .Number("level_prominence", &S::level_prominence, "", Range::Between(1, 100),
                  "level density / neighbours'")
          .Number("min_tread_depth", &S::min_tread_depth, "m", Range::Between(0, 2),
                  "a level's extent along the walk")
          .Number("step_min_rise", &S::step_min_rise, "m", rise, "stairs: smallest rise")
          .Number("step_max_rise", &S::step_max_rise, "m", rise, "stairs: largest rise")
          .Number("rise_tolerance", &S::rise_tolerance, "", {0, 0.5, true},
                  "level k within this share of a rise of k rises")
          .Integer("min_levels_depth_only", &S::min_levels_depth_only, "levels",
                   Range::Between(1, 20), "step levels, depth alone")
          .Integer("min_levels_with_colour", &S::min_levels_with_colour, "levels",
                   Range::Between(1, 20), "step levels, with a chirp group")
          .Integer("min_supporting_lines", &S::min_supporting_lines, "lines",
                   Range::Between(1, 100), "chirp lines on the steps")
          .Section<StairEdgeOptions>("edges", &S::edges, StairEdgeOptions::Table(),
                                     "the colour stage")
          .Section<WarningOptions>("warning", &S::warning, WarningOptions::Table(),
                                   "quantisation of the warning")
          .Rule([](const S& o) {
            return Need(o.max_distance > o.min_distance, "max_distance", o.max_distance,
                        "> min_distance = " + FormatValue(o.min_distance));
          })
          .Rule([](const S& o) {
            return Need(o.step_max_rise > o.step_min_rise, "step_max_rise", o.step_max_rise,
                        "> step_min_rise = " + FormatValue(o.step_min_rise));
          })
          .Rule([](const S& o) {
            return Need(o.level_half_width >= o.bin, "level_half_width", o.level_half_width,
                        ">= bin = " + FormatValue(o.bin));
          });
  return t;
}

void StairRgbdOptions::Validate() const {
  Table().Validate(*this);
}

std::unique_ptr<Detector> StairRgbd::Make(YamlMap* m, const DeviceMounting& mount) {
  StairRgbdOptions o;
  if (m) StairRgbdOptions::Table().Read(*m, o);
  auto d = std::make_unique<StairRgbd>(o);
  d->sensor_height_ = mount.sensor_height;
  return d;
}

StairRgbd::StairRgbd(StairRgbdOptions options) : options_(std::move(options)) {
  options_.Validate();
}

Detections StairRgbd::Detect(const SensorFrame& f) {
  if (f.depth.type() != CV_32FC1 ||
      (!f.rgb.empty() && (f.rgb.size() != f.depth.size() || f.rgb.type() != CV_8UC3)))
    throw std::invalid_argument(
        "stair_rgbd: depth must be float, the RGB image 8-bit BGR at the depth's size");
  const StairRgbdOptions& o = options_;
  const auto t0 = Clock::now();
  auto last = t0;
  Detections d;
  d.timestamp = f.timestamp;
  auto lap = [&](const char* stage) {
    const auto now = Clock::now();
    d.timings_ms.emplace_back(stage, std::chrono::duration<double, std::milli>(now - last).count());
    last = now;
  };
  const UserFrame uf = UserFrame::FromAccelerometer(f.accel);
  d.up_C = uf.up_C;
  const PinholeIntrinsics& K = f.intrinsics;
  // Frames at QVGA are read at every pixel: the processing resolution stays 320x240.
  const int step = std::max(1, std::min(o.depth_step, f.depth.cols / 320));
  const double scale = double(step * step) * (640.0 * 480.0) /
                       (4.0 * f.depth.cols * f.depth.rows);  // to 320x240 counts

  // 1. The walking band's points, heights above the sensor.
  std::vector<BandPoint> pts;
  pts.reserve(size_t(f.depth.total() / size_t(step * step) / 2));
  for (int v = step / 2; v < f.depth.rows; v += step) {
    const float* row = f.depth.ptr<float>(v);
    const float y = float((v - K.cy) / K.fy);
    for (int u = step / 2; u < f.depth.cols; u += step) {
      const float z = row[u];
      if (!std::isfinite(z) || z <= 0) continue;
      const Eigen::Vector3f g = uf.ToG(Eigen::Vector3f(float((u - K.cx) / K.fx) * z, y * z, z));
      if (std::abs(g.x()) > o.band_half_width || g.z() < o.min_distance || g.z() > o.max_distance)
        continue;
      pts.push_back({-g.y(), std::hypot(g.x(), g.z()), g.x(), v * f.depth.cols + u});
    }
  }
  // 2. Horizontal levels (heights above the sensor) around the mount height's floor.
  const double half = o.level_half_width;
  const double range = 6 * o.step_max_rise + 0.1;
  std::vector<Level> levels =
      FindLevels(pts, -sensor_height_ - range, -sensor_height_ + range, scale, o);
  // 3. The floor: of the levels near the mount height, the one the walker stands on, i.e. the
  // nearest (a chest camera close to stairs up sees more of the first tread than of the
  // floor); none (the floor below the view, at the top of a flight): the mount height.
  double floor_height = -sensor_height_;
  const Level* floor = nullptr;
  for (const auto& l : levels)
    if (std::abs(l.height + sensor_height_) <= o.floor_search && (!floor || l.near < floor->near))
      floor = &l;
  if (floor) floor_height = floor->height, d.ground_found = true;
  for (auto& p : pts) p.height -= float(floor_height);
  std::vector<Level> steps;
  for (auto l : levels)
    if (l.height -= floor_height; std::abs(l.height) >= o.step_min_rise / 2) steps.push_back(l);
  lap("depth_levels");

  // 4. Colour: the chirp group of stair edges.
  edges_ = f.rgb.empty() ? StairEdges{} : FindStairEdges(f.rgb, o.edges);
  for (const auto& t : edges_.timings_ms) d.timings_ms.push_back(t);
  last = Clock::now();

  // 5. Fusion: step levels on either side, supported by the colour lines where they are few.
  double rise_up = 0, rise_down = 0;
  const auto up = StepSequence(steps, +1, o, rise_up);
  const auto down = StepSequence(steps, -1, o, rise_down);
  auto supporting = [&](const std::vector<Level>& seq) {
    if (!edges_.group || seq.empty()) return 0;
    const double lo = seq.front().near - 0.3, hi = seq.back().far + 0.3;
    int support = 0;
    for (const auto& line : edges_.group->lines) {
      std::vector<float> dist;
      for (int k = 0; k <= 20; ++k) {
        const float x = line.a.x + (line.b.x - line.a.x) * float(k) / 20, y = float(line.RowAt(x));
        const int u = std::clamp(int(x), 0, f.depth.cols - 1),
                  v = std::clamp(int(y), 0, f.depth.rows - 1);
        const float z = f.depth.at<float>(v, u);
        if (!std::isfinite(z)) continue;
        const Eigen::Vector3f g =
            uf.ToG(Eigen::Vector3f(float((u - K.cx) / K.fx) * z, float((v - K.cy) / K.fy) * z, z));
        dist.push_back(std::hypot(g.x(), g.z()));
      }
      if (dist.size() >= 5) {
        const double m = Quantile(dist, 0.5);
        support += m >= lo && m <= hi;
      }
    }
    return support;
  };
  auto accepted = [&](const std::vector<Level>& seq) {
    const int n_levels = int(seq.size());
    return n_levels >= o.min_levels_depth_only ||
           (n_levels >= o.min_levels_with_colour && supporting(seq) >= o.min_supporting_lines);
  };
  const bool up_ok = accepted(up), down_ok = accepted(down);
  std::optional<bool> is_up;
  if (up_ok && down_ok)
    is_up =
        up.size() != down.size() ? up.size() > down.size() : up.front().near <= down.front().near;
  else if (up_ok || down_ok)
    is_up = up_ok;

  if (is_up) {
    const auto& seq = *is_up ? up : down;
    const double rise = *is_up ? rise_up : rise_down;
    double distance = 0;
    std::vector<float> near;
    if (*is_up) {
      // The first riser's upper half, its nosing and the first tread: their nearest points.
      for (const auto& p : pts)
        if (p.height >= 0.5 * rise && p.height <= 1.3 * rise &&
            p.distance >= seq.front().near - 0.1)
          near.push_back(p.distance);
      distance = Quantile(near, 0.02);
    } else {
      // Where the floor ends. The ray grazing the top nosing at D meets level k (depth
      // |h_k|) at D (1 + |h_k| / H), H the sensor's height: D from the first level's near
      // edge; when the nosing is below the view this gives where the view's lowest ray meets
      // the floor, the nearest the edge can be seen. Floor points running up to it (no gap
      // over 0.25 m) give D directly.
      const double H = -floor_height;
      const double graze = seq.front().near / (1 + std::abs(seq.front().height) / H);
      for (const auto& p : pts)
        if (std::abs(p.height) <= half) near.push_back(p.distance);
      std::sort(near.begin(), near.end());
      double edge = 0;
      for (size_t k = 0; k < near.size() && near[k] <= graze + 0.15; ++k) {
        if (k > 0 && near[k] > near[k - 1] + 0.25) break;
        edge = near[k];
      }
      distance = edge > graze - 0.15 ? edge : graze;
    }
    d.stairs = DetectedStairs{*is_up, distance, int(seq.size()), rise};
    // Labels: floor and the step levels' pixels (blocks of the read step).
    d.labels = cv::Mat::zeros(f.depth.size(), CV_8U);
    for (const auto& p : pts) {
      uint8_t label = 0;
      if (std::abs(p.height) <= half) label = kLabelGround;
      for (const auto& l : seq)
        if (std::abs(p.height - l.height) <= half) label = kLabelStairs;
      if (!label) continue;
      const int u = p.pixel % f.depth.cols, v = p.pixel / f.depth.cols;
      d.labels(cv::Rect(u - step / 2, v - step / 2, step, step) &
               cv::Rect(0, 0, f.depth.cols, f.depth.rows)) = label;
    }
    if (distance <= o.warning.far_max) {
      d.warning.cls = *is_up ? Warning::Class::kStairsUp : Warning::Class::kStairsDown;
      d.warning.direction = Warning::Direction::kFront;  // the levels are in the walking band
      d.warning.level = o.warning.LevelOf(distance);
      d.warning.distance = distance;
    }
  }
  lap("fusion");
  d.total_ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
  return d;
}

}  // namespace etasim
