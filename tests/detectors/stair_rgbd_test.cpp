// stair_rgbd (seed 001 section 3.7): the colour stage on synthetic lines, stairs of known rise
// and run seen by a chest Kinect, a striped corridor that only depth tells from stairs, the
// options' messages, and the detection rate and distance over walks on the built-in scenes.
#include "detectors/stair_rgbd.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <map>
#include <numbers>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "detectors/stair_walk_score.h"
#include "scenes/scenario_loader.h"
#include "scenes/yaml_reader.h"
#include "sim/engine/frame_source.h"
#include "test_support.h"

namespace etasim {
namespace {

const bool kVerbose = std::getenv("ETASIM_STAIRS_VERBOSE") != nullptr;

std::string Asset(const std::string& name) {
  return std::string(ETASIM_SOURCE_DIR) + "/assets/scenarios/stairs/" + name;
}

struct Seen {
  Detections d;
  StairTruth truth;
  StairEdges edges;
};

// Frame k of `scenario` (standing at walker.start, or walking) through stair_rgbd.
std::vector<Seen> RunStairs(Scenario scenario, int frames, bool walk, YamlMap* options = nullptr) {
  FrameSourceOptions fo;
  fo.frames = frames, fo.walk = walk;
  const auto src = OpenScenarioSource(scenario, fo);
  auto det = MakeDetector("stair_rgbd", options, src->mounting());
  auto* stairs = dynamic_cast<StairRgbd*>(det.get());
  std::vector<Seen> out;
  for (size_t k = 0; k < src->size(); ++k) {
    const SourceFrame f = src->Get(k);
    Seen s;
    s.d = det->Detect(f.observed);
    s.truth = TrueStairsAhead(*src->scenario(), f.truth->X_WC, f.observed.intrinsics);
    s.edges = stairs->last_edges();
    if (kVerbose)
      std::printf(
          "  frame %zu truth %s %.2f m | %s %.2f m levels %d rise %.3f | lines %zu group %zu | "
          "%.1f ms\n",
          k, s.truth.ahead ? (s.truth.up ? "up" : "down") : "-", s.truth.distance,
          std::string(ToString(s.d.warning.cls)).c_str(), s.d.warning.distance,
          s.d.stairs ? s.d.stairs->steps : 0, s.d.stairs ? s.d.stairs->rise : 0.0,
          s.edges.lines.size(), s.edges.group ? s.edges.group->lines.size() : 0, s.d.total_ms);
    if (kVerbose) {
      for (const auto& [stage, ms] : s.d.timings_ms) std::printf("    %s %.2f", stage.c_str(), ms);
      std::printf("\n");
    }
    out.push_back(std::move(s));
  }
  return out;
}

std::string Flight(const std::string& direction, double at, double rise = 0.17, double run = 0.28) {
  return "world:\n  corridor: {length: 12, width: 2.2, end: wall}\n  stairs:\n    - {at: " +
         std::to_string(at) + ", direction: " + direction +
         ", steps: 8, rise: " + std::to_string(rise) + ", run: " + std::to_string(run) +
         "}\n"
         "device: {sensor: {model: kinect_v1, mount: chest, height: 1.3, pitch_deg: -20}}\n"
         "walker: {start: [0, 0.5], goal: [0, 2.0]}\n";
}

TEST(StairRgbd, RisingFlightOfKnownRiseAndRunIsStairsUpAtItsDistance) {
  for (double at : {2.25, 2.6, 3.4}) {
    const auto r = RunStairs(ParseScenario(Flight("up", at), "up.yaml"), 1, false);
    const Seen& s = r[0];
    ASSERT_TRUE(s.truth.ahead && s.truth.up && s.truth.in_sight());
    ASSERT_TRUE(s.d.stairs.has_value()) << "at " << at;
    EXPECT_TRUE(s.d.stairs->up);
    EXPECT_EQ(s.d.warning.cls, Warning::Class::kStairsUp);
    EXPECT_NEAR(s.d.warning.distance, s.truth.distance, 0.15) << "at " << at;
    EXPECT_NEAR(s.d.stairs->rise, 0.17, 0.02);
    EXPECT_GE(s.d.stairs->steps, 2);
    ASSERT_TRUE(s.edges.group.has_value()) << "the colour stage sees the step edges";
    EXPECT_GE(s.edges.group->lines.size(), 3u);
  }
}

TEST(StairRgbd, DescendingFlightOfKnownRiseAndRunIsStairsDownAtItsDistance) {
  // A camera h = 1.3 m up sees a strip run - rise D / h of each tread below the top nosing at
  // distance D: nothing beyond h run / rise = 2.4 m for this flight (rise 0.16, run 0.30),
  // and its view reaches the floor from 1.47 m on.
  for (double at : {2.2, 2.4}) {
    const auto r = RunStairs(ParseScenario(Flight("down", at, 0.16, 0.30), "down.yaml"), 1, false);
    const Seen& s = r[0];
    ASSERT_TRUE(s.truth.ahead && !s.truth.up && s.truth.in_sight());
    ASSERT_TRUE(s.d.stairs.has_value()) << "at " << at;
    EXPECT_FALSE(s.d.stairs->up);
    EXPECT_EQ(s.d.warning.cls, Warning::Class::kStairsDown);
    EXPECT_NEAR(s.d.warning.distance, s.truth.distance, 0.15) << "at " << at;
  }
}

TEST(StairRgbd, StripedCorridorLooksLikeStairsInColourButDepthRejectsIt) {
  const auto r = RunStairs(LoadScenario(Asset("striped_corridor.yaml")), 1, false);
  const Seen& s = r[0];
  ASSERT_TRUE(s.edges.group.has_value()) << "the mats make a chirp group: a hard negative";
  EXPECT_GE(s.edges.group->lines.size(), 4u);
  EXPECT_FALSE(s.d.stairs.has_value()) << s.d.stairs->steps << " levels";
  EXPECT_EQ(s.d.warning.cls, Warning::Class::kNone);
  EXPECT_TRUE(s.d.ground_found);
}

// Synthetic image: grey background, dark lines at the rows of a flight seen in perspective
// (each row from a pinhole camera 1.3 m above nosings 0.3 m apart: the chirp).
cv::Mat ChirpImage(std::vector<double>& rows) {
  cv::Mat img(480, 640, CV_8UC3, cv::Scalar(150, 150, 150));
  rows.clear();
  for (int k = 0; k < 6; ++k) {
    const double z = 2.0 + 0.3 * k, h = 1.3 - 0.16 * k;
    rows.push_back(240 + 525 * h / z - 250);  // the principal point shifted: a camera looking down
  }
  for (double v : rows)
    cv::line(img, cv::Point(180, int(v)), cv::Point(460, int(v)), cv::Scalar(60, 60, 60), 3);
  // Distractors: vertical door frames, a short tilted scratch, noise.
  cv::line(img, cv::Point(60, 50), cv::Point(60, 470), cv::Scalar(40, 40, 40), 4);
  cv::line(img, cv::Point(580, 40), cv::Point(580, 470), cv::Scalar(40, 40, 40), 4);
  cv::line(img, cv::Point(500, 100), cv::Point(540, 160), cv::Scalar(60, 60, 60), 2);
  cv::Mat noise(img.size(), CV_8UC3);
  cv::randn(noise, 0, 3);
  img += noise;
  return img;
}

TEST(StairEdges, GaborHoughFindsTheChirpGroupOfParallelLines) {
  std::vector<double> rows;
  const cv::Mat img = ChirpImage(rows);
  const StairEdges e = FindStairEdges(img, StairEdgeOptions{});
  if (kVerbose) {
    cv::Mat dbg = img.clone();
    for (const auto& l : e.lines) cv::line(dbg, l.a, l.b, cv::Scalar(0, 0, 255), 1);
    cv::imwrite("/tmp/chirp_lines.png", dbg);
    cv::imwrite("/tmp/chirp_edges.png", e.edges);
    for (const auto& l : e.lines)
      std::printf("line %.0f,%.0f - %.0f,%.0f\n", l.a.x, l.a.y, l.b.x, l.b.y);
  }
  ASSERT_TRUE(e.group.has_value());
  ASSERT_EQ(e.group->lines.size(), rows.size()) << "one line per drawn edge";
  std::sort(rows.begin(), rows.end());  // the group is top first
  for (size_t k = 0; k < rows.size(); ++k)
    EXPECT_NEAR(e.group->lines[k].RowAt(320), rows[k], 3.0) << "line " << k;
  for (const auto& l : e.lines)
    EXPECT_LE(std::abs(l.angle()), StairEdgeOptions{}.max_line_tilt) << "no vertical lines";
}

TEST(StairEdges, SpacingShrinkingDownwardIsNotAChirp) {
  // The same lines mirrored top to bottom: spacing grows upward, which no flight in view makes.
  StairEdgeOptions o;
  std::vector<EdgeLine> lines;
  double v = 100;
  for (double gap : {60.0, 30.0, 15.0, 8.0}) {
    lines.push_back({{200, float(v)}, {440, float(v)}});
    v += gap;
  }
  lines.push_back({{200, float(v)}, {440, float(v)}});
  const auto g = FindChirpGroup(lines, 480, o);
  EXPECT_TRUE(!g || g->lines.size() <= 2u) << g->lines.size() << " lines";
  // Reversed gaps are a chirp.
  lines.clear(), v = 100;
  for (double gap : {8.0, 15.0, 30.0, 60.0}) {
    lines.push_back({{200, float(v)}, {440, float(v)}});
    v += gap;
  }
  lines.push_back({{200, float(v)}, {440, float(v)}});
  ASSERT_TRUE(FindChirpGroup(lines, 480, o).has_value());
  EXPECT_EQ(FindChirpGroup(lines, 480, o)->lines.size(), 5u);
}

TEST(StairRgbd, OptionsAreReadFromYamlWithOneLineErrors) {
  YamlMap ok = YamlMap::LoadString(
      "band_half_width: 0.5\nedges: {gabor_orientations: 5, max_line_tilt_deg: 30}\n", "o.yaml");
  auto det = MakeDetector("stair_rgbd", &ok, {});
  const auto& o = dynamic_cast<StairRgbd&>(*det).options();
  EXPECT_DOUBLE_EQ(o.band_half_width, 0.5);
  EXPECT_EQ(o.edges.gabor_orientations, 5);
  EXPECT_NEAR(o.edges.max_line_tilt, 30 * std::numbers::pi / 180, 1e-12);

  YamlMap range = YamlMap::LoadString("edges:\n  gabor_orientations: 0\n", "o.yaml");
  const std::string m1 = InputErrorOf([&] { MakeDetector("stair_rgbd", &range, {}); });
  EXPECT_TRUE(Contains(m1, "o.yaml:2: edges.gabor_orientations: '0' is out of range")) << m1;
  EXPECT_EQ(m1.find('\n'), std::string::npos) << "one line";
  YamlMap rule = YamlMap::LoadString("step_min_rise: 0.3\nstep_max_rise: 0.2\n", "o.yaml");
  EXPECT_TRUE(Contains(InputErrorOf([&] { MakeDetector("stair_rgbd", &rule, {}); }),
                       "step_max_rise = 0.2 (allowed > step_min_rise = 0.3)"));
  YamlMap unknown = YamlMap::LoadString("gabor_orientations: 3\n", "o.yaml");
  EXPECT_TRUE(
      Contains(InputErrorOf([&] { MakeDetector("stair_rgbd", &unknown, {}); }), "o.yaml:1"));
  DeviceMounting depth_only{1.0, SensorChannels{.depth = true}, "depth_camera"};
  EXPECT_TRUE(
      Contains(InputErrorOf([&] { MakeDetector("stair_rgbd", nullptr, depth_only, "s.yaml", 3); }),
               "s.yaml:3: detector: 'stair_rgbd' needs depth, rgb"));
  StairRgbdOptions bad;
  bad.edges.edge_threshold = 0;
  EXPECT_THROW(bad.Validate(), std::invalid_argument);
}

double ThreadCpuMs() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return 1e3 * double(t.tv_sec) + 1e-6 * double(t.tv_nsec);
}

// Seed 001's abstract: 493 ms per frame (its laptop); issue 12's target: 10x faster on one core.
TEST(StairRgbd, OneCoreTimePerVgaFrameIsATenthOfTheSeeds) {
  FrameSourceOptions fo;
  fo.frames = 1;
  const auto src = OpenScenarioSource(LoadScenario(Asset("rising.yaml")), fo);
  const SourceFrame f = src->Get(0);
  ASSERT_EQ(f.observed.rgb.cols, 640);
  auto det = MakeDetector("stair_rgbd", nullptr, src->mounting());
  const int threads = cv::getNumThreads();
  cv::setNumThreads(1);     // OpenCV's filters on this thread only: one core
  det->Detect(f.observed);  // warm-up (kernels, allocations)
  const int n = 10;
  const double t0 = ThreadCpuMs();
  std::map<std::string, double> stages;
  for (int k = 0; k < n; ++k)
    for (const auto& [stage, ms] : det->Detect(f.observed).timings_ms) stages[stage] += ms / n;
  const double ms = (ThreadCpuMs() - t0) / n;
  cv::setNumThreads(threads);
  std::printf(
      "stair_rgbd 640x480: %.1f ms CPU per frame on one core (seed 001: 493 ms, %.0fx faster); "
      "wall per stage:",
      ms, 493 / ms);
  for (const auto& [stage, t] : stages) std::printf(" %s %.1f", stage.c_str(), t);
  std::printf("\n");
  EXPECT_LT(ms, 49.3);
}

// Seed 001 section 4.2.2 / abstract: detection rate 82.9 %, 493 ms per frame. Here: each
// built-in stair scene walked from 4.4 m to 0.5 m before the first edge at 10 Hz, Kinect noise;
// positives 0.8-3.0 m from the edge, all of them and those with the treads and the first edge
// in sight (StairTruth::in_sight).
TEST(StairWalk, DetectionRateAndDistanceOnTheBuiltInStairScenes) {
  const int frames = 45;
  auto [all, all_visible] = StairWalkScore::Pair();
  std::printf(
      "scene            | 0.8-3.0 m: pos det rate | treads in sight: pos det rate mean|err| "
      "max|err| | false/neg\n");
  for (const char* name :
       {"rising", "descending", "occluded", "dim", "bright", "striped_corridor"}) {
    const auto r = RunStairs(LoadScenario(Asset(std::string(name) + ".yaml")), frames, true);
    auto [s, v] = StairWalkScore::Pair();
    for (const auto& f : r)
      s.Add(f.d, f.truth), v.Add(f.d, f.truth), all.Add(f.d, f.truth),
          all_visible.Add(f.d, f.truth);
    std::printf("%-16s | %14d %3d %3.0f%% | %19d %3d %3.0f%% %9.3f %8.3f | %d/%d\n", name,
                s.positives, s.detected, 100 * s.Rate(), v.positives, v.detected, 100 * v.Rate(),
                v.MeanAbsError(), v.max_abs_error, s.false_alarms, s.negatives);
    if (std::string(name) == "striped_corridor") {
      EXPECT_EQ(s.positives, 0);
      EXPECT_GE(s.negatives, 40);
      EXPECT_EQ(s.false_alarms, 0) << "floor mats and a striped poster are not stairs";
    } else {
      EXPECT_GE(v.positives, 5) << name;
      EXPECT_GE(v.Rate(), 0.8) << name;
      EXPECT_EQ(s.wrong_direction, 0) << name;
      EXPECT_LT(v.MeanAbsError(), 0.10) << name;
      EXPECT_LT(v.max_abs_error, 0.15) << name;
    }
  }
  std::printf("all              | %14d %3d %3.0f%% | %19d %3d %3.0f%% %9.3f %8.3f | %d/%d\n",
              all.positives, all.detected, 100 * all.Rate(), all_visible.positives,
              all_visible.detected, 100 * all_visible.Rate(), all_visible.MeanAbsError(),
              all_visible.max_abs_error, all.false_alarms, all.negatives);
}

}  // namespace
}  // namespace etasim
