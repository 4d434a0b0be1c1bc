// FastPlaneExtractor (etasim's cell-based plane path) against analytic truth, against the PCL
// reference path on rendered Kinect frames, and against the PCL path's speed.
#include "detectors/fast_plane_extractor.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "detectors/organized_cloud.h"
#include "scenes/scenario_loader.h"
#include "sim/engine/device_rig.h"
#include "test_support.h"

namespace etasim {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

double Sigma(double z) {
  return 0.0012 + 0.0019 * (z - 0.4) * (z - 0.4);
}

// ---------------------------------------------------------------------------------------------
// Analytic scenes in a level body frame B (x right, y down, z forward, camera at the origin).

struct Face {
  Eigen::Vector3d n;  ///< n . x + d = 0 in B
  double d;
  Eigen::Vector3d lo, hi;  ///< bounds of the face's points (infinite for floor and wall)
  int plane;               ///< truth plane id
};

struct SyntheticScene {
  std::vector<Face> faces;
  int planes = 0;
  int AddPlane(const Eigen::Vector3d& n, double d) {
    const double inf = std::numeric_limits<double>::infinity();
    faces.push_back(
        {n, d, Eigen::Vector3d::Constant(-inf), Eigen::Vector3d::Constant(inf), planes});
    return planes++;
  }
  /// Axis-aligned box: six faces, each its own truth plane.
  void AddBox(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
    for (int axis = 0; axis < 3; ++axis)
      for (int side = 0; side < 2; ++side) {
        Eigen::Vector3d n = Eigen::Vector3d::Zero();
        n[axis] = 1;
        const double at = side == 0 ? lo[axis] : hi[axis];
        Eigen::Vector3d flo = lo, fhi = hi;
        flo[axis] = fhi[axis] = at;
        faces.push_back({n, -at, flo, fhi, planes++});
      }
  }
};

SyntheticScene Floor() {
  SyntheticScene s;
  s.AddPlane({0, 1, 0}, -1.0);  // y = 1: 1 m below the camera
  return s;
}
SyntheticScene FloorAndWall() {
  SyntheticScene s = Floor();
  s.AddPlane({0, 0, 1}, -3.0);  // z = 3: a wall 3 m ahead
  return s;
}
SyntheticScene FloorAndBox() {
  SyntheticScene s = Floor();
  s.AddBox({0.1, 0.45, 1.8}, {0.75, 1.0, 2.4});  // 0.55 m high, to the right of the walk line
  return s;
}
/// A pillar right in front of the camera cuts the visible floor into a left and a right part.
SyntheticScene FloorAndPillar() {
  SyntheticScene s = Floor();
  s.AddBox({-0.1, -3.0, 0.6}, {0.1, 1.0, 0.75});
  return s;
}

struct Truth {
  cv::Mat depth;                        ///< CV_32F, NaN = none
  cv::Mat plane;                        ///< CV_32S truth plane id, -1 = none
  std::vector<Eigen::Vector4f> planes;  ///< truth planes in the camera frame, oriented
  std::vector<int> visible;             ///< pixels of each truth plane
  PinholeIntrinsics K;
};

/// Ray-casts the scene from a camera pitched down by `pitch_deg`; depth beyond `max_range`
/// (m, along the optical axis) is NaN, as a Kinect reports nothing there.
Truth Render(const SyntheticScene& scene, double pitch_deg, double max_range = 5.0,
             int downsample = 2) {
  Truth t;
  t.K = PinholeIntrinsics{}.Downsampled(downsample);
  const Eigen::Matrix3d R_BC =
      Eigen::AngleAxisd(-pitch_deg * kDeg, Eigen::Vector3d::UnitX()).toRotationMatrix();
  t.depth =
      cv::Mat(t.K.height, t.K.width, CV_32F, cv::Scalar(std::numeric_limits<float>::quiet_NaN()));
  t.plane = cv::Mat(t.K.height, t.K.width, CV_32S, cv::Scalar(-1));
  t.visible.assign(size_t(scene.planes), 0);
  for (int p = 0; p < scene.planes; ++p) {
    for (const Face& f : scene.faces)
      if (f.plane == p) {
        const Eigen::Vector3f n = (R_BC.transpose() * f.n).cast<float>();
        t.planes.push_back(OrientTowardsOrigin(Eigen::Vector4f(n.x(), n.y(), n.z(), float(f.d))));
        break;
      }
  }
  for (int v = 0; v < t.K.height; ++v)
    for (int u = 0; u < t.K.width; ++u) {
      const Eigen::Vector3d r = R_BC * t.K.Ray(u, v);  // r_C has z = 1: the ray parameter is depth
      double best = std::numeric_limits<double>::infinity();
      int plane = -1;
      for (const Face& f : scene.faces) {
        const double den = f.n.dot(r);
        if (std::fabs(den) < 1e-12) continue;
        const double s = -f.d / den;
        if (!(s > 0 && s < best)) continue;
        const Eigen::Vector3d x = s * r;
        if ((x.array() < f.lo.array() - 1e-9).any() || (x.array() > f.hi.array() + 1e-9).any())
          continue;
        best = s, plane = f.plane;
      }
      if (plane < 0 || best > max_range) continue;
      t.depth.at<float>(v, u) = float(best);
      t.plane.at<int>(v, u) = plane;
      ++t.visible[size_t(plane)];
    }
  return t;
}

/// Kinect-like noise along each pixel's ray (sigma of depth z) and `holes` of random NaNs.
cv::Mat AddNoise(const Truth& t, double holes, uint32_t seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::bernoulli_distribution hole(holes);
  cv::Mat depth = t.depth.clone();
  for (int v = 0; v < depth.rows; ++v)
    for (int u = 0; u < depth.cols; ++u) {
      float& z = depth.at<float>(v, u);
      if (!std::isfinite(z)) continue;
      const double len = t.K.Ray(u, v).norm();  // range = z * len
      const double range = z * len + Sigma(z) * gauss(rng);
      z = hole(rng) ? std::numeric_limits<float>::quiet_NaN() : float(range / len);
    }
  return depth;
}

double AngleDeg(const Eigen::Vector4f& a, const Eigen::Vector4f& b) {
  const double c =
      std::clamp(double(a.head<3>().normalized().dot(b.head<3>().normalized())), -1.0, 1.0);
  return std::acos(c) / kDeg;
}

struct Check {
  double angle_deg, offset_m;  ///< tolerances
  double min_coverage, max_wrong;
  int large =
      1500;  ///< truth planes with at least this many visible pixels must be found (320x240)
};

/// Matches found planes to truth planes and checks coverage and mislabelled pixels.
void ExpectPlanesMatchTruth(const Truth& t, const PlaneExtraction& e, const Check& c,
                            const std::string& what) {
  SCOPED_TRACE(what);
  ASSERT_EQ(e.labels.type(), CV_32S);
  ASSERT_EQ(e.labels.size(), t.plane.size());
  // Count labels per (found, truth) pair.
  std::vector<std::vector<int>> hits(e.planes.size(), std::vector<int>(t.planes.size(), 0));
  for (int v = 0; v < t.plane.rows; ++v)
    for (int u = 0; u < t.plane.cols; ++u) {
      const int l = e.labels.at<int>(v, u), tp = t.plane.at<int>(v, u);
      ASSERT_LT(l, int(e.planes.size()));
      if (l >= 0 && tp >= 0) ++hits[size_t(l)][size_t(tp)];
    }
  // Every found plane must be a truth plane (no spurious planes): of the truth planes within
  // the tolerance (a box's hidden bottom is the floor's plane), the one it covers most.
  std::vector<int> truth_of(e.planes.size(), -1);
  for (size_t k = 0; k < e.planes.size(); ++k) {
    double best_angle = 1e9, best_offset = 1e9;
    for (size_t p = 0; p < t.planes.size(); ++p) {
      const double a = AngleDeg(e.planes[k].coefficients, t.planes[p]);
      const double o = std::fabs(e.planes[k].coefficients[3] - t.planes[p][3]);
      if (a <= c.angle_deg && o <= c.offset_m &&
          (truth_of[k] < 0 || hits[k][p] > hits[k][size_t(truth_of[k])]))
        truth_of[k] = int(p);
      if (a + 100 * o < best_angle + 100 * best_offset) best_angle = a, best_offset = o;
    }
    EXPECT_GE(truth_of[k], 0) << "found plane " << k << " (" << e.planes[k].coefficients.transpose()
                              << ", " << e.planes[k].inliers
                              << " inliers) matches no truth plane; nearest is " << best_angle
                              << " deg / " << best_offset << " m off";
  }
  int wrong = 0;
  const int total = t.plane.rows * t.plane.cols;
  for (int i = 0; i < total; ++i) {
    const int l = e.labels.ptr<int>()[i];
    if (l >= 0 && t.plane.ptr<int>()[i] != truth_of[size_t(l)]) ++wrong;
  }
  EXPECT_LT(wrong, c.max_wrong * total)
      << wrong << " of " << total << " pixels labelled to the wrong plane";
  int large = 0, found_large = 0;
  for (size_t p = 0; p < t.planes.size(); ++p) {
    if (t.visible[p] < c.large) continue;
    ++large;
    int matches = 0, covered = 0;
    for (size_t k = 0; k < e.planes.size(); ++k)
      if (truth_of[k] == int(p)) ++matches, covered += hits[k][p];
    EXPECT_EQ(matches, 1) << "truth plane " << p << " (" << t.planes[p].transpose() << ", "
                          << t.visible[p] << " px) found " << matches << " times";
    found_large += matches == 1;
    const double coverage = double(covered) / t.visible[p];
    EXPECT_GE(coverage, c.min_coverage) << "truth plane " << p << ": labels cover " << covered
                                        << " of " << t.visible[p] << " visible pixels";
    std::printf("[ %s ] truth plane %zu: %d px visible, coverage %.4f\n", what.c_str(), p,
                t.visible[p], coverage);
  }
  EXPECT_EQ(found_large, large) << "large planes found";
  EXPECT_GT(large, 0);
}

PlaneExtraction RunFast(const cv::Mat& depth, const PinholeIntrinsics& K) {
  FastPlaneExtractor fast{PlaneExtractionOptions{}};
  return fast.Extract(*ToOrganizedCloud(depth, K));
}

struct Case {
  const char* name;
  SyntheticScene (*scene)();
  int planes;  ///< expected large truth planes
};

const Case kCases[] = {{"floor", Floor, 1},
                       {"floor+wall", FloorAndWall, 2},
                       {"floor+box", FloorAndBox, 3},
                       {"floor+pillar", FloorAndPillar, 2}};

TEST(FastPlaneExtractor, CleanSyntheticPlanesExactAndPixelAccurate) {
  for (const Case& c : kCases) {
    const Truth t = Render(c.scene(), 25.0);
    int large = 0;
    for (int px : t.visible) large += px >= 1500;
    ASSERT_EQ(large, c.planes) << c.name << ": the scene itself changed";
    ExpectPlanesMatchTruth(t, RunFast(t.depth, t.K), {1.0, 0.01, 0.95, 0.01}, c.name);
  }
}

TEST(FastPlaneExtractor, FloorCutByAPillarIsOnePlane) {
  const Truth t = Render(FloorAndPillar(), 25.0);
  // The pillar must really cut the floor: no floor pixel in the pillar's image columns.
  int left = 0, right = 0;
  for (int v = 0; v < t.plane.rows; ++v)
    for (int u = 0; u < t.plane.cols; ++u)
      if (t.plane.at<int>(v, u) == 0) (u < t.K.width / 2 ? left : right)++;
  ASSERT_GT(left, 3000);
  ASSERT_GT(right, 3000);
  for (int v = 0; v < t.plane.rows; ++v)
    ASSERT_NE(t.plane.at<int>(v, int(t.K.cx)), 0) << "row " << v;
  const PlaneExtraction e = RunFast(t.depth, t.K);
  int floors = 0;
  for (const auto& p : e.planes) floors += AngleDeg(p.coefficients, t.planes[0]) < 1.0;
  EXPECT_EQ(floors, 1) << "both halves of the floor are one plane";
}

TEST(FastPlaneExtractor, NoisySyntheticPlanesWithHoles) {
  uint32_t seed = 1;
  for (const Case& c : kCases) {
    const Truth t = Render(c.scene(), 25.0);
    for (int rep = 0; rep < 3; ++rep) {
      const cv::Mat noisy = AddNoise(t, 0.01, seed++);
      ExpectPlanesMatchTruth(t, RunFast(noisy, t.K), {2.0, 0.02, 0.92, 0.02},
                             std::string(c.name) + " noisy #" + std::to_string(rep));
    }
  }
}

TEST(FastPlaneExtractor, FullResolutionWithLargerCells) {
  const Truth t = Render(FloorAndBox(), 25.0, 5.0, 1);
  ASSERT_EQ(t.plane.cols, 640);
  PlaneExtractionOptions o;
  o.min_inliers = 1200;  // 300 at 320x240
  FastPlaneOptions f;
  f.cell_size = 20;  // the same 32x24 grid
  FastPlaneExtractor fast(o, f);
  const auto cloud = ToOrganizedCloud(t.depth, t.K);
  const PlaneExtraction e = fast.Extract(*cloud);
  ExpectPlanesMatchTruth(t, e, {1.0, 0.01, 0.95, 0.01, 4 * 1500}, "floor+box 640x480");
  const auto t0 = std::chrono::steady_clock::now();
  (void)fast.Extract(*cloud);
  std::printf(
      "  640x480, cells of 20 px: %.3f ms\n",
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
}

TEST(FastPlaneExtractor, FillsTheResultContract) {
  const Truth t = Render(FloorAndBox(), 25.0);
  const PlaneExtraction e = RunFast(t.depth, t.K);
  ASSERT_FALSE(e.planes.empty());
  std::vector<int> count(e.planes.size(), 0);
  for (int i = 0; i < int(e.labels.total()); ++i) {
    const int l = e.labels.ptr<int>()[i];
    ASSERT_GE(l, -1);
    if (l >= 0) {
      ASSERT_LT(l, int(e.planes.size()));
      ++count[size_t(l)];
      EXPECT_TRUE(std::isfinite(t.depth.ptr<float>()[i])) << "only valid pixels are labelled";
    }
  }
  for (size_t k = 0; k < e.planes.size(); ++k) {
    const auto& p = e.planes[k];
    EXPECT_EQ(p.inliers, count[k]) << "inliers = labelled pixels";
    EXPECT_GE(p.inliers, PlaneExtractionOptions{}.min_inliers);
    EXPECT_NEAR(p.coefficients.head<3>().norm(), 1.0, 1e-5);
    EXPECT_GT(p.coefficients[3], 0) << "oriented towards the origin";
    EXPECT_NEAR(p.coefficients.head<3>().dot(p.centroid) + p.coefficients[3], 0.0, 1e-3)
        << "centroid on the plane";
  }
  std::vector<std::string> stages;
  for (const auto& [name, ms] : e.timings_ms) {
    stages.push_back(name);
    EXPECT_GE(ms, 0.0);
  }
  EXPECT_EQ(stages, (std::vector<std::string>{"cells", "grow", "refine"}));
}

TEST(FastPlaneExtractor, BadOptionsNameTheField) {
  auto message = [](FastPlaneOptions f, PlaneExtractionOptions o = {}) -> std::string {
    try {
      FastPlaneExtractor e(o, f);
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "(no exception)";
  };
  FastPlaneOptions f;
  f.cell_size = 0;
  EXPECT_NE(message(f).find("cell_size = 0"), std::string::npos) << message(f);
  f = {};
  f.min_valid_fraction = 1.5;
  EXPECT_NE(message(f).find("min_valid_fraction = 1.5"), std::string::npos) << message(f);
  f = {};
  f.noise_factor = -1;
  EXPECT_NE(message(f).find("noise_factor = -1"), std::string::npos) << message(f);
  f = {};
  f.sigma_a = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(message(f).find("sigma_a"), std::string::npos) << message(f);
  PlaneExtractionOptions o;
  o.angular_threshold = 0;
  EXPECT_NE(message({}, o).find("angular_threshold"), std::string::npos) << message({}, o);
  EXPECT_EQ(message({}), "(no exception)");
  FastPlaneExtractor ok{PlaneExtractionOptions{}};
  pcl::PointCloud<pcl::PointXYZ> unorganized(100, 1);
  EXPECT_THROW(ok.Extract(unorganized), std::invalid_argument);
}

// ---------------------------------------------------------------------------------------------
// Rendered Kinect frames of the default scenario along a walk: agreement with and speed against
// the PCL path.

class FastPlaneOnRenderedFrames : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const Scenario s = DefaultScenario();
    auto scene = std::make_shared<Scene>(BuildScene(s));
    auto geometry = std::make_shared<SceneGeometry>(scene);
    const DeviceRig rig = MakeDeviceRig(s);
    const StraightWalk body(s, *scene, 0.8, true);
    RayCaster caster(geometry);
    uint64_t index = 0;
    for (double t : kTimes) {
      caster.SetTime(t);
      const Frame f = KinectV1(std::get<KinectOptions>(rig.sensor), 7)
                          .Capture(caster, body.Camera(rig.mount, t), body.X_WB(t), t, index++);
      cv::Mat depth = DownsampleDepth(f.observed.depth, 2);
      FillIsolatedHoles(depth);
      clouds_.push_back(ToOrganizedCloud(depth, f.observed.intrinsics.Downsampled(2)));
    }
  }
  static void TearDownTestSuite() { clouds_.clear(); }
  static constexpr double kTimes[] = {1.0, 5.0, 10.0, 16.0};
  static inline std::vector<pcl::PointCloud<pcl::PointXYZ>::Ptr> clouds_;
};

struct Counterpart {
  bool found = false;                      ///< some plane within 2 degrees and 2 cm
  double angle_deg = 1e9, offset_m = 1e9;  ///< of the closest such plane, else of the nearest
};

Counterpart FindCounterpart(const PlaneRegion& p, const std::vector<PlaneRegion>& others) {
  Counterpart best;
  for (const auto& o : others) {
    const double a = AngleDeg(p.coefficients, o.coefficients);
    const double d = std::fabs(p.coefficients[3] - o.coefficients[3]);
    const bool ok = a <= 2.0 && d <= 0.02;
    // Prefer planes within the tolerance, then the closest in the combined sense (1 deg ~ 1 cm).
    if ((ok && !best.found) ||
        (ok == best.found && a + 100 * d < best.angle_deg + 100 * best.offset_m))
      best = {ok, a, d};
  }
  return best;
}

void PrintPlanes(const char* who, const PlaneExtraction& e) {
  for (size_t k = 0; k < e.planes.size(); ++k) {
    const auto& p = e.planes[k];
    std::printf(
        "    %s %2zu: n = (%+.4f %+.4f %+.4f) d = %.4f inliers %5d centroid (%+.2f %+.2f %+.2f)\n",
        who, k, p.coefficients[0], p.coefficients[1], p.coefficients[2], p.coefficients[3],
        p.inliers, p.centroid.x(), p.centroid.y(), p.centroid.z());
  }
}

TEST_F(FastPlaneOnRenderedFrames, LargePlanesAgreeWithPclPath) {
  constexpr int kLarge = 2500;
  PclPlaneExtractor pcl_path{PlaneExtractionOptions{}};
  FastPlaneExtractor fast_path{PlaneExtractionOptions{}};
  double max_angle = 0, max_offset = 0;
  int compared = 0;
  for (size_t f = 0; f < clouds_.size(); ++f) {
    SCOPED_TRACE("frame at t = " + std::to_string(kTimes[f]));
    const PlaneExtraction ref = pcl_path.Extract(*clouds_[f]);
    const PlaneExtraction fast = fast_path.Extract(*clouds_[f]);
    std::printf("  t = %.1f s: PCL %zu planes, fast %zu planes\n", kTimes[f], ref.planes.size(),
                fast.planes.size());
    PrintPlanes("pcl ", ref);
    PrintPlanes("fast", fast);
    int large_ref = 0;
    for (const auto& [mine, theirs, who] :
         {std::tuple{&ref, &fast, "PCL"}, std::tuple{&fast, &ref, "fast"}}) {
      for (const auto& p : mine->planes) {
        if (p.inliers < kLarge) continue;
        if (mine == &ref) ++large_ref;
        const Counterpart n = FindCounterpart(p, theirs->planes);
        ++compared;
        max_angle = std::max(max_angle, n.angle_deg), max_offset = std::max(max_offset, n.offset_m);
        EXPECT_TRUE(n.found) << who << " plane (" << p.coefficients.transpose() << ", " << p.inliers
                             << " inliers) has no counterpart within 2 deg / 2 cm; nearest is "
                             << n.angle_deg << " deg / " << n.offset_m << " m off";
      }
    }
    EXPECT_GT(large_ref, 0) << "the PCL reference finds no large plane (the floor) on this frame";
  }
  std::printf("  agreement over %d large planes: max angle %.3f deg, max offset %.4f m\n", compared,
              max_angle, max_offset);
}

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

template <class F>
double MedianMs(F&& run, int reps) {
  std::vector<double> ms;
  for (int i = 0; i < reps; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    run();
    ms.push_back(
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  }
  return Median(ms);
}

TEST_F(FastPlaneOnRenderedFrames, FastPathIsAtLeastThreeTimesFasterThanPcl) {
  PclPlaneExtractor pcl_path{PlaneExtractionOptions{}};
  FastPlaneExtractor fast_path{PlaneExtractionOptions{}};
  std::vector<double> pcl_ms, fast_ms;
  size_t sink = 0;
  for (size_t f = 0; f < clouds_.size(); ++f) {
    const auto& cloud = *clouds_[f];
    (void)fast_path.Extract(cloud);  // warm the buffers and caches
    (void)pcl_path.Extract(cloud);
    pcl_ms.push_back(MedianMs([&] { sink += pcl_path.Extract(cloud).planes.size(); }, 5));
    fast_ms.push_back(MedianMs([&] { sink += fast_path.Extract(cloud).planes.size(); }, 11));
    std::printf("  t = %4.1f s (%ux%u): PCL %.2f ms, fast %.3f ms (%.1fx)\n", kTimes[f],
                cloud.width, cloud.height, pcl_ms.back(), fast_ms.back(),
                pcl_ms.back() / fast_ms.back());
    const PlaneExtraction e = fast_path.Extract(cloud);
    std::printf("      fast stages:");
    for (const auto& [name, ms] : e.timings_ms) std::printf(" %s %.3f ms", name.c_str(), ms);
    std::printf("\n");
  }
  const double p = Median(pcl_ms), q = Median(fast_ms);
  std::printf(
      "  median over frames: PCL %.2f ms, fast %.3f ms, %.1fx faster (%zu); 2 ms target %s\n", p, q,
      p / q, sink, q <= 2.0 ? "met" : "NOT met");
  EXPECT_GE(p / q, 3.0);
}

}  // namespace
}  // namespace etasim
