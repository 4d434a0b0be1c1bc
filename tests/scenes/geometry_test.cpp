// BuildScene on small scenarios written inline: corridor, stairs, obstacle kinds, people, doors.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <set>
#include <string>

#include "scenes/floor_profile.h"
#include "scenes/input_error.h"
#include "scenes/obstacle_kinds.h"
#include "scenes/person.h"
#include "scenes/scenario_loader.h"
#include "scenes/scene.h"
#include "scenes/swinging_door.h"
#include "test_support.h"

namespace etasim {
namespace {

constexpr double kPi = std::numbers::pi;

Scene Build(const std::string& yaml) {
  return BuildScene(ParseScenario(yaml, "geometry.yaml"));
}

// Id of the instance called `name` (0 when there is none).
InstanceId IdOf(const Scene& scene, const std::string& name) {
  for (size_t i = 0; i < scene.instances.size(); ++i)
    if (scene.instances[i].name == name) return InstanceId(i);
  return 0;
}

// Bounds of the static meshes of one instance.
Aabb StaticBounds(const Scene& scene, InstanceId id) {
  Aabb b;
  for (const auto& m : scene.static_meshes)
    if (m.instance == id) b.Extend(m.mesh.Bounds());
  return b;
}

Aabb StaticBounds(const Scene& scene, const std::string& name) {
  const InstanceId id = IdOf(scene, name);
  EXPECT_NE(id, 0) << "no instance " << name;
  return StaticBounds(scene, id);
}

// Bounds of an actor's parts posed at time t.
Aabb ActorBounds(const Actor& actor, double t) {
  std::vector<Eigen::Isometry3f> poses;
  actor.PartPoses(t, poses);
  EXPECT_EQ(poses.size(), actor.parts().size());
  Aabb b;
  for (size_t i = 0; i < actor.parts().size() && i < poses.size(); ++i) {
    TriangleMesh m = actor.parts()[i].mesh;
    b.Extend(m.Transform(poses[i]).Bounds());
  }
  return b;
}

void ExpectBounds(const Aabb& b, const Eigen::Vector3f& lo, const Eigen::Vector3f& hi,
                  float tol = 1e-4f) {
  ASSERT_FALSE(b.Empty());
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(b.min[k], lo[k], tol) << "min, axis " << k;
    EXPECT_NEAR(b.max[k], hi[k], tol) << "max, axis " << k;
  }
}

StairsSpec Flight(double at, StairsSpec::Direction dir, int steps, double rise, double run,
                  int line = 0) {
  StairsSpec s;
  s.at = at;
  s.direction = dir;
  s.steps = steps;
  s.rise = rise;
  s.run = run;
  s.line = line;
  return s;
}

// ---------------------------------------------------------------------------------------------
// Corridor

TEST(Corridor, FloorWallsAndCeilingSpanLengthWidthAndHeight) {
  const Scene scene = Build("world:\n  corridor: {length: 12, width: 3, height: 2.5}\n");
  EXPECT_EQ(scene.corridor_length, 12.0);
  EXPECT_EQ(scene.corridor_width, 3.0);
  ExpectBounds(StaticBounds(scene, "floor"), {-1.5f, 0, 0}, {1.5f, 12, 0});
  ExpectBounds(StaticBounds(scene, "ceiling"), {-1.5f, 0, 2.5f}, {1.5f, 12, 2.5f});
  // Walls reach a little below the floor (no gap at the edge) and up to the ceiling.
  ExpectBounds(StaticBounds(scene, "wall_left"), {-1.5f, 0, -0.05f}, {-1.5f, 12, 2.5f});
  ExpectBounds(StaticBounds(scene, "wall_right"), {1.5f, 0, -0.05f}, {1.5f, 12, 2.5f});
  ExpectBounds(StaticBounds(scene, "wall_start"), {-1.5f, 0, -0.05f}, {1.5f, 0, 2.5f});
  ExpectBounds(StaticBounds(scene, "wall_end"), {-1.5f, 12, -0.05f}, {1.5f, 12, 2.5f});
  ExpectBounds(scene.Bounds(), {-1.5f, 0, -0.05f}, {1.5f, 12, 2.5f});
  EXPECT_EQ(scene.instances[IdOf(scene, "floor")].cls, SemanticClass::kFloor);
  EXPECT_EQ(scene.instances[IdOf(scene, "ceiling")].cls, SemanticClass::kCeiling);
  EXPECT_EQ(scene.instances[IdOf(scene, "wall_left")].cls, SemanticClass::kWall);
  EXPECT_TRUE(scene.actors.empty());
}

TEST(Corridor, WindowsAreGlassInstancesOfClassWindow) {
  const Scene scene = Build(
      "world:\n  corridor: {length: 10, width: 2, height: 2.8, left_side: windows,"
      " window_sill: 1.0, window_top: 2.0, window_width: 1.0, window_spacing: 2.0}\n");
  const InstanceId id = IdOf(scene, "windows_left");
  ASSERT_NE(id, 0);
  EXPECT_EQ(scene.instances[id].cls, SemanticClass::kWindow);
  EXPECT_EQ(IdOf(scene, "windows_right"), 0);
  int glass_meshes = 0;
  for (const auto& m : scene.static_meshes) {
    if (m.instance != id) continue;
    ++glass_meshes;
    EXPECT_EQ(m.cls, SemanticClass::kWindow);
    EXPECT_EQ(scene.materials.at(m.material).name, "glass");
    EXPECT_TRUE(scene.materials.at(m.material).IsGlass());
    // 5 cells of 2 m with a 1 m pane each: 5 quads.
    EXPECT_EQ(m.mesh.triangles.size(), 10u);
  }
  EXPECT_EQ(glass_meshes, 1);
  // Panes sit in the left wall between the sill and the top, centred in their cells.
  ExpectBounds(StaticBounds(scene, id), {-1, 0.5f, 1.0f}, {-1, 9.5f, 2.0f});
  // The wall around them is not glass.
  for (const auto& m : scene.static_meshes)
    if (m.instance == IdOf(scene, "wall_left")) {
      EXPECT_EQ(m.cls, SemanticClass::kWall);
      EXPECT_FALSE(scene.materials.at(m.material).IsGlass());
    }
}

TEST(Corridor, OpenSideHasNoWall) {
  const Scene scene = Build(
      "world:\n  corridor: {length: 10, width: 2, right_side: open, left_side: windows,"
      " end: open}\n");
  EXPECT_TRUE(StaticBounds(scene, IdOf(scene, "wall_right")).Empty());
  EXPECT_EQ(IdOf(scene, "wall_end"), 0);
  EXPECT_NE(IdOf(scene, "wall_start"), 0);
  // No wall or window vertex lies in the plane of the open side.
  for (const auto& m : scene.static_meshes) {
    if (m.cls != SemanticClass::kWall && m.cls != SemanticClass::kWindow) continue;
    if (m.instance == IdOf(scene, "wall_start")) continue;  // spans the whole width at y = 0
    EXPECT_LT(m.mesh.Bounds().max.x(), 0.0f) << scene.instances[m.instance].name;
  }
}

TEST(Corridor, NoCeilingWhenDisabled) {
  const Scene scene = Build("world:\n  corridor: {length: 10, ceiling: false}\n");
  EXPECT_EQ(IdOf(scene, "ceiling"), 0);
  for (const auto& m : scene.static_meshes) EXPECT_NE(m.cls, SemanticClass::kCeiling);
}

// ---------------------------------------------------------------------------------------------
// Floor profile and stairs

TEST(FloorProfile, DescendingFlight) {
  const auto p =
      FloorProfile::Build(30, {Flight(24, StairsSpec::Direction::kDown, 10, 0.16, 0.30)}, "f");
  EXPECT_DOUBLE_EQ(p.HeightAt(0.0), 0.0);
  EXPECT_DOUBLE_EQ(p.HeightAt(23.99), 0.0);
  for (int k = 1; k < 10; ++k) {
    const double mid = 24.0 + (k - 1) * 0.30 + 0.15;  // middle of tread k
    EXPECT_NEAR(p.HeightAt(mid), -0.16 * k, 1e-9) << "tread " << k;
  }
  EXPECT_NEAR(p.HeightAt(26.75), -10 * 0.16, 1e-9);
  EXPECT_NEAR(p.HeightAt(29.99), -1.6, 1e-9);
  EXPECT_NEAR(p.HeightAt(100.0), -1.6, 1e-9);  // clamped beyond the end
  EXPECT_NEAR(p.min_level(), -1.6, 1e-9);
  EXPECT_EQ(p.max_level(), 0.0);
  // Strips cover the corridor without gaps: floor, 9 treads, floor.
  const auto& strips = p.strips();
  ASSERT_EQ(strips.size(), 11u);
  EXPECT_EQ(strips.front().y0, 0.0);
  EXPECT_EQ(strips.back().y1, 30.0);
  for (size_t i = 1; i < strips.size(); ++i) EXPECT_NEAR(strips[i].y0, strips[i - 1].y1, 1e-9);
  EXPECT_FALSE(strips.front().stair_tread);
  EXPECT_TRUE(strips[1].stair_tread);
  EXPECT_FALSE(strips.back().stair_tread);
}

TEST(FloorProfile, AscendingFlightAndBackDown) {
  const auto p = FloorProfile::Build(
      20,
      {Flight(12, StairsSpec::Direction::kDown, 5, 0.17, 0.28),
       Flight(4, StairsSpec::Direction::kUp, 5, 0.17, 0.28)},  // given out of order
      "f");
  EXPECT_DOUBLE_EQ(p.HeightAt(3.9), 0.0);
  for (int k = 1; k < 5; ++k) EXPECT_NEAR(p.HeightAt(4 + (k - 1) * 0.28 + 0.1), 0.17 * k, 1e-9);
  EXPECT_NEAR(p.HeightAt(8.0), 5 * 0.17, 1e-9);
  EXPECT_NEAR(p.HeightAt(11.9), 0.85, 1e-9);
  EXPECT_NEAR(p.HeightAt(12.1), 0.85 - 0.17, 1e-9);
  EXPECT_NEAR(p.HeightAt(19.0), 0.0, 1e-9);
  EXPECT_NEAR(p.max_level(), 0.85, 1e-9);
  EXPECT_EQ(p.min_level(), 0.0);
}

TEST(FloorProfile, NoStairsIsFlat) {
  const auto p = FloorProfile::Build(10, {}, "f");
  ASSERT_EQ(p.strips().size(), 1u);
  EXPECT_EQ(p.HeightAt(5), 0.0);
  EXPECT_EQ(FloorProfile().HeightAt(3), 0.0);
}

TEST(FloorProfile, OverlapAndOverrunAreInputErrors) {
  const std::string overlap = InputErrorOf([] {
    FloorProfile::Build(30,
                        {Flight(5, StairsSpec::Direction::kDown, 10, 0.16, 0.3, 4),
                         Flight(7.0, StairsSpec::Direction::kUp, 3, 0.16, 0.3, 9)},
                        "f.yaml");
  });
  EXPECT_EQ(overlap.rfind("f.yaml:9: world.stairs.at: flight at y = 7", 0), 0u) << overlap;
  EXPECT_THROW(
      FloorProfile::Build(10, {Flight(8, StairsSpec::Direction::kDown, 10, 0.16, 0.3)}, "f"),
      InputError);
  // Just fitting is fine: 9 treads of 0.3 m end 0.3 m before the end wall.
  EXPECT_NO_THROW(
      FloorProfile::Build(10, {Flight(7.0, StairsSpec::Direction::kDown, 10, 0.16, 0.3)}, "f"));
}

TEST(Stairs, DescendingFlightGeometryFollowsTheProfile) {
  const Scene scene = Build(
      "world:\n  corridor: {length: 30, width: 2, height: 2.8}\n"
      "  stairs:\n    - {at: 24, direction: down, steps: 10, rise: 0.16, run: 0.30}\n");
  EXPECT_NEAR(scene.floor.HeightAt(28), -1.6, 1e-9);
  const Aabb stairs = StaticBounds(scene, "stairs_0");
  ExpectBounds(stairs, {-1, 24 - 0.001f, -1.65f}, {1, 26.7f + 0.025f, 0.0f}, 2e-3f);
  EXPECT_EQ(scene.instances[IdOf(scene, "stairs_0")].cls, SemanticClass::kStairs);
  // The floor has an upper and a lower part, nothing in between.
  const Aabb floor = StaticBounds(scene, "floor");
  EXPECT_NEAR(floor.min.z(), -1.6f, 1e-5f);
  EXPECT_NEAR(floor.max.z(), 0.0f, 1e-5f);
  for (const auto& m : scene.static_meshes)
    if (m.cls == SemanticClass::kFloor)
      for (const auto& v : m.mesh.vertices) {
        if (v.y() < 24 - 1e-4f) {
          EXPECT_NEAR(v.z(), 0.0f, 1e-5f);
        }
        if (v.y() > 26.7f + 1e-4f) {
          EXPECT_NEAR(v.z(), -1.6f, 1e-5f);
        }
      }
  // The ceiling keeps the corridor height above the lower floor.
  const Aabb ceiling = StaticBounds(scene, "ceiling");
  EXPECT_NEAR(ceiling.min.z(), -1.6f + 2.8f, 1e-5f);
  EXPECT_NEAR(ceiling.max.z(), 2.8f, 1e-5f);
  // Handrails exist and are of class handrail.
  bool rail = false;
  for (const auto& m : scene.static_meshes) rail |= m.cls == SemanticClass::kHandrail;
  EXPECT_TRUE(rail);
}

// ---------------------------------------------------------------------------------------------
// Obstacles

// A 4 m wide corridor holding one obstacle of `kind` at (0.5, 5) with extra `keys`.
std::string OneObstacle(const std::string& kind, const std::string& keys = "") {
  return "world:\n  corridor: {length: 10, width: 4, height: 2.8}\n  obstacles:\n    - {kind: " +
         kind + ", at: [0.5, 5.0]" + (keys.empty() ? "" : ", " + keys) + "}\n";
}

// Checks that `b` is the box of an obstacle of footprint w x d and height h standing at
// (x, y) with its lowest point at `bottom`: round shapes fill most of their footprint.
void ExpectObstacleBox(const Aabb& b, double x, double y, double w, double d, double bottom,
                       double h) {
  ASSERT_FALSE(b.Empty());
  constexpr float kTol = 1e-4f;
  EXPECT_GE(b.min.x(), x - w / 2 - kTol);
  EXPECT_LE(b.max.x(), x + w / 2 + kTol);
  EXPECT_GE(b.min.y(), y - d / 2 - kTol);
  EXPECT_LE(b.max.y(), y + d / 2 + kTol);
  EXPECT_GE(b.max.x() - b.min.x(), 0.85 * w);
  EXPECT_GE(b.max.y() - b.min.y(), 0.85 * d);
  EXPECT_NEAR(b.min.z(), bottom, kTol);
  EXPECT_NEAR(b.max.z(), bottom + h, 1e-3);
}

TEST(Obstacles, EveryKindHasItsDefaultSizeAtItsPlace) {
  for (const auto& kind : BuiltinObstacleKinds()) {
    const std::string name(kind.name);
    SCOPED_TRACE(name);
    // Doors open by 90 degrees by default; build this one closed (leaf along +x from `at`).
    const Scene scene = Build(OneObstacle(name, name == "door" ? "open_deg: 0" : ""));
    const InstanceId id = IdOf(scene, name + "_0");
    ASSERT_NE(id, 0);
    EXPECT_EQ(scene.instances[id].cls, kind.cls);
    const Aabb b = StaticBounds(scene, id);
    const auto& s = kind.size;
    if (kind.cls == SemanticClass::kDoor) {
      ExpectBounds(b, {0.5f, 5 - float(s[1] / 2), 0.01f},
                   {0.5f + float(s[0]), 5 + float(s[1] / 2), float(s[2])});
    } else if (kind.cls == SemanticClass::kColumn) {
      EXPECT_EQ(s[2], 0.0);  // height 0: floor to ceiling
      ExpectObstacleBox(b, 0.5, 5, s[0], s[1], 0.0, 2.8);
    } else if (kind.cls == SemanticClass::kSign) {
      ExpectObstacleBox(b, 0.5, 5, s[0], s[1], kind.bottom, 2.8 - kind.bottom);  // rods to 2.8
    } else {
      ExpectObstacleBox(b, 0.5, 5, s[0], s[1], kind.bottom, s[2]);
    }
  }
}

TEST(Obstacles, SizeOverrideAndBottom) {
  for (const auto& kind : BuiltinObstacleKinds()) {
    const std::string name(kind.name);
    if (kind.cls == SemanticClass::kDoor || kind.cls == SemanticClass::kSign) continue;
    SCOPED_TRACE(name);
    // Round kinds take their radius from the smaller side, so the footprint is square here.
    const Scene scene = Build(OneObstacle(name, "size: [0.6, 0.6, 1.2], bottom: 0.3"));
    ExpectObstacleBox(StaticBounds(scene, name + "_0"), 0.5, 5, 0.6, 0.6, 0.3, 1.2);
  }
  // Box-shaped kinds fill any footprint.
  for (const char* name : {"box", "table", "chair", "column"}) {
    SCOPED_TRACE(name);
    const Scene scene = Build(OneObstacle(name, "size: [0.9, 0.3, 0.8]"));
    ExpectBounds(StaticBounds(scene, std::string(name) + "_0"), {0.05f, 4.85f, 0},
                 {0.95f, 5.15f, 0.8f});
  }
  // A sign's size is its panel; the rods still reach the ceiling.
  const Scene sign = Build(OneObstacle("sign", "size: [0.8, 0.04, 0.4], bottom: 2.0"));
  ExpectObstacleBox(StaticBounds(sign, "sign_0"), 0.5, 5, 0.8, 0.04, 2.0, 0.8);
  // A door's size is its leaf.
  const Scene door = Build(OneObstacle("door", "open_deg: 0, size: [1.2, 0.05, 2.2]"));
  ExpectBounds(StaticBounds(door, "door_0"), {0.5f, 4.975f, 0.01f}, {1.7f, 5.025f, 2.2f});
}

TEST(Obstacles, YawTurnsTheFootprint) {
  const Scene scene = Build(OneObstacle("box", "size: [1.0, 0.2, 0.5], yaw_deg: 90"));
  ExpectBounds(StaticBounds(scene, "box_0"), {0.4f, 4.5f, 0}, {0.6f, 5.5f, 0.5f});
  // A door opened by 90 degrees turns from +x to +y about its hinge at `at`.
  const Scene door = Build(OneObstacle("door"));
  ExpectBounds(StaticBounds(door, "door_0"), {0.48f, 5.0f, 0.01f}, {0.52f, 5.9f, 2.0f});
}

TEST(Obstacles, StandOnTheLowerFloorBeyondAFlight) {
  const Scene scene = Build(
      "world:\n  corridor: {length: 20}\n  stairs:\n    - {at: 5, steps: 4, rise: 0.2}\n"
      "  obstacles:\n    - {kind: box, at: [0, 15]}\n    - {kind: box, at: [0, 2]}\n");
  EXPECT_NEAR(StaticBounds(scene, "box_0").min.z(), -0.8f, 1e-5f);
  EXPECT_NEAR(StaticBounds(scene, "box_0").max.z(), -0.8f + 0.4f, 1e-5f);
  EXPECT_NEAR(StaticBounds(scene, "box_1").min.z(), 0.0f, 1e-5f);
}

TEST(Obstacles, SignHangsWithItsPanelBottomAtHeadHeight) {
  const Scene scene = Build(OneObstacle("sign"));
  const InstanceId id = IdOf(scene, "sign_0");
  ASSERT_NE(id, 0);
  const ObstacleKind& kind = *FindObstacleKind("sign");
  EXPECT_EQ(kind.bottom, 1.55);
  // Nothing of the sign is below its bottom.
  const Aabb b = StaticBounds(scene, id);
  EXPECT_NEAR(b.min.z(), 1.55f, 1e-5f);
  EXPECT_NEAR(b.max.z(), 2.8f, 1e-4f);  // rods reach the ceiling
  // The panel (the part wider than the rods) spans 1.55 .. 1.55 + 0.30.
  float panel_lo = 1e9f, panel_hi = -1e9f;
  for (const auto& m : scene.static_meshes)
    if (m.instance == id)
      for (const auto& v : m.mesh.vertices)
        if (std::abs(v.x() - 0.5f) > 0.25f) {
          panel_lo = std::min(panel_lo, v.z());
          panel_hi = std::max(panel_hi, v.z());
        }
  EXPECT_NEAR(panel_lo, 1.55f, 1e-5f);
  EXPECT_NEAR(panel_hi, 1.85f, 1e-5f);
  // The space below the sign is free: no vertex of the sign between the floor and 1.55 m.
  for (const auto& m : scene.static_meshes) {
    if (m.instance != id) continue;
    for (const auto& v : m.mesh.vertices) EXPECT_GE(v.z(), 1.55f - 1e-5f);
  }
}

TEST(Obstacles, UnknownMaterialIsAnInputErrorAtBuildTime) {
  const Scenario s = ParseScenario(OneObstacle("box", "material: unobtainium"), "g.yaml");
  const std::string msg = InputErrorOf([&] { BuildScene(s); });
  EXPECT_EQ(msg.rfind("g.yaml:4: world.obstacles[0].material: unknown material 'unobtainium'", 0),
            0u)
      << msg;
}

// The override is a scenario key, so its error must point into the scenario, not the model.
TEST(Obstacles, UnknownMaterialOfAMeshObstacleNamesTheScenarioKey) {
  const Scenario s = ParseScenario(
      "world:\n  corridor: {length: 10}\n  obstacles:\n"
      "    - {mesh: assets/models/water_cooler.glb, at: [0, 5], material: unobtainium}\n",
      "g.yaml");
  const std::string msg = InputErrorOf([&] { BuildScene(s); });
  EXPECT_EQ(msg.rfind("g.yaml:4: world.obstacles[0].material: unknown material 'unobtainium'", 0),
            0u)
      << msg;
}

TEST(Obstacles, MeshObstacleStandsAtItsPlace) {
  const Scene scene = Build(
      "world:\n  corridor: {length: 10}\n  obstacles:\n"
      "    - {mesh: assets/models/plant_pot.glb, at: [-0.5, 4.0], scale: 2}\n");
  const InstanceId id = IdOf(scene, "plant_pot_0");
  ASSERT_NE(id, 0);
  EXPECT_EQ(scene.instances[id].cls, SemanticClass::kPlantPot);
  const Aabb b = StaticBounds(scene, id);
  EXPECT_NEAR(b.min.z(), 0.0f, 2e-3f);
  EXPECT_NEAR(b.max.z(), 2.1f, 0.08f);  // a 1.05 m model, doubled
  EXPECT_NEAR(0.5f * (b.min.x() + b.max.x()), -0.5f, 0.1f);
  EXPECT_NEAR(0.5f * (b.min.y() + b.max.y()), 4.0f, 0.1f);
}

// ---------------------------------------------------------------------------------------------
// People

const Person& OnlyPerson(const Scene& scene) {
  EXPECT_EQ(scene.actors.size(), 1u);
  const auto* p = dynamic_cast<const Person*>(scene.actors.at(0).get());
  EXPECT_NE(p, nullptr);
  return *p;
}

TEST(People, FollowTheirPolylineAtTheirSpeed) {
  const Scene scene = Build(
      "world:\n  corridor: {length: 12}\n  people:\n"
      "    - {path: [[0.5, 2.0], [0.5, 8.0], [-0.5, 8.0]], speed: 1.0, start: 2.0, height: 1.8}\n");
  const Person& p = OnlyPerson(scene);
  const InstanceId id = p.instance();
  EXPECT_EQ(scene.instances.at(id).name, "person_0");
  EXPECT_EQ(scene.instances.at(id).cls, SemanticClass::kPerson);
  EXPECT_TRUE(scene.instances.at(id).moving);
  EXPECT_EQ(p.cls(), SemanticClass::kPerson);

  auto at = [&](double t) { return p.PlanarStateAt(t); };
  // Before the start: at path[0].
  EXPECT_NEAR(at(0.0).x(), 0.5, 1e-9);
  EXPECT_NEAR(at(0.0).y(), 2.0, 1e-9);
  EXPECT_NEAR(at(2.0).y(), 2.0, 1e-9);
  // speed * (t - start) along the path.
  EXPECT_NEAR(p.DistanceAt(5.0), 3.0, 1e-9);
  EXPECT_NEAR(at(5.0).x(), 0.5, 1e-9);
  EXPECT_NEAR(at(5.0).y(), 5.0, 1e-9);
  EXPECT_NEAR(at(5.0).z(), 0.0, 1e-9);  // heading +y
  EXPECT_NEAR(at(8.5).x(), 0.0, 1e-9);  // 6.5 m: half way along the second segment
  EXPECT_NEAR(at(8.5).y(), 8.0, 1e-9);
  EXPECT_NEAR(at(8.5).z(), kPi / 2, 1e-9);  // heading -x
  // After the end: stays at the end.
  EXPECT_NEAR(p.DistanceAt(100.0), 7.0, 1e-9);
  EXPECT_NEAR(at(100.0).x(), -0.5, 1e-9);
  EXPECT_NEAR(at(100.0).y(), 8.0, 1e-9);
  // The footprint follows.
  const Footprint f = p.FootprintAt(5.0);
  EXPECT_NEAR(f.center.x(), 0.5, 1e-9);
  EXPECT_NEAR(f.center.y(), 5.0, 1e-9);
  EXPECT_NEAR(f.top - f.bottom, 1.8, 1e-9);
  // The posed body stands where the person is.
  const Aabb b = ActorBounds(p, 5.0);
  EXPECT_NEAR(0.5f * (b.min.x() + b.max.x()), 0.5f, 0.1f);
  EXPECT_NEAR(0.5f * (b.min.y() + b.max.y()), 5.0f, 0.3f);
}

TEST(People, LoopingWalksBackAndForth) {
  const Scene scene = Build(
      "world:\n  corridor: {length: 10}\n  people:\n"
      "    - {path: [[0, 2], [0, 6]], speed: 1.0, loop: true}\n");
  const Person& p = OnlyPerson(scene);
  EXPECT_NEAR(p.PlanarStateAt(3.0).y(), 5.0, 1e-9);
  EXPECT_NEAR(std::abs(p.PlanarStateAt(3.0).z()), 0.0, 1e-9);
  // 6 m walked on a 4 m path: 2 m back from the end, facing -y.
  EXPECT_NEAR(p.PlanarStateAt(6.0).y(), 4.0, 1e-9);
  EXPECT_NEAR(std::abs(p.PlanarStateAt(6.0).z()), kPi, 1e-9);
  // 9 m: back at the start and going forward again.
  EXPECT_NEAR(p.PlanarStateAt(9.0).y(), 3.0, 1e-9);
  EXPECT_NEAR(std::abs(p.PlanarStateAt(9.0).z()), 0.0, 1e-9);
}

TEST(People, BodySpansTheirHeight) {
  for (double height : {1.5, 1.75, 2.0}) {
    SCOPED_TRACE(height);
    const Scene scene = Build(
        "world:\n  corridor: {length: 10}\n  people:\n    - {path: [[0, 2], [0, 8]], start: 1,"
        " height: " +
        std::to_string(height) + "}\n");
    const Person& p = OnlyPerson(scene);
    for (double t : {0.0, 2.3, 3.1}) {  // standing, then walking
      SCOPED_TRACE(t);
      const Aabb b = ActorBounds(p, t);
      EXPECT_NEAR(b.min.z(), 0.0, 0.04 * height);
      EXPECT_NEAR(b.max.z(), height, 0.04 * height);
      EXPECT_LT(b.max.x() - b.min.x(), 0.8);  // shoulders, not a wall
    }
  }
}

TEST(People, WalkOnTheFloorProfile) {
  const Scene scene = Build(
      "world:\n  corridor: {length: 20}\n  stairs:\n    - {at: 5, steps: 4, rise: 0.2}\n"
      "  people:\n    - {path: [[0, 15], [0, 18]]}\n");
  const Aabb b = ActorBounds(OnlyPerson(scene), 0.0);
  EXPECT_NEAR(b.min.z(), -0.8, 0.05);
  EXPECT_NEAR(b.max.z(), -0.8 + 1.75, 0.07);
}

// ---------------------------------------------------------------------------------------------
// Doors

TEST(Doors, SwingingDoorChangesAngleOverTime) {
  const Scene scene = Build(
      "world:\n  corridor: {length: 10, width: 3}\n  obstacles:\n"
      "    - {kind: door, at: [-1.0, 5.0], open_deg: 90, swing_period: 4}\n");
  ASSERT_EQ(scene.actors.size(), 1u);
  const auto* door = dynamic_cast<const SwingingDoor*>(scene.actors[0].get());
  ASSERT_NE(door, nullptr);
  EXPECT_EQ(door->cls(), SemanticClass::kDoor);
  EXPECT_TRUE(scene.instances.at(door->instance()).moving);
  EXPECT_EQ(scene.instances.at(door->instance()).name, "door_0");
  EXPECT_TRUE(StaticBounds(scene, door->instance()).Empty());  // no static copy

  EXPECT_NEAR(door->AngleAt(0.0), 0.0, 1e-9);
  EXPECT_NEAR(door->AngleAt(1.0), kPi / 4, 1e-9);
  EXPECT_NEAR(door->AngleAt(2.0), kPi / 2, 1e-9);
  EXPECT_NEAR(door->AngleAt(4.0), 0.0, 1e-9);
  // Closed: the leaf runs along +x from the hinge; open: along +y.
  const Aabb closed = ActorBounds(*door, 0.0), open = ActorBounds(*door, 2.0);
  ExpectBounds(closed, {-1.0f, 4.98f, 0.01f}, {-0.1f, 5.02f, 2.0f}, 1e-3f);
  ExpectBounds(open, {-1.02f, 5.0f, 0.01f}, {-0.98f, 5.9f, 2.0f}, 1e-3f);
  // The footprint moves with the leaf.
  EXPECT_NEAR(door->FootprintAt(0.0).center.x(), -0.55, 1e-4);
  EXPECT_NEAR(door->FootprintAt(2.0).center.y(), 5.45, 1e-4);
}

TEST(Doors, StaticDoorIsNotAnActor) {
  const Scene scene = Build(OneObstacle("door", "open_deg: 45"));
  EXPECT_TRUE(scene.actors.empty());
  const InstanceId id = IdOf(scene, "door_0");
  EXPECT_FALSE(scene.instances.at(id).moving);
  EXPECT_FALSE(StaticBounds(scene, id).Empty());
}

// ---------------------------------------------------------------------------------------------
// Labels

TEST(Labels, EveryTriangleHasAnInstanceWithAClass) {
  const Scene scene = BuildScene(DefaultScenario());
  ASSERT_GT(scene.instances.size(), 1u);
  EXPECT_EQ(scene.instances[0].cls, SemanticClass::kNone);
  EXPECT_EQ(scene.instances[0].name, "none");
  size_t triangles = 0;
  for (const auto& m : scene.static_meshes) {
    ASSERT_GT(m.instance, 0);
    ASSERT_LT(m.instance, scene.instances.size());
    EXPECT_NE(m.cls, SemanticClass::kNone);
    EXPECT_EQ(m.cls, scene.instances[m.instance].cls) << scene.instances[m.instance].name;
    EXPECT_LT(m.material, scene.materials.size());
    triangles += m.mesh.triangles.size();
    const int n = int(m.mesh.vertices.size());
    for (const auto& t : m.mesh.triangles)
      for (int k = 0; k < 3; ++k) ASSERT_TRUE(t[k] >= 0 && t[k] < n);
  }
  for (const auto& a : scene.actors) {
    ASSERT_GT(a->instance(), 0);
    ASSERT_LT(a->instance(), scene.instances.size());
    EXPECT_EQ(a->cls(), scene.instances[a->instance()].cls);
    EXPECT_TRUE(scene.instances[a->instance()].moving);
    for (const auto& part : a->parts()) triangles += part.mesh.triangles.size();
  }
  EXPECT_EQ(triangles, scene.TriangleCount());
  // Instance names are unique.
  std::set<std::string> names;
  for (const auto& in : scene.instances) EXPECT_TRUE(names.insert(in.name).second) << in.name;
}

TEST(Labels, EachObstacleHasItsOwnInstance) {
  const Scenario s = DefaultScenario();
  const Scene scene = BuildScene(s);
  std::set<InstanceId> ids;
  for (size_t i = 0; i < s.obstacles.size(); ++i) {
    const std::string kind =
        s.obstacles[i].kind.empty() ? std::string("plant_pot") : s.obstacles[i].kind;
    const InstanceId id = IdOf(scene, kind + "_" + std::to_string(i));
    ASSERT_NE(id, 0) << kind << "_" << i;
    EXPECT_TRUE(ids.insert(id).second);
    EXPECT_FALSE(StaticBounds(scene, id).Empty());
    // Every mesh of the obstacle lies near its `at`.
    const Aabb b = StaticBounds(scene, id);
    EXPECT_NEAR(0.5 * (b.min.x() + b.max.x()), s.obstacles[i].at[0], 0.35) << kind;
    EXPECT_NEAR(0.5 * (b.min.y() + b.max.y()), s.obstacles[i].at[1], 0.35) << kind;
  }
  EXPECT_EQ(ids.size(), 5u);
  // A kind made of several pieces (pot and foliage) keeps one instance for all of them.
  const Scene pot = Build(OneObstacle("plant_pot"));
  const InstanceId pot_id = IdOf(pot, "plant_pot_0");
  int pieces = 0;
  std::set<std::string> materials;
  for (const auto& m : pot.static_meshes)
    if (m.instance == pot_id) ++pieces, materials.insert(pot.materials.at(m.material).name);
  EXPECT_EQ(pieces, 2);
  EXPECT_EQ(materials, (std::set<std::string>{"terracotta", "foliage"}));
}

TEST(Labels, SunDirectionFromElevationAndAzimuth) {
  const Scene scene =
      Build("lighting:\n  sun: {irradiance: 300, elevation_deg: 30, azimuth_deg: 90}\n");
  EXPECT_EQ(scene.sun.irradiance, 300.0);
  // Azimuth clockwise from +y towards +x: 90 deg is the sun in +x.
  EXPECT_NEAR(scene.sun.to_sun.x(), std::cos(kPi / 6), 1e-9);
  EXPECT_NEAR(scene.sun.to_sun.y(), 0.0, 1e-9);
  EXPECT_NEAR(scene.sun.to_sun.z(), 0.5, 1e-9);
}

TEST(Labels, EmptyWorldIsAnInputError) {
  Scenario s = ParseScenario("seed: 1\n", "e.yaml");
  s.corridor.reset();
  const std::string msg = InputErrorOf([&] { BuildScene(s); });
  EXPECT_EQ(msg.rfind("e.yaml: world: the scene is empty", 0), 0u) << msg;
}

}  // namespace
}  // namespace etasim
