// `etasim detect` and `etasim reproduce` as a user runs them (`bench detect`:
// bench_detect_test.cpp).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

#include "test_support.h"

namespace etasim {
namespace {

namespace fs = std::filesystem;

std::vector<nlohmann::json> ReadJsonl(const std::string& path) {
  std::vector<nlohmann::json> out;
  std::ifstream in(path);
  for (std::string line; std::getline(in, line);) out.push_back(nlohmann::json::parse(line));
  return out;
}

TEST(DetectCli, ScenarioRunWritesDetectionsEvaluationAndOverlays) {
  const std::string dir = test::TempDir("detect") + "/out";
  std::string out;
  ASSERT_EQ(
      test::RunEtasim("detect default --walk --frames 6 --start 14 --out " + dir + " -q", &out), 0)
      << out;
  const auto lines = ReadJsonl(dir + "/detections.jsonl");
  ASSERT_EQ(lines.size(), 6u);
  for (const auto& j : lines) {
    EXPECT_TRUE(j.contains("warning") && j["warning"].contains("class"));
    EXPECT_TRUE(j.contains("timings_ms") && j.contains("planes") && j.contains("obstacles"));
  }
  // At 14 s the default walker stands 3.2 m before the box of the default scenario.
  EXPECT_EQ(lines[0]["warning"]["class"], "stationary") << lines[0].dump();
  std::ifstream e(dir + "/evaluation.json");
  const auto ev = nlohmann::json::parse(e);
  for (const char* k : {"pixel", "object", "distance_error_m", "confusion", "latency_ms", "frames"})
    EXPECT_TRUE(ev.contains(k)) << k;
  EXPECT_EQ(ev["frames"], 6);
  EXPECT_GT(ev["pixel"]["f"].get<double>(), 0.5);
  EXPECT_TRUE(fs::exists(dir + "/overlays/0000.png"));
}

TEST(DetectCli, TumFolderRunsWithAndWithoutGroundTruth) {
  const std::string base = test::TempDir("detect_tum");
  std::string out;
  ASSERT_EQ(test::RunEtasim(
                "render default --frames 3 --start 14 --no-pcd -q --out " + base + "/tum", &out),
            0)
      << out;
  ASSERT_EQ(test::RunEtasim("detect " + base + "/tum --out " + base + "/a -q", &out), 0) << out;
  EXPECT_EQ(ReadJsonl(base + "/a/detections.jsonl").size(), 3u);
  EXPECT_TRUE(fs::exists(base + "/a/evaluation.json")) << "a rendered folder has truth/";
  fs::remove_all(base + "/tum/truth");  // now it is like a recorded Kinect sequence
  ASSERT_EQ(test::RunEtasim("detect " + base + "/tum --out " + base + "/b -q", &out), 0) << out;
  EXPECT_EQ(ReadJsonl(base + "/b/detections.jsonl").size(), 3u);
  EXPECT_FALSE(fs::exists(base + "/b/evaluation.json"));
}

// A rendered one-frame folder, copied and corrupted one way per case: each is exit 2, one line
// naming the file, and no output folder.
TEST(DetectCli, CorruptTumFoldersExitTwoNamingTheFile) {
  const std::string base = test::TempDir("detect_tum_bad");
  std::string out;
  ASSERT_EQ(test::RunEtasim("render default --frames 1 --no-pcd -q --out " + base + "/tum", &out),
            0)
      << out;
  std::string stamp;
  for (const auto& e : fs::directory_iterator(base + "/tum/depth"))
    stamp = e.path().filename().string();
  ASSERT_FALSE(stamp.empty());
  int n = 0;
  auto expect_refused = [&](const std::function<void(const std::string&)>& corrupt,
                            const std::string& file, const std::string& message) {
    const std::string tum = base + "/case" + std::to_string(++n);
    fs::copy(base + "/tum", tum, fs::copy_options::recursive);
    corrupt(tum);
    EXPECT_EQ(test::RunEtasim("detect " + tum + " --out " + tum + "-out -q", &out), 2)
        << file << ": " << out;
    EXPECT_TRUE(Contains(out, tum + "/" + file + ": " + message));
    EXPECT_EQ(std::count(out.begin(), out.end(), '\n'), 1) << out;
    EXPECT_FALSE(fs::exists(tum + "-out"));
  };
  auto image = [&](const std::string& sub, const cv::Mat& img) {
    return [=](const std::string& tum) {
      ASSERT_TRUE(cv::imwrite(tum + "/" + sub + "/" + stamp, img));
    };
  };
  auto metadata = [&](const std::string& key, double v) {
    return [=](const std::string& tum) {
      std::ifstream in(tum + "/metadata.json");
      auto j = nlohmann::json::parse(in);
      j["sensor"]["intrinsics"][key] = v;
      std::ofstream(tum + "/metadata.json") << j.dump(2);
    };
  };
  expect_refused(image("player", cv::Mat(240, 320, CV_8UC1, cv::Scalar(0))), "player/" + stamp,
                 "320x240 pixels (allowed: 640x480");
  expect_refused(image("depth", cv::Mat(481, 641, CV_16UC1, cv::Scalar(9000))), "depth/" + stamp,
                 "641x481 pixels (allowed: 640x480");
  expect_refused(image("truth/depth", cv::Mat(480, 640, CV_8UC1, cv::Scalar(90))),
                 "truth/depth/" + stamp,
                 "8-bit 1-channel image (allowed: 16-bit 1-channel true depth PNG)");
  expect_refused(metadata("fx", -1), "metadata.json",
                 "sensor.intrinsics.fx: '-1' is out of range (allowed > 0 px, finite)");
  expect_refused(metadata("width", -1), "metadata.json",
                 "sensor.intrinsics.width: '-1' is out of range (allowed 1..16384 px)");
  fs::remove_all(base);
}

TEST(DetectCli, BadDetectorNamesAndOptionsExitTwoListingWhatIsAllowed) {
  const std::string dir = test::TempDir("detect_bad");
  std::string out;
  EXPECT_EQ(test::RunEtasim("detect default --detector yolo --out " + dir + "/x", &out), 2);
  EXPECT_NE(out.find("'yolo' is not a detector (allowed: plane_segmentation, ransac_vlaminck"),
            std::string::npos)
      << out;
  EXPECT_EQ(std::count(out.begin(), out.end(), '\n'), 1) << out;
  EXPECT_FALSE(fs::exists(dir + "/x"));
  std::ofstream(dir + "/opts.yaml") << "planes: fast\nclusterdistance: 0.1\n";
  EXPECT_EQ(
      test::RunEtasim("detect default --options " + dir + "/opts.yaml --out " + dir + "/y", &out),
      2);
  EXPECT_NE(out.find("opts.yaml:2: clusterdistance: unknown key"), std::string::npos) << out;
  std::ofstream(dir + "/bad.yaml")
      << "device: {detector: plane_segmentation, detector_options: {downsample: 0}}\n";
  EXPECT_EQ(test::RunEtasim("detect " + dir + "/bad.yaml --out " + dir + "/z", &out), 2);
  EXPECT_NE(out.find("device.detector_options.downsample: '0' is out of range (allowed 1..8)"),
            std::string::npos)
      << out;
}

}  // namespace
}  // namespace etasim

namespace etasim {
namespace {

// The detections alone: without what depends on the machine (the stage timings) and the
// evaluation against truth (a folder's true depth is quantised to 1/5000 m in its PNGs).
std::vector<nlohmann::json> WithoutTimings(std::vector<nlohmann::json> lines) {
  for (auto& j : lines) j.erase("timings_ms"), j.erase("total_ms"), j.erase("truth");
  return lines;
}

// A stereo device delivering the raw pair: `etasim render` writes left/, right/,
// disparity_truth/ and the device's stereo_calibration.yml; `etasim detect` replaying that folder
// rectifies with it and gives the live run's detections, frame by frame.
TEST(DetectCli, StereoRenderFolderReplaysAsTheLiveRun) {
  const std::string base = test::TempDir("detect_stereo");
  const std::string yaml = base + "/s.yaml";
  // A textured corridor with a box 1.5 m ahead: the path finder warns in every frame.
  std::ofstream(yaml) << "name: stereo\nworld:\n  corridor: {length: 12, width: 2.4}\n"
                         "  materials: {floor: terrazzo, walls: terrazzo}\n"
                         "  obstacles:\n    - {kind: box, size: [0.8, 0.4, 1.0], at: [0.0, 2.0]}\n"
                         "device:\n  sensor: {model: stereo_camera, raw: true, radial_k1: -0.1}\n"
                         "  detector: stereo_path_finder\n"
                         "walker: {start: [0.0, 0.5], goal: [0.0, 11.0]}\n";
  std::string out;
  ASSERT_EQ(test::RunEtasim("render " + yaml + " -n 3 -q --out " + base + "/r", &out), 0) << out;
  ASSERT_TRUE(fs::exists(base + "/r/stereo_calibration.yml"));
  EXPECT_TRUE(Contains(test::ReadFile(base + "/r/left.txt"), "raw"));
  ASSERT_EQ(test::RunEtasim("detect " + yaml + " -n 3 -j 1 -q --out " + base + "/live", &out), 0)
      << out;
  ASSERT_EQ(test::RunEtasim("detect " + base + "/r -j 1 -q --out " + base + "/replay", &out), 0)
      << out;
  const auto live = WithoutTimings(ReadJsonl(base + "/live/detections.jsonl"));
  const auto replay = WithoutTimings(ReadJsonl(base + "/replay/detections.jsonl"));
  ASSERT_EQ(live.size(), 3u);
  ASSERT_EQ(replay.size(), live.size());
  for (size_t k = 0; k < live.size(); ++k) {
    EXPECT_EQ(replay[k], live[k]) << "frame " << k;
    EXPECT_EQ(live[k]["warning"]["class"], "stationary") << live[k].dump();
  }
  EXPECT_TRUE(fs::exists(base + "/replay/evaluation.json")) << "the folder has truth/";

  // Without its calibration the raw folder is refused in one line naming the file; --calib
  // gives one back.
  fs::rename(base + "/r/stereo_calibration.yml", base + "/calib.yml");
  EXPECT_EQ(test::RunEtasim("detect " + base + "/r -q --out " + base + "/none", &out), 2) << out;
  EXPECT_TRUE(Contains(out, "stereo_calibration.yml")) << out;
  EXPECT_TRUE(Contains(out, "--calib")) << out;
  EXPECT_FALSE(fs::exists(base + "/none"));
  ASSERT_EQ(test::RunEtasim("detect " + base + "/r -j 1 -q --calib " + base + "/calib.yml --out " +
                                base + "/calib",
                            &out),
            0)
      << out;
  EXPECT_EQ(WithoutTimings(ReadJsonl(base + "/calib/detections.jsonl")), live);
  // A depth detector on the stereo folder is refused as on the live device.
  EXPECT_EQ(test::RunEtasim("detect " + base + "/r -d plane_segmentation -q --calib " + base +
                                "/calib.yml --out " + base + "/depth",
                            &out),
            2)
      << out;
}

}  // namespace
}  // namespace etasim
