#include "detectors/vdisparity_region_growth.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>
#include <random>
#include <stdexcept>
#include <vector>

#include "detectors/obstacle_fusion.h"
#include "detectors/stage_timer.h"
#include "detectors/user_frame.h"

namespace etasim {
namespace {

double Median(std::vector<double>& x) {
  if (x.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::nth_element(x.begin(), x.begin() + x.size() / 2, x.end());
  return x[x.size() / 2];
}

// Eq. (4): pixels whose summed absolute difference to their 8 neighbours reaches th become 0.
cv::Mat RemoveEdges(const cv::Mat& p, int th) {
  cv::Mat out = p.clone();
  const int W = p.cols, H = p.rows;
  for (int v = 0; v < H; ++v) {
    const uint8_t* r = p.ptr<uint8_t>(v);
    uint8_t* o = out.ptr<uint8_t>(v);
    for (int u = 0; u < W; ++u) {
      if (!r[u]) continue;
      int sum = 0;
      for (int dv = -1; dv <= 1; ++dv) {
        const int vv = v + dv;
        if (vv < 0 || vv >= H) continue;
        const uint8_t* n = p.ptr<uint8_t>(vv);
        for (int du = -1; du <= 1; ++du) {
          const int uu = u + du;
          if (uu >= 0 && uu < W) sum += std::abs(int(n[uu]) - int(r[u]));
        }
      }
      if (sum >= th) o[u] = 0;
    }
  }
  return out;
}

// Unit normal of the least-squares plane through `p` (the smallest principal axis), on the
// side of `up`.
Eigen::Vector3f FloorNormal(const std::vector<Eigen::Vector3f>& p, const Eigen::Vector3f& up) {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& q : p) mean += q.cast<double>();
  mean /= double(p.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const auto& q : p) {
    const Eigen::Vector3d e = q.cast<double>() - mean;
    cov += e * e.transpose();
  }
  const Eigen::Vector3f n =
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(cov).eigenvectors().col(0).cast<float>();
  return n.dot(up) >= 0 ? n : Eigen::Vector3f(-n);
}

// The ground plane among `p` by RANSAC (seed 002 section 2.6: "RANSAC plane fitting is used to
// determine the ground plane in the 3D space"): its inliers. At the top of a flight down the
// ground pixels hold two floors, the landing and the floor below it, and one least-squares plane
// through both tilts by some 20 deg. Candidates more than `max_tilt` from the accelerometer's
// `up` are not floors; a candidate `height` below the sensor (the floor the user stands on, the
// mount's height) within `height_tol` is preferred to a larger floor at another level.
// Deterministic (fixed seed).
std::vector<Eigen::Vector3f> FloorInliers(const std::vector<Eigen::Vector3f>& p,
                                          const Eigen::Vector3f& up, float inlier, float max_tilt,
                                          float height, float height_tol) {
  std::mt19937 rng(1);
  std::uniform_int_distribution<size_t> pick(0, p.size() - 1);
  const float cos_tilt = std::cos(max_tilt);
  size_t best = 0;
  bool best_own = false;  // at the user's own floor's height
  Eigen::Vector3f best_n = up;
  float best_d = height;
  for (int it = 0; it < 100; ++it) {
    const Eigen::Vector3f &a = p[pick(rng)], &b = p[pick(rng)], &c = p[pick(rng)];
    Eigen::Vector3f n = (b - a).cross(c - a);
    if (n.norm() < 1e-9f) continue;
    n.normalize();
    if (n.dot(up) < 0) n = -n;
    if (n.dot(up) < cos_tilt) continue;
    const float d = -n.dot(a);  // the plane's height below the sensor
    const bool own = std::abs(d - height) <= height_tol;
    size_t count = 0;
    for (const auto& q : p) count += std::abs(n.dot(q) + d) <= inlier;
    if ((own && !best_own) || (own == best_own && count > best))
      best = count, best_own = own, best_n = n, best_d = d;
  }
  std::vector<Eigen::Vector3f> in;
  for (const auto& q : p)
    if (std::abs(best_n.dot(q) + best_d) <= inlier) in.push_back(q);
  return in;
}

}  // namespace

const OptionTable<VDisparityRegionGrowthOptions>& VDisparityRegionGrowthOptions::Table() {
  using O = VDisparityRegionGrowthOptions;
  const Range levels = Range::Between(1, 255);
  static const auto t =
      OptionTable<O>()
          .Number("max_depth", &O::max_depth, "m", {0, 20, true},
                  "full scale of the 8-bit depth map (P = 255 z / max_depth)")
          .Integer("closing_size", &O::closing_size, "px", Range::Between(1, 31),
                   "side of the closing's square element")
          .Integer("ground_offset", &O::ground_offset, "levels", levels,
                   "TH1: offset below the ground curve (eq. 3)")
          .Integer("edge_threshold", &O::edge_threshold, "levels", levels,
                   "TH2: summed neighbour difference of an edge (eq. 4)")
          .Integer("drop_threshold", &O::drop_threshold, "levels", levels,
                   "TH3: depth jump of a stair-edge point")
          .Integer("ground_window", &O::ground_window, "rows", Range::Between(1, 100),
                   "n of eq. (5)")
          .Integer("ground_rise", &O::ground_rise, "levels", Range::Between(0, 255),
                   "rise of the ground over the window (eq. 5)")
          .Number("max_range", &O::max_range, "m", {0, 20, true}, "only what is nearer is labelled")
          .Number("descent_depth", &O::descent_depth, "m", {0, 2, true},
                  "this far below the floor: a flight down or a drop, not an obstacle")
          .Number("floor_inlier_distance", &O::floor_inlier_distance, "m", {0, 1, true},
                  "RANSAC inlier distance of the ground plane")
          .Angle("stair_line_angle_deg", &O::stair_line_angle, {0, 45, true},
                 "stair edge: largest angle from horizontal")
          .Integer("stair_line_length", &O::stair_line_length, "px", Range::Between(2, 4000),
                   "stair edge: shortest Hough line")
          .Integer("stair_line_votes", &O::stair_line_votes, "points", Range::Between(2, 4000),
                   "stair edge: Hough votes")
          .Integer("min_region_pixels", &O::min_region_pixels, "px", Range::Between(1, 1e7),
                   "smallest object")
          .Integer("stair_min_steps", &O::stair_min_steps, "steps", Range::Between(2, 50),
                   "rising stairs: plateaus")
          .Integer("stair_plateau_rows", &O::stair_plateau_rows, "rows", Range::Between(1, 100),
                   "rising stairs: rows of a plateau")
          .Number("stair_min_run", &O::stair_min_run, "m", {0, 2, true},
                  "rising stairs: depth between plateaus")
          .Number("stair_max_run", &O::stair_max_run, "m", {0, 2, true},
                  "rising stairs: farthest lower step")
          .Number("stair_max_rise", &O::stair_max_rise, "m", {0.05, 1, true},
                  "rising stairs: tallest riser")
          .Number(
              "ground_min_fraction", [](O& o) -> double& { return o.ground_curve.min_fraction; },
              "", {0, 1, true}, "ground curve: share of a row a V-disparity cell needs")
          .Integer(
              "ground_max_step", [](O& o) -> int& { return o.ground_curve.max_step; }, "levels",
              levels, "ground curve: largest change per row")
          .Integer(
              "ground_max_flat_rows", [](O& o) -> int& { return o.ground_curve.max_flat_rows; },
              "rows", Range::Between(1, 1000), "ground curve: rows without rising before it stops")
          .Integer(
              "ground_min_rows", [](O& o) -> int& { return o.ground_curve.min_rows; }, "rows",
              Range::Between(3, 1000), "ground curve: fewest rows")
          .Section<WarningOptions>("warning", &O::warning, WarningOptions::Table(),
                                   "quantisation of the warning")
          .Rule([](const O& o) {
            return Need(o.max_range <= o.max_depth, "max_range", o.max_range,
                        "<= max_depth = " + FormatValue(o.max_depth));
          });
  return t;
}

std::unique_ptr<Detector> VDisparityRegionGrowth::Make(YamlMap* m, const DeviceMounting& mount) {
  VDisparityRegionGrowthOptions o;
  if (m) VDisparityRegionGrowthOptions::Table().Read(*m, o);
  return std::make_unique<VDisparityRegionGrowth>(o, mount.sensor_height);
}

VDisparityRegionGrowth::VDisparityRegionGrowth(VDisparityRegionGrowthOptions options,
                                               double sensor_height)
    : options_(std::move(options)), sensor_height_(sensor_height) {
  options_.Validate();
}

Detections VDisparityRegionGrowth::Detect(const SensorFrame& f) {
  return Detect(f, nullptr);
}

Detections VDisparityRegionGrowth::Detect(const SensorFrame& f, VDisparityStages* stages) {
  if (f.depth.type() != CV_32FC1 || f.depth.empty())
    throw std::invalid_argument("vdisparity_region_growth: depth must be a float image");
  const VDisparityRegionGrowthOptions& o = options_;
  Detections d;
  d.timestamp = f.timestamp;
  StageTimer timer(d);
  const int W = f.depth.cols, H = f.depth.rows;
  // Pixel sizes are stated at 640 wide (seed 002 section 3: 640x480), counts at 640x480.
  const double sx = W / 640.0, area = double(W) * H / (640.0 * 480.0);
  const PinholeIntrinsics& K = f.intrinsics;
  // The accelerometer's frame, until the ground pixels give the floor's own (step 7).
  UserFrame uf = UserFrame::FromAccelerometer(f.accel);
  d.up_C = uf.up_C;
  const double to_m = o.max_depth / 255.0;

  // 1. The 8-bit depth map and the closing of its black holes (section 2.2).
  const cv::Mat p8 = DepthTo255(f.depth, o.max_depth);
  const int k = std::max(1, int(std::lround(o.closing_size * sx)) | 1);
  cv::Mat closed;
  cv::morphologyEx(p8, closed, cv::MORPH_CLOSE, cv::getStructuringElement(cv::MORPH_RECT, {k, k}));
  timer.Lap("closing");

  // 2. V-disparity and the ground curve; TH1(v) = curve(v) - offset (eq. 3).
  VDisparity vd = ComputeVDisparity(closed);
  const GroundCurve curve = FitGroundCurve(vd.counts, o.ground_curve);
  std::vector<double> th1(size_t(H),
                          std::numeric_limits<double>::infinity());  // no curve: no ground
  if (curve.found)
    for (int v = 0; v < H; ++v) th1[size_t(v)] = curve.At(v) - o.ground_offset;
  timer.Lap("v_disparity");

  // Camera-frame point of pixel i: the sensor's depth where it has one, else the closed map's.
  auto depth_at = [&](int u, int v) {
    const float z = f.depth.at<float>(v, u);
    return std::isfinite(z) && z > 0 ? double(z) : closed.at<uint8_t>(v, u) * to_m;
  };
  auto point = [&](int u, int v) -> Eigen::Vector3f {
    return K.Unproject(u, v, depth_at(u, v)).cast<float>();
  };
  const int range_level = int(std::floor(o.max_range / to_m));  // levels below this are < max_range

  // 3. Descending stairs (section 2.5): a ground pixel (above TH1) in range whose upper
  // neighbour is TH3 farther or has no depth (the view falls past the edge), then a near
  // horizontal Hough line through those points.
  cv::Mat possible = cv::Mat::zeros(H, W, CV_8U);
  for (int v = 1; v < H; ++v) {
    const uint8_t* up = closed.ptr<uint8_t>(v - 1);
    const uint8_t* lo = closed.ptr<uint8_t>(v);
    uint8_t* out = possible.ptr<uint8_t>(v);
    for (int u = 0; u < W; ++u)
      if (lo[u] && lo[u] < range_level && lo[u] > th1[size_t(v)] &&
          (!up[u] || up[u] - lo[u] >= o.drop_threshold))
        out[u] = 255;
  }
  std::vector<cv::Vec4i> lines;
  if (cv::countNonZero(possible) >= o.stair_line_votes)  // fewer points cannot make a line
    cv::HoughLinesP(possible, lines, 1, CV_PI / 180, o.stair_line_votes, o.stair_line_length * sx,
                    10 * sx);
  double down_at = std::numeric_limits<double>::infinity();
  int down_lines = 0;
  for (const auto& l : lines) {
    if (std::atan2(std::abs(l[3] - l[1]), std::abs(l[2] - l[0])) > o.stair_line_angle) continue;
    std::vector<double> dist;
    double xmin = 1e9, xmax = -1e9;
    cv::LineIterator it(possible, {l[0], l[1]}, {l[2], l[3]}, 8);
    for (int i = 0; i < it.count; ++i, ++it) {
      const cv::Point q = it.pos();
      for (int dv = -2; dv <= 2; ++dv) {
        const int v = q.y + dv;
        if (v < 0 || v >= H || !possible.at<uint8_t>(v, q.x)) continue;
        const Eigen::Vector3f g = uf.ToG(point(q.x, v));
        dist.push_back(std::hypot(g.x(), g.z()));
        xmin = std::min(xmin, double(g.x())), xmax = std::max(xmax, double(g.x()));
        break;
      }
    }
    if (dist.empty() || o.warning.DirectionOf(xmin, xmax) != Warning::Direction::kFront) continue;
    ++down_lines;
    down_at = std::min(down_at, Median(dist));
  }
  if (down_lines > 0) d.stairs = DetectedStairs{false, down_at, down_lines, 0.0};
  timer.Lap("stairs_down");

  // 4. Edge removal (eq. 4).
  const cv::Mat no_edges = RemoveEdges(closed, o.edge_threshold);
  timer.Lap("edges");

  // 5. Ground removal (eq. 5; its y is the height in the image, so y - i is i rows further
  // down): a pixel above TH1 at the top of a run of n rows whose values fall at every step down
  // (the floor comes nearer) and by at least ground_rise over the run. The bottom n rows use
  // the run just above the image's bottom.
  const int n = std::min(o.ground_window, H - 1);
  cv::Mat run(H, W, CV_16U, cv::Scalar(0));  // consecutive falling steps downwards from (u, v)
  for (int v = H - 2; v >= 0; --v) {
    const uint8_t* a = no_edges.ptr<uint8_t>(v);
    const uint8_t* b = no_edges.ptr<uint8_t>(v + 1);
    const uint16_t* rb = run.ptr<uint16_t>(v + 1);
    uint16_t* ra = run.ptr<uint16_t>(v);
    for (int u = 0; u < W; ++u) ra[u] = a[u] && b[u] && a[u] >= b[u] ? uint16_t(rb[u] + 1) : 0;
  }
  cv::Mat no_ground = no_edges.clone();
  cv::Mat ground = cv::Mat::zeros(H, W, CV_8U);
  for (int v = 0; v < H; ++v) {
    const int w = std::min(v, H - 1 - n);
    const uint8_t* p = no_edges.ptr<uint8_t>(v);
    const uint8_t* top = no_edges.ptr<uint8_t>(w);
    const uint8_t* bottom = no_edges.ptr<uint8_t>(w + n);
    const uint16_t* r = run.ptr<uint16_t>(w);
    uint8_t* g = ground.ptr<uint8_t>(v);
    uint8_t* q = no_ground.ptr<uint8_t>(v);
    for (int u = 0; u < W; ++u)
      if (p[u] && p[u] > th1[size_t(v)] && r[u] >= n && top[u] - bottom[u] >= o.ground_rise)
        g[u] = 255, q[u] = 0;
  }
  timer.Lap("ground");

  // 6. Range (section 2.7: < 3 m), seeds by eq. (6) and seeded region growth over
  // 8-neighbours that differ by less than TH2.
  for (int v = 0; v < H; ++v) {
    uint8_t* q = no_ground.ptr<uint8_t>(v);
    for (int u = 0; u < W; ++u)
      if (q[u] >= range_level) q[u] = 0;
  }
  cv::Mat labels(H, W, CV_32S, cv::Scalar(0));
  std::vector<int> sizes{0}, stack;
  for (int v = 0; v < H; ++v) {
    const uint8_t* q = no_ground.ptr<uint8_t>(v);
    const uint8_t* above = v > 0 ? no_ground.ptr<uint8_t>(v - 1) : nullptr;
    for (int u = 0; u < W; ++u) {
      if (!q[u] || labels.at<int>(v, u)) continue;
      const bool seed =
          (u == 0 || !q[u - 1]) &&
          (!above || ((u == 0 || !above[u - 1]) && !above[u] && (u == W - 1 || !above[u + 1])));
      if (!seed) continue;
      const int id = int(sizes.size());
      int count = 0;
      stack.assign(1, v * W + u);
      labels.at<int>(v, u) = id;
      while (!stack.empty()) {
        const int i = stack.back();
        stack.pop_back();
        ++count;
        const int pv = i / W, pu = i % W;
        const int pval = no_ground.at<uint8_t>(pv, pu);
        for (int dv = -1; dv <= 1; ++dv)
          for (int du = -1; du <= 1; ++du) {
            const int nv = pv + dv, nu = pu + du;
            if (nv < 0 || nv >= H || nu < 0 || nu >= W) continue;
            const int nval = no_ground.at<uint8_t>(nv, nu);
            int& l = labels.at<int>(nv, nu);
            if (!nval || l || std::abs(nval - pval) >= o.edge_threshold) continue;
            l = id;
            stack.push_back(nv * W + nu);
          }
      }
      sizes.push_back(count);
    }
  }
  timer.Lap("region_growth");

  // 7. Objects, rising stairs (section 2.8) and the walls beside the path.
  std::vector<uint8_t> label_of(sizes.size(), kLabelNone);
  const int min_pixels = std::max(1, int(std::lround(o.min_region_pixels * area)));
  std::vector<std::vector<int>> members(sizes.size());
  for (int i = 0; i < W * H; ++i)
    if (const int id = labels.ptr<int>()[i]; id && sizes[size_t(id)] >= min_pixels)
      members[size_t(id)].push_back(i);
  // The floor from the ground pixels (sampled): its plane gives "up" (seed 002 section 2.6
  // determines the ground plane in 3D, "because the sensor cannot be fixed"), its median the
  // height below the sensor; without ground, the accelerometer and the mount's height. A
  // walking chest's accelerometer reads the gait's sway and bounce as well as gravity (a few
  // degrees, sensors/body_mount.cpp): a wall beside the path then leans into the front sector.
  double ground_height = sensor_height_;
  {
    std::vector<Eigen::Vector3f> g;
    for (int v = 0; v < H; v += 4)
      for (int u = 0; u < W; u += 4)
        if (ground.at<uint8_t>(v, u)) g.push_back(point(u, v));
    d.ground_found = g.size() >= size_t(std::max(1.0, 200 * area / 16));
    if (d.ground_found) {
      // A floor within 10 deg of the accelerometer's up (the gait's sway tilts that by about 4,
      // sensors/body_mount.cpp).
      constexpr float kMaxTilt = 0.1745f;
      const auto floor = FloorInliers(g, uf.up_C, float(o.floor_inlier_distance), kMaxTilt,
                                      float(sensor_height_), float(o.descent_depth));
      // The floor's own up where its inliers reach far enough ahead to show its tilt (a strip
      // of landing before a nosing does not: least squares then tilts it towards the camera).
      std::vector<double> ahead;
      for (const auto& p : floor) ahead.push_back(uf.ToG(p).z());
      std::sort(ahead.begin(), ahead.end());
      if (floor.size() >= 3 && ahead[ahead.size() * 95 / 100] - ahead[ahead.size() / 20] >= 0.5) {
        const Eigen::Vector3f n = FloorNormal(floor, uf.up_C);
        if (n.dot(uf.up_C) >= std::cos(kMaxTilt))
          uf = UserFrame::FromAccelerometer(-9.81 * n.cast<double>()), d.up_C = uf.up_C;
      }
      std::vector<double> h;
      for (const auto& p : floor) h.push_back(-uf.Up(p));
      // A floor a step or more below the one the user stands on (the mount's height above it
      // is known) is the floor past a drop: the user's own is out of view below the image.
      if (const double seen = Median(h); seen < sensor_height_ + o.descent_depth)
        ground_height = seen;
    }
  }
  struct Flight {
    DetectedObstacle extent;
    int steps;
  };
  std::vector<Flight> flights;
  std::vector<size_t> obstacle_ids;  // region of each of d.obstacles
  // What lies a step or more below the floor the user stands on is not in the way: it is a
  // tread of a flight down or the floor past a drop, seen over the edge (seed 002 Table 6 calls
  // no descending flight an obstacle; section 3.2: an obstacle "affects the path of a user").
  // Heights are above the user's floor, m; `below` marks the labelled and ground pixels (within
  // range) a step below it, `on_floor` the labelled ones under the floor's plane (section 2.6)
  // by less than a step (a nosing's pixels mix the floor and the tread below).
  cv::Mat below = cv::Mat::zeros(H, W, CV_8U), on_floor = cv::Mat::zeros(H, W, CV_8U);
  cv::Mat height_of(H, W, CV_32F, cv::Scalar(0));
  int below_front = 0;  // of them in the front sector
  double descent_at = std::numeric_limits<double>::infinity();
  for (int v = 0; v < H; ++v)
    for (int u = 0; u < W; ++u) {
      const bool labelled = labels.at<int>(v, u) != 0;
      if (!labelled && !(ground.at<uint8_t>(v, u) && closed.at<uint8_t>(v, u) < range_level))
        continue;
      const Eigen::Vector3f p = point(u, v), g = uf.ToG(p);
      const double height = ground_height + uf.Up(p);
      height_of.at<float>(v, u) = float(height);
      if (height < -o.floor_inlier_distance && height >= -o.descent_depth && labelled)
        on_floor.at<uint8_t>(v, u) = 255;
      if (height >= -o.descent_depth) continue;
      below.at<uint8_t>(v, u) = 255;
      if (std::abs(g.x()) > o.warning.front_half_width) continue;
      // The ray to it passed over the floor's edge before it crossed the floor's plane: the
      // edge is no farther than that crossing (the nosing hides the first tread's near part; at
      // the nosing the image's bottom row already looks past it).
      ++below_front;
      descent_at = std::min(
          descent_at, ground_height / (ground_height - height) * double(std::hypot(g.x(), g.z())));
    }
  if (below_front < min_pixels) descent_at = std::numeric_limits<double>::infinity();
  for (size_t id = 1; id < sizes.size(); ++id) {
    auto& idx = members[id];
    if (idx.empty()) continue;
    // The region's pixels not under the floor's plane make the obstacle; a region with too few
    // of them is the treads below the floor (joined to the side walls that go down
    // beside a flight into one image-wide region).
    std::vector<Eigen::Vector3f> pts;
    pts.reserve(idx.size());
    std::vector<int> standing;
    standing.reserve(idx.size());
    std::vector<double> ahead;  // of each standing pixel: its distance ahead along the floor, m
    ahead.reserve(idx.size());
    cv::Mat mask = cv::Mat::zeros(H, W, CV_8U);
    int in_front = 0, below_count = 0;
    for (int i : idx) {
      if (height_of.ptr<float>()[i] < -o.floor_inlier_distance) {
        below_count += below.ptr<uint8_t>()[i] != 0;
        continue;
      }
      const Eigen::Vector3f p = point(i % W, i / W);
      pts.push_back(p), standing.push_back(i), mask.ptr<uint8_t>()[i] = 255;
      const Eigen::Vector3f g = uf.ToG(p);
      ahead.push_back(g.z());
      in_front += std::abs(g.x()) <= o.warning.front_half_width;
    }
    if (int(standing.size()) < min_pixels) {
      label_of[id] = below_count > 0 ? kLabelStairs : kLabelGround;
      continue;
    }
    idx = std::move(standing);
    DetectedObstacle ob = MakeObstacle(pts, uf, mask, false);
    ob.bottom_height = BottomHeight(ob, ground_height, H);
    // A region whose part in the front sector is smaller than an object (Kinect noise and the
    // gait's sway on a wall a hand's width from the shoulder) and that reaches the top of the
    // image, or lies on both sides of the sector (the two walls beside a flight down, joined
    // by its treads), is the side walls.
    const double hw = o.warning.front_half_width;
    if (in_front < min_pixels &&
        (ob.rect.y <= 1 || (ob.box_min.x() < -hw && ob.box_max.x() > hw))) {
      label_of[id] = kLabelWall;
      continue;
    }
    // Rising stairs: the row medians of the distance ahead fall from top to bottom in
    // plateaus. Along the floor, not along the optical axis: a chest camera pitched down sees
    // a vertical face's lower rows farther in depth (0.12 m over a chair's back at 2 m), so
    // depth cuts one tall face into short "risers".
    std::vector<std::vector<double>> rows(size_t(ob.rect.height)), heights(rows.size());
    for (size_t k = 0; k < idx.size(); ++k) {
      const int i = idx[k];
      rows[size_t(i / W - ob.rect.y)].push_back(ahead[k]);
      heights[size_t(i / W - ob.rect.y)].push_back(height_of.ptr<float>()[i]);
    }
    std::vector<double> med, med_height;
    for (size_t r = 0; r < rows.size(); ++r)
      if (rows[r].size() >= 3)
        med.push_back(Median(rows[r])), med_height.push_back(Median(heights[r]));
    // A plateau: at least plateau_rows rows within the noise of its first row (a riser) and
    // no taller than a riser (a chair's back or a box's front is one tall face: with the
    // seat's or the lid's edge below it, two "levels" that are not steps); plateaus are
    // stair_min_run apart and nearer going down.
    std::vector<double> plateaus;
    int rising = 0;
    size_t start = 0;
    const int plateau_rows = std::max(2, int(std::lround(o.stair_plateau_rows * H / 480.0)));
    const auto close_plateau = [&](size_t end) {  // rows [start, end) within the noise
      if (int(end - start) < plateau_rows ||
          med_height[start] - med_height[end - 1] > o.stair_max_rise)
        return;
      if (plateaus.empty() || plateaus.back() - med[start] >= o.stair_min_run)
        plateaus.push_back(med[start]);
    };
    for (size_t j = 1; j < med.size(); ++j) {
      const double tol = 0.01 + 0.01 * med[start] * med[start];  // Kinect noise grows with z^2
      rising += med[j] > med[j - 1] + 3 * tol;  // nearer going down, else not stairs
      if (std::abs(med[j] - med[start]) > tol) close_plateau(j), start = j;
    }
    if (!med.empty()) close_plateau(med.size());
    const bool stairs_up =
        int(plateaus.size()) >= o.stair_min_steps && rising <= int(0.1 * med.size());
    if (stairs_up) {
      label_of[id] = kLabelStairs;
      flights.push_back({std::move(ob), int(plateaus.size())});
      continue;
    }
    label_of[id] = kLabelObstacle;
    obstacle_ids.push_back(id);
    d.obstacles.push_back(std::move(ob));
  }
  // The flight down ahead: at its nearest tread seen (the nosing hides the near part of the
  // first), unless the Hough line of its edge (step 3) is nearer.
  if (std::isfinite(descent_at) && (!d.stairs || descent_at < d.stairs->distance))
    d.stairs = DetectedStairs{false, descent_at, std::max(1, down_lines), 0.0};
  // The lowest steps of a rising flight are often regions of their own (their treads fall
  // under TH1 and are removed with the ground; seed 002 section 3.7 counts such blocks as
  // obstacles): a region nearer than the flight, overlapping it sideways, no higher than the
  // flight's lowest point and within stair_max_run of its front, is one of its lower steps.
  for (Flight& fl : flights) {
    const DetectedObstacle& e = fl.extent;
    const double bottom = ground_height - e.box_max.y(), top = ground_height - e.box_min.y();
    double front = e.distance, lowest = bottom;
    for (bool grew = true; grew;) {
      grew = false;
      for (size_t j = 0; j < d.obstacles.size() && !grew; ++j) {
        const DetectedObstacle& ob = d.obstacles[j];
        const bool beside = ob.box_max.x() >= e.box_min.x() && ob.box_min.x() <= e.box_max.x();
        if (!beside || ob.distance >= e.distance || ob.distance < front - o.stair_max_run ||
            ground_height - ob.box_min.y() > bottom + 0.05)
          continue;
        front = std::min(front, ob.distance),
        lowest = std::min(lowest, ground_height - double(ob.box_max.y()));
        label_of[obstacle_ids[j]] = kLabelStairs;
        d.obstacles.erase(d.obstacles.begin() + long(j)),
            obstacle_ids.erase(obstacle_ids.begin() + long(j));
        ++fl.steps, grew = true;
      }
    }
    if (!d.stairs || front < d.stairs->distance)  // the nearest flight, up or down
      d.stairs = DetectedStairs{true, front, fl.steps, (top - std::max(0.0, lowest)) / fl.steps};
  }
  timer.Lap("objects");

  // 8. The warning: the nearest of the obstacles and stairs (obstacle_fusion.cpp).
  d.warning = FuseWarning(d, o.warning);
  d.labels = cv::Mat::zeros(H, W, CV_8U);
  for (int i = 0; i < W * H; ++i) {
    uint8_t& l = d.labels.ptr<uint8_t>()[i];
    if (const int id = labels.ptr<int>()[i])
      l = below.ptr<uint8_t>()[i]      ? uint8_t(kLabelStairs)
          : on_floor.ptr<uint8_t>()[i] ? uint8_t(kLabelGround)
                                       : label_of[size_t(id)];
    else if (ground.ptr<uint8_t>()[i])
      l = kLabelGround;
    if (possible.ptr<uint8_t>()[i] && d.stairs && !d.stairs->up) l = kLabelStairs;
  }
  timer.Lap("fusion");
  timer.Finish();
  if (stages) {
    stages->p8 = p8, stages->closed = closed, stages->no_edges = no_edges,
    stages->no_ground = no_ground;
    stages->possible_stair_points = possible, stages->vdisparity = std::move(vd),
    stages->ground = curve;
  }
  return d;
}

}  // namespace etasim
