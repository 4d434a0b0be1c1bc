#pragma once
// `etasim reproduce lighting`: why etasim models both sensors (issue 12). The Kinect v1 (with
// seed 000's plane_segmentation) and seed 003's stereo camera (with its stereo_path_finder, the
// only registered detector that reads a stereo pair: vdisparity_region_growth needs the depth
// channel the stereo camera does not deliver) wear the same belt mount in the same scene
// (assets/scenarios/lighting/wall_ahead.yaml: a walker approaching a wall from 7 m to 1 m), swept
// over
//  (i)  sun irradiance, 0 .. 1000 W/m^2 (full sun), walls and floor textured, and
//  (ii) wall and floor texture (texture-less, plain paint, textured, repeated stripes), no sun.
// Per sensor and condition:
//  - valid depth: the fraction of pixels whose true depth lies in both sensors' range that the
//    sensor measures within 1 px of the true disparity (the Middlebury bad-pixel threshold,
//    detectors/disparity_metrics.h), each in its own geometry: the Kinect's depth as f b / z
//    (b = 75 mm projector baseline), the stereo pair through OpenCV's SGBM, the dense reference
//    matcher (seed 003's own matcher fills every pixel by interpolation, so it has no invalid
//    pixels to count);
//  - recall: of the frames whose truth is an obstacle ahead (detectors/evaluation.h: a wall
//    facing the user within 3 m), those whose warning announces one (Evaluate's situation).

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "sim/engine/progress_callback.h"

namespace etasim {

struct SensorScore {
  double valid = 0;         ///< fraction of in-range pixels measured within 1 px of the truth
  double reported = 0;      ///< fraction of in-range pixels with any reading
  int obstacle_frames = 0;  ///< frames whose truth is an obstacle ahead
  int detected = 0;         ///< of those, frames whose warning is an obstacle ahead
  int clear_frames = 0;     ///< frames with nothing ahead
  int false_alarms = 0;     ///< of those, frames with an obstacle warning
  double recall() const { return obstacle_frames > 0 ? double(detected) / obstacle_frames : 0.0; }
};

struct LightingCondition {
  std::string label;  ///< "0 W/m^2", "texture-less", ...
  double value = 0;   ///< irradiance, W/m^2 (sun sweep) or the condition's index (texture sweep)
  SensorScore kinect, stereo;
};

struct LightingComparison {
  std::string scenario;  ///< the scene's file
  int frames = 0;        ///< frames per condition and sensor
  std::vector<LightingCondition> sun, texture;
};

/// Runs both sweeps with `frames` frames per condition along the walk (>= 2), reporting each
/// frame to `progress`.
LightingComparison RunLightingComparison(int frames, const ProgressCallback& progress = {});
nlohmann::json ToJson(const LightingComparison& c);
/// Both sweeps as the command prints them.
std::string FormatLightingTable(const LightingComparison& c);

/// One sweep as a PNG plot: valid depth and recall of both sensors per condition.
cv::Mat LightingPlot(const std::vector<LightingCondition>& sweep, const std::string& title,
                     const std::string& x_label);

}  // namespace etasim
