// `etasim bench detect`: one entry per registered detector at its seed's resolution, beside
// the paper's time, and the two ratios of issue 12 (seed 003 matcher / SGBM, stereo / Kinect
// capture). Timings are not asserted against targets: a shared machine cannot promise them.
#include <gtest/gtest.h>

#include <map>
#include <nlohmann/json.hpp>

#include "detectors/detector.h"
#include "sim/study/detector_bench.h"
#include "test_support.h"

namespace etasim {
namespace {

// Every detector of the registry has a benchmark: its seed's scene and resolution. A detector
// added without one fails here before anything is rendered.
TEST(BenchDetect, EveryRegistryDetectorHasABenchmark) {
  for (const auto& name : DetectorNames()) {
    const DetectorBenchSpec& s = DetectorBenchSpecOf(name);
    EXPECT_EQ(s.detector, name);
    EXPECT_EQ(s.width, 640) << name << ": every seed ran 640x480 images";
    EXPECT_EQ(s.height, 480) << name;
  }
  EXPECT_THROW(DetectorBenchSpecOf("not_a_detector"), std::logic_error);
}

TEST(BenchDetect, JsonHasEveryDetectorWithItsPaperTimeAndTheRatios) {
  const std::string dir = test::TempDir("bench_detect");
  std::string out;
  ASSERT_EQ(test::RunEtasim("bench detect --reps 1 --json " + dir + "/bench.json", &out), 0) << out;
  const auto j = nlohmann::json::parse(test::ReadFile(dir + "/bench.json"));
  EXPECT_EQ(j["threads"], 1);
  // The seeds' own figures (seed 000 Fig. 21, seed 001 abstract, seed 003 §IV); the others
  // give none.
  const std::map<std::string, double> paper = {{"plane_segmentation", 200},
                                               {"ransac_vlaminck", 200},
                                               {"stair_rgbd", 493},
                                               {"stereo_path_finder", 1000}};
  ASSERT_EQ(j["detectors"].size(), DetectorNames().size()) << j["detectors"].dump(2);
  for (size_t i = 0; i < DetectorNames().size(); ++i) {
    const auto& d = j["detectors"][i];
    const std::string name = DetectorNames()[i];
    ASSERT_EQ(d["detector"], name);
    EXPECT_GT(d["ms"].get<double>(), 0.0) << name;
    // One thread: each call's CPU time is at most its wall time, so the medians are ordered.
    EXPECT_GT(d["cpu_ms"].get<double>(), 0.0) << name;
    EXPECT_LE(d["cpu_ms"].get<double>(), d["ms"].get<double>() + 1e-3) << name;
    EXPECT_EQ(d["resolution"], nlohmann::json::array({640, 480})) << name;
    EXPECT_EQ(d["sensor"], name == "stereo_path_finder" ? "stereo_camera" : "kinect_v1") << name;
    if (paper.count(name)) {
      EXPECT_EQ(d["paper_ms"].get<double>(), paper.at(name)) << name;
      EXPECT_NEAR(d["speedup"].get<double>(), paper.at(name) / d["ms"].get<double>(), 1e-9) << name;
      EXPECT_EQ(d["target_holds"].get<bool>(), d["speedup"].get<double>() >= 10.0) << name;
    } else {
      EXPECT_TRUE(d["paper_ms"].is_null()) << name;
      EXPECT_TRUE(d["target_holds"].is_null()) << name;
    }
  }
  const auto& m = j["seed003_matcher_vs_sgbm"];
  EXPECT_NEAR(m["ratio"].get<double>(), m["seed003_ms"].get<double>() / m["sgbm_ms"].get<double>(),
              1e-9);
  EXPECT_EQ(m["max_disparity_px"], 110);
  EXPECT_EQ(m["target_ratio_max"], 0.5);
  const auto& c = j["stereo_vs_kinect_capture"];
  EXPECT_NEAR(c["ratio"].get<double>(),
              c["stereo_capture_ms"].get<double>() / c["kinect_capture_ms"].get<double>(), 1e-9);
  EXPECT_EQ(c["resolution"], nlohmann::json::array({640, 480}));
  EXPECT_EQ(c["target_ratio_max"], 2.0);
  const auto& p = j["plane_segmentation_vs_pcl"];
  EXPECT_GT(p["pipeline_ms"].get<double>(), 0.0);
  EXPECT_NEAR(p["ratio"].get<double>(),
              p["pipeline_ms"].get<double>() / p["pcl_reference_ms"].get<double>(), 1e-9);
  // The table names every detector too.
  for (const auto& name : DetectorNames()) EXPECT_TRUE(Contains(out, name));
}

}  // namespace
}  // namespace etasim
