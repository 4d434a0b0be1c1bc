#include "sim/cli/detect_command.h"

#include <tbb/enumerable_thread_specific.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <set>

#include "detectors/detections_json.h"
#include "detectors/evaluation.h"
#include "scenes/input_error.h"
#include "scenes/run_limits.h"
#include "scenes/yaml_reader.h"
#include "sim/cli/cli_checks.h"
#include "sim/cli/progress.h"
#include "sim/engine/frame_source.h"
#include "sim/output/output_dir.h"
#include "sim/report/detection_overlay.h"
#include "sim/version.h"

namespace etasim {
namespace {

struct DetectArgs {
  std::string input;
  std::string detector;
  std::string options_file;
  std::string calib;
  int frames = 20;
  bool walk = false;
  double start = 0.0;
  int64_t seed = -1;
  bool clean = false;
  std::string out;
  int jobs = 1;
  int overlays = 8;
  bool quiet = false;
};

// A folder's detector without --detector: the first of the registry its sensor can feed
// (plane_segmentation for a Kinect folder, stereo_path_finder for a stereo one).
std::string DefaultDetector(const FrameSource& src) {
  const std::optional<SensorChannels> channels = src.mounting().channels;
  for (const DetectorEntry& e : DetectorRegistry())
    if (!channels || channels->Covers(e.needs)) return e.name;
  return DetectorNames().front();
}

// The detector of the run: --detector, else the scenario's; options from --options FILE,
// else the scenario's device.detector_options.
std::unique_ptr<Detector> BuildDetector(const DetectArgs& a, const FrameSource& src) {
  const Scenario* s = src.scenario();
  const std::string name = !a.detector.empty() ? a.detector
                           : s                 ? s->device.detector
                                               : DefaultDetector(src);
  if (!a.options_file.empty()) {
    YamlMap m = YamlMap::LoadFile(a.options_file);
    return MakeDetector(name, &m, src.mounting(), a.options_file, 0);
  }
  if (s && s->device.detector_options && name == s->device.detector) {
    YamlMap m(s->device.detector_options, s->device.file, "device.detector_options");
    return MakeDetector(name, &m, src.mounting(), s->device.file, s->device.detector_line);
  }
  return MakeDetector(name, nullptr, src.mounting(),
                      a.detector.empty() && s ? s->device.file : "--detector",
                      a.detector.empty() && s ? s->device.detector_line : 0);
}

void Detect(const DetectArgs& a) {
  FrameSourceOptions so;
  so.frames = a.frames, so.start = a.start, so.walk = a.walk, so.clean = a.clean;
  so.calib = a.calib;
  if (a.seed >= 0) so.seed = uint64_t(a.seed);
  const auto source = OpenFrameSource(a.input, so);
  std::string detector_name;
  {
    const auto probe = BuildDetector(a, *source);  // validates name and options before any work
    detector_name = std::string(probe->name());
  }
  OutputDir out(a.out);
  std::unique_ptr<tbb::global_control> threads;
  if (a.jobs > 0)
    threads =
        std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism, a.jobs);

  const size_t n = source->size();
  std::vector<std::string> lines(n);
  std::vector<std::optional<FrameEvaluation>> evals(n);
  std::set<size_t> overlay_frames;
  for (int i = 0; i < a.overlays && n > 0; ++i)
    overlay_frames.insert(
        a.overlays <= 1 ? 0 : size_t(std::lround(i * double(n - 1) / (a.overlays - 1))));
  tbb::enumerable_thread_specific<std::unique_ptr<Detector>> detectors;
  EvaluationAccumulator acc;
  Progress progress("detect", n, a.quiet);
  tbb::parallel_for(size_t(0), n, [&](size_t k) {
    auto& det = detectors.local();
    if (!det) det = BuildDetector(a, *source);
    const SourceFrame f = source->Get(k);
    const Detections d = det->Detect(f.observed);
    nlohmann::json j = DetectionsToJson(d);
    j["frame"] = k;
    if (f.truth && source->scene()) {
      evals[k] = Evaluate(d, *f.truth, *source->scene(), f.observed.intrinsics, acc.options());
      const FrameEvaluation& e = *evals[k];
      j["truth"] = {{"situation", ToString(e.truth)}, {"predicted", ToString(e.predicted)}};
      if (e.distance) j["truth"]["distance_error_m"] = std::round(e.distance->error * 1e4) / 1e4;
    }
    lines[k] = j.dump();
    if (overlay_frames.count(k)) {
      char name[64];
      std::snprintf(name, sizeof name, "overlays/%04zu.png", k);
      cv::imwrite(out.Path(name), DetectionOverlay(f.observed, d, 0.8, 4.0));
    }
    progress.Advance();
  });
  std::string jsonl;
  for (const auto& l : lines) jsonl += l + "\n";
  WriteFileAtomic(out.Path("detections.jsonl"), jsonl);
  bool evaluated = false;
  for (const auto& e : evals)
    if (e) acc.Add(*e), evaluated = true;
  if (evaluated) {
    const EvaluationSummary sum = acc.Summary();
    nlohmann::json j = sum.ToJson();
    j["detector"] = detector_name;
    j["source"] = source->description();
    j["clean_depth"] = a.clean;
    j["etasim_version"] = kEtasimVersion;
    j["threads"] = a.jobs;
    WriteFileAtomic(out.Path("evaluation.json"), j.dump(2) + "\n");
    if (!a.quiet) {
      std::printf("%s on %s, %zu frames%s\n", detector_name.c_str(), source->description().c_str(),
                  n, a.clean ? " (clean depth)" : "");
      std::printf("  pixel  P %.3f R %.3f F %.3f   object  P %.3f R %.3f F %.3f\n",
                  sum.pixel.precision(), sum.pixel.recall(), sum.pixel.f(), sum.object.precision(),
                  sum.object.recall(), sum.object.f());
      std::printf("  distance error: mean %.3f m, p95 %.3f m, within 10 cm %.0f%% (%d warnings)\n",
                  sum.distance_mean, sum.distance_p95, 100 * sum.distance_within,
                  sum.distance_count);
      std::printf("  latency: mean %.2f ms, p95 %.2f ms per frame\n%s", sum.latency_mean,
                  sum.latency_p95, sum.FormatTable().c_str());
    }
  }
  out.Commit();
  if (!a.quiet) std::fprintf(stderr, "detect: %zu frames -> %s\n", n, out.final_path().c_str());
}

}  // namespace

void AddDetectCommand(CLI::App& app) {
  auto args = std::make_shared<DetectArgs>();
  CLI::App* cmd = app.add_subcommand(
      "detect", "Run an obstacle detector on a scenario or a TUM RGB-D folder and evaluate it");
  cmd->add_option(
         "input", args->input,
         "Scenario YAML, 'default', or a TUM RGB-D or stereo folder (recorded or rendered)")
      ->required();
  cmd->add_option("--detector,-d", args->detector,
                  "Detector name (default: the scenario's device.detector)");
  cmd->add_option("--options", args->options_file, "YAML file with the detector's options");
  cmd->add_option("--calib", args->calib,
                  "Stereo calibration YAML (as `disparity --calib` reads) that rectifies raw "
                  "pairs, instead of the device's own");
  cmd->add_option("--frames,-n", args->frames,
                  "Frames (scenario: at the device rate; folder: at most)")
      ->check(FiniteRange(1, kMaxDetectFrames));
  cmd->add_flag("--walk", args->walk, "Walk from walker.start towards walker.goal");
  cmd->add_option("--start", args->start, "Time of the first frame, s")
      ->check(FiniteRange(0.0, 1e6));
  cmd->add_option("--seed", args->seed, "Seed for the sensor noise")
      ->check(FiniteRange(int64_t(0), int64_t(1) << 53));
  cmd->add_flag("--clean", args->clean,
                "Detect on the true depth (an ideal sensor) instead of the Kinect's");
  cmd->add_option("--out,-o", args->out, "Output folder")->required();
  cmd->add_option("--jobs,-j", args->jobs, "Threads (latency figures are honest at 1)")
      ->check(FiniteRange(1, 1024));
  cmd->add_option("--overlays", args->overlays, "Overlay PNGs spread over the run")
      ->check(FiniteRange(0, 100000));
  cmd->add_flag("--quiet,-q", args->quiet, "No progress or summary output");
  cmd->callback([args] { Detect(*args); });
}

}  // namespace etasim
