#include "detectors/plane_segmentation.h"

#include <pcl/segmentation/euclidean_cluster_comparator.h>
#include <pcl/segmentation/organized_connected_component_segmentation.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>

#include "detectors/fast_plane_extractor.h"
#include "detectors/obstacle_fusion.h"
#include "detectors/organized_cloud.h"
#include "detectors/stage_timer.h"
#include "detectors/user_frame.h"

namespace etasim {
namespace {

// 3 sigma of the Kinect's axial noise at depth z (Nguyen et al. 2012), m.
inline float NoiseBand(float z) {
  return 3.0f * (0.0012f + 0.0019f * (z - 0.4f) * (z - 0.4f));
}

struct Level {
  int plane;
  double offset;  // m below the ground (+) or above it (-)
};

}  // namespace

const OptionTable<PlaneSegmentationOptions>& PlaneSegmentationOptions::Table() {
  using P = PlaneSegmentationOptions;
  using Planes = PlaneSegmentationOptions::Planes;
  const Range count = Range::Between(1, 1e7), height = {0, 3, true}, rise = {0, 1, true};
  const Range angle = {0, 60, true};  // deg: beyond 60 a "horizontal" plane is a wall
  static const auto t =
      OptionTable<P>()
          .Choice<Planes>("planes", &P::planes, {{"fast", Planes::kFast}, {"pcl", Planes::kPcl}},
                          "plane path: etasim's cell extractor or PCL's OMPS (the seed's)")
          .Integer("downsample", &P::downsample, "px", Range::Between(1, 8),
                   "block size of the downsampling")
          .Integer(
              "min_plane_inliers", [](P& o) -> int& { return o.extraction.min_inliers; }, "points",
              Range::Between(3, 1e7), "smallest plane, in points of the downsampled cloud")
          .Angle(
              "angular_threshold_deg",
              [](P& o) -> double& { return o.extraction.angular_threshold; }, angle,
              "largest angle between normals of one plane")
          .Number(
              "distance_threshold", [](P& o) -> double& { return o.extraction.distance_threshold; },
              "m", {0, 0.5, true}, "largest point-to-plane distance of plane members")
          .Angle("ground_angle_deg", &P::ground_angle, angle,
                 "ground: normal within this angle of gravity")
          .Integer("ground_min_points", &P::ground_min_points, "points", count,
                   "ground: at least this many points")
          .Number("ground_height_min", &P::ground_height_min, "m", height,
                  "ground: at least this far below the sensor")
          .Number("ground_height_max", &P::ground_height_max, "m", height,
                  "ground: at most this far below the sensor")
          .Angle("wall_angle_deg", &P::wall_angle, angle,
                 "walls: normal within this angle of horizontal")
          .Integer("wall_min_points", &P::wall_min_points, "points", count,
                   "walls: at least this many points")
          .Number("wall_min_extent", &P::wall_min_extent, "m", Range::Between(0, 10),
                  "walls: vertical extent")
          .Number("wall_min_width", &P::wall_min_width, "m", Range::Between(0, 50),
                  "walls: horizontal extent")
          .Number("refine_distance", &P::refine_distance, "m", Range::Between(0, 0.5),
                  "points this close join the ground")
          .Number("wall_refine_distance", &P::wall_refine_distance, "m", Range::Between(0, 0.5),
                  "points this close join a wall")
          .Number("drop_hole_fraction", &P::drop_hole_fraction, "", {0, 1, true},
                  "share of the expected floor that must be missing for a drop")
          .Number("cluster_distance", &P::cluster_distance, "m", {0, 1, true},
                  "clustering: neighbour distance")
          .Integer("min_obstacle_points", &P::min_obstacle_points, "points", count,
                   "obstacles: at least this many points")
          .Number("min_obstacle_height", &P::min_obstacle_height, "m", Range::Between(0, 2),
                  "obstacle points: lowest height")
          .Number("max_obstacle_height", &P::max_obstacle_height, "m", Range::Between(0.1, 10),
                  "obstacle points: highest height")
          .Number("step_min_rise", &P::step_min_rise, "m", rise, "stairs: smallest rise")
          .Number("step_max_rise", &P::step_max_rise, "m", rise,
                  "stairs: largest rise (beyond: a drop)")
          .Number("drop_min_depth", &P::drop_min_depth, "m", height,
                  "drop: planes this far below the ground")
          .Bool("use_player_mask", &P::use_player_mask, "people from the Kinect SDK's player mask")
          .Number("assumed_sensor_height", &P::assumed_sensor_height, "m", height,
                  "sensor height when no ground is seen")
          .Section<WarningOptions>("warning", &P::warning, WarningOptions::Table(),
                                   "quantisation of the warning")
          .Rule([](const P& o) {
            return Need(o.ground_height_max > o.ground_height_min, "ground_height_max",
                        o.ground_height_max,
                        "> ground_height_min = " + FormatValue(o.ground_height_min));
          })
          .Rule([](const P& o) {
            return Need(o.max_obstacle_height > o.min_obstacle_height, "max_obstacle_height",
                        o.max_obstacle_height,
                        "> min_obstacle_height = " + FormatValue(o.min_obstacle_height));
          })
          .Rule([](const P& o) {
            return Need(o.step_max_rise > o.step_min_rise, "step_max_rise", o.step_max_rise,
                        "> step_min_rise = " + FormatValue(o.step_min_rise));
          });
  return t;
}

void PlaneSegmentationOptions::Validate() const {
  Table().Validate(*this);
  extraction.Validate();  // the extractor's internal fields (curvature, smoothing)
}

std::unique_ptr<Detector> PlaneSegmentation::Make(YamlMap* m, const DeviceMounting& mount) {
  PlaneSegmentationOptions o;
  // Seed 000's 0.8-1.2 m band is for a belt at ~1 m: keep its +-0.2 m around the mount height.
  o.ground_height_min = mount.sensor_height - 0.2;
  o.ground_height_max = mount.sensor_height + 0.2;
  o.assumed_sensor_height = mount.sensor_height;
  if (m) PlaneSegmentationOptions::Table().Read(*m, o);
  return std::make_unique<PlaneSegmentation>(o);
}

PlaneSegmentation::PlaneSegmentation(PlaneSegmentationOptions options)
    : options_(std::move(options)) {
  options_.Validate();
  if (options_.planes == PlaneSegmentationOptions::Planes::kPcl)
    extractor_ = std::make_unique<PclPlaneExtractor>(options_.extraction);
  else
    extractor_ = std::make_unique<FastPlaneExtractor>(options_.extraction, FastPlaneOptions{});
}

Detections PlaneSegmentation::Detect(const SensorFrame& f) {
  // The player mask is indexed by depth pixel; readers check their images
  // (sensors/tum_dataset.cpp), this keeps any other caller from reading past one.
  if (f.depth.type() != CV_32FC1 ||
      (!f.player.empty() && (f.player.size() != f.depth.size() || f.player.type() != CV_8UC1)))
    throw std::invalid_argument(
        "plane_segmentation: depth must be float, the player mask 8-bit at the depth's size");
  const PlaneSegmentationOptions& o = options_;
  Detections d;
  d.timestamp = f.timestamp;
  StageTimer timer(d);
  // Frames already at 320x240 (the Kinect's QVGA mode) are not downsampled again; point counts
  // given "at full resolution" mean 640x480 whatever the input.
  const int ds = std::max(1, std::min(o.downsample, f.depth.cols / 320));
  const double scale = double(f.depth.cols / ds) * double(f.depth.rows / ds) / (640.0 * 480.0);

  // 1. Organized cloud at 2x2 blocks (seed 000 section 3.2.1).
  cv::Mat small = DownsampleDepth(f.depth, ds);
  FillIsolatedHoles(small);
  const PinholeIntrinsics K = f.intrinsics.Downsampled(ds);
  if (!cloud_) cloud_ = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  ToOrganizedCloud(small, K, *cloud_);
  const auto& cloud = cloud_;
  const int W = small.cols, H = small.rows, N = W * H;
  const UserFrame uf = UserFrame::FromAccelerometer(f.accel);
  d.up_C = uf.up_C;
  timer.Lap("cloud");

  // 2. Planes (PCL integral-image normals + OMPS, or the fast cell-based path).
  const PlaneExtraction ex = extractor_->Extract(*cloud);
  timer.Add(ex.timings_ms);

  // 3. Ground, walls and other planes, from the plane coefficients rotated by gravity.
  using Kind = DetectedPlane::Kind;
  const double cos_ground = std::cos(o.ground_angle), sin_wall = std::sin(o.wall_angle);
  std::vector<DetectedPlane> planes(ex.planes.size());
  std::vector<std::vector<int>> members(ex.planes.size());
  for (size_t k = 0; k < members.size(); ++k)
    members[k].reserve(size_t(std::max(0, ex.planes[k].inliers)));
  for (int i = 0; i < N; ++i)
    if (const int l = ex.labels.ptr<int>()[i]; l >= 0) members[size_t(l)].push_back(i);
  auto point = [&](int i) {
    const auto& p = cloud->points[size_t(i)];
    return Eigen::Vector3f(p.x, p.y, p.z);
  };
  int ground = -1;
  // The floor's height before the planes are classified: the largest horizontal plane in the
  // ground band, else the mount height.
  double ground_height_hint = o.assumed_sensor_height;
  {
    int best = 0;
    for (const auto& r : ex.planes) {
      const double c = r.coefficients.head<3>().dot(uf.up_C), h = r.coefficients[3] * c;
      if (c > cos_ground && h >= o.ground_height_min && h <= o.ground_height_max &&
          r.inliers > best)
        best = r.inliers, ground_height_hint = h;
    }
  }
  for (size_t i = 0; i < ex.planes.size(); ++i) {
    DetectedPlane& p = planes[i];
    const PlaneRegion& r = ex.planes[i];
    p.coefficients_C = r.coefficients;
    const Eigen::Vector3f n = r.coefficients.head<3>();
    p.normal_G = uf.ToG(n);
    p.inliers = r.inliers;
    const double cos_up = n.dot(uf.up_C);
    p.height = r.coefficients[3] * cos_up;  // the sensor is d from the plane along n
    if (cos_up > cos_ground) {
      p.kind = Kind::kHorizontal;
      if (p.height >= o.ground_height_min && p.height <= o.ground_height_max &&
          r.inliers >= o.ground_min_points * scale &&
          (ground < 0 || r.inliers > planes[size_t(ground)].inliers))
        ground = int(i);
    } else if (cos_up < -cos_ground) {
      p.kind = Kind::kCeiling;
    } else if (std::abs(cos_up) < sin_wall && r.inliers >= o.wall_min_points * scale) {
      // Extent up and along the plane's horizontal direction; a plane cut by the top of the
      // image goes on above what the camera sees (a walker's camera looking down sees walls
      // only near the floor).
      const Eigen::Vector3f along = uf.up_C.cross(n).normalized();
      float lo = 1e9f, hi = -1e9f, left = 1e9f, right = -1e9f;
      bool cut_by_top = false;
      for (int k : members[i]) {
        const Eigen::Vector3f x = point(k);
        const float h = uf.Up(x), a = along.dot(x);
        lo = std::min(lo, h), hi = std::max(hi, h), left = std::min(left, a),
        right = std::max(right, a);
        cut_by_top |= k < 2 * W;
      }
      // A plane cut by the top of the image must come down to the floor to count as tall: the
      // topmost riser of a flight seen from a walker is cut too, but starts steps above it.
      const bool reaches_floor = lo <= -(ground_height_hint - 0.1);
      const bool tall = hi - lo >= o.wall_min_extent || (cut_by_top && reaches_floor);
      p.kind = tall && right - left >= o.wall_min_width ? Kind::kWall : Kind::kOther;
    }
  }
  if (ground >= 0) planes[size_t(ground)].kind = Kind::kGround;
  d.ground_found = ground >= 0;
  const double ground_height =
      ground >= 0 ? planes[size_t(ground)].height : o.assumed_sensor_height;
  timer.Lap("classify");

  // 4. Refinement: points near the ground or a wall plane join it (seed 000 section 3.2.3).
  std::vector<uint8_t> label(size_t(N), kLabelNone);
  std::vector<int> plane_of(size_t(N), -1);
  for (int i = 0; i < N; ++i) {
    if (!std::isfinite(cloud->points[size_t(i)].z)) continue;
    const int l = ex.labels.ptr<int>()[i];
    plane_of[size_t(i)] = l;
    label[size_t(i)] = l < 0                                     ? kLabelObstacle
                       : planes[size_t(l)].kind == Kind::kGround ? kLabelGround
                       : planes[size_t(l)].kind == Kind::kWall   ? kLabelWall
                                                                 : kLabelPlane;
  }
  std::vector<int> wall_planes;
  for (size_t i = 0; i < planes.size(); ++i)
    if (planes[i].kind == Kind::kWall) wall_planes.push_back(int(i));
  for (int i = 0; i < N; ++i) {
    if (label[size_t(i)] != kLabelObstacle && label[size_t(i)] != kLabelPlane) continue;
    const Eigen::Vector3f x = point(i);
    const float band = std::max(float(o.refine_distance), NoiseBand(x.z()));
    if (ground >= 0 && std::abs(planes[size_t(ground)].coefficients_C.head<3>().dot(x) +
                                planes[size_t(ground)].coefficients_C[3]) < band) {
      label[size_t(i)] = kLabelGround, plane_of[size_t(i)] = ground;
      continue;
    }
    const float wall_band = std::max(float(o.wall_refine_distance), NoiseBand(x.z()));
    for (int w : wall_planes) {
      const auto& c = planes[size_t(w)].coefficients_C;
      if (std::abs(c.head<3>().dot(x) + c[3]) < wall_band) {
        label[size_t(i)] = kLabelWall, plane_of[size_t(i)] = w;
        break;
      }
    }
  }
  timer.Lap("plane_membership");

  // 5. People from the player mask (seed 000 section 3.2.4: the Kinect SDK's human index).
  std::map<int, std::vector<int>> people;
  if (o.use_player_mask && !f.player.empty() && cv::countNonZero(f.player) > 0) {
    for (int v = 0; v < H; ++v)
      for (int u = 0; u < W; ++u) {
        int id = 0;
        for (int dv = 0; dv < ds && !id; ++dv)
          for (int du = 0; du < ds && !id; ++du)
            id = f.player.at<uint8_t>(v * ds + dv, u * ds + du);
        const int i = v * W + u;
        if (id && std::isfinite(cloud->points[size_t(i)].z))
          people[id].push_back(i), label[size_t(i)] = kLabelMoving;
      }
  }
  timer.Lap("people");

  // 6. Stairs and drops from horizontal planes offset from the ground.
  const double fhw = o.warning.front_half_width;
  auto ahead = [&](const Eigen::Vector3f& g) { return g.z() > 0.2f && std::abs(g.x()) < 1.0f; };
  std::vector<Level> below, above;
  for (size_t i = 0; i < planes.size(); ++i) {
    if (planes[i].kind != Kind::kHorizontal || int(i) == ground) continue;
    if (planes[i].inliers < 0.25 * o.min_obstacle_points * scale) continue;
    if (!ahead(uf.ToG(ex.planes[i].centroid))) continue;
    const double offset = planes[i].height - ground_height;
    if (offset >= std::min(o.step_min_rise, o.drop_min_depth))
      below.push_back({int(i), offset});
    else if (-offset >= o.step_min_rise && -offset <= 1.5)
      above.push_back({int(i), offset});
  }
  auto stair_like = [&](std::vector<Level> levels) {  // consistent rises from the ground on
    std::sort(levels.begin(), levels.end(), [](const Level& a, const Level& b) {
      return std::abs(a.offset) < std::abs(b.offset);
    });
    std::vector<double> rises;
    double previous = 0;
    for (const auto& l : levels) {
      const double rise = std::abs(l.offset) - previous;
      if (rise < o.step_min_rise * 0.5) continue;  // the same level split in two
      if (rise > o.step_max_rise) break;
      rises.push_back(rise);
      previous = std::abs(l.offset);
    }
    return rises;
  };
  auto nearest_of = [&](const std::vector<Level>& levels) {
    double best = std::numeric_limits<double>::infinity();
    for (const auto& l : levels)
      for (int k : members[size_t(l.plane)]) {
        const Eigen::Vector3f g = uf.ToG(point(k));
        if (std::abs(g.x()) <= fhw) best = std::min(best, double(std::hypot(g.x(), g.z())));
      }
    return best;
  };
  if (!below.empty()) {
    // Where the walking surface ends in front: the farthest ground point in the front sector.
    double edge = nearest_of(below);
    if (ground >= 0) {
      double far_ground = 0;
      for (int k : members[size_t(ground)]) {
        const Eigen::Vector3f g = uf.ToG(point(k));
        if (std::abs(g.x()) <= fhw) far_ground = std::max(far_ground, double(g.z()));
      }
      if (far_ground > 0 && far_ground < edge) edge = far_ground;
    }
    const auto rises = stair_like(below);
    if (std::isfinite(edge)) {
      if (rises.size() >= 2) {
        std::vector<double> r = rises;
        std::nth_element(r.begin(), r.begin() + r.size() / 2, r.end());
        d.stairs = DetectedStairs{false, edge, int(rises.size()), r[r.size() / 2]};
      } else {
        double depth = 0;
        for (const auto& l : below) depth = std::max(depth, l.offset);
        d.drop = DetectedDrop{edge, depth};
      }
      for (const auto& l : below)
        for (int k : members[size_t(l.plane)]) label[size_t(k)] = kLabelStairs;
    }
  }
  if (!d.stairs && !d.drop && ground >= 0) {
    // The ground ends ahead, and where the floor would go on the image shows no surface or one
    // below the floor: a drop whose bottom the sensor cannot see.
    const Eigen::Vector4f& gc = planes[size_t(ground)].coefficients_C;
    double edge = 0;
    for (int k : members[size_t(ground)]) {
      const Eigen::Vector3f g = uf.ToG(point(k));
      if (std::abs(g.x()) <= fhw) edge = std::max(edge, double(g.z()));
    }
    for (int i = 0; i < N; ++i)
      if (label[size_t(i)] == kLabelGround) {
        const Eigen::Vector3f g = uf.ToG(point(i));
        if (std::abs(g.x()) <= fhw) edge = std::max(edge, double(g.z()));
      }
    int beyond = 0, floor = 0;
    const double far = std::min(o.warning.far_max, 3.8);
    if (edge > 0.3 && edge < far - 0.5) {
      std::vector<float> xs(static_cast<size_t>(W)),
          ys(static_cast<size_t>(H));  // the rays' parts, once per column and row
      for (int u = 0; u < W; ++u) xs[size_t(u)] = float((u - K.cx) / K.fx);
      for (int v = 0; v < H; ++v) ys[size_t(v)] = float((v - K.cy) / K.fy);
      for (int v = 0; v < H; ++v)
        for (int u = 0; u < W; ++u) {
          const Eigen::Vector3f ray(xs[size_t(u)], ys[size_t(v)], 1.0f);
          const float denom = gc.head<3>().dot(ray);
          if (denom >= 0) continue;        // this pixel's ray never meets the floor
          const float t = -gc[3] / denom;  // the floor's depth along this pixel's ray
          const Eigen::Vector3f g = uf.ToG(ray * t);
          if (std::abs(g.x()) > fhw || g.z() < edge + 0.2 || g.z() > far) continue;
          const float z = cloud->points[size_t(v) * W + u].z;
          if (!std::isfinite(z) || z > t * 1.03f + 0.05f)
            ++beyond;  // nothing, or below the floor
          else if (std::abs(z - t) <= std::max(0.05f, 0.03f * t))
            ++floor;
        }
    }
    if (beyond + floor > 50 && beyond >= o.drop_hole_fraction * (beyond + floor))
      d.drop = DetectedDrop{edge, std::numeric_limits<double>::infinity()};
  }
  if (!d.stairs && !above.empty()) {
    const auto rises = stair_like(above);
    if (rises.size() >= 2) {
      // The risers and nosings between the treads belong to the stairs too: every point no
      // higher than the top tread, from just before the first tread on, in its width.
      double top = 0, xmin = 1e9, xmax = -1e9;
      for (const auto& l : above) {
        top = std::max(top, -l.offset);
        for (int k : members[size_t(l.plane)]) {
          const Eigen::Vector3f g = uf.ToG(point(k));
          xmin = std::min(xmin, double(g.x())), xmax = std::max(xmax, double(g.x()));
        }
      }
      const double first = nearest_of(above) - 2 * o.step_max_rise;
      double nearest = nearest_of(above);
      for (int i = 0; i < N; ++i) {
        if (label[size_t(i)] != kLabelObstacle && label[size_t(i)] != kLabelPlane) continue;
        const Eigen::Vector3f x = point(i), g = uf.ToG(x);
        const double h = ground_height + uf.Up(x), dist = std::hypot(g.x(), g.z());
        if (h <= top + 0.05 && dist >= first && g.x() >= xmin && g.x() <= xmax) {
          label[size_t(i)] = kLabelStairs;
          if (std::abs(g.x()) <= fhw) nearest = std::min(nearest, dist);
        }
      }
      std::vector<double> r = rises;
      std::nth_element(r.begin(), r.begin() + r.size() / 2, r.end());
      d.stairs = DetectedStairs{true, nearest, int(rises.size()), r[r.size() / 2]};
      for (const auto& l : above)
        for (int k : members[size_t(l.plane)]) label[size_t(k)] = kLabelStairs;
    }
  }
  timer.Lap("stairs");

  // 7. Euclidean clustering of what is left, on the organized grid (NaN-masked cloud: PCL
  // 1.13's label exclusion acts as an inclusion list, NOTES-PCL.md).
  if (!masked_) masked_ = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  const auto& masked = masked_;
  masked->header = cloud->header;
  masked->resize(size_t(N));
  masked->width = cloud->width, masked->height = cloud->height, masked->is_dense = false;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (int i = 0; i < N; ++i) {
    bool keep = label[size_t(i)] == kLabelObstacle || label[size_t(i)] == kLabelPlane;
    if (keep && plane_of[size_t(i)] >= 0 &&
        planes[size_t(plane_of[size_t(i)])].kind == Kind::kCeiling)
      keep = false;
    if (keep) {
      const double h = ground_height + uf.Up(point(i));
      keep = h >= o.min_obstacle_height && h <= o.max_obstacle_height;
    }
    masked->points[size_t(i)] = keep ? cloud->points[size_t(i)] : pcl::PointXYZ(nan, nan, nan);
    if (!keep && label[size_t(i)] == kLabelObstacle) label[size_t(i)] = kLabelNone;
  }
  auto comparator = std::make_shared<pcl::EuclideanClusterComparator<pcl::PointXYZ, pcl::Label>>();
  comparator->setInputCloud(masked);
  comparator->setDistanceThreshold(float(o.cluster_distance), true);  // x z^2: the noise grows so
  pcl::OrganizedConnectedComponentSegmentation<pcl::PointXYZ, pcl::Label> occ(comparator);
  occ.setInputCloud(masked);
  pcl::PointCloud<pcl::Label> cluster_labels;
  std::vector<pcl::PointIndices> clusters;
  occ.segment(cluster_labels, clusters);
  timer.Lap("clustering");

  // 8. Obstacles above the size threshold, and fusion into the warning.
  auto mask_of = [&](const std::vector<int>& idx) {
    cv::Mat m = cv::Mat::zeros(H, W, CV_8U);
    for (int k : idx) m.ptr<uint8_t>()[k] = 255;
    return ds == 1 ? m : UpsampleNearest(m, ds);  // m owns its pixels: no copy needed
  };
  const int min_points = std::max(1, int(std::lround(o.min_obstacle_points * scale)));
  for (const auto& c : clusters) {
    if (int(c.indices.size()) < min_points) {
      for (int k : c.indices) label[size_t(k)] = kLabelNone;
      continue;
    }
    std::vector<Eigen::Vector3f> pts;
    pts.reserve(c.indices.size());
    for (int k : c.indices) pts.push_back(point(k)), label[size_t(k)] = kLabelObstacle;
    DetectedObstacle ob = MakeObstacle(pts, uf, mask_of(c.indices), false);
    ob.points = int(pts.size());
    ob.bottom_height = BottomHeight(ob, ground_height, f.depth.rows);
    d.obstacles.push_back(std::move(ob));
  }
  for (auto& [id, idx] : people) {
    if (int(idx.size()) < min_points / 2) continue;
    std::vector<Eigen::Vector3f> pts;
    for (int k : idx) pts.push_back(point(k));
    DetectedObstacle person = MakeObstacle(pts, uf, mask_of(idx), true);
    person.bottom_height = BottomHeight(person, ground_height, f.depth.rows);
    d.obstacles.push_back(std::move(person));
  }
  // A wall across the walking direction, close ahead, blocks the path.
  for (int w : wall_planes) {
    if (planes[size_t(w)].normal_G.z() > -0.8f) continue;  // not facing the user
    double nearest = std::numeric_limits<double>::infinity();
    for (int k : members[size_t(w)]) {
      const Eigen::Vector3f g = uf.ToG(point(k));
      if (std::abs(g.x()) <= fhw) nearest = std::min(nearest, double(std::hypot(g.x(), g.z())));
    }
    if (nearest <= o.warning.blocked_distance && (!d.blocked_at || nearest < *d.blocked_at))
      d.blocked_at = nearest;
  }
  d.planes = std::move(planes);
  d.warning = FuseWarning(d, o.warning);
  cv::Mat small_labels(H, W, CV_8U, label.data());
  d.labels = UpsampleNearest(small_labels, ds);
  timer.Lap("fusion");
  timer.Finish();
  return d;
}

}  // namespace etasim
