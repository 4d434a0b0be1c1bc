#include "sim/study/lighting_comparison.h"

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "detectors/detector.h"
#include "detectors/evaluation.h"
#include "detectors/stereo_matcher.h"
#include "detectors/stereo_path_finder.h"
#include "scenes/asset_paths.h"
#include "scenes/device_preset.h"
#include "scenes/scenario_loader.h"
#include "sensors/ray_caster.h"
#include "sim/engine/device_rig.h"
#include "sim/report/sweep_plot.h"
#include "sim/version.h"

namespace etasim {
namespace {

constexpr const char* kScenario = "scenarios/lighting/wall_ahead.yaml";
// The two devices, as their seeds wore them (assets/devices): the same belt, height and pitch.
constexpr const char* kKinectDevice = "seed000_tongue";  // kinect_v1 + plane_segmentation
constexpr const char* kStereoDevice = "seed003_belt";    // stereo_camera + stereo_path_finder
// Irradiance of the sun sweep, W/m^2: dark to full sun (~1000 W/m^2 at sea level, clear sky).
const std::vector<double> kIrradiance = {0, 100, 250, 500, 750, 1000};
// A reading within this many pixels of the true disparity is valid (Middlebury's bad-1).
constexpr double kDisparityTolerance = 1.0;

struct TextureCase {
  const char* label;
  Texture texture;
};
// The texture sweep: none; the library's paint_white (plain paint) and concrete (textured);
// stripes of 10 cm period, which repeat every 522 px * 0.1 m / z (26 px at 2 m) along the
// epipolar lines, several times inside the 0..110 px search range.
std::vector<TextureCase> TextureCases() {
  const MaterialLibrary& lib = MaterialLibrary::Default();
  const auto tex = [&](const char* name) { return lib.at(*lib.Find(name)).texture; };
  return {{"texture-less", Texture{Texture::Pattern::kNone, 0.5, 0.0}},
          {"plain paint", tex("paint_white")},
          {"textured", tex("concrete")},
          {"stripes 10 cm", Texture{Texture::Pattern::kStripes, 0.10, 0.8}}};
}

// One device in one condition: the frames along the walk, scored.
SensorScore Measure(Scenario s, const std::string& device, const Texture& texture, int frames,
                    ProgressCounter& progress) {
  ApplyDevicePreset(s, LoadDevicePreset(device));
  const DeviceRig rig = MakeDeviceRig(s);
  Scene built = BuildScene(s);
  // Only the visible texture changes: each surface keeps its albedo and IR reflectance, so the
  // Kinect sees the same scene in every texture case.
  for (const std::string& name : {s.materials.walls, s.materials.floor}) {
    Material m = built.materials.at(*built.materials.Find(name));
    m.texture = texture;
    built.materials.Add(m);
  }
  auto scene = std::make_shared<Scene>(std::move(built));
  auto geometry = std::make_shared<SceneGeometry>(scene);
  const std::unique_ptr<Sensor> sensor = MakeSensor(rig.sensor, s.seed);
  const StraightWalk body(s, *scene, 1.0, true);
  const double walk_s =
      std::hypot(s.walker.goal[0] - s.walker.start[0], s.walker.goal[1] - s.walker.start[1]);
  const DeviceMounting mount{rig.mount.height, ChannelsOf(rig.sensor),
                             std::string(ModelName(rig.sensor))};
  // Pixels both sensors could measure: the Kinect's 0.8-4.0 m lies inside the stereo's 0.3-7 m.
  const SensorOptions kinect_defaults = DefaultSensorOptions("kinect_v1"),
                      stereo_defaults = DefaultSensorOptions("stereo_camera");
  const double lo = std::max(MinRange(kinect_defaults), MinRange(stereo_defaults));
  const double hi = std::min(MaxRange(kinect_defaults), MaxRange(stereo_defaults));
  const auto* kinect = std::get_if<KinectOptions>(&rig.sensor);

  struct Local {
    std::unique_ptr<RayCaster> caster;
    std::unique_ptr<Detector> detector;
    std::unique_ptr<StereoMatcher> sgbm;
  };
  tbb::enumerable_thread_specific<Local> locals;
  std::vector<int64_t> in_range(frames), valid(frames), reported(frames);
  std::vector<FrameEvaluation> evals(frames);
  tbb::parallel_for(0, frames, [&](int k) {
    Local& l = locals.local();
    if (!l.caster) {
      l.caster = std::make_unique<RayCaster>(geometry);
      l.detector = MakeDetector(s.device.detector, nullptr, mount, s.file);
      l.sgbm = MakeStereoMatcher("sgbm");
    }
    const double t = walk_s * k / (frames - 1);  // 1 m/s: evenly spaced from start to goal
    l.caster->SetTime(t);
    const Frame f =
        sensor->Capture(*l.caster, body.Camera(rig.mount, t), body.X_WB(t), t, uint64_t(k));
    // The reading as a disparity in the sensor's own geometry, and the truth's.
    cv::Mat disparity, truth;
    if (kinect) {
      const double fb = f.observed.intrinsics.fx * kinect->baseline;
      disparity = fb / f.observed.depth;  // NaN stays NaN
      truth = fb / f.truth.depth;
    } else {
      disparity = l.sgbm->Match(f.observed.left, f.observed.right);
      truth = f.truth.disparity;
    }
    for (int v = 0; v < truth.rows; ++v)
      for (int u = 0; u < truth.cols; ++u) {
        const float z = f.truth.depth.at<float>(v, u);
        if (!(z >= lo && z <= hi)) continue;
        ++in_range[k];
        const float d = disparity.at<float>(v, u);
        if (!std::isfinite(d)) continue;
        ++reported[k];
        if (std::abs(d - truth.at<float>(v, u)) <= kDisparityTolerance) ++valid[k];
      }
    evals[k] = Evaluate(l.detector->Detect(f.observed), f.truth, *scene, f.observed.intrinsics);
    progress.Advance();
  });
  SensorScore out;
  int64_t n = 0, nv = 0, nr = 0;
  for (int k = 0; k < frames; ++k) {
    n += in_range[k], nv += valid[k], nr += reported[k];
    const bool warned = evals[k].predicted == Situation::kObstacle;
    if (evals[k].truth == Situation::kObstacle) {
      ++out.obstacle_frames;
      out.detected += warned;
    } else if (evals[k].truth == Situation::kBarrierFree) {
      ++out.clear_frames;
      out.false_alarms += warned;
    }
  }
  out.valid = n > 0 ? double(nv) / double(n) : 0.0;
  out.reported = n > 0 ? double(nr) / double(n) : 0.0;
  return out;
}

nlohmann::json ScoreJson(const SensorScore& s) {
  return {{"valid_depth", s.valid},        {"reported_depth", s.reported},
          {"recall", s.recall()},          {"obstacle_frames", s.obstacle_frames},
          {"detected", s.detected},        {"clear_frames", s.clear_frames},
          {"false_alarms", s.false_alarms}};
}

}  // namespace

cv::Mat LightingPlot(const std::vector<LightingCondition>& sweep, const std::string& title,
                     const std::string& x_label) {
  SweepPlot p;
  p.title = title, p.x_label = x_label, p.y_label = "fraction";
  for (const auto& c : sweep) p.x.push_back(c.value), p.x_ticks.push_back(c.label);
  const cv::Scalar kinect_color(40, 90, 220), stereo_color(200, 120, 30);  // BGR: red, blue
  PlotSeries kv{"Kinect valid depth", kinect_color, false, {}, {}, {}},
      sv{"stereo valid depth", stereo_color, false, {}, {}, {}};
  PlotSeries kr{"Kinect recall", kinect_color, true, {}, {}, {}},
      sr{"stereo recall", stereo_color, true, {}, {}, {}};
  for (const auto& c : sweep) {
    kv.values.push_back(c.kinect.valid), sv.values.push_back(c.stereo.valid);
    kr.values.push_back(c.kinect.recall()), sr.values.push_back(c.stereo.recall());
  }
  p.series = {kv, sv, kr, sr};
  return DrawSweepPlot(p);
}

LightingComparison RunLightingComparison(int frames, const ProgressCallback& report) {
  if (frames < 2)
    throw std::invalid_argument("lighting comparison: at least 2 frames per condition");
  const Scenario base = LoadScenario(AssetPath(kScenario));
  const auto textures = TextureCases();
  LightingComparison out;
  out.scenario = base.file, out.frames = frames;
  ProgressCounter progress(report, 2 * (kIrradiance.size() + textures.size()) * size_t(frames));
  for (const double e : kIrradiance) {
    Scenario s = base;
    s.lighting.sun.irradiance = e;
    LightingCondition c;
    char label[32];
    std::snprintf(label, sizeof label, "%.0f W/m^2", e);
    c.label = label, c.value = e;
    const Texture& textured =
        textures[2].texture;  // matchable surfaces: the sun is all that changes
    c.kinect = Measure(s, kKinectDevice, textured, frames, progress);
    c.stereo = Measure(s, kStereoDevice, textured, frames, progress);
    out.sun.push_back(c);
  }
  for (size_t i = 0; i < textures.size(); ++i) {
    LightingCondition c;
    c.label = textures[i].label, c.value = double(i);
    c.kinect = Measure(base, kKinectDevice, textures[i].texture, frames, progress);
    c.stereo = Measure(base, kStereoDevice, textures[i].texture, frames, progress);
    out.texture.push_back(c);
  }
  return out;
}

nlohmann::json ToJson(const LightingComparison& c) {
  nlohmann::json j = {
      {"etasim_version", kEtasimVersion},
      {"scenario", c.scenario},
      {"frames_per_condition", c.frames},
      {"kinect",
       {{"device", kKinectDevice}, {"sensor", "kinect_v1"}, {"detector", "plane_segmentation"}}},
      {"stereo",
       {{"device", kStereoDevice},
        {"sensor", "stereo_camera"},
        {"detector", "stereo_path_finder"},
        {"valid_depth_matcher", "sgbm"}}},
      {"valid_depth_tolerance_px", kDisparityTolerance}};
  for (const auto& [key, sweep] : {std::pair{"sun", &c.sun}, std::pair{"texture", &c.texture}})
    for (const auto& x : *sweep)
      j[key].push_back({{"condition", x.label},
                        {"value", x.value},
                        {"kinect", ScoreJson(x.kinect)},
                        {"stereo", ScoreJson(x.stereo)}});
  return j;
}

std::string FormatLightingTable(const LightingComparison& c) {
  std::string out;
  char line[256];
  auto add = [&](const std::string& title, const std::vector<LightingCondition>& sweep) {
    std::snprintf(
        line, sizeof line, "\n%s\n%-16s | %-31s | %-31s\n%-16s | %9s %9s %11s | %9s %9s %11s\n",
        title.c_str(), "", "Kinect v1 + plane_segmentation", "stereo + stereo_path_finder",
        "condition", "valid", "recall", "false alarm", "valid", "recall", "false alarm");
    out += line;
    for (const auto& x : sweep) {
      auto cell = [](const SensorScore& s) {
        char b[64];
        std::snprintf(b, sizeof b, "%9.3f %4d/%-4d %5d/%-5d", s.valid, s.detected,
                      s.obstacle_frames, s.false_alarms, s.clear_frames);
        return std::string(b);
      };
      std::snprintf(line, sizeof line, "%-16s | %s | %s\n", x.label.c_str(), cell(x.kinect).c_str(),
                    cell(x.stereo).c_str());
      out += line;
    }
  };
  std::snprintf(line, sizeof line,
                "Lighting comparison: %s, %d frames per condition along the walk\n",
                c.scenario.c_str(), c.frames);
  out += line;
  std::snprintf(line, sizeof line,
                "valid: in-range pixels measured within %.0f px of the true disparity (stereo pair "
                "through SGBM)\n"
                "recall: frames with the wall ahead within 3 m whose warning announces it; false "
                "alarm: frames with "
                "nothing ahead that warn\n",
                kDisparityTolerance);
  out += line;
  add("(i) sun irradiance, textured walls and floor", c.sun);
  add("(ii) wall and floor texture, no sun", c.texture);
  // Why the stereo device rarely warns of the wall: seed 003's thresholds are in disparity
  // pixels of its own camera (detectors/stereo_path_finder.h, sensors/README.md).
  const StereoPathFinderOptions pf;
  const StereoOptions stereo = std::get<StereoOptions>(DefaultSensorOptions("stereo_camera"));
  const double d_blocked = pf.blocked_mode * pf.max_disparity / 255.0;
  std::snprintf(
      line, sizeof line,
      "stereo_path_finder says blocked only where all three regions' disparity mode exceeds %d/255 "
      "of %.0f px "
      "(%.0f px): nearer than fx B / d = %.2f m with this camera (fx %.0f px, B %.0f mm)\n",
      pf.blocked_mode, pf.max_disparity, d_blocked,
      stereo.intrinsics.fx * stereo.baseline / d_blocked, stereo.intrinsics.fx,
      1000 * stereo.baseline);
  out += line;
  return out;
}

}  // namespace etasim
