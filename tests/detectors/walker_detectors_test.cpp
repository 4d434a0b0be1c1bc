// Seed 004's two walker detectors (detectors/walker_depth_column.h, walker_pointcloud.h) on
// scenes rendered from scenario YAML with the walker mount (sensors/body_mount.h): a Kinect on
// the rollator's basket, 0.8 m up, looking 35 deg down, 0.5 m ahead of the body.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "detectors/evaluation.h"
#include "detectors/walker_depth_column.h"
#include "detectors/walker_pointcloud.h"
#include "scenes/input_error.h"
#include "scenes/scenario_loader.h"
#include "scenes/yaml_reader.h"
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
                         [](const auto& info) {
                           return std::string(std::get<0>(info.param)) + "_" +
                                  std::to_string(int(std::get<1>(info.param))) + "m";
                         });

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
