#pragma once
// report.html of `etasim trial` (docs/ARCHITECTURE.md §7): one self-contained page per trial run
// with the summary, a top-down map of every walker's path and events, warning timelines, speed
// profiles, sensor frame snapshots, the encoding's actuator patterns and a per-walker table.

#include <array>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "trials/trial_record.h"
#include "trials/trial_summary.h"

namespace etasim {

struct ReportObstacle {
  std::string name, cls;       ///< instance name and class name ("box", "sign", ...)
  double x0, y0, x1, y1;       ///< footprint rectangle, world m (x right, y forward)
  double bottom = 0, top = 0;  ///< m above floor
  bool moving = false;
};

struct ReportStairs {
  double y0, y1;  ///< m along the corridor
  bool down = true;
};

struct ReportPerson {
  std::vector<std::array<double, 2>> path;  ///< polyline walked by a scripted pedestrian, [x, y]
};

struct ReportScene {
  double length = 30, width = 2.2;
  std::string left_side = "wall", right_side = "wall";  ///< wall | windows | open
  std::vector<ReportObstacle> obstacles;
  std::vector<ReportStairs> stairs;
  std::vector<ReportPerson> people;
  std::array<double, 2> start{0, 0.5}, goal{0, 29};
  std::string end = "wall";  ///< wall | open: the far end of the corridor
};

/// An encoding's actuators and the pattern of each code, drawn as small multiples.
struct ActuatorPicture {
  std::string title;
  std::vector<std::array<double, 2>> actuators;  ///< mm, x right, y forward (drawn up)
  std::vector<std::string> actuator_names;       ///< optional, one per actuator
  struct Code {
    std::string name;
    std::vector<double> intensity;  ///< per actuator, 0 = off (any unit; shaded by the maximum)
    double duration_s = 0;
  };
  std::vector<Code> codes;
};

struct ReportInput {
  std::string title;
  std::string scenario_name;
  std::string device_summary;  ///< e.g. "kinect_v1 + plane_segmentation + tongue_matrix"
  /// The summary table (TrialSummary::FromJson of results.json's "summary"); none: the page
  /// says there is none.
  std::optional<TrialSummary> summary;
  nlohmann::json results;  ///< the results.json content: every other block, as run details
  ReportScene scene;
  std::vector<TrialRecord> trials;
  std::optional<ActuatorPicture> actuators;
};

/// A self-contained HTML page (inline CSS, inline SVG, images as base64 PNG data URIs; no
/// scripts required, no external resources).
std::string RenderTrialReport(const ReportInput& input);
/// RFC 4648 base64 of `data` (the reports' PNG data URIs).
std::string Base64(const std::vector<unsigned char>& data);
/// Writes it atomically (temp file + rename).
void WriteTrialReport(const ReportInput& input, const std::string& path);

}  // namespace etasim
