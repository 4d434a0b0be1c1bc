// Seed 002's V-disparity detector (detectors/vdisparity_region_growth.h): the ground curve of an
// analytic floor, a box at a known distance, stairs down and up of known rise and run, options.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <opencv2/imgproc.hpp>

#include "detectors/evaluation.h"
#include "detectors/v_disparity.h"
#include "detectors/vdisparity_region_growth.h"
#include "scenes/scenario_loader.h"
#include "scenes/yaml_reader.h"
#include "sensors/kinect_options.h"
#include "sim/engine/frame_source.h"
#include "test_support.h"

namespace etasim {
namespace {

constexpr double kPi = 3.14159265358979323846;

// A level-rolled camera at height h pitched down by `pitch` (rad) over an infinite floor: the
// depth along the optical axis of row v is z = h / (cos(pitch) (v - cy) / f + sin(pitch)).
SensorFrame FloorFrame(double h, double pitch, double max_z = 3.9) {
  SensorFrame f;
  f.depth = cv::Mat(480, 640, CV_32F, cv::Scalar(std::numeric_limits<float>::quiet_NaN()));
  for (int v = 0; v < 480; ++v) {
    const double den = std::cos(pitch) * (v - f.intrinsics.cy) / f.intrinsics.fy + std::sin(pitch);
    const double z = den > 0 ? h / den : -1;
    if (z > 0.5 && z < max_z) f.depth.row(v).setTo(float(z));
  }
  f.accel = 9.81 * Eigen::Vector3d(0, std::cos(pitch), std::sin(pitch));
  return f;
}

using Outcome = test::ScenarioDetection;

Outcome DetectOn(const std::string& yaml, bool clean) {
  return test::DetectOnScenario(yaml, 0, clean, "vdisparity_region_growth");
}

std::string Corridor(const std::string& world, const std::string& extra = "") {
  return "world:\n  corridor: {length: 12, width: 2.2}\n" + world + extra +
         "walker: {start: [0, 0.5], goal: [0, 11]}\n";
}

std::string Describe(const Detections& d) {
  std::string s = std::string(ToString(d.warning.cls)) + " " +
                  std::string(ToString(d.warning.direction)) + " at " +
                  std::to_string(d.warning.distance) + "; obstacles:";
  for (const auto& o : d.obstacles)
    s += " [" + std::to_string(o.distance) + " m, " + std::to_string(o.points) + " px, x " +
         std::to_string(o.box_min.x()) + ".." + std::to_string(o.box_max.x()) + "]";
  if (d.stairs)
    s += d.stairs->up ? " stairs up at " : " stairs down at ",
        s += std::to_string(d.stairs->distance);
  return s;
}

TEST(VDisparity, DepthMapIsLinearInDepthWithZeroForNoReading) {
  cv::Mat z =
      (cv::Mat_<float>(1, 5) << std::numeric_limits<float>::quiet_NaN(), 0.0f, 1.0f, 2.0f, 9.0f);
  const cv::Mat p = DepthTo255(z, 4.0);
  EXPECT_EQ(p.at<uint8_t>(0), 0);
  EXPECT_EQ(p.at<uint8_t>(1), 0);
  EXPECT_EQ(p.at<uint8_t>(2), 64);  // 255 / 4 = 63.75
  EXPECT_EQ(p.at<uint8_t>(3), 128);
  EXPECT_EQ(p.at<uint8_t>(4), 255);
  const VDisparity vd = ComputeVDisparity(p);
  EXPECT_EQ(vd.counts.at<int>(0, 0), 2);
  EXPECT_EQ(vd.image.at<uint8_t>(0, 0), 102) << "eq. (1): 255 * 2 / 5";
}

TEST(VDisparity, QuadraticFitRecoversItsCoefficients) {
  std::vector<double> v, d;
  for (int i = 200; i < 480; i += 3) v.push_back(i), d.push_back(0.004 * i * i - 3.1 * i + 700);
  const GroundCurve g = FitQuadratic(v.data(), d.data(), int(v.size()));
  ASSERT_TRUE(g.found);
  EXPECT_NEAR(g.a, 0.004, 1e-9);
  EXPECT_NEAR(g.b, -3.1, 1e-6);
  EXPECT_NEAR(g.c, 700, 1e-3);
}

// The floor of FloorFrame in the 8-bit map is P(v) = 255 z(v) / 4, a hyperbola in v; the
// ground curve must be its least-squares quadratic over the rows where the floor is seen.
TEST(VDisparity, AnalyticFloorGivesTheLeastSquaresQuadraticOfItsHyperbola) {
  for (const double pitch : {-10.0, -20.0, -30.0}) {
    const double h = 1.0, p = -pitch * kPi / 180;
    const SensorFrame f = FloorFrame(h, p);
    const VDisparity vd = ComputeVDisparity(DepthTo255(f.depth, 4.0));
    const GroundCurve g = FitGroundCurve(vd.counts, {});
    ASSERT_TRUE(g.found) << pitch;
    // The closed form: the exact floor values on every row the floor covers, fitted the same way.
    std::vector<double> rows, values;
    for (int v = 0; v < 480; ++v) {
      const float z = f.depth.at<float>(v, 0);
      if (std::isfinite(z)) rows.push_back(v), values.push_back(255.0 * z / 4.0);
    }
    const GroundCurve exact = FitQuadratic(rows.data(), values.data(), int(rows.size()));
    EXPECT_EQ(g.row_max, 479);
    EXPECT_NEAR(g.row_min, rows.front(), 2) << "tracked up to where the floor ends";
    EXPECT_NEAR(g.a, exact.a, 0.02 * std::abs(exact.a)) << pitch;
    EXPECT_NEAR(g.b, exact.b, 0.02 * std::abs(exact.b)) << pitch;
    EXPECT_NEAR(g.c, exact.c, 0.02 * std::abs(exact.c)) << pitch;
    for (double v : rows)
      EXPECT_NEAR(g.At(v), exact.At(v), 1.0) << "row " << v << " pitch " << pitch;
    EXPECT_GT(exact.a, 0) << "the hyperbola bends up: a quadratic, not a line";
  }
}

// Belt (1.0 m, 10 deg down) and chest (1.3 m, 20 deg down) mounts. Eq. (5) needs the floor to
// recede by 2 levels (31 mm) over 10 rows: nearer than about sqrt(0.031 f h / 10) (1.34 m at
// 1 m high) it cannot, which these views keep out of the image.
TEST(VDisparity, AnalyticFloorIsAllGroundAndWarnsNothing) {
  for (const auto& [h, pitch_deg] : {std::pair{1.0, 10.0}, std::pair{1.3, 20.0}}) {
    const SensorFrame f = FloorFrame(h, pitch_deg * kPi / 180);
    VDisparityRegionGrowth det({}, h);
    const Detections d = det.Detect(f);
    EXPECT_TRUE(d.ground_found);
    EXPECT_EQ(d.warning.cls, Warning::Class::kNone);
    EXPECT_TRUE(d.obstacles.empty())
        << Describe(d) << " rect " << (d.obstacles.empty() ? cv::Rect() : d.obstacles[0].rect);
    int ground = 0, floor = 0;
    for (int i = 0; i < 640 * 480; ++i) {
      const float z = f.depth.ptr<float>()[i];
      if (!std::isfinite(z) || z >= 3.0) continue;
      ++floor;
      ground += d.labels.ptr<uint8_t>()[i] == kLabelGround;
    }
    EXPECT_GT(ground, 0.9 * floor) << ground << " of " << floor;
  }
}

TEST(VDisparity, OptionsAreReadAndCheckedFromYaml) {
  YamlMap good = YamlMap::LoadString(
      "ground_offset: 30\nstair_line_angle_deg: 10\nwarning: {near_max: 0.8}\n", "o.yaml");
  const auto det = MakeDetector("vdisparity_region_growth", &good, {});
  const auto& o = dynamic_cast<const VDisparityRegionGrowth&>(*det).options();
  EXPECT_EQ(o.ground_offset, 30);
  EXPECT_NEAR(o.stair_line_angle, 10 * kPi / 180, 1e-12);
  EXPECT_EQ(o.warning.near_max, 0.8);
  EXPECT_EQ(o.edge_threshold, 15) << "TH2 stays the seed's";
  YamlMap range = YamlMap::LoadString("edge_threshold: 300\n", "o.yaml");
  EXPECT_TRUE(Contains(InputErrorOf([&] { MakeDetector("vdisparity_region_growth", &range, {}); }),
                       "o.yaml:1: edge_threshold: '300' is out of range (allowed 1..255)"));
  YamlMap unknown = YamlMap::LoadString("th1: 35\n", "o.yaml");
  EXPECT_TRUE(Contains(
      InputErrorOf([&] { MakeDetector("vdisparity_region_growth", &unknown, {}); }), "th1"));
  YamlMap rule = YamlMap::LoadString("max_depth: 2.5\n", "o.yaml");
  EXPECT_TRUE(Contains(InputErrorOf([&] { MakeDetector("vdisparity_region_growth", &rule, {}); }),
                       "max_range = 3 (allowed <= max_depth = 2.5)"));
  DeviceMounting stereo_only;
  stereo_only.channels = SensorChannels{.stereo = true};
  stereo_only.sensor_model = "stereo_camera";
  EXPECT_TRUE(Contains(
      InputErrorOf([&] { MakeDetector("vdisparity_region_growth", nullptr, stereo_only); }),
      "needs depth"));
}

class VDispDepths : public ::testing::TestWithParam<bool> {};

TEST_P(VDispDepths, BoxOnTheFloorIsAnObstacleAtItsDistance) {
  for (const double at : {1.8, 2.5, 3.0}) {
    const Outcome r =
        DetectOn(Corridor("  obstacles:\n    - {kind: box, size: [0.5, 0.4, 0.9], at: [0.0, " +
                          std::to_string(at) + "]}\n"),
                 GetParam());
    const double face = at - 0.2 - 0.62;  // box face, the camera at y = 0.62
    EXPECT_EQ(r.d.warning.cls, Warning::Class::kStationary) << Describe(r.d);
    EXPECT_EQ(r.d.warning.direction, Warning::Direction::kFront);
    EXPECT_NEAR(r.d.warning.distance, face, 0.10) << Describe(r.d);
    ASSERT_TRUE(r.e.distance.has_value());
    EXPECT_LT(std::abs(r.e.distance->error), 0.10);
    EXPECT_EQ(r.e.predicted, Situation::kObstacle);
  }
}

TEST_P(VDispDepths, EmptyCorridorIsBarrierFree) {
  const Outcome r = DetectOn(Corridor(""), GetParam());
  EXPECT_EQ(r.d.warning.cls, Warning::Class::kNone) << Describe(r.d);
  EXPECT_TRUE(r.d.ground_found);
  EXPECT_EQ(r.e.predicted, Situation::kBarrierFree);
}

TEST_P(VDispDepths, DescendingStairsFromTheDepthJump) {
  // Rise 0.17 m, run 0.28 m; from a belt at 1 m the view past the top nosing falls to the
  // landing far below: a jump of more than TH3.
  const Outcome r = DetectOn(
      Corridor("  stairs: [{at: 2.5, direction: down, steps: 8, rise: 0.17, run: 0.28}]\n"),
      GetParam());
  ASSERT_TRUE(r.d.stairs.has_value()) << Describe(r.d);
  EXPECT_FALSE(r.d.stairs->up);
  EXPECT_EQ(r.d.warning.cls, Warning::Class::kStairsDown) << Describe(r.d);
  EXPECT_NEAR(r.d.warning.distance, 2.5 - 0.62, 0.10) << "the top nosing";
  EXPECT_EQ(r.e.predicted, Situation::kDownstairs);
  EXPECT_EQ(r.e.truth, Situation::kDownstairs);
}

TEST_P(VDispDepths, RisingStairsFromTheHierarchicalDepth) {
  const Outcome r =
      DetectOn(Corridor("  stairs: [{at: 2.0, direction: up, steps: 8, rise: 0.17, run: 0.28}]\n"),
               GetParam());
  ASSERT_TRUE(r.d.stairs.has_value()) << Describe(r.d);
  EXPECT_TRUE(r.d.stairs->up);
  EXPECT_EQ(r.d.warning.cls, Warning::Class::kStairsUp) << Describe(r.d);
  EXPECT_NEAR(r.d.warning.distance, 2.0 - 0.62, 0.10) << "the first riser";
  EXPECT_GE(r.d.stairs->steps, 3);
  EXPECT_EQ(r.e.predicted, Situation::kUpstairs);
}

// Seed 002's chest Kinect (assets/devices/seed002_voice.yaml) walking 0.15 m from a side wall
// (the walker's closest line, trials/walker_agent.cpp LineLimit): the wall is 0.40 m from the
// sensor, 5 cm outside the front sector. Walking, the accelerometer reads the gait's sway and
// bounce too; "up" from it tilted the wall into the sector ("stationary front near" on most
// frames) until the floor's plane gave "up".
TEST(VDisparity, SideWallBesideTheShoulderIsNotInFrontWhileWalking) {
  const std::string yaml =
      "world:\n  corridor: {length: 12, width: 2.4}\n"
      "device:\n  sensor: {model: kinect_v1, mount: chest, height: 1.3, pitch_deg: -20, rate: "
      "10}\n  detector: vdisparity_region_growth\n"
      "walker: {profile: blindfolded_sighted, start: [-0.8, 0.5], goal: [-0.8, 11]}\n";
  FrameSourceOptions o;
  o.frames = 20, o.walk = true, o.seed = 3;
  const auto src = OpenScenarioSource(ParseScenario(yaml, "test.yaml"), o);
  auto det = MakeDetector("vdisparity_region_growth", nullptr, src->mounting());
  int front = 0, walls = 0;
  for (size_t k = 0; k < src->size(); ++k) {
    const Detections d = det->Detect(src->Get(k).observed);
    front +=
        d.warning.cls != Warning::Class::kNone && d.warning.direction == Warning::Direction::kFront;
    walls += cv::countNonZero(d.labels == kLabelWall) > 0;
  }
  EXPECT_EQ(front, 0) << "of " << src->size() << " frames";
  EXPECT_GE(walls, int(src->size()) - 2) << "the wall is seen and called a wall";
}

INSTANTIATE_TEST_SUITE_P(NoisyAndClean, VDispDepths, ::testing::Values(false, true),
                         [](const auto& info) { return info.param ? "clean" : "kinect"; });

}  // namespace
}  // namespace etasim

namespace etasim {
namespace {

// Milliseconds per frame of both detectors at their seeds' resolutions (printed; the lead's
// `etasim bench detect` is the reference). Disabled: timings need a quiet machine.
TEST(DetectorSpeed, DISABLED_VDisparityAndPathFinderAtVga) {
  FrameSourceOptions o;
  o.frames = 1;
  const auto src = OpenScenarioSource(
      ParseScenario("world:\n  corridor: {length: 12, width: 2.2}\n  obstacles:\n    - {kind: box, "
                    "size: [0.5, 0.4, "
                    "0.9], at: [0.0, 2.5]}\nwalker: {start: [0, 0.5], goal: [0, 11]}\n",
                    "speed.yaml"),
      o);
  const SensorFrame f = src->Get(0).observed;
  VDisparityRegionGrowth det({}, 1.0);
  double best = 1e9, sum = 0;
  const int n = 30;
  std::map<std::string, double> stages;
  for (int i = 0; i < n; ++i) {
    const Detections d = det.Detect(f);
    best = std::min(best, d.total_ms), sum += d.total_ms;
    for (const auto& [k, v] : d.timings_ms) stages[k] += v / n;
  }
  std::cout << "vdisparity_region_growth 640x480: min " << best << " ms, mean " << sum / n
            << " ms;";
  for (const auto& [k, v] : stages) std::cout << " " << k << " " << v;
  std::cout << "\n";
  // Seed 003: a 640x480 pair, the decision on its map and the stand-in SGBM matcher.
  cv::Mat left(480, 640, CV_8U), right;
  cv::randu(left, 0, 255);
  cv::GaussianBlur(left, left, {5, 5}, 1.0);
  right = cv::Mat(left, cv::Rect(20, 0, 620, 480)).clone();
  cv::copyMakeBorder(right, right, 0, 0, 0, 20, cv::BORDER_REPLICATE);
  SensorFrame s;
  s.left = left, s.right = right, s.stereo_baseline = 0.063, s.intrinsics.fx = 522;
  const auto finder = MakeDetector("stereo_path_finder", nullptr, {});
  best = 1e9;
  double decision = 1e9;
  for (int i = 0; i < 10; ++i) {
    const Detections d = finder->Detect(s);
    best = std::min(best, d.total_ms);
    decision = std::min(decision, d.total_ms - d.timings_ms[0].second);
  }
  std::cout << "stereo_path_finder 640x480: min " << best << " ms (SGBM stand-in), decision "
            << decision << " ms\n";
}

}  // namespace
}  // namespace etasim

namespace etasim {
namespace {

// Seed 002's own test path (assets/scenarios/seed002_path/stairs_and_obstacles.yaml): at the
// top of its descending flight (five steps of 0.15 m down from the landing, top nosing at
// y = 19.0) the chest Kinect (1.3 m, 20 deg down, 0.15 m ahead of the feet, sensors/body_mount.cpp)
// sees the treads below the landing between the side walls that go down with them. Seed 002 Table 6
// never calls a descending flight an obstacle (0 of 261 downstairs frames); there the walls and the
// treads merged into one image-wide region and warned "stationary front" at every step.
constexpr double kNosingY = 19.0, kChestForward = 0.15;

Outcome AtTheTopOfTheFlight(double walker_y, const std::string& obstacle, bool clean) {
  std::string yaml = test::ReadFile(std::string(ETASIM_SOURCE_DIR) +
                                    "/assets/scenarios/seed002_path/stairs_and_obstacles.yaml");
  auto replace = [&](const std::string& from, const std::string& to) {
    const size_t at = yaml.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    yaml.replace(at, from.size(), to);
  };
  replace("start: [0.0, 0.5]", "start: [0.0, " + std::to_string(walker_y) + "]");
  replace("detector: plane_segmentation", "detector: vdisparity_region_growth");
  if (!obstacle.empty()) replace("  obstacles:\n", "  obstacles:\n" + obstacle);
  return DetectOn(yaml, clean);
}

class VDispFlightDown : public ::testing::TestWithParam<bool> {};

TEST_P(VDispFlightDown, TopOfTheFlightIsStairsDownNotAFrontObstacle) {
  // The chest Kinect's bottom row reaches the landing this far ahead; nearer, the nosing is out
  // of view and the flight is known only to begin within that reach.
  const KinectOptions kinect;
  const double bottom_row =
      20 * kPi / 180 + std::atan((479 - kinect.intrinsics.cy) / kinect.intrinsics.fy);
  const double reach = 1.3 / std::tan(bottom_row);
  for (const double y : {16.8, 17.1, 17.3, 17.6, 17.9}) {
    const Outcome r = AtTheTopOfTheFlight(y, "", GetParam());
    const double nosing = kNosingY - (y + kChestForward);
    for (const auto& o : r.d.obstacles)
      EXPECT_NE(WarningOptions{}.DirectionOf(o.box_min.x(), o.box_max.x()),
                Warning::Direction::kFront)
          << "at y " << y << ": " << Describe(r.d);
    EXPECT_NE(r.d.warning.cls, Warning::Class::kStationary)
        << "at y " << y << ": " << Describe(r.d);
    // Past 2 m the treads within the 3 m range (section 2.7) are thin strips, fewer pixels than
    // an object on a Kinect (seed 002 Table 6 misses 13 of 261 flights down too).
    if (nosing > 2.0) continue;
    EXPECT_EQ(r.d.warning.cls, Warning::Class::kStairsDown)
        << "at y " << y << ": " << Describe(r.d);
    ASSERT_TRUE(r.d.stairs.has_value()) << "at y " << y;
    EXPECT_FALSE(r.d.stairs->up);
    EXPECT_EQ(r.d.warning.direction, Warning::Direction::kFront);
    EXPECT_GT(r.d.warning.distance, nosing - 0.10) << "at y " << y << ": " << Describe(r.d);
    EXPECT_LT(r.d.warning.distance, std::max(nosing, reach) + 0.10)
        << "at y " << y << ": " << Describe(r.d);
  }
}

TEST_P(VDispFlightDown, BoxOnTheLandingBeforeTheFlightIsStillAFrontObstacle) {
  // A 0.5 x 0.4 x 0.8 m box on the landing, its near face 0.9 m ahead of the sensor.
  const double y = 17.3, face = 0.9, centre = y + kChestForward + face + 0.2;
  const Outcome r = AtTheTopOfTheFlight(
      y, "    - {kind: box, size: [0.5, 0.4, 0.8], at: [0.0, " + std::to_string(centre) + "]}\n",
      GetParam());
  EXPECT_EQ(r.d.warning.cls, Warning::Class::kStationary) << Describe(r.d);
  EXPECT_EQ(r.d.warning.direction, Warning::Direction::kFront) << Describe(r.d);
  EXPECT_NEAR(r.d.warning.distance, face, 0.10) << Describe(r.d);
}

INSTANTIATE_TEST_SUITE_P(NoisyAndClean, VDispFlightDown, ::testing::Values(false, true),
                         [](const auto& info) { return info.param ? "clean" : "kinect"; });

}  // namespace
}  // namespace etasim

namespace etasim {
namespace {

// Seed 002's chest Kinect (1.3 m, 20 deg down) before a chair and before a rising flight
// (assets/scenarios/seed002_table6). A chair's back and its front legs are two tall faces, the
// back farther: "hierarchical from top to bottom and from large to small" (section 2.8) holds
// for it as for stairs, and it read as rising stairs until the plateaus were measured along the
// floor and capped at a riser's height. Table 6 calls none of 1 684 obstacle frames stairs.
Outcome OnTheTable6Scene(const std::string& scene, double walker_y, bool clean) {
  std::string yaml = test::ReadFile(std::string(ETASIM_SOURCE_DIR) +
                                    "/assets/scenarios/seed002_table6/" + scene + ".yaml");
  const std::string from = "start: [0.0, 0.5]";
  const size_t at = yaml.find(from);
  EXPECT_NE(at, std::string::npos) << scene;
  if (at != std::string::npos)
    yaml.replace(at, from.size(), "start: [0.0, " + std::to_string(walker_y) + "]");
  return DetectOn(yaml, clean);
}

class VDispTallFaces : public ::testing::TestWithParam<bool> {};

TEST_P(VDispTallFaces, AChairIsAnObstacleNotRisingStairs) {
  // The chair's back at y 2.4 + 0.2 m; the sensor 0.15 m ahead of the feet: 1.0 to 2.3 m.
  for (const double y : {0.0, 0.3, 0.6, 0.9}) {
    const Outcome r = OnTheTable6Scene("obstacle_chair", y, GetParam());
    EXPECT_FALSE(r.d.stairs.has_value()) << "at y " << y << ": " << Describe(r.d);
    EXPECT_EQ(r.d.warning.cls, Warning::Class::kStationary)
        << "at y " << y << ": " << Describe(r.d);
    EXPECT_EQ(r.e.predicted, Situation::kObstacle) << "at y " << y;
  }
}

TEST_P(VDispTallFaces, ARisingFlightOfSeventeenCentimetreRisersIsStillStairsUp) {
  for (const double y : {0.2, 0.5, 0.8}) {
    const Outcome r = OnTheTable6Scene("upstairs", y, GetParam());
    ASSERT_TRUE(r.d.stairs.has_value()) << "at y " << y << ": " << Describe(r.d);
    EXPECT_TRUE(r.d.stairs->up) << "at y " << y;
    EXPECT_EQ(r.d.warning.cls, Warning::Class::kStairsUp) << "at y " << y << ": " << Describe(r.d);
    // The flight's region joins the side walls beside it (the overlay shows one region): its
    // nearest pixels within range put the flight up to 0.3 m nearer than its first riser, a
    // warning early rather than late (the same before the riser cap).
    const double riser = 2.6 - (y + 0.15);
    EXPECT_GT(r.d.warning.distance, riser - 0.35) << "at y " << y;
    EXPECT_LT(r.d.warning.distance, riser + 0.10) << "at y " << y;
  }
}

TEST(VDispTallFaces, WithoutTheRiserCapTheChairReadsAsRisingStairs) {
  // The cap is what separates the two: with none, the chair's back (0.44 m tall) and its front
  // legs (0.44 m), 0.44 m apart along the floor, are two "steps".
  FrameSourceOptions fo;
  fo.frames = 1, fo.clean = true;
  const auto src = OpenScenarioSource(
      ParseScenario(test::ReadFile(std::string(ETASIM_SOURCE_DIR) +
                                   "/assets/scenarios/seed002_table6/obstacle_chair.yaml"),
                    "obstacle_chair.yaml"),
      fo);
  const SourceFrame f = src->Get(0);
  auto seed = MakeDetector("vdisparity_region_growth", nullptr, src->mounting());
  YamlMap options = YamlMap::LoadString("stair_max_rise: 1.0\n", "o.yaml");
  auto uncapped = MakeDetector("vdisparity_region_growth", &options, src->mounting());
  const Detections d = seed->Detect(f.observed), u = uncapped->Detect(f.observed);
  EXPECT_EQ(d.warning.cls, Warning::Class::kStationary) << Describe(d);
  ASSERT_TRUE(u.stairs.has_value()) << Describe(u);
  EXPECT_TRUE(u.stairs->up) << Describe(u);
}

INSTANTIATE_TEST_SUITE_P(NoisyAndClean, VDispTallFaces, ::testing::Values(false, true),
                         [](const auto& info) { return info.param ? "clean" : "kinect"; });

}  // namespace
}  // namespace etasim
