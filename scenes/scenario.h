#pragma once
// The scenario file (docs/ARCHITECTURE.md §3) as data. ScenarioLoader fills it and is the only
// place that knows YAML; everything here is already validated and in SI units (radians).

#include <yaml-cpp/yaml.h>

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "scenes/clutter_options.h"

namespace etasim {

using Point2 = std::array<double, 2>;

struct CorridorSpec {
  enum class Side { kWall, kWindows, kOpen };
  enum class End { kWall, kOpen };
  double length = 30.0;           ///< m, along +y from the origin.
  double width = 2.2;             ///< m, centred on x = 0.
  double height = 2.8;            ///< m, floor to ceiling.
  Side left_side = Side::kWall;   ///< x = -width/2.
  Side right_side = Side::kWall;  ///< x = +width/2.
  End start = End::kWall;         ///< y = 0.
  End end = End::kWall;           ///< y = length.
  bool ceiling = true;
  double window_sill = 0.9;     ///< m above the floor.
  double window_top = 2.2;      ///< m above the floor.
  double window_width = 1.5;    ///< m of glass per window.
  double window_spacing = 2.0;  ///< m from one window's start to the next.
};

struct CorridorMaterials {
  std::string floor = "vinyl_grey";
  std::string walls = "paint_white";
  std::string ceiling = "ceiling_tile";
  std::string windows = "glass";
  std::string stairs = "concrete";
  std::string handrail = "steel_brushed";
};

struct StairsSpec {
  enum class Direction { kUp, kDown };
  double at = 0.0;  ///< m, y of the first step edge (the top nosing when going down).
  Direction direction = Direction::kDown;
  int steps = 10;
  double rise = 0.16;     ///< m per step.
  double run = 0.30;      ///< m per step (tread depth).
  double nosing = 0.025;  ///< m the tread overhangs the riser.
  bool handrail = true;
  int line = 0;                      ///< source line, for messages.
  std::string key = "world.stairs";  ///< key path, for messages ("world.stairs[1]").
};

struct ObstacleSpec {
  std::string kind;                           ///< built-in kind name, or empty when `mesh` is set.
  std::string mesh;                           ///< resolved path of a glTF mesh, or empty.
  Point2 at = {0, 0};                         ///< m, on the floor.
  double yaw = 0.0;                           ///< rad about +z.
  std::optional<std::array<double, 3>> size;  ///< m [width x, depth y, height z]; kind default.
  std::optional<double> bottom;  ///< m above the floor of the lowest point; kind default.
  std::string material;          ///< override; empty = kind default.
  double scale = 1.0;            ///< uniform scale of a mesh obstacle.
  double open = 1.5708;          ///< door: opening angle, rad.
  double swing_period = 0.0;     ///< door: s for a full open-close cycle; 0 = static.
  int line = 0;
};

struct PersonSpec {
  std::vector<Point2> path;  ///< polyline on the floor, m.
  double speed = 1.3;        ///< m/s along the path.
  double start = 0.0;        ///< s; stands at path[0] before.
  double height = 1.75;      ///< m.
  bool loop = false;         ///< walk the path back and forth forever.
  int line = 0;
};

struct SunSpec {
  double irradiance = 0.0;    ///< W/m^2 arriving indoors on a surface normal to the sun.
  double elevation = 0.6109;  ///< rad above the horizon.
  double azimuth = 4.7124;    ///< rad clockwise from +y (forward) towards +x: 3pi/2 = from -x.
};

struct LightingSpec {
  SunSpec sun;
  /** Visible indoor light level for the RGB camera, 0..1 (1 = bright office). */
  double indoor = 0.6;
};

/// `device.sensor`: the keys every model shares. The model's own keys (`min_range`, `baseline`,
/// ...) are read by the sensor registry (sensors/sensor_registry.h) from `node`.
struct SensorSpec {
  std::string model = "kinect_v1";
  std::string mount = "belt";    ///< belt | chest | head | walker
  std::optional<double> height;  ///< m above the floor; mount default when absent.
  std::optional<double> pitch;   ///< rad, negative looks down; mount default when absent.
  double rate = 10.0;            ///< Hz.
  YAML::Node node;               ///< the whole mapping (null: defaults)
  int line = 0;
};

/// The `device.sensor` keys every model shares (SensorSpec's fields).
const std::vector<std::string>& SharedSensorKeys();

struct DeviceSpec {
  std::string file;  ///< the file it was read from (a scenario or a device preset), for messages
  SensorSpec sensor;
  std::string detector = "plane_segmentation";
  int detector_line = 0;
  /// `device.detector_options`: a mapping validated by the detector's own options reader.
  YAML::Node detector_options;
  std::string encoding = "tongue_matrix";
};

struct WalkerSpec {
  std::string profile = "trained_vi_user";
  int count = 20;
  Point2 start = {0.0, 0.5};
  Point2 goal = {0.0, 29.0};
  /// s a walker may take before the trial ends as timed out; 0 = 3 x the straight walk at the
  /// profile's preferred speed + 30 s (sim/engine/trial_loop.cpp). A protocol without a limit
  /// (seed 004's subjects walked to the end) states one that the slowest walker stays under.
  double time_limit = 0;
};

struct Scenario {
  std::string name = "unnamed";
  std::string file;    ///< where it was read from ("<built-in default>" for the default).
  std::string sha256;  ///< of the file's bytes.
  uint64_t seed = 1;
  std::optional<CorridorSpec> corridor;  ///< absent when the world is only glTF.
  std::string world_gltf;                ///< resolved path, or empty.
  CorridorMaterials materials;
  std::vector<StairsSpec> stairs;
  std::vector<ObstacleSpec> obstacles;
  std::vector<PersonSpec> people;  ///< the scenario's own, then the clutter's background people
  std::optional<ClutterOptions> clutter;  ///< `world.clutter`; needs a corridor
  LightingSpec lighting;
  DeviceSpec device;
  WalkerSpec walker;
};

}  // namespace etasim
