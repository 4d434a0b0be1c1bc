// Seed 004's two walker detectors (detectors/walker_depth_column.h, walker_pointcloud.h) on
// scenes rendered from scenario YAML with the walker mount (sensors/body_mount.h): a Kinect on
// the rollator's basket, 0.8 m up, looking 35 deg down, 0.5 m ahead of the body.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>

#include "detectors/evaluation.h"
#include "detectors/walker_depth_column.h"
#include "detectors/walker_pointcloud.h"
#include "scenes/input_error.h"
#include "scenes/scenario.h"
#include "scenes/scenario_loader.h"
#include "scenes/yaml_reader.h"
#include "sensors/body_mount.h"
#include "sensors/kinect_options.h"
#include "sim/engine/frame_source.h"
#include "test_support.h"

namespace etasim {
namespace {

const char* const kBoth[] = {"walker_depth_column", "walker_pointcloud"};

// The walker stands at y = 0.5 with the mount's 0.5 m forward offset: the sensor is at y = 1.0.
constexpr double kSensorY = 1.0;

std::string WalkerScene(const std::string& world) {
  return "world:\n  corridor: {length: 12, width: 2.0}\n" + world +
         "device:\n  sensor: {mount: walker}\nwalker: {start: [0.0, 0.5], goal: [0.0, 11.0]}\n";
}

struct Seen {
  Detections d;
  FrameEvaluation e;
};

// One Kinect frame of `yaml` (standing still), seen by `detector`.
Seen DetectOn(const std::string& yaml, const std::string& detector) {
  FrameSourceOptions o;
  o.frames = 1;
  const auto src = OpenScenarioSource(ParseScenario(yaml, "walker.yaml"), o);
  const SourceFrame f = src->Get(0);
  Seen r;
  r.d = MakeDetector(detector, nullptr, src->mounting())->Detect(f.observed);
  r.e = Evaluate(r.d, *f.truth, *src->scene(), f.observed.intrinsics);
  return r;
}

// Test names of (detector, distance in m) parameters: "walker_pointcloud_2m".
std::string DetectorAndMetres(
    const ::testing::TestParamInfo<std::tuple<const char*, double>>& info) {
  return std::string(std::get<0>(info.param)) + "_" + std::to_string(int(std::get<1>(info.param))) +
         "m";
}

class WalkerBox : public ::testing::TestWithParam<std::tuple<const char*, double>> {};

// The acceptance of issue 12: the distance to a box at 1, 2 and 3 m within 10 cm. The distance
// is horizontal, from the sensor (at the walker's front, on its basket) to the box's near face.
TEST_P(WalkerBox, ReportsTheBoxFaceWithin10cm) {
  const auto [detector, face] = GetParam();
  // A 0.5 x 0.4 x 0.5 m carton (seed 004 Table I's "item in path"); its centre is 0.2 m
  // behind the face.
  const std::string box = "  obstacles:\n    - {kind: box, size: [0.5, 0.4, 0.5], at: [0.0, " +
                          std::to_string(kSensorY + face + 0.2) + "]}\n";
  const Seen r = DetectOn(WalkerScene(box), detector);
  EXPECT_EQ(r.d.warning.cls, Warning::Class::kStationary) << ToString(r.d.warning.cls);
  EXPECT_EQ(r.d.warning.direction, Warning::Direction::kFront);
  EXPECT_NEAR(r.d.warning.distance, face, 0.10);
  ASSERT_TRUE(r.e.distance.has_value()) << "the warning lies on the box";
  EXPECT_NEAR(r.e.distance->truth, face, 0.02) << "the evaluation's truth is the near face too";
  EXPECT_LT(std::abs(r.e.distance->error), 0.10);
}

INSTANTIATE_TEST_SUITE_P(Seed004, WalkerBox,
                         ::testing::Combine(::testing::ValuesIn(kBoth),
                                            ::testing::Values(1.0, 2.0, 3.0)),
                         DetectorAndMetres);

class WalkerEither : public ::testing::TestWithParam<const char*> {};

TEST_P(WalkerEither, EmptyHallwayGivesNothing) {
  // The floor rises steadily in depth from the bottom row to the top: no obstacle in it.
  const Seen r = DetectOn(WalkerScene(""), GetParam());
  EXPECT_EQ(r.d.warning.cls, Warning::Class::kNone)
      << ToString(r.d.warning.cls) << " at " << r.d.warning.distance;
  EXPECT_TRUE(r.d.obstacles.empty());
  EXPECT_FALSE(r.d.drop.has_value());
}

INSTANTIATE_TEST_SUITE_P(Seed004, WalkerEither, ::testing::ValuesIn(kBoth));

TEST(WalkerDepthColumn, DescendingStepIsADropAtItsEdge) {
  // A flight down whose top edge is 1.5 m ahead of the sensor: the depth jumps past the edge.
  const Seen r = DetectOn(
      WalkerScene("  stairs: [{at: 2.5, direction: down, steps: 6, rise: 0.17, run: 0.28}]\n"),
      "walker_depth_column");
  EXPECT_EQ(r.d.warning.cls, Warning::Class::kDrop) << ToString(r.d.warning.cls);
  ASSERT_TRUE(r.d.drop.has_value());
  EXPECT_NEAR(r.d.drop->distance, 1.5, 0.10) << "the distance just before the jump";
  EXPECT_GT(r.d.drop->depth, 0.1) << "the floor beyond lies below the walker's";
  EXPECT_EQ(r.e.predicted, Situation::kDownstairs);
}

TEST(WalkerDepthColumn, WallAheadIsAnObstacleAtTheWall) {
  // Seed 004 Table I's wall at 128 cm: the depth column turns back at the wall's foot.
  const Seen r = DetectOn(
      "world:\n  corridor: {length: 2.28, width: 2.0}\ndevice:\n  sensor: {mount: walker}\n"
      "walker: {start: [0.0, 0.5], goal: [0.0, 2.0]}\n",
      "walker_depth_column");
  EXPECT_EQ(r.d.warning.cls, Warning::Class::kStationary) << ToString(r.d.warning.cls);
  EXPECT_NEAR(r.d.warning.distance, 1.28, 0.10);
}

// Seed 004 Table I's distance errors, by their causes. The seed prints depth along the tilted
// optical axis (detectors/walker_distance.h): on the carton's front face the nearest camera z is
// its top edge, z = D cos(p) + (h_sensor - h_box) sin(p) for pitch p below the horizontal, so
// `camera_z` reads short of the horizontal distance D, more the farther the box (both approaches
// take the minimum beyond the floor: IV-B's "minimum distance value", IV-C's "minimum z value").
// The horizontal distance differs from D only by the Kinect's noise: the point cloud's nearest
// of many noisy points is short by a few sigma (Nguyen et al. 2012: 3-8 mm at 1-3 m), the
// column's averaged row is not biased.
class WalkerBias : public ::testing::TestWithParam<std::tuple<const char*, double>> {};

TEST_P(WalkerBias, CameraZIsShortByTheTopEdgeGeometryHorizontalOnlyByNoise) {
  const auto [detector, face] = GetParam();
  const std::string box = "  obstacles:\n    - {kind: box, size: [0.5, 0.4, 0.5], at: [0.0, " +
                          std::to_string(kSensorY + face + 0.2) + "]}\n";
  const std::string yaml = WalkerScene(box);
  const BodyMountOptions walker = BodyMountOptions::ForKind(BodyMountOptions::Kind::kWalker);
  const double p = -walker.pitch;
  // The face's nearest visible point: its top edge, or the top image row where the face
  // reaches above it (depression p - atan(cy / fy) below the horizontal: 12.5 deg at 640x480).
  const KinectOptions kinect;
  const double top_row = p - std::atan(kinect.intrinsics.cy / kinect.intrinsics.fy);
  const double predicted =
      face * std::cos(p) + std::max(walker.height - 0.5, face * std::tan(top_row)) * std::sin(p);
  // The Kinect's axial noise at the face (Nguyen et al. 2012, sensors/kinect_options.h).
  const double sigma = kinect.nguyen_a + kinect.nguyen_b * std::pow(face - kinect.nguyen_c, 2);
  double horizontal = 0, camera_z = 0;
  const int kFrames = 3;
  for (int k = 0; k < kFrames; ++k) {
    FrameSourceOptions o;
    o.frames = kFrames;
    const auto src = OpenScenarioSource(ParseScenario(yaml, "walker.yaml"), o);
    const SourceFrame f = src->Get(size_t(k));
    YamlMap seed_mode = YamlMap::LoadString("distance: camera_z\n", "o.yaml");
    const Detections h = MakeDetector(detector, nullptr, src->mounting())->Detect(f.observed);
    const Detections z = MakeDetector(detector, &seed_mode, src->mounting())->Detect(f.observed);
    ASSERT_EQ(h.warning.cls, Warning::Class::kStationary);
    ASSERT_EQ(z.warning.cls, Warning::Class::kStationary);
    horizontal += h.warning.distance / kFrames, camera_z += z.warning.distance / kFrames;
  }
  EXPECT_NEAR(camera_z, predicted, 0.01 + 3 * sigma) << "the nearest visible point's camera z";
  EXPECT_LT(camera_z, face) << "short of the face, as seed 004's approach 2 (-6..-10 cm)";
  if (std::string(detector) == "walker_pointcloud") {
    EXPECT_LT(horizontal, face) << "the nearest noisy point is short";
  }
  EXPECT_NEAR(horizontal, face, 0.01 + 3 * sigma);
}

INSTANTIATE_TEST_SUITE_P(Seed004, WalkerBias,
                         ::testing::Combine(::testing::ValuesIn(kBoth),
                                            ::testing::Values(1.0, 2.0, 3.0)),
                         DetectorAndMetres);

// The sign of the seed's printed error depends on the obstacle's shape, not on the approach. On
// the walker mount's tilted camera (pitch p = 35 deg below the horizontal) both approaches
// report the nearest camera z of what stands ahead (IV-B's "minimum distance value", IV-C's
// "minimum z value"). A wall filling the view is nearest in z at the top image row, whose ray
// is a_t = atan(cy / fy) above the axis: z = D cos(a_t) / cos(p - a_t), short of D. A flight's
// first riser is nearest at its nosing, low down: z = (D - nosing) cos(p) + (h - rise) sin(p),
// beyond D.
// Seed 004 Table I has one sign per approach for wall, stairwell and item alike (approach 1
// +2..+5 cm, approach 2 -6..-10 cm) and its two approaches differ by 10-15 cm on the same
// obstacles, which the two algorithms as described cannot produce from one set-up (they differ
// here by about 1 cm): its camera's pitch, height and the point its tape measured from are not
// given (detectors/walker_distance.h), so Table I's errors are not reproduced by fitting them.
class WalkerBiasShape : public ::testing::TestWithParam<const char*> {};

TEST_P(WalkerBiasShape, CameraZIsShortAtAWallAndLongAtAStairwell) {
  const BodyMountOptions walker = BodyMountOptions::ForKind(BodyMountOptions::Kind::kWalker);
  const double p = -walker.pitch;
  const KinectOptions kinect;
  const double a_t = std::atan(kinect.intrinsics.cy / kinect.intrinsics.fy);
  struct Case {
    const char* file;
    double distance, predicted;
  };
  // assets/scenarios/seed004_table1: the end wall 1.28 m and the first riser (0.17 m, the
  // default nosing of scenes/scenario.h over it) 1.25 m ahead of the sensor.
  const Case cases[] = {
      {"wall.yaml", 1.28, 1.28 * std::cos(a_t) / std::cos(p - a_t)},
      {"stairwell_bottom.yaml", 1.25,
       (1.25 - StairsSpec{}.nosing) * std::cos(p) + (walker.height - 0.17) * std::sin(p)}};
  YamlMap seed_mode = YamlMap::LoadString("distance: camera_z\n", "o.yaml");
  for (const Case& c : cases) {
    FrameSourceOptions o;
    o.frames = 3;
    const auto src = OpenScenarioSource(
        LoadScenario(std::string(ETASIM_SOURCE_DIR) + "/assets/scenarios/seed004_table1/" + c.file),
        o);
    auto det = MakeDetector(GetParam(), &seed_mode, src->mounting());
    double z = 0;
    for (size_t k = 0; k < src->size(); ++k) {
      const Detections d = det->Detect(src->Get(k).observed);
      ASSERT_EQ(d.warning.cls, Warning::Class::kStationary) << c.file;
      z += d.warning.distance / double(src->size());
    }
    const double sigma =
        kinect.nguyen_a + kinect.nguyen_b * std::pow(c.distance - kinect.nguyen_c, 2);
    EXPECT_NEAR(z, c.predicted, 0.015 + 3 * sigma) << c.file;
    if (c.predicted < c.distance)
      EXPECT_LT(z, c.distance - 0.03) << c.file << ": short, as the geometry says";
    else
      EXPECT_GT(z, c.distance + 0.03) << c.file << ": long, as the geometry says";
  }
}

INSTANTIATE_TEST_SUITE_P(Seed004, WalkerBiasShape, ::testing::ValuesIn(kBoth),
                         [](const auto& info) { return std::string(info.param); });

// Seed 004 Table II's empty hallway (assets/scenarios/seed004_table2/hallway_empty.yaml) seen by
// the smart walker (walker mount, point cloud) walking along it: on the line, off it by 0.3 m,
// or heading 3 deg off (the veering walker's typical heading error, trials/walker_profile.h),
// the floor is removed and nothing is left: no warning. Heading 12 deg towards a wall, the wall
// crosses the +-0.4 m pass-through ahead where the geometry says, and is warned of: the warnings
// the walkers met in this hallway were of walls ahead of a swinging heading, not false alarms of
// the floor, the frame or the mount.
struct HallwayWalk {
  double x, heading_deg;
};

std::vector<Detections> WalkTheHallway(const HallwayWalk& w, int frames) {
  Scenario s = LoadScenario(std::string(ETASIM_SOURCE_DIR) +
                            "/assets/scenarios/seed004_table2/hallway_empty.yaml");
  const double th = w.heading_deg * std::numbers::pi / 180;
  s.walker.start = {w.x, 0.5};
  s.walker.goal = {w.x + 20 * std::sin(th), 0.5 + 20 * std::cos(th)};
  FrameSourceOptions o;
  o.frames = frames, o.walk = true;
  const auto src = OpenScenarioSource(s, o);
  auto det = MakeDetector("walker_pointcloud", nullptr, src->mounting());
  std::vector<Detections> out;
  for (int k = 0; k < frames; ++k) out.push_back(det->Detect(src->Get(size_t(k)).observed));
  return out;
}

TEST(WalkerPointcloud, EmptyHallwayWalkedStraightOrVeeringGentlyGivesNoWarning) {
  for (const HallwayWalk w : {HallwayWalk{0, 0}, {0.3, 0}, {-0.3, 0}, {0, 3}, {0.2, -3}}) {
    int warned = 0;
    for (const Detections& d : WalkTheHallway(w, 8)) {
      EXPECT_TRUE(d.ground_found);
      warned += d.warning.cls != Warning::Class::kNone;
    }
    EXPECT_EQ(warned, 0) << "x " << w.x << " m, heading " << w.heading_deg << " deg";
  }
}

TEST(WalkerPointcloud, HeadingTowardsAWallWarnsWhereTheWallEntersThePassThrough) {
  // The walker at x = 0 heading 12 deg right: the right wall (x = 0.9) is 0.4 m right of the
  // camera axis at body distance (0.9 - 0.4 cos th) / sin th, the sensor 0.5 m ahead of the body.
  const double th = 12 * std::numbers::pi / 180;
  const double expected = (0.9 - 0.4 * std::cos(th)) / std::sin(th) - 0.5;
  const auto d = WalkTheHallway({0, 12}, 1);
  ASSERT_EQ(d[0].warning.cls, Warning::Class::kStationary);
  EXPECT_NEAR(d[0].warning.distance, expected, 0.15);
}

TEST(WalkerOptions, ReadFromYamlWithOneLineErrors) {
  YamlMap good = YamlMap::LoadString(
      "column_fraction: 0.2\ndifference: 4\nwarning: {near_max: 0.8}\n", "o.yaml");
  auto det = MakeDetector("walker_depth_column", &good, {});
  const auto& o = dynamic_cast<const WalkerDepthColumn&>(*det).options();
  EXPECT_DOUBLE_EQ(o.column_fraction, 0.2);
  EXPECT_EQ(o.difference, 4);
  EXPECT_DOUBLE_EQ(o.warning.near_max, 0.8);
  EXPECT_DOUBLE_EQ(o.sensor_height, DeviceMounting{}.sensor_height) << "from the mount";

  YamlMap wide = YamlMap::LoadString("column_fraction: 1.5\n", "o.yaml");
  EXPECT_TRUE(Contains(InputErrorOf([&] { MakeDetector("walker_depth_column", &wide, {}); }),
                       "o.yaml:1: column_fraction: '1.5' is out of range"));
  YamlMap slopes = YamlMap::LoadString("obstacle_slope: 5\ndrop_slope: 2\n", "o.yaml");
  EXPECT_TRUE(Contains(InputErrorOf([&] { MakeDetector("walker_depth_column", &slopes, {}); }),
                       "drop_slope = 2 (allowed > obstacle_slope = 5)"));

  YamlMap cloud = YamlMap::LoadString("voxel: 0.02\nplane_angle_deg: 5\n", "o.yaml");
  auto pc = MakeDetector("walker_pointcloud", &cloud, {});
  const auto& p = dynamic_cast<const WalkerPointcloud&>(*pc).options();
  EXPECT_DOUBLE_EQ(p.voxel, 0.02);
  EXPECT_NEAR(p.plane_angle, 5 * 3.14159265358979 / 180, 1e-12);
  YamlMap range = YamlMap::LoadString("min_z: 3\nmax_z: 2\n", "o.yaml");
  EXPECT_TRUE(Contains(InputErrorOf([&] { MakeDetector("walker_pointcloud", &range, {}); }),
                       "max_z = 2 (allowed > min_z = 3)"));
  YamlMap typo = YamlMap::LoadString("voxle: 0.02\n", "o.yaml");
  EXPECT_TRUE(
      Contains(InputErrorOf([&] { MakeDetector("walker_pointcloud", &typo, {}); }), "voxle"));
}

TEST(WalkerTable1, ReproduceDetectionRunsBothWalkerAlgorithms) {
  // `etasim reproduce detection` puts the seed's two approaches beside its Table I figures.
  const std::string json = test::TempDir("walker_table1") + "/table.json";
  std::string output;
  ASSERT_EQ(test::RunEtasim(
                "reproduce detection --frames 1 --situation-frames 1 -q -j 2 --json '" + json + "'",
                &output),
            0)
      << output;
  EXPECT_TRUE(Contains(output, "walker_depth_column")) << output;
  std::ifstream in(json);
  const auto j = nlohmann::json::parse(in);
  const auto& item = j.at("table1").at("item");
  EXPECT_EQ(item.at("seed004"), "187 / 172 / 182 cm");
  for (const char* det : kBoth) {
    const std::string cell = item.at("reported").at(det);
    ASSERT_EQ(cell.rfind("stationary ", 0), 0u) << det << ": " << cell;
    EXPECT_NEAR(std::stod(cell.substr(11)), 182, 10) << det << ": " << cell;
    EXPECT_EQ(j.at("table1").at("none").at("reported").at(det), "*") << det;
  }
  EXPECT_EQ(std::string(j.at("table1").at("drop").at("reported").at("walker_depth_column"))
                .rfind("drop", 0),
            0u);
}

}  // namespace
}  // namespace etasim
