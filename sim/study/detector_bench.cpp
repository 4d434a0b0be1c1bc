#include "sim/study/detector_bench.h"

#include <tbb/global_control.h>

#include <algorithm>
#include <ctime>
#include <opencv2/core/utility.hpp>
#include <stdexcept>

#include "detectors/detector.h"
#include "scenes/asset_paths.h"
#include "scenes/device_preset.h"
#include "scenes/scenario_loader.h"
#include "sim/engine/frame_source.h"
#include "sim/study/interleaved_timer.h"

namespace etasim {
namespace {

// CPU time of the calling thread, ms: on a loaded machine the wall clock also counts the
// time other processes held the core; with one thread for TBB and OpenCV every detector
// runs on this thread.
double ThreadCpuMs() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return double(ts.tv_sec) * 1e3 + double(ts.tv_nsec) * 1e-6;
}

double MedianAfterWarmUp(std::vector<double> v) {
  v.erase(v.begin());  // Interleaved's untimed warm-up call
  std::nth_element(v.begin(), v.begin() + std::ptrdiff_t(v.size() / 2), v.end());
  return v[v.size() / 2];
}

}  // namespace

const std::vector<DetectorBenchSpec>& DetectorBenchSpecs() {
  // Each detector on a scene of its own seed's experiment, wearing that seed's device. All five
  // seeds ran 640x480 images (Kinect v1 depth and colour, seed 003's stereo pair); seed 000
  // block-averages to 320x240 inside its pipeline, as plane_segmentation does.
  static const std::vector<DetectorBenchSpec> specs = {
      {"plane_segmentation", "scenarios/seed000_dataset1/corridor_1.yaml", "seed000_tongue", 640,
       480, 200.0,
       "seed 000 §4.4, Fig. 21: 4-5 Hz (200 ms/frame) on an Intel Core i7-2720QM, 640x480 in 2x2 "
       "blocks"},
      {"ransac_vlaminck", "scenarios/seed000_dataset1/corridor_1.yaml", "seed000_tongue", 640, 480,
       200.0, "seed 000 §4.4, Fig. 21: both methods 4-5 Hz (200 ms/frame), same PC and 2x2 blocks"},
      {"walker_depth_column", "scenarios/seed004_table1/item.yaml", "seed004_walker", 640, 480,
       std::nullopt, "seed 004 §IV-B: runs on a Raspberry Pi, no time given; Kinect v1 640x480"},
      {"walker_pointcloud", "scenarios/seed004_table1/item.yaml", "seed004_walker", 640, 480,
       std::nullopt, "seed 004 §IV-C: runs on a laptop, no time given; Kinect v1 640x480"},
      {"vdisparity_region_growth", "scenarios/seed002_path/stairs_and_obstacles.yaml",
       "seed002_voice", 640, 480, std::nullopt,
       "seed 002 §3: 640x480 Kinect depth on an Intel i5-3210M, no time per frame given"},
      {"stereo_path_finder", "scenarios/seed003_path/obstacles_2.yaml", "seed003_belt", 640, 480,
       1000.0,
       "seed 003 §IV: 640x480 pairs at 1 frame/s on a Raspberry Pi compute module (about 1 s per "
       "frame)"},
      {"stair_rgbd", "scenarios/stairs/descending.yaml", "", 640, 480, 493.0,
       "seed 001 abstract: 493 ms per frame for obstacles and stairs, 640x480 Kinect v1 (hardware "
       "not stated)"},
  };
  return specs;
}

const DetectorBenchSpec& DetectorBenchSpecOf(const std::string& detector) {
  for (const auto& s : DetectorBenchSpecs())
    if (detector == s.detector) return s;
  throw std::logic_error("detector '" + detector +
                         "' has no benchmark: add its seed's scenario, resolution and time to "
                         "sim/study/detector_bench.cpp");
}

nlohmann::json BenchDetectors(const DetectorBenchOptions& o) {
  struct Bench {
    const DetectorBenchSpec* spec;
    std::unique_ptr<FrameSource> source;
    std::vector<SensorFrame> frames;
    std::unique_ptr<Detector> detector;
    size_t next = 0;
    std::vector<double> cpu_ms;  ///< this thread's CPU time per call, the warm-up first
  };
  std::vector<Bench> benches;
  for (const auto& entry : DetectorRegistry()) {
    Bench b;
    b.spec = &DetectorBenchSpecOf(entry.name);
    Scenario s = LoadScenario(AssetPath(b.spec->scenario));
    if (*b.spec->device) ApplyDevicePreset(s, LoadDevicePreset(b.spec->device));
    s.device.detector = entry.name;
    FrameSourceOptions fo;
    fo.frames = o.frames, fo.walk = true;
    b.source = OpenScenarioSource(std::move(s), fo);
    for (size_t k = 0; k < b.source->size(); ++k) b.frames.push_back(b.source->Get(k).observed);
    const PinholeIntrinsics& K = b.frames.front().intrinsics;
    if (K.width != b.spec->width || K.height != b.spec->height)
      throw std::logic_error(std::string(b.spec->detector) + ": the device renders " +
                             std::to_string(K.width) + "x" + std::to_string(K.height) +
                             ", not its seed's " + std::to_string(b.spec->width) + "x" +
                             std::to_string(b.spec->height));
    b.detector = MakeDetector(entry.name, nullptr, b.source->mounting(), b.spec->scenario);
    benches.push_back(std::move(b));
  }
  // One core, as issue 12 states its targets: TBB (PCL-free stages, Embree) and OpenCV alike.
  const int cv_threads = cv::getNumThreads();
  cv::setNumThreads(1);
  Interleaved t;
  {
    tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
    for (auto& b : benches)
      t.Add(b.spec->detector, [&b] {
        const double cpu0 = ThreadCpuMs();
        (void)b.detector->Detect(b.frames[b.next++ % b.frames.size()]);
        b.cpu_ms.push_back(ThreadCpuMs() - cpu0);
      });
    t.Run(o.reps);
  }
  cv::setNumThreads(cv_threads);
  nlohmann::json out = nlohmann::json::array();
  for (const auto& b : benches) {
    const double ms = t.Median(b.spec->detector);
    const nlohmann::json none;
    const auto& K = b.frames.front().intrinsics;
    out.push_back({{"detector", b.spec->detector},
                   {"sensor", b.source->mounting().sensor_model},
                   {"resolution", {K.width, K.height}},
                   {"scenario", b.spec->scenario},
                   {"device", b.spec->device},
                   {"ms", ms},
                   {"fastest_ms", t.Min(b.spec->detector)},
                   {"cpu_ms", MedianAfterWarmUp(b.cpu_ms)},
                   {"paper_ms", b.spec->paper_ms ? nlohmann::json(*b.spec->paper_ms) : none},
                   {"paper_source", b.spec->paper_source},
                   {"speedup", b.spec->paper_ms ? nlohmann::json(*b.spec->paper_ms / ms) : none},
                   {"target_speedup_min", kDetectorSpeedupMin},
                   {"target_holds",
                    b.spec->paper_ms ? nlohmann::json(*b.spec->paper_ms / ms >= kDetectorSpeedupMin)
                                     : none}});
  }
  return out;
}

}  // namespace etasim
