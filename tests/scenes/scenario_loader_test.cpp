#include "scenes/scenario_loader.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>

#include "scenes/floor_profile.h"
#include "scenes/input_error.h"
#include "scenes/obstacle_kinds.h"
#include "scenes/scene.h"
#include "test_support.h"

namespace etasim {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// The message of the InputError that parsing `text` as "s.yaml" raises ("" when none). Every
// message must be a single line.
std::string ParseError(const std::string& text) {
  return InputErrorOf([&] { ParseScenario(text, "s.yaml"); });
}

// Same, for errors found when the scene is built from the parsed scenario.
std::string BuildError(const std::string& text) {
  return InputErrorOf([&] { BuildScene(ParseScenario(text, "s.yaml")); });
}

TEST(ScenarioLoader, DefaultScenarioHasTheDocumentedValues) {
  const Scenario s = DefaultScenario();
  EXPECT_EQ(s.name, "corridor-mixed");
  EXPECT_EQ(s.file, "<built-in default>");
  EXPECT_EQ(s.seed, 7u);
  EXPECT_EQ(s.sha256.size(), 64u);
  ASSERT_TRUE(s.corridor.has_value());
  EXPECT_EQ(s.corridor->length, 30.0);
  EXPECT_EQ(s.corridor->width, 2.2);
  EXPECT_EQ(s.corridor->height, 2.8);
  EXPECT_EQ(s.corridor->left_side, CorridorSpec::Side::kWindows);
  EXPECT_EQ(s.corridor->right_side, CorridorSpec::Side::kWall);
  EXPECT_EQ(s.corridor->end, CorridorSpec::End::kWall);
  EXPECT_TRUE(s.world_gltf.empty());

  ASSERT_EQ(s.stairs.size(), 1u);
  EXPECT_EQ(s.stairs[0].at, 24.0);
  EXPECT_EQ(s.stairs[0].direction, StairsSpec::Direction::kDown);
  EXPECT_EQ(s.stairs[0].steps, 10);
  EXPECT_DOUBLE_EQ(s.stairs[0].rise, 0.16);
  EXPECT_DOUBLE_EQ(s.stairs[0].run, 0.30);

  ASSERT_EQ(s.obstacles.size(), 5u);
  EXPECT_EQ(s.obstacles[0].kind, "fire_extinguisher");
  EXPECT_EQ(s.obstacles[0].at[0], 0.8);
  EXPECT_EQ(s.obstacles[0].at[1], 6.0);
  EXPECT_EQ(s.obstacles[1].kind, "box");
  ASSERT_TRUE(s.obstacles[1].size.has_value());
  EXPECT_EQ(*s.obstacles[1].size, (std::array<double, 3>{0.5, 0.4, 0.9}));
  EXPECT_NEAR(s.obstacles[1].yaw, 10 * kDeg, 1e-12);
  EXPECT_EQ(s.obstacles[2].kind, "sign");
  ASSERT_TRUE(s.obstacles[2].bottom.has_value());
  EXPECT_EQ(*s.obstacles[2].bottom, 1.55);
  EXPECT_TRUE(s.obstacles[3].kind.empty());
  EXPECT_EQ(std::filesystem::path(s.obstacles[3].mesh).filename(), "plant_pot.glb");
  EXPECT_TRUE(std::filesystem::is_regular_file(s.obstacles[3].mesh)) << s.obstacles[3].mesh;
  EXPECT_EQ(s.obstacles[4].kind, "trash_bin");

  ASSERT_EQ(s.people.size(), 1u);
  ASSERT_EQ(s.people[0].path.size(), 2u);
  EXPECT_EQ(s.people[0].path[0], (Point2{0.5, 20.0}));
  EXPECT_EQ(s.people[0].path[1], (Point2{0.5, 2.0}));
  EXPECT_EQ(s.people[0].speed, 1.3);
  EXPECT_EQ(s.people[0].start, 3.0);

  EXPECT_EQ(s.lighting.sun.irradiance, 400.0);
  EXPECT_NEAR(s.lighting.sun.elevation, 35 * kDeg, 1e-12);
  EXPECT_NEAR(s.lighting.sun.elevation, 0.610865, 1e-6);
  EXPECT_NEAR(s.lighting.sun.azimuth, 1.5 * std::numbers::pi, 1e-12);

  EXPECT_EQ(s.device.sensor.model, "kinect_v1");
  EXPECT_EQ(s.device.sensor.mount, "belt");
  ASSERT_TRUE(s.device.sensor.height.has_value());
  EXPECT_EQ(*s.device.sensor.height, 1.0);
  ASSERT_TRUE(s.device.sensor.pitch.has_value());
  EXPECT_NEAR(*s.device.sensor.pitch, -10 * kDeg, 1e-12);
  EXPECT_EQ(s.device.sensor.rate, 10.0);
  EXPECT_EQ(s.walker.profile, "trained_vi_user");
  EXPECT_EQ(s.walker.count, 20);
  EXPECT_EQ(s.walker.start, (Point2{0.0, 0.5}));
  EXPECT_EQ(s.walker.goal, (Point2{0.0, 29.0}));
}

TEST(ScenarioLoader, DefaultScenarioTextIsTheShippedFile) {
  std::ifstream in(std::string(ETASIM_SOURCE_DIR) + "/assets/scenarios/default.yaml",
                   std::ios::binary);
  ASSERT_TRUE(in);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(DefaultScenarioText(), text.str());
  // Loading the file gives the same scenario (and the same hash) as the built-in copy.
  const Scenario loaded =
      LoadScenario(std::string(ETASIM_SOURCE_DIR) + "/assets/scenarios/default.yaml");
  EXPECT_EQ(loaded.sha256, DefaultScenario().sha256);
  EXPECT_EQ(loaded.obstacles.size(), 5u);
}

TEST(ScenarioLoader, EmptyWorldGetsTheDefaultCorridorAndNameFromTheFile) {
  const Scenario s = ParseScenario("seed: 3\n", "some/dir/my_test.yaml");
  EXPECT_EQ(s.name, "my_test");
  EXPECT_EQ(s.seed, 3u);
  ASSERT_TRUE(s.corridor.has_value());
  EXPECT_EQ(s.corridor->length, CorridorSpec{}.length);
  EXPECT_TRUE(s.obstacles.empty());
  EXPECT_NE(s.sha256, ParseScenario("seed: 4\n", "x.yaml").sha256);
}

// A section written without a value (`corridor:`) reads as an empty section, as YamlMap::Map
// documents: the default corridor, not an unknown key.
TEST(ScenarioLoader, EmptyCorridorSectionIsTheDefaultCorridor) {
  try {
    const Scenario s = ParseScenario("world:\n  corridor:\n", "s.yaml");
    ASSERT_TRUE(s.corridor.has_value());
    EXPECT_EQ(s.corridor->length, CorridorSpec{}.length);
  } catch (const InputError& e) {
    ADD_FAILURE() << "rejected: " << e.what();
  }
}

TEST(ScenarioLoader, UnknownTopLevelKey) {
  const std::string msg = ParseError("name: x\nnmae: y\n");
  EXPECT_TRUE(Contains(msg, "s.yaml:2: nmae: unknown key (allowed: "));
  for (const char* key : {"name", "seed", "world", "lighting", "device", "walker"})
    EXPECT_TRUE(Contains(msg, key));
}

TEST(ScenarioLoader, UnknownNestedKey) {
  const std::string msg = ParseError("world:\n  corridor:\n    length: 20\n    lenght: 30\n");
  EXPECT_TRUE(Contains(msg, "s.yaml:4: world.corridor.lenght: unknown key (allowed: "));
  EXPECT_TRUE(Contains(msg, "length"));
  EXPECT_TRUE(Contains(msg, "left_side"));
}

// The allowed-key list of an unknown-key message must include the optional keys of that map,
// also when the scenario does not use them.
TEST(ScenarioLoader, UnknownKeyInWorldListsCorridorAndGltf) {
  const std::string msg = ParseError("world:\n  corridr: {length: 20}\n");
  EXPECT_TRUE(Contains(msg, "s.yaml:2: world.corridr: unknown key (allowed: "));
  EXPECT_TRUE(Contains(msg, "corridor"));
  EXPECT_TRUE(Contains(msg, "gltf"));
}

TEST(ScenarioLoader, UnknownKeyInObstacleListsSizeAndBottom) {
  const std::string msg =
      ParseError("world:\n  obstacles:\n    - {kind: box, at: [0, 5], sise: [1, 1, 1]}\n");
  EXPECT_TRUE(Contains(msg, "s.yaml:3: world.obstacles[0].sise: unknown key (allowed: "));
  EXPECT_TRUE(Contains(msg, "size"));
  EXPECT_TRUE(Contains(msg, "bottom"));
}

TEST(ScenarioLoader, WrongType) {
  EXPECT_EQ(ParseError("world:\n  corridor: {length: long}\n"),
            "s.yaml:2: world.corridor.length: 'long' is not a number (allowed 2..500)");
  EXPECT_TRUE(Contains(ParseError("seed: lucky\n"), "s.yaml:1: seed: 'lucky' is not a number"));
  EXPECT_TRUE(Contains(ParseError("world:\n  corridor: {ceiling: sometimes}\n"),
                       "s.yaml:2: world.corridor.ceiling: 'sometimes' is not a boolean"));
  EXPECT_TRUE(Contains(ParseError("world:\n  stairs:\n    - {at: 5, steps: 2.5}\n"),
                       "s.yaml:3: world.stairs[0].steps: '2.5' is not an integer"));
  EXPECT_TRUE(Contains(ParseError("world: [1, 2]\n"), "s.yaml:1: world: a list of 2 is not a"));
  EXPECT_TRUE(Contains(ParseError("seed: 1.5\n"), "s.yaml:1: seed: is not an integer"));
}

TEST(ScenarioLoader, OutOfRangeValues) {
  EXPECT_TRUE(Contains(ParseError("world:\n  corridor: {length: 1000}\n"),
                       "s.yaml:2: world.corridor.length: '1000' is out of range (allowed 2..500)"));
  EXPECT_TRUE(Contains(ParseError("lighting:\n  sun: {irradiance: 5000}\n"),
                       "s.yaml:2: lighting.sun.irradiance: '5000' is out of range"));
  EXPECT_TRUE(Contains(ParseError("lighting:\n  sun: {elevation_deg: .nan}\n"),
                       "lighting.sun.elevation_deg: '.nan' is not finite"));
  EXPECT_TRUE(Contains(ParseError("device:\n  sensor: {rate: 60}\n"),
                       "s.yaml:2: device.sensor.rate: '60' is out of range (allowed 0.1..30)"));
  EXPECT_TRUE(Contains(ParseError("device:\n  sensor: {mount: pocket}\n"),
                       "device.sensor.mount: 'pocket' is not allowed (allowed: belt, chest, head, "
                       "walker)"));
}

TEST(ScenarioLoader, NegativeSizeOfABox) {
  EXPECT_EQ(
      ParseError("world:\n  obstacles:\n    - {kind: box, at: [0, 5], size: [0.5, -0.4, 0.4]}\n"),
      "s.yaml:3: world.obstacles[0].size: '-0.4' is out of range (allowed > 0 and <= 100)");
}

// Positions and sizes have the same bounds with and without a corridor: a start at 1e39 m was a
// non-finite ray in the ray caster (issue 15).
TEST(ScenarioLoader, PositionsAndSizesAreBoundedWithOrWithoutACorridor) {
  const std::string no_corridor = "world:\n  obstacles:\n    - {kind: box, at: [0, 5]}\n";
  EXPECT_EQ(ParseError(no_corridor + "walker:\n  start: [0, 1e39]\n"),
            "s.yaml:5: walker.start: '1e39' is out of range (allowed -1000..1000)");
  EXPECT_EQ(ParseError(no_corridor + "walker:\n  goal: [-1e300, 3]\n"),
            "s.yaml:5: walker.goal: '-1e300' is out of range (allowed -1000..1000)");
  for (const std::string world : {"world:\n", "world:\n  corridor: {}\n"}) {
    const int line = world == "world:\n" ? 3 : 4;
    const std::string at = "s.yaml:" + std::to_string(line) + ": world.";
    EXPECT_EQ(ParseError(world + "  obstacles:\n    - {kind: box, at: [1e300, 5]}\n"),
              at + "obstacles[0].at: '1e300' is out of range (allowed -1000..1000)");
    EXPECT_EQ(
        ParseError(world + "  obstacles:\n    - {kind: box, at: [0, 5], size: [1, 1e300, 1]}\n"),
        at + "obstacles[0].size: '1e300' is out of range (allowed > 0 and <= 100)");
    EXPECT_EQ(
        ParseError(world + "  obstacles:\n    - {mesh: assets/models/water_cooler.glb, at: [0, 5], "
                           "scale: 1e300}\n"),
        at + "obstacles[0].scale: '1e300' is out of range (allowed 0.001..1000)");
    EXPECT_EQ(ParseError(world + "  people:\n    - {path: [[0, 1], [0, 1e300]]}\n"),
              at + "people[0].path: '1e300' is out of range (allowed -1000..1000)");
    EXPECT_EQ(ParseError(world + "  people:\n    - {path: [[0, 1]], start: 1e300}\n"),
              at + "people[0].start: '1e300' is out of range (allowed 0..1e+06)");
  }
  // The bounds themselves are allowed.
  const Scenario s = ParseScenario(
      "world:\n  obstacles:\n    - {kind: box, at: [-1000, 1000], size: [100, 1, 1]}\n"
      "  people:\n    - {path: [[1000, -1000]]}\nwalker:\n  start: [-1000, 0]\n  goal: [1000, 0]\n",
      "s.yaml");
  EXPECT_EQ(s.obstacles[0].at[1], 1000.0);
  EXPECT_EQ(s.walker.start[0], -1000.0);
}

TEST(ScenarioLoader, NonFiniteValuesAreErrors) {
  EXPECT_TRUE(Contains(ParseError("walker:\n  start: [0, .inf]\n"),
                       "s.yaml:2: walker.start: '.inf' is not finite"));
  EXPECT_TRUE(Contains(ParseError("world:\n  corridor: {length: .nan}\n"),
                       "s.yaml:2: world.corridor.length: '.nan' is not finite (allowed 2..500)"));
  EXPECT_TRUE(
      Contains(ParseError("world:\n  obstacles:\n    - {kind: box, at: [0, 5], bottom: -.inf}\n"),
               "s.yaml:3: world.obstacles[0].bottom: '-.inf' is not finite"));
}

// yaml-cpp keeps the first of two equal keys, reads only the first document and lets a tag
// change a value's type; in a scenario each is an error naming where it is.
TEST(ScenarioLoader, DuplicateKeysSecondDocumentsAndTagsAreErrors) {
  EXPECT_EQ(
      ParseError("world:\n  corridor:\n    length: 30\n    length: abc\n"),
      "s.yaml:4: world.corridor.length: duplicate key (first on line 3; allowed: each key once)");
  EXPECT_TRUE(
      Contains(ParseError("world:\n  corridor: {length: 20}\nseed: 3\nworld:\n  corridor: {}\n"),
               "s.yaml:4: world: duplicate key (first on line 1;"));
  EXPECT_TRUE(
      Contains(ParseError("device:\n  detector_options: {downsample: 2, downsample: 4}\n"),
               "s.yaml:2: device.detector_options.downsample: duplicate key (first on line 2;"));
  EXPECT_TRUE(Contains(ParseError("seed: 2\n---\nseed: 3\n"),
                       "s.yaml:2: a second YAML document starts here"));
  EXPECT_EQ(ParseError("seed: !!int 5.5\n"),
            "s.yaml:1: seed: tag '!!int' is not supported (allowed: untagged values)");
  EXPECT_TRUE(Contains(ParseError("world:\n  obstacles:\n    - !box {kind: box, at: [0, 5]}\n"),
                       "s.yaml:3: world.obstacles[0]: tag '!box' is not supported"));
}

TEST(ScenarioLoader, UnknownObstacleKindListsTheBuiltInKinds) {
  const std::string msg = ParseError(
      "world:\n  obstacles:\n    - {kind: box, at: [0, 5]}\n    - {kind: sofa, at: [0, 8]}\n");
  EXPECT_TRUE(Contains(msg, "s.yaml:4: world.obstacles[1].kind: 'sofa' is not a built-in kind"));
  EXPECT_TRUE(Contains(msg, BuiltinObstacleKindNames()));
  ASSERT_FALSE(BuiltinObstacleKinds().empty());
  for (const auto& kind : BuiltinObstacleKinds())
    EXPECT_TRUE(Contains(msg, std::string(kind.name)));
}

TEST(ScenarioLoader, ObstacleNeedsExactlyOneOfKindAndMesh) {
  const std::string both = ParseError(
      "world:\n  obstacles:\n    - {kind: box, mesh: assets/models/plant_pot.glb, at: [0, 5]}\n");
  EXPECT_TRUE(Contains(both, "s.yaml:3: world.obstacles[0]: needs exactly one of 'kind'"));
  EXPECT_TRUE(Contains(both, "'mesh'"));
  const std::string neither = ParseError("world:\n  obstacles:\n    - {at: [0, 5]}\n");
  EXPECT_TRUE(Contains(neither, "s.yaml:3: world.obstacles[0]: needs exactly one of 'kind'"));
}

TEST(ScenarioLoader, MissingMeshFile) {
  EXPECT_EQ(
      ParseError("world:\n  obstacles:\n    - {mesh: models/no_such_model.glb, at: [0, 5]}\n"),
      "s.yaml:3: world.obstacles[0].mesh: 'models/no_such_model.glb': no such file");
}

TEST(ScenarioLoader, MeshObstaclesResolveAgainstTheProjectAndRejectASize) {
  const Scenario s = ParseScenario(
      "world:\n  obstacles:\n    - {mesh: assets/models/water_cooler.glb, at: [0, 5],"
      " scale: 2}\n",
      "elsewhere/s.yaml");
  ASSERT_EQ(s.obstacles.size(), 1u);
  EXPECT_TRUE(std::filesystem::is_regular_file(s.obstacles[0].mesh)) << s.obstacles[0].mesh;
  EXPECT_EQ(s.obstacles[0].scale, 2.0);
  EXPECT_TRUE(Contains(
      ParseError("world:\n  obstacles:\n    - {mesh: assets/models/water_cooler.glb, at: [0, 5],"
                 " size: [1, 1, 1]}\n"),
      "s.yaml:3: world.obstacles[0].size: only built-in kinds have a size"));
}

TEST(ScenarioLoader, OverlappingStairs) {
  const std::string text =
      "world:\n"
      "  corridor: {length: 30}\n"
      "  stairs:\n"
      "    - {at: 5, steps: 10, run: 0.3}\n"    // 5 .. 7.7
      "    - {at: 7.5, steps: 4, run: 0.3}\n";  // starts on the first flight
  // Parsing rejects it already: the floor profile is checked with the scenario.
  EXPECT_TRUE(Contains(BuildError(text), "s.yaml:5: world.stairs[1].at: flight at y = 7.5"));
  EXPECT_TRUE(Contains(BuildError(text), "overlaps the previous flight"));
  EXPECT_TRUE(Contains(InputErrorOf([&] { (void)ParseScenario(text, "f.yaml"); }),
                       "f.yaml:5: world.stairs[1].at:"));
}

TEST(ScenarioLoader, StairsThatDoNotFit) {
  const std::string text =
      "world:\n  corridor: {length: 30}\n  stairs:\n    - {at: 28, steps: 10, run: 0.3}\n";
  const std::string msg = BuildError(text);
  EXPECT_TRUE(Contains(msg, "s.yaml:4: world.stairs[0].at: flight from y = 28"));
  EXPECT_TRUE(Contains(msg, "does not fit in the corridor"));
  // Too close to the corridor start.
  EXPECT_TRUE(Contains(BuildError("world:\n  stairs:\n    - {at: 0.1}\n"),
                       "s.yaml:3: world.stairs[0].at: flight at y = 0.1"));
}

TEST(ScenarioLoader, StairsNeedACorridor) {
  EXPECT_TRUE(Contains(
      ParseError("world:\n  obstacles:\n    - {kind: box, at: [0, 2]}\n  stairs:\n    - {at: 5}\n"),
      "world.stairs: stairs need a corridor"));
}

TEST(ScenarioLoader, WalkerStartOutsideTheCorridor) {
  const std::string msg =
      ParseError("world:\n  corridor: {length: 20, width: 2}\nwalker:\n  start: [1.5, 0.5]\n");
  EXPECT_TRUE(Contains(msg, "s.yaml:4: walker.start: [1.5, 0.5] is outside the corridor"));
  EXPECT_TRUE(Contains(ParseError("world:\n  corridor: {length: 20}\nwalker:\n  goal: [0, 25]\n"),
                       "s.yaml:4: walker.goal:"));
  EXPECT_TRUE(Contains(ParseError("walker:\n  start: [0, 3]\n  goal: [0, 3.2]\n"),
                       "s.yaml:3: walker.goal: is less than 0.5 m from the start"));
  // The default goal follows a short corridor.
  const Scenario s = ParseScenario("world:\n  corridor: {length: 12}\n", "s.yaml");
  EXPECT_EQ(s.walker.goal[1], 11.0);
}

TEST(ScenarioLoader, DegreesAreConvertedToRadians) {
  const Scenario s = ParseScenario(
      "world:\n"
      "  obstacles:\n"
      "    - {kind: box, at: [0, 5], yaw_deg: 90}\n"
      "    - {kind: door, at: [1, 9], open_deg: -45, swing_period: 4}\n"
      "    - {kind: door, at: [1, 12]}\n"
      "lighting:\n"
      "  sun: {elevation_deg: 10, azimuth_deg: 90}\n"
      "device:\n"
      "  sensor: {pitch_deg: -20}\n",
      "s.yaml");
  ASSERT_EQ(s.obstacles.size(), 3u);
  EXPECT_NEAR(s.obstacles[0].yaw, std::numbers::pi / 2, 1e-12);
  EXPECT_NEAR(s.obstacles[1].open, -std::numbers::pi / 4, 1e-12);
  EXPECT_EQ(s.obstacles[1].swing_period, 4.0);
  EXPECT_NEAR(s.obstacles[2].open, std::numbers::pi / 2, 1e-12);  // default 90 deg
  EXPECT_NEAR(s.lighting.sun.elevation, 10 * kDeg, 1e-12);
  EXPECT_NEAR(s.lighting.sun.azimuth, std::numbers::pi / 2, 1e-12);
  ASSERT_TRUE(s.device.sensor.pitch.has_value());
  EXPECT_NEAR(*s.device.sensor.pitch, -20 * kDeg, 1e-12);
  // Degree ranges are checked in degrees.
  EXPECT_TRUE(
      Contains(ParseError("world:\n  obstacles:\n    - {kind: box, at: [0, 5], yaw_deg: 400}\n"),
               "world.obstacles[0].yaw_deg: '400' is out of range (allowed -360..360)"));
}

TEST(ScenarioLoader, DoorOnlyKeysAreUnknownOnOtherKinds) {
  EXPECT_TRUE(
      Contains(ParseError("world:\n  obstacles:\n    - {kind: box, at: [0, 5], open_deg: 30}\n"),
               "s.yaml:3: world.obstacles[0].open_deg: unknown key"));
  EXPECT_TRUE(Contains(
      ParseError("world:\n  obstacles:\n    - {kind: door, at: [0, 5], swing_period: 0.5}\n"),
      "world.obstacles[0].swing_period: below 1 s"));
}

TEST(ScenarioLoader, PeopleNeedAPath) {
  EXPECT_TRUE(Contains(ParseError("world:\n  people:\n    - {speed: 1}\n"),
                       "s.yaml:3: world.people[0].path: missing"));
  EXPECT_TRUE(Contains(ParseError("world:\n  people:\n    - {path: [[0, 1], [2]]}\n"),
                       "world.people[0].path: a list of 1 is not an [x, y] point"));
  EXPECT_TRUE(Contains(ParseError("world:\n  people:\n    - {path: [[0, 1]], height: 3}\n"),
                       "world.people[0].height: '3' is out of range (allowed 1..2.2)"));
}

TEST(ScenarioLoader, MessagesStayOnOneLineWithMultiLineValues) {
  const std::string msg = ParseError("device:\n  sensor: {mount: \"belt\\nstrap\"}\n");
  EXPECT_TRUE(Contains(msg, "'belt strap' is not allowed"));
}

TEST(ScenarioLoader, LoadScenarioNamesTheFile) {
  EXPECT_EQ(InputErrorOf([] { LoadScenario("/nonexistent/etasim/scenario.yaml"); }),
            "/nonexistent/etasim/scenario.yaml: no such scenario file");
  const std::string dir = test::TempDir("scenario_loader");
  const std::string path = dir + "/typo.yaml";
  std::ofstream(path) << "name: t\nworld:\n  corridor: {length: 10, colour: red}\n";
  EXPECT_TRUE(Contains(InputErrorOf([&] { LoadScenario(path); }),
                       path + ":3: world.corridor.colour: unknown key"));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace etasim
