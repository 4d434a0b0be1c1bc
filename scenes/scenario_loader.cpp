#include "scenes/scenario_loader.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>

#include "scenes/asset_paths.h"
#include "scenes/clutter.h"
#include "scenes/default_scenario.h"
#include "scenes/floor_profile.h"
#include "scenes/input_error.h"
#include "scenes/obstacle_kinds.h"
#include "scenes/run_limits.h"
#include "scenes/sha256.h"
#include "scenes/yaml_reader.h"

namespace etasim {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// Bounds of the lengths and positions in a scenario, with or without a corridor (README
// "Scenario format"): a building's floor fits in them, and they stay far inside what the ray
// caster's float rays handle (`walker.start: [0, 1e39]` was a non-finite ray and an abort).
const Range kPosition = Range::Between(-1000, 1000);   // m, x or y of anything placed
const Range kSize = {0, 100, true};                    // m, each side of an obstacle's box
const Range kMeshScale = Range::Between(0.001, 1000);  // a mesh in mm .. in km
const Range kTime = Range::Between(0, 1e6);            // s, as the CLI's --start

CorridorSpec::Side ReadSide(YamlMap& m, const char* key) {
  const std::string v = m.Choice(key, "wall", {"wall", "windows", "open"});
  return v == "windows" ? CorridorSpec::Side::kWindows
         : v == "open"  ? CorridorSpec::Side::kOpen
                        : CorridorSpec::Side::kWall;
}

CorridorSpec::End ReadEnd(YamlMap& m, const char* key) {
  return m.Choice(key, "wall", {"wall", "open"}) == "open" ? CorridorSpec::End::kOpen
                                                           : CorridorSpec::End::kWall;
}

CorridorSpec ReadCorridor(YamlMap m) {
  CorridorSpec c;
  c.length = m.Number("length", c.length, Range::Between(2, 500));
  c.width = m.Number("width", c.width, Range::Between(0.8, 30));
  c.height = m.Number("height", c.height, Range::Between(2.0, 20));
  c.left_side = ReadSide(m, "left_side");
  c.right_side = ReadSide(m, "right_side");
  c.start = ReadEnd(m, "start");
  c.end = ReadEnd(m, "end");
  c.ceiling = m.Bool("ceiling", c.ceiling);
  c.window_sill = m.Number("window_sill", c.window_sill, Range::Between(0, c.height));
  c.window_top =
      m.Number("window_top", c.window_top, Range::Between(c.window_sill + 0.1, c.height));
  c.window_spacing = m.Number("window_spacing", c.window_spacing, Range::Between(0.3, 50));
  c.window_width = m.Number("window_width", std::min(c.window_width, c.window_spacing),
                            Range::Between(0.1, c.window_spacing));
  m.Finish();
  return c;
}

CorridorMaterials ReadMaterials(YamlMap m) {
  CorridorMaterials out;
  out.floor = m.String("floor", out.floor);
  out.walls = m.String("walls", out.walls);
  out.ceiling = m.String("ceiling", out.ceiling);
  out.windows = m.String("windows", out.windows);
  out.stairs = m.String("stairs", out.stairs);
  out.handrail = m.String("handrail", out.handrail);
  m.Finish();
  return out;
}

StairsSpec ReadStairs(YamlMap m) {
  StairsSpec s;
  s.line = m.line();
  s.at = m.RequiredNumber("at", Range::Between(0, 500));  // fits the longest corridor
  s.direction = m.Choice("direction", "down", {"up", "down"}) == "up"
                    ? StairsSpec::Direction::kUp
                    : StairsSpec::Direction::kDown;
  s.steps = m.Integer("steps", s.steps, Range::Between(1, 60));
  s.rise = m.Number("rise", s.rise, {0.0, 1.5, true});
  s.run = m.Number("run", s.run, Range::Between(0.15, 1.0));
  s.nosing = m.Number("nosing", s.nosing, Range::Between(0, 0.06));
  s.handrail = m.Bool("handrail", s.handrail);
  s.key = m.path();
  m.Finish();
  return s;
}

ObstacleSpec ReadObstacle(YamlMap m) {
  ObstacleSpec o;
  o.line = m.line();
  if (m.Has("mesh") == m.Has("kind"))
    m.Fail("", "needs exactly one of 'kind' (" + BuiltinObstacleKindNames() +
                   ") or 'mesh' (a .glb/.gltf file)");
  const ObstacleKind* kind = nullptr;
  if (m.Has("kind")) {
    o.kind = m.RequiredString("kind");
    kind = FindObstacleKind(o.kind);
    if (!kind)
      m.Fail("kind", "'" + o.kind +
                         "' is not a built-in kind (allowed: " + BuiltinObstacleKindNames() + ")");
  } else {
    const std::string raw = m.RequiredString("mesh");
    o.mesh = ResolveUserPath(raw, m.file());
    std::error_code ec;
    if (!std::filesystem::is_regular_file(o.mesh, ec))
      m.Fail("mesh", "'" + raw + "': no such file");
    o.scale = m.Number("scale", 1.0, kMeshScale);
  }
  o.at = m.RequiredVector<2>("at", kPosition);
  o.yaw = m.Number("yaw_deg", 0.0, Range::Between(-360, 360)) * kDeg;
  if (m.Has("size")) {
    if (!kind) m.Fail("size", "only built-in kinds have a size (use 'scale' for a mesh)");
    o.size = m.RequiredVector<3>("size", kSize);
  }
  if (m.Has("bottom")) o.bottom = m.RequiredNumber("bottom", Range::Between(0, 10));
  o.material = m.String("material", "");
  if (kind && kind->cls == SemanticClass::kDoor) {
    o.open = m.Number("open_deg", 90.0, Range::Between(-180, 180)) * kDeg;
    o.swing_period = m.Number("swing_period", 0.0, Range::Between(0, 3600));
    if (o.swing_period > 0 && o.swing_period < 1.0)
      m.Fail("swing_period", "below 1 s (allowed 0 = static, or >= 1)");
  }
  m.Finish();
  return o;
}

PersonSpec ReadPerson(YamlMap m) {
  PersonSpec p;
  p.line = m.line();
  p.path = m.Points2("path", 1, kPosition);
  p.speed = m.Number("speed", p.speed, Range::Between(0, 3));
  p.start = m.Number("start", p.start, kTime);
  p.height = m.Number("height", p.height, Range::Between(1.0, 2.2));
  p.loop = m.Bool("loop", p.loop);
  m.Finish();
  return p;
}

LightingSpec ReadLighting(YamlMap m) {
  LightingSpec l;
  YamlMap sun = m.Map("sun");
  // Full sun at the surface is about 1000 W/m^2 (AM1.5); allow some headroom.
  l.sun.irradiance = sun.Number("irradiance", 0.0, Range::Between(0, 1500));
  l.sun.elevation = sun.Number("elevation_deg", 35.0, Range::Between(0, 90)) * kDeg;
  l.sun.azimuth = sun.Number("azimuth_deg", 270.0, Range::Between(0, 360)) * kDeg;
  sun.Finish();
  l.indoor = m.Number("indoor", l.indoor, Range::Between(0, 1));
  m.Finish();
  return l;
}

}  // namespace

const std::vector<std::string>& SharedSensorKeys() {
  static const std::vector<std::string> keys = {"model", "mount", "height", "pitch_deg", "rate"};
  return keys;
}

namespace {

DeviceSpec ReadDevice(YamlMap m) {
  DeviceSpec d;
  d.file = m.file();
  YamlMap s = m.Map("sensor");
  d.sensor.model = s.String("model", d.sensor.model);  // checked by the sensor registry
  d.sensor.mount = s.Choice("mount", "belt", {"belt", "chest", "head", "walker"});
  if (s.Has("height")) d.sensor.height = s.RequiredNumber("height", Range::Between(0.1, 2.5));
  if (s.Has("pitch_deg"))
    d.sensor.pitch = s.RequiredNumber("pitch_deg", Range::Between(-90, 90)) * kDeg;
  d.sensor.rate =
      s.Number("rate", d.sensor.rate, Range::Between(0.1, 30));  // Kinect v1 streams at <= 30 Hz
  d.sensor.node = s.node();
  d.sensor.line = s.line();  // the model's own keys are checked when the device is built
  d.detector = m.String("detector", d.detector);
  d.detector_line = m.LineOf("detector");
  if (m.Has("detector_options")) {
    YamlMap opts = m.Map("detector_options");  // its keys are checked by the detector itself
    d.detector_options = opts.node();
  }
  d.encoding = m.String("encoding", d.encoding);
  m.Finish();
  return d;
}

WalkerSpec ReadWalker(YamlMap m, const Scenario& s) {
  WalkerSpec w;
  w.profile = m.String("profile", w.profile);
  w.count = m.Integer("count", w.count, Range::Between(1, kMaxWalkers));
  const double len = s.corridor ? s.corridor->length : 1e6;
  w.start = m.Vector<2>("start", w.start, kPosition);
  w.goal = m.Vector<2>("goal", {w.goal[0], std::min(w.goal[1], len - 1.0)}, kPosition);
  if (s.corridor) {
    const double hw = s.corridor->width / 2;
    for (auto [key, p] : {std::pair{"start", w.start}, std::pair{"goal", w.goal}})
      if (std::abs(p[0]) > hw || p[1] < 0 || p[1] > len)
        m.Fail(key, "[" + FormatValue(p[0]) + ", " + FormatValue(p[1]) +
                        "] is outside the corridor (allowed |x| <= " + FormatValue(hw) +
                        ", 0 <= y <= " + FormatValue(len) + ")");
  }
  if (std::hypot(w.goal[0] - w.start[0], w.goal[1] - w.start[1]) < 0.5)
    m.Fail("goal", "is less than 0.5 m from the start");
  // An hour bounds the simulated work of one walker (10 Hz frames: 36 000 at most).
  w.time_limit = m.Number("time_limit", w.time_limit, Range::Between(0, 3600));
  m.Finish();
  return w;
}

// The entries of list `key`; more than `max` of them is an InputError stating the limit
// (scenes/run_limits.h).
std::vector<YamlMap> ListOfAtMost(YamlMap& m, const std::string& key, size_t max) {
  std::vector<YamlMap> list = m.MapList(key);
  if (list.size() > max)
    m.Fail(key,
           std::to_string(list.size()) + " entries (allowed: at most " + std::to_string(max) + ")");
  return list;
}

}  // namespace

DeviceSpec ReadDeviceSpec(YamlMap m) {
  return ReadDevice(std::move(m));
}

Scenario ParseScenario(const std::string& text, const std::string& name) {
  YamlMap root = YamlMap::LoadString(text, name);
  Scenario s;
  s.file = name;
  s.sha256 = Sha256Hex(text);
  s.name = root.String("name", std::filesystem::path(name).stem().string());
  const double seed = root.Number("seed", 1, Range::Between(0, 9007199254740991.0));
  if (seed != std::floor(seed)) root.Fail("seed", "is not an integer");
  s.seed = static_cast<uint64_t>(seed);

  YamlMap world = root.Map("world");
  if (world.Has("corridor")) s.corridor = ReadCorridor(world.Map("corridor"));
  if (world.Has("gltf")) {
    const std::string raw = world.RequiredString("gltf");
    s.world_gltf = ResolveUserPath(raw, name);
    std::error_code ec;
    if (!std::filesystem::is_regular_file(s.world_gltf, ec))
      world.Fail("gltf", "'" + raw + "': no such file");
  }
  if (!s.corridor && s.world_gltf.empty() && !world.Has("obstacles"))
    s.corridor = CorridorSpec{};  // a scenario without a world gets the default corridor
  s.materials = ReadMaterials(world.Map("materials"));
  for (auto& m : world.MapList("stairs")) s.stairs.push_back(ReadStairs(m));
  if (!s.stairs.empty() && !s.corridor) world.Fail("stairs", "stairs need a corridor");
  if (s.corridor)
    (void)FloorProfile::Build(s.corridor->length, s.stairs, name);  // flights fit, no overlap
  for (auto& m : ListOfAtMost(world, "obstacles", kMaxObstacles))
    s.obstacles.push_back(ReadObstacle(m));
  for (auto& m : ListOfAtMost(world, "people", kMaxPeople)) s.people.push_back(ReadPerson(m));
  if (world.Has("clutter")) {
    if (!s.corridor)
      world.Fail("clutter", "clutter needs a corridor (its walls and floor carry it)");
    YamlMap m = world.Map("clutter");
    s.clutter.emplace();
    ClutterOptions::Table().Read(m, *s.clutter);
  }
  world.Finish();

  s.lighting = ReadLighting(root.Map("lighting"));
  s.device = ReadDevice(root.Map("device"));
  s.walker = ReadWalker(root.Map("walker"), s);
  root.Finish();
  if (s.clutter) {
    const auto extra = BackgroundPeople(*s.clutter, s.seed, *s.corridor, s.walker,
                                        FloorProfile::Build(s.corridor->length, s.stairs, name));
    s.people.insert(s.people.end(), extra.begin(), extra.end());
  }
  return s;
}

Scenario LoadScenario(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    ThrowInputError(path, 0, "", "no such scenario file");
  std::ifstream in(path, std::ios::binary);
  if (!in) ThrowInputError(path, 0, "", "cannot be read");
  std::stringstream text;
  text << in.rdbuf();
  return ParseScenario(text.str(), path);
}

const std::string& DefaultScenarioText() {
  static const std::string text(kDefaultScenarioYaml);
  return text;
}

Scenario DefaultScenario() {
  // Paths in the default scenario resolve against the assets folder, as if read from there.
  Scenario s = ParseScenario(DefaultScenarioText(), AssetPath("scenarios/default.yaml"));
  s.file = "<built-in default>";
  return s;
}

}  // namespace etasim
