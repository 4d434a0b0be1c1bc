// The detectors on rendered scenarios with known answers, on Kinect frames and on clean ones.
#include <gtest/gtest.h>

#include <numbers>

#include "detectors/evaluation.h"
#include "detectors/plane_segmentation.h"
#include "scenes/input_error.h"
#include "scenes/scenario_loader.h"
#include "scenes/yaml_reader.h"
#include "sim/engine/frame_source.h"
#include "test_support.h"

namespace etasim {
namespace {

using Outcome = test::ScenarioDetection;

// Renders frame `k` of `yaml` and runs `detector` on it (clean: the true depth instead).
Outcome DetectOn(const std::string& yaml, double t, bool clean,
                 const std::string& detector = "plane_segmentation") {
  return test::DetectOnScenario(yaml, t, clean, detector);
}

std::string Corridor(const std::string& world, const std::string& extra = "") {
  return "world:\n  corridor: {length: 12, width: 2.2}\n" + world + extra +
         "walker: {start: [0, 0.5], goal: [0, 11]}\n";
}

class BothDepths : public ::testing::TestWithParam<bool> {};

TEST_P(BothDepths, BoxAheadIsStationaryInFrontAtItsDistance) {
  const Outcome r =
      DetectOn(Corridor("  obstacles:\n    - {kind: box, size: [0.5, 0.4, 0.9], at: [0.0, 2.5]}\n"),
               0, GetParam());
  EXPECT_EQ(r.d.warning.cls, Warning::Class::kStationary);
  EXPECT_EQ(r.d.warning.direction, Warning::Direction::kFront);
  ASSERT_TRUE(r.e.distance.has_value());
  EXPECT_LT(std::abs(r.e.distance->error), 0.10) << "reported " << r.d.warning.distance << " m";
  EXPECT_NEAR(r.d.warning.distance, 2.5 - 0.2 - 0.62, 0.10) << "box face 2.3 m, camera at y = 0.62";
  EXPECT_TRUE(r.d.ground_found);
}

TEST_P(BothDepths, BinOnTheLeftIsWarnedLeft) {
  const Outcome r = DetectOn(Corridor("  obstacles:\n    - {kind: trash_bin, at: [-0.75, 2.4]}\n"),
                             0, GetParam());
  EXPECT_EQ(r.d.warning.cls, Warning::Class::kStationary);
  EXPECT_EQ(r.d.warning.direction, Warning::Direction::kLeft);
  ASSERT_TRUE(r.e.distance.has_value());
  EXPECT_LT(std::abs(r.e.distance->error), 0.10);
}

TEST_P(BothDepths, EmptyCorridorGivesNoWarning) {
  const Outcome r = DetectOn(Corridor(""), 0, GetParam());
  EXPECT_EQ(r.d.warning.cls, Warning::Class::kNone)
      << ToString(r.d.warning.cls) << " at " << r.d.warning.distance;
  EXPECT_TRUE(r.d.ground_found);
  int walls = 0;
  for (const auto& p : r.d.planes) walls += p.kind == DetectedPlane::Kind::kWall;
  EXPECT_EQ(walls, 2) << "both side walls";
}

TEST_P(BothDepths, DescendingStairsAheadAreStairsDownOrADrop) {
  // A chest-worn camera looks down enough to see past the top step.
  const Outcome r = DetectOn(Corridor("  stairs: [{at: 3.0, direction: down, steps: 8}]\n",
                                      "device: {sensor: {mount: chest}}\n"),
                             0, GetParam());
  EXPECT_TRUE(r.d.warning.cls == Warning::Class::kStairsDown ||
              r.d.warning.cls == Warning::Class::kDrop)
      << ToString(r.d.warning.cls);
  EXPECT_NEAR(r.d.warning.distance, 3.0 - 0.62 + 0.03, 0.25) << "the top edge";
  EXPECT_EQ(r.e.truth, Situation::kDownstairs);
  EXPECT_EQ(r.e.predicted, Situation::kDownstairs);
}

TEST_P(BothDepths, ApproachingPersonIsMoving) {
  const Outcome r =
      DetectOn(Corridor("  people: [{path: [[0.1, 6.0], [0.1, 1.0]], speed: 1.2, start: 0}]\n"),
               2.0, GetParam());
  EXPECT_EQ(r.d.warning.cls, Warning::Class::kMoving);
  EXPECT_EQ(r.d.warning.direction, Warning::Direction::kFront);
  ASSERT_TRUE(r.e.distance.has_value());
  EXPECT_LT(std::abs(r.e.distance->error), 0.10);
}

TEST_P(BothDepths, WallCloseAheadBlocksThePath) {
  const Outcome r = DetectOn(
      "world:\n  corridor: {length: 2.0, width: 2.2}\nwalker: {start: [0, 0.5], goal: [0, 1.9]}\n",
      0, GetParam());
  EXPECT_EQ(r.d.warning.cls, Warning::Class::kBlocked) << ToString(r.d.warning.cls);
  EXPECT_NEAR(r.d.warning.distance, 2.0 - 0.62, 0.10);
}

INSTANTIATE_TEST_SUITE_P(NoisyAndClean, BothDepths, ::testing::Values(false, true),
                         [](const auto& info) { return info.param ? "clean" : "kinect"; });

TEST(PlaneSegmentation, KeepsDetectingWithoutGround) {
  // Sensor pitched up: no floor in view, a person close ahead (seed 000's dataset 2).
  const Outcome r =
      DetectOn(Corridor("  obstacles:\n    - {kind: box, size: [0.6, 0.4, 1.6], at: [0.0, 2.2]}\n",
                        "device: {sensor: {pitch_deg: 15}}\n"),
               0, false);
  EXPECT_FALSE(r.d.ground_found);
  EXPECT_EQ(r.d.warning.cls, Warning::Class::kStationary);
  EXPECT_EQ(r.d.warning.direction, Warning::Direction::kFront);
}

TEST(RansacVlaminck, FindsTheBoxButNeedsTheGround) {
  const std::string box =
      "  obstacles:\n    - {kind: box, size: [0.6, 0.4, 1.6], at: [0.0, 2.2]}\n";
  const Outcome with_ground = DetectOn(Corridor(box), 0, false, "ransac_vlaminck");
  EXPECT_TRUE(with_ground.d.ground_found);
  EXPECT_EQ(with_ground.d.warning.cls, Warning::Class::kStationary);
  ASSERT_TRUE(with_ground.e.distance.has_value());
  EXPECT_LT(std::abs(with_ground.e.distance->error), 0.10);
  const Outcome up =
      DetectOn(Corridor(box, "device: {sensor: {pitch_deg: 15}}\n"), 0, false, "ransac_vlaminck");
  EXPECT_FALSE(up.d.ground_found);
  EXPECT_EQ(up.d.warning.cls, Warning::Class::kNone) << "no ground: the baseline reports nothing";
}

TEST(DetectorFactory, BadNamesAndOptionsListWhatIsAllowed) {
  EXPECT_TRUE(Contains(InputErrorOf([] { MakeDetector("yolo", nullptr, {}); }),
                       "allowed: plane_segmentation, ransac_vlaminck"));
  YamlMap bad = YamlMap::LoadString("planes: gpu\n", "o.yaml");
  EXPECT_TRUE(Contains(InputErrorOf([&] { MakeDetector("plane_segmentation", &bad, {}); }),
                       "o.yaml:1: planes: 'gpu' is not allowed (allowed: fast, pcl)"));
  YamlMap unknown = YamlMap::LoadString("downsampel: 2\n", "o.yaml");
  EXPECT_THROW(MakeDetector("plane_segmentation", &unknown, {}), InputError);
  YamlMap range = YamlMap::LoadString("ground_height_min: 1.5\nground_height_max: 1.0\n", "o.yaml");
  EXPECT_TRUE(Contains(InputErrorOf([&] { MakeDetector("plane_segmentation", &range, {}); }),
                       "ground_height_max = 1"));
}

TEST(DetectorFactory, ReadingAndValidationShareOneRange) {
  // ground_angle_deg was capped at 60 when read and at 90 when validated; now one declaration.
  YamlMap steep = YamlMap::LoadString("ground_angle_deg: 70\n", "o.yaml");
  EXPECT_TRUE(Contains(InputErrorOf([&] { MakeDetector("plane_segmentation", &steep, {}); }),
                       "o.yaml:1: ground_angle_deg: '70' is out of range (allowed > 0 and <= 60)"));
  PlaneSegmentationOptions o;
  o.ground_angle = 70 * std::numbers::pi / 180;
  EXPECT_THROW(o.Validate(), std::invalid_argument);
  o.ground_angle = 59 * std::numbers::pi / 180;
  EXPECT_NO_THROW(o.Validate());
  // Written back as the user writes it: degrees under the _deg key.
  EXPECT_NEAR(PlaneSegmentationOptions::Table().Write(o)["ground_angle_deg"].get<double>(), 59.0,
              1e-9);
  EXPECT_TRUE(Contains(PlaneSegmentationOptions::Table().Markdown(),
                       "| `ground_angle_deg` | 9.99811 | deg | allowed > 0 and <= 60 |"));
}

TEST(DetectorFactory, ADetectorIsRefusedOnASensorWithoutItsChannels) {
  DeviceMounting stereo_only{1.0, SensorChannels{.stereo = true}, "stereo_camera"};
  EXPECT_TRUE(Contains(
      InputErrorOf([&] { MakeDetector("plane_segmentation", nullptr, stereo_only, "s.yaml", 7); }),
      "s.yaml:7: detector: 'plane_segmentation' needs depth but the sensor 'stereo_camera' "
      "delivers "
      "stereo pair"));
  for (const auto& e : DetectorRegistry())
    EXPECT_NE(MakeDetector(e.name, nullptr, {}), nullptr) << e.name;
}

}  // namespace
}  // namespace etasim
