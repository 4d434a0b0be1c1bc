// The registry of detectors: one line per detector. Adding one: its files (a class with a
// static Make and an options struct with its Table), and its line here.
#include <stdexcept>

#include "detectors/detector.h"
#include "detectors/plane_segmentation.h"
#include "detectors/ransac_vlaminck.h"
#include "detectors/stair_rgbd.h"
#include "detectors/stereo_path_finder.h"
#include "detectors/vdisparity_region_growth.h"
#include "detectors/walker_depth_column.h"
#include "detectors/walker_pointcloud.h"
#include "scenes/input_error.h"
#include "scenes/yaml_reader.h"

namespace etasim {

const std::vector<DetectorEntry>& DetectorRegistry() {
  static const std::vector<DetectorEntry> entries = {
      {"plane_segmentation",
       {.depth = true},
       {.depth = true, .player = true},
       &PlaneSegmentation::Make,
       "seed 000/001: multi-plane segmentation of the depth cloud, ground, walls, stairs, drops, "
       "people"},
      {"ransac_vlaminck",
       {.depth = true},
       {.depth = true},
       &RansacVlaminck::Make,
       "seed 000's baseline (Vlaminck et al.): voxel grid, RANSAC ground and walls, clustering"},
      {"walker_depth_column",
       {.depth = true},
       {.depth = true},
       &WalkerDepthColumn::Make,
       "seed 004 approach 1 (Algorithm 1): slopes of the averaged centre column, obstacle or drop"},
      {"walker_pointcloud",
       {.depth = true},
       {.depth = true},
       &WalkerPointcloud::Make,
       "seed 004 approach 2: pass-through, 1 cm voxels, RANSAC floor, nearest point above it"},
      {"vdisparity_region_growth",
       {.depth = true},
       {.depth = true},
       &VDisparityRegionGrowth::Make,
       "seed 002: 8-bit depth, V-disparity ground curve, edge and ground removal, region growth, "
       "stairs"},
      {"stereo_path_finder",
       {.stereo = true},
       {.stereo = true},
       &StereoPathFinder::Make,
       "seed 003: disparity map, modes of three regions -> left / straight / right / blocked, head "
       "window"},
      {"stair_rgbd",
       {.depth = true, .rgb = true},
       {.depth = true, .rgb = true},
       &StairRgbd::Make,
       "seed 001 section 3.7: colour stair edges (Gabor, thinning, Hough, chirp group) fused with "
       "depth step levels"},
  };
  return entries;
}

const std::vector<std::string>& DetectorNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const auto& e : DetectorRegistry()) n.push_back(e.name);
    return n;
  }();
  return names;
}

const DetectorEntry* FindDetector(const std::string& name) {
  for (const auto& e : DetectorRegistry())
    if (name == e.name) return &e;
  return nullptr;
}

std::unique_ptr<Detector> MakeDetector(const std::string& name, YamlMap* options,
                                       const DeviceMounting& mounting, const std::string& file,
                                       int line) {
  const DetectorEntry* entry = FindDetector(name);
  if (!entry) {
    ThrowInputError(
        file, line, "detector",
        "'" + name + "' is not a detector (allowed: " + JoinNames(DetectorNames()) + ")");
  }
  if (mounting.channels && !mounting.channels->Covers(entry->needs))
    ThrowInputError(file, line, "detector",
                    "'" + name + "' needs " + entry->needs.Describe() + " but the sensor '" +
                        mounting.sensor_model + "' delivers " + mounting.channels->Describe() +
                        " (allowed: a detector for that sensor)");
  try {
    return entry->make(options, mounting);
  } catch (const std::invalid_argument& e) {
    ThrowInputError(options ? options->file() : file, options ? options->line() : line,
                    options ? options->path() : "detector", e.what());
  }
}

}  // namespace etasim
