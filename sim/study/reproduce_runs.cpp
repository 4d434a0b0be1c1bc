#include "sim/study/reproduce_runs.h"

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cstdarg>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <stdexcept>

#include "detectors/detector.h"
#include "scenes/asset_paths.h"
#include "scenes/device_preset.h"
#include "scenes/scenario_loader.h"
#include "scenes/yaml_reader.h"

namespace etasim {

namespace fs = std::filesystem;

std::vector<std::string> ScenariosIn(const std::string& folder) {
  std::vector<std::string> files;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(AssetPath(folder), ec))
    if (e.path().extension() == ".yaml") files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  return files;
}

const std::vector<WornDetector>& WornDetectors() {
  // reports: obstacle, upstairs, downstairs, barrier free (the Warning classes each one can
  // raise, detectors/*.cpp; SituationOf in detectors/evaluation.h maps them).
  static const std::vector<WornDetector> d = {
      {"plane_segmentation", "seed000_tongue", "seed 000's belt Kinect", {true, true, true, true}},
      {"ransac_vlaminck",
       "seed000_tongue",
       "seed 000's belt Kinect (its baseline [24])",
       {true, false, false, true}},
      {"vdisparity_region_growth",
       "seed002_voice",
       "seed 002's chest Kinect",
       {true, true, true, true}},
      {"stair_rgbd",
       "seed002_voice",
       "a chest Kinect (seed 001 names no mount; the stair scenes are built for it)",
       {false, true, true, true}},
      {"stereo_path_finder",
       "seed003_belt",
       "seed 003's belt stereo camera",
       {true, false, false, true}},
      {"walker_depth_column",
       "seed004_walker",
       "seed 004's walker Kinect (a drop is downstairs)",
       {true, false, true, true}},
      {"walker_pointcloud",
       "seed004_walker",
       "seed 004's walker Kinect",
       {true, false, false, true}},
  };
  return d;
}

const WornDetector& WornDetectorOf(const std::string& detector) {
  for (const auto& w : WornDetectors())
    if (w.detector == detector) return w;
  throw std::invalid_argument("no device for detector '" + detector + "'");
}

Scenario WornBy(Scenario s, const WornDetector& worn, double rate) {
  ApplyDevicePreset(s, LoadDevicePreset(worn.preset));
  s.device.detector = worn.detector;
  s.device.sensor.rate = rate;
  return s;
}

std::vector<FrameEvaluation> RunScenario(const Scenario& scenario, const std::string& detector,
                                         const FrameSourceOptions& o, ProgressCounter& progress,
                                         const FrameVisitor& visit, const std::string& options) {
  const auto src = OpenScenarioSource(scenario, o);
  std::vector<FrameEvaluation> evals(src->size());
  tbb::enumerable_thread_specific<std::unique_ptr<Detector>> local;
  tbb::parallel_for(size_t(0), src->size(), [&](size_t k) {
    auto& d = local.local();
    if (!d) {
      std::optional<YamlMap> m;  // one per thread
      if (!options.empty()) m = YamlMap::LoadString(options, "detector options");
      d = MakeDetector(detector, m ? &*m : nullptr, src->mounting(), scenario.file);
    }
    const SourceFrame f = src->Get(k);
    const Detections det = d->Detect(f.observed);
    evals[k] = Evaluate(det, *f.truth, *src->scene(), f.observed.intrinsics);
    if (visit) visit({k, f, det, evals[k], *src});
    progress.Advance();
  });
  return evals;
}

std::vector<FrameEvaluation> RunSet(const std::vector<std::string>& files,
                                    const std::string& detector, int frames, bool walk,
                                    ProgressCounter& progress, std::vector<Detections>* detections,
                                    const std::string& options) {
  std::vector<FrameEvaluation> out;
  for (const auto& file : files) {
    FrameSourceOptions o;
    o.frames = frames, o.walk = walk;
    std::vector<Detections> dets(static_cast<size_t>(frames));
    const auto evals = RunScenario(
        LoadScenario(file), detector, o, progress,
        [&](const RunFrame& f) { dets[f.index] = f.detections; }, options);
    out.insert(out.end(), evals.begin(), evals.end());
    if (detections) detections->insert(detections->end(), dets.begin(), dets.end());
  }
  return out;
}

EvaluationSummary Summarise(const std::vector<FrameEvaluation>& evals) {
  EvaluationAccumulator acc;
  for (const auto& e : evals) acc.Add(e);
  return acc.Summary();
}

void Appendf(std::string& text, const char* format, ...) {
  char buf[1000];
  va_list args;
  va_start(args, format);
  std::vsnprintf(buf, sizeof buf, format, args);
  va_end(args);
  text += buf;
}

}  // namespace etasim
