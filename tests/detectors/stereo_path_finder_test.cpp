// Seed 003's path finder (detectors/stereo_path_finder.h): Tables 2 and 3 on synthetic 0..255
// disparity maps, every branch, the thresholds at their edges, the mapping to a Warning, options.
#include "detectors/stereo_path_finder.h"

#include <gtest/gtest.h>

#include "scenes/yaml_reader.h"
#include "test_support.h"

namespace etasim {
namespace {

using A = PathDecision::Action;

// A 640x480 (or w x h) map: the three region columns at the given levels, the rest at `rest`.
cv::Mat Regions(int left, int centre, int right, int rest = 20, cv::Size size = {640, 480}) {
  cv::Mat m(size, CV_8U, cv::Scalar(rest));
  const int w = size.width;
  const cv::Range rows(size.height / 3, size.height * 3 / 4);  // inside rows 160..370 at 480
  m(rows, cv::Range(0, w / 3)).setTo(left);
  m(rows, cv::Range(w / 3, 2 * w / 3)).setTo(centre);
  m(rows, cv::Range(2 * w / 3, w)).setTo(right);
  return m;
}

TEST(StereoPathFinder, ThreeRegionsChooseTheFarthest) {
  const StereoPathFinderOptions o;
  EXPECT_EQ(DecidePath(Regions(40, 40, 40), o).action, A::kStraight) << "a tie goes to the centre";
  EXPECT_EQ(DecidePath(Regions(40, 120, 90), o).action, A::kLeft);
  EXPECT_EQ(DecidePath(Regions(90, 120, 40), o).action, A::kRight);
  EXPECT_EQ(DecidePath(Regions(90, 40, 60), o).action, A::kStraight);
  EXPECT_EQ(DecidePath(Regions(60, 120, 60), o).action, A::kLeft) << "Table 2 order for a side tie";
  const PathDecision p = DecidePath(Regions(40, 120, 90), o);
  EXPECT_EQ(p.modes[0], 40);
  EXPECT_EQ(p.modes[1], 120);
  EXPECT_EQ(p.modes[2], 90);
}

TEST(StereoPathFinder, BlockedAboveModeOneHundredThirty) {
  const StereoPathFinderOptions o;
  EXPECT_EQ(DecidePath(Regions(131, 131, 131), o).action, A::kBlocked);
  EXPECT_EQ(DecidePath(Regions(130, 131, 131), o).action, A::kLeft) << "130 is not > 130";
  EXPECT_EQ(DecidePath(Regions(130, 130, 130), o).action, A::kStraight);
  EXPECT_EQ(DecidePath(Regions(200, 131, 250), o).action, A::kBlocked);
}

TEST(StereoPathFinder, HeadWindowRows20To40Columns161To300) {
  const StereoPathFinderOptions o;
  cv::Mat m = Regions(40, 40, 40);
  m(cv::Range(20, 40), cv::Range(161, 300)).setTo(101);
  PathDecision p = DecidePath(m, o);
  EXPECT_TRUE(p.head_alert);
  EXPECT_EQ(p.head_mode, 101);
  EXPECT_EQ(p.head_window, cv::Rect(161, 20, 139, 20));
  m(cv::Range(20, 40), cv::Range(161, 300)).setTo(100);
  EXPECT_FALSE(DecidePath(m, o).head_alert) << "100 is not > 100";
  // Just outside the window: no alert.
  m.setTo(40);
  m(cv::Range(0, 20), cv::Range::all()).setTo(200);
  m(cv::Range::all(), cv::Range(300, 640)).setTo(200);
  EXPECT_FALSE(DecidePath(m, o).head_alert);
}

TEST(StereoPathFinder, WindowsScaleWithTheImage) {
  const StereoPathFinderOptions o;
  cv::Mat m = Regions(90, 120, 40, 20, {320, 240});
  m(cv::Range(10, 20), cv::Range(81, 150)).setTo(180);
  const PathDecision p = DecidePath(m, o);
  EXPECT_EQ(p.action, A::kRight);
  EXPECT_TRUE(p.head_alert);
  EXPECT_EQ(p.head_window, cv::Rect(81, 10, 69, 10));  // 161/2 = 80.5 rounds away from zero
  EXPECT_EQ(p.regions[1], cv::Rect(107, 80, 106, 105));
}

TEST(StereoPathFinder, DecisionsBecomeWarnings) {
  StereoPathFinderOptions o;
  const double fb = 0.063 * 522;  // px m: 63 mm baseline, fx 522 px
  auto warn = [&](const cv::Mat& m) { return PathDetections(DecidePath(m, o), m, fb, o); };
  EXPECT_EQ(warn(Regions(40, 40, 40)).warning.cls, Warning::Class::kNone);
  const Detections blocked = warn(Regions(140, 150, 160));
  EXPECT_EQ(blocked.warning.cls, Warning::Class::kBlocked);
  EXPECT_EQ(blocked.warning.direction, Warning::Direction::kFront);
  ASSERT_TRUE(blocked.blocked_at.has_value());
  EXPECT_NEAR(*blocked.blocked_at, fb / (140 * 110.0 / 255), 1e-9)
      << "z = f B / d of the smallest mode";
  const Detections left = warn(Regions(40, 120, 90));
  EXPECT_EQ(left.warning.cls, Warning::Class::kStationary);
  EXPECT_EQ(left.warning.direction, Warning::Direction::kRight)
      << "turn left: the obstacle is on the right";
  EXPECT_NEAR(left.warning.distance, fb / (120 * 110.0 / 255), 1e-9)
      << "the centre, nearer than the right";
  ASSERT_EQ(left.obstacles.size(), 1u);
  EXPECT_EQ(left.obstacles[0].distance, left.warning.distance);
  EXPECT_EQ(warn(Regions(90, 120, 40)).warning.direction, Warning::Direction::kLeft);
  cv::Mat head = Regions(90, 120, 40);
  head(cv::Range(20, 40), cv::Range(161, 300)).setTo(120);
  const Detections h = warn(head);
  EXPECT_EQ(h.warning.cls, Warning::Class::kStationary);
  EXPECT_EQ(h.warning.direction, Warning::Direction::kFront);
  EXPECT_TRUE(h.warning.head_height) << "the head alert outranks a turn";
  cv::Mat both = Regions(200, 200, 200);
  both(cv::Range(20, 40), cv::Range(161, 300)).setTo(120);
  EXPECT_EQ(warn(both).warning.cls, Warning::Class::kBlocked) << "blocked outranks the head alert";
}

TEST(StereoPathFinder, OptionsAreReadAndCheckedFromYaml) {
  YamlMap good = YamlMap::LoadString("blocked_mode: 120\nhead_mode: 90\n", "o.yaml");
  const auto det = MakeDetector("stereo_path_finder", &good, {});
  const auto& o = dynamic_cast<const StereoPathFinder&>(*det).options();
  EXPECT_EQ(o.blocked_mode, 120);
  EXPECT_EQ(o.head_mode, 90);
  EXPECT_EQ(o.head_col_begin, 161);
  YamlMap range = YamlMap::LoadString("blocked_mode: 256\n", "o.yaml");
  EXPECT_TRUE(Contains(InputErrorOf([&] { MakeDetector("stereo_path_finder", &range, {}); }),
                       "o.yaml:1: blocked_mode: '256' is out of range (allowed 0..255)"));
  YamlMap rule = YamlMap::LoadString("head_row_begin: 40\nhead_row_end: 20\n", "o.yaml");
  EXPECT_TRUE(Contains(InputErrorOf([&] { MakeDetector("stereo_path_finder", &rule, {}); }),
                       "head_row_end = 20 (allowed > head_row_begin = 40)"));
  DeviceMounting kinect;
  kinect.channels = SensorChannels{.depth = true, .ir = true, .rgb = true, .player = true};
  kinect.sensor_model = "kinect_v1";
  EXPECT_TRUE(Contains(InputErrorOf([&] { MakeDetector("stereo_path_finder", nullptr, kinect); }),
                       "needs stereo pair"));
}

TEST(StereoPathFinder, RefusesAFrameWithoutAPair) {
  const auto det = MakeDetector("stereo_path_finder", nullptr, {});
  SensorFrame f;
  f.depth = cv::Mat(480, 640, CV_32F, cv::Scalar(1.0f));
  EXPECT_THROW(det->Detect(f), std::invalid_argument);
}

}  // namespace
}  // namespace etasim
