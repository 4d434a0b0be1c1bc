// report.html: a hand-made trial run rendered to a self-contained page.
#include "sim/report/trial_report.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "sim/report/html_text.h"
#include "test_support.h"
#include "trials/trial_summary.h"

namespace etasim {
namespace {

using Type = TrialEvent::Type;

size_t Count(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t p = text.find(what); p != std::string::npos; p = text.find(what, p + what.size()))
    ++n;
  return n;
}

/// The text between the first `begin` and the next `end` after it.
std::string Between(const std::string& text, const std::string& begin, const std::string& end) {
  const size_t a = text.find(begin);
  if (a == std::string::npos) return {};
  const size_t b = text.find(end, a);
  return text.substr(a, b == std::string::npos ? std::string::npos : b - a);
}

/// The opening tags `<name ...>` in text that carry `attr`.
std::vector<std::string> Tags(const std::string& text, const std::string& name,
                              const std::string& attr) {
  std::vector<std::string> tags;
  for (size_t p = text.find("<" + name + " "); p != std::string::npos;
       p = text.find("<" + name + " ", p + 1)) {
    const std::string tag = text.substr(p, text.find('>', p) - p + 1);
    if (tag.find(attr) != std::string::npos) tags.push_back(tag);
  }
  return tags;
}

std::vector<uchar> DecodeBase64(const std::string& s) {
  static const std::string kAlphabet =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::vector<uchar> out;
  uint32_t acc = 0;
  int bits = 0;
  for (const char c : s) {
    if (c == '=') break;
    const size_t v = kAlphabet.find(c);
    if (v == std::string::npos) return {};
    acc = (acc << 6) | static_cast<uint32_t>(v);
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out.push_back(static_cast<uchar>((acc >> bits) & 0xff));
    }
  }
  return out;
}

/// One walker walking up the corridor at `speed`, dodging the box, every 20 ms; it warns about
/// the obstacles at `obstacle_y` as it comes within 4 m of them.
TrialRecord Walker(int id, double speed, double y_end, const std::vector<double>& obstacle_y) {
  TrialRecord r;
  r.walker = id;
  r.seed = 1000 + id;
  r.profile = "trained_vi_user";
  r.preferred_speed = speed * 1.15;
  for (double t = 0; 0.5 + speed * t <= y_end; t += 0.02) {
    PathSample p;
    p.t = t;
    p.y = 0.5 + speed * t;
    p.x = -0.45 * std::exp(-std::pow((p.y - 15.0) / 1.2, 2)) + 0.05 * id;
    p.speed =
        speed * (1 - 0.4 * std::exp(-std::pow((p.y - 15.0) / 1.0, 2))) + 0.05 * std::sin(t * 6);
    r.path.push_back(p);
  }
  for (const double oy : obstacle_y) {
    for (double t = (oy - 4.5) / speed; t < (oy - 0.5) / speed; t += 1.3) {
      const double d = oy - 0.5 - speed * t;
      const std::string code = d < 1 ? "S-front-near" : d < 2 ? "S-front-medium" : "S-front-far";
      r.events.push_back({t, Type::kWarningSent, 0, 0.5 + speed * t, 0, code});
      r.events.push_back({t + 0.45, Type::kWarningPerceived, 0, 0.5 + speed * (t + 0.45), 0, code});
    }
  }
  r.events.push_back({9.0, Type::kMisread, 0, 0.5 + speed * 9, 0, "S-left-near"});
  r.events.push_back({13.2, Type::kStop, 0, 0.5 + speed * 13.2, 0, ""});
  r.events.push_back({15.0, Type::kCaneContact, 0.3, 14.3, 3, "box"});
  r.events.push_back({16.0, Type::kNearMiss, -0.3, 15.0, 3, "box"});
  r.metrics.time = r.path.back().t;
  r.metrics.walking_speed = speed;
  r.metrics.ppws = 100 / 1.15;
  r.metrics.near_misses = 1;
  r.metrics.reached_goal = y_end > 28;
  return r;
}

ReportInput Example() {
  ReportInput in;
  in.title = "corridor-mixed: 2 walkers";
  in.scenario_name = "corridor-mixed";
  in.device_summary = "kinect_v1 + plane_segmentation + tongue_matrix";
  in.results = nlohmann::json::parse(R"({
    "scenario": "corridor-mixed", "seed": 7, "walkers": 2, "profile": "trained_vi_user",
    "device": {"sensor": "kinect_v1", "detector": "plane_segmentation",
               "encoding": "tongue_matrix"}})");
  ReportScene& s = in.scene;
  s.left_side = "windows";
  s.obstacles = {{"extinguisher_1", "fire_extinguisher", 0.65, 5.85, 0.95, 6.15, 0, 0.6},
                 {"<box&1>", "box", 0.05, 14.8, 0.55, 15.2, 0, 0.9},
                 {"plant", "plant_pot", -0.9, 16.8, -0.5, 17.2, 0, 1.1},
                 {"sign_1", "sign", -0.4, 18.95, 0.4, 19.05, 1.55, 1.85}};
  s.stairs = {{24.0, 27.0, true}};
  s.people = {{{{0.5, 20.0}, {0.5, 2.0}}}};
  TrialRecord a = Walker(0, 0.8, 24.0, {6.0, 15.0, 19.0});
  a.events.push_back({23.4, Type::kCollision, 0.0, 19.0, 4, "sign"});
  a.events.push_back({29.4, Type::kFall, 0.0, 24.0, 0, "stairs"});
  a.metrics.collisions = a.metrics.head_collisions = 1;
  a.metrics.falls = 1;
  // The engine records the frame and its detections; the report draws them.
  FrameSnapshot snap;
  snap.t = 12.5;
  snap.frame.intrinsics.width = 640, snap.frame.intrinsics.height = 480;
  snap.frame.depth = cv::Mat(480, 640, CV_32F);
  for (int v = 0; v < 480; ++v)
    for (int u = 0; u < 640; ++u) snap.frame.depth.at<float>(v, u) = 0.8f + 0.005f * float(u % 500);
  snap.near_m = 0.8, snap.far_m = 4.0;
  snap.warning.cls = Warning::Class::kStationary;
  snap.warning.level = Warning::Level::kNear;
  snap.warning.distance = 0.93;
  a.snapshots.push_back(snap);
  in.trials.push_back(a);
  in.trials.push_back(Walker(1, 0.9, 29.0, {6.0, 15.0}));

  ActuatorPicture act;
  act.title = "tongue_matrix";
  act.actuators.push_back({0, 0});
  act.actuator_names.push_back("c");
  const char* dirs[] = {"N", "NE", "E", "SE", "S", "SW", "W", "NW"};
  for (int ring = 1; ring <= 2; ++ring)
    for (int k = 0; k < 8; ++k) {
      const double angle = M_PI / 2 - k * M_PI / 4;
      act.actuators.push_back({5.0 * ring * std::cos(angle), 5.0 * ring * std::sin(angle)});
      act.actuator_names.push_back(dirs[k] + std::to_string(ring));
    }
  ActuatorPicture::Code front{"S-front-near", std::vector<double>(17, 0.0), 1.3};
  front.intensity[1] = front.intensity[9] = 1.0;  // N1, N2
  ActuatorPicture::Code left{"M-left-far", std::vector<double>(17, 0.0), 1.4};
  left.intensity[7] = 0.4;   // W1
  left.intensity[15] = 0.6;  // W2
  act.codes = {front, left};
  in.actuators = act;
  in.summary = TrialSummary::Of(in.trials);
  in.results["summary"] = in.summary->ToJson();  // as results.json has it
  return in;
}

TEST(TrialReport, ShowsMapTimelinesFramesActuatorsAndWalkers) {
  const ReportInput in = Example();
  const std::string html = RenderTrialReport(in);
  ASSERT_EQ(html.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_NE(html.find("</html>"), std::string::npos);
  EXPECT_EQ(html.find("<script"), std::string::npos);
  EXPECT_EQ(html.find("http://www.w3.org/2000/svg\"", 0) != std::string::npos, true);
  EXPECT_EQ(Count(html, "src=\"http"), 0u) << "no external resources";

  // The map: one polyline per walker, decimated; the collision and the fall marks.
  const std::string map = Between(html, "<svg class=\"map\"", "</svg>");
  ASSERT_FALSE(map.empty());
  const auto walkers = Tags(map, "polyline", "class=\"walker\"");
  ASSERT_EQ(walkers.size(), 2u);
  for (const auto& tag : walkers) {
    const size_t points = Count(tag, ",");
    EXPECT_GT(points, 40u) << tag.substr(0, 80);
    EXPECT_LE(points, 301u) << "decimated from ~1800 samples";
  }
  EXPECT_EQ(Count(map, "class=\"col\""), 2u) << "one collision mark + its legend entry";
  EXPECT_EQ(Count(map, "class=\"fall\""), 2u) << "one fall mark + its legend entry";
  EXPECT_EQ(Count(map, "class=\"near\""), 3u) << "two near misses + the legend";
  EXPECT_NE(map.find("class=\"win\""), std::string::npos) << "left side has windows";
  EXPECT_NE(map.find("stairs down"), std::string::npos);
  EXPECT_EQ(Tags(map, "rect", "class=\"obst head\"").size(), 2u) << "the sign + the legend";
  EXPECT_EQ(Tags(map, "polyline", "class=\"person\"").size(), 1u);

  // Names from user files are escaped, everywhere.
  EXPECT_NE(html.find("&lt;box&amp;1&gt;"), std::string::npos);
  EXPECT_EQ(html.find("<box&1>"), std::string::npos);

  // Timelines with code labels, and the speed chart.
  EXPECT_EQ(Count(html, "<svg class=\"timeline\""), 2u);
  EXPECT_NE(html.find(">S-front-far</text>"), std::string::npos);
  EXPECT_NE(html.find("S-left-near"), std::string::npos);
  EXPECT_EQ(Tags(html, "polyline", "class=\"speedline\"").size(), 2u);

  // The snapshot is a PNG, downscaled to 320 px wide, with its time and warning.
  const std::string kUri = "data:image/png;base64,";
  const size_t at = html.find(kUri);
  ASSERT_NE(at, std::string::npos);
  const size_t from = at + kUri.size();
  const cv::Mat png =
      cv::imdecode(DecodeBase64(html.substr(from, html.find('"', from) - from)), cv::IMREAD_COLOR);
  ASSERT_FALSE(png.empty());
  EXPECT_EQ(png.cols, 320);
  EXPECT_EQ(png.rows, 240);
  EXPECT_NE(html.find("t = 12.50 s \u00b7 stationary front near, 0.93 m"), std::string::npos);

  // Actuator patterns: both codes with their durations.
  EXPECT_NE(html.find("<b>S-front-near</b><br>1.30 s"), std::string::npos);
  EXPECT_NE(html.find("<b>M-left-far</b><br>1.40 s"), std::string::npos);
  EXPECT_EQ(Tags(html, "circle", "class=\"act on\"").size(), 4u);

  // The typed summary: every metric with its interval, at the file's digits.
  const std::string summary = Between(html, "<table class=\"summary\"", "</table>");
  const TrialSummary r = in.summary->Rounded();
  EXPECT_NE(summary.find("walking speed</td><td>" + Fmt(r.walking_speed.mean, 2) + "</td><td>" +
                         Fmt(r.walking_speed.lo, 2) + " \u2013 " + Fmt(r.walking_speed.hi, 2) +
                         "</td><td class=\"l\">m/s</td>"),
            std::string::npos)
      << summary;
  EXPECT_NE(summary.find("falls</td><td>0.50</td><td>0.00 \u2013 6.85</td>"), std::string::npos)
      << "1 fall of 2 walkers\n"
      << summary;
  EXPECT_NE(summary.find("reached goal</td><td>50</td><td>9 \u2013 91</td>"), std::string::npos)
      << summary;
  // The metrics without a row of their own, by name, as results.json lists them.
  EXPECT_LT(summary.find(">head_collisions<"), summary.find(">path_efficiency<"));
  EXPECT_LT(summary.find(">path_efficiency<"), summary.find(">warnings_sent<"));
  EXPECT_NE(summary.find(">head_collisions</td><td>0.500</td>"), std::string::npos) << summary;
  // The summary is not repeated among the run details.
  EXPECT_EQ(html.find("summary.collisions"), std::string::npos);
  EXPECT_NE(html.find("plane_segmentation"), std::string::npos);

  // The per-walker table.
  const std::string table = Between(html, "<table class=\"walkers\"", "</table>");
  EXPECT_EQ(Count(table, "<tr"), 3u);
  EXPECT_NE(table.find("<td>1000</td>"), std::string::npos);
  EXPECT_NE(table.find("<td>1001</td>"), std::string::npos);
  // How each trial ended: the first walker fell, the second reached the goal.
  EXPECT_NE(table.find("<td>1 (1)</td><td>1</td><td>1</td><td class=\"l\">fell</td>"),
            std::string::npos)
      << table;
  EXPECT_NE(table.find("<td>0 (0)</td><td>0</td><td>1</td><td class=\"l\">reached goal</td>"),
            std::string::npos);

  EXPECT_LT(html.size(), 400u * 1024) << "modest size";

  // WriteTrialReport writes the same page.
  const std::string path = test::TempDir("trial_report") + "/report.html";
  WriteTrialReport(in, path);
  std::ifstream f(path, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  EXPECT_EQ(ss.str(), html);
}

TEST(TrialReport, SummaryShowsCompletionWithIntervalsAndWhyWalkersTurnedBack) {
  ReportInput in = Example();
  TrialRecord back = in.trials[1];
  back.metrics.reached_goal = false;
  back.metrics.turned_back = true;
  back.events.push_back({40.0, Type::kTurnedBack, 0, 24.1, 0,
                         "8 blind side-steps without getting forward (at stairs down)"});
  in.trials.push_back(back);
  in.summary = TrialSummary::Of(in.trials);  // 1 fell, 1 reached the goal, 1 turned back
  const std::string html = RenderTrialReport(in);
  const std::string summary = Between(html, "<table class=\"summary\"", "</table>");
  // 1 of 3: 33 %, Wilson [6, 79].
  for (const char* row :
       {"reached goal</td><td>33</td><td>6 \u2013 79</td>", "turned back</td><td>33</td>",
        "fell</td><td>33</td>", "timed out</td><td>0</td><td>0 \u2013 56</td>"})
    EXPECT_NE(summary.find(row), std::string::npos) << row << "\n" << summary;
  EXPECT_NE(summary.find("% of walkers (1 of 3), Wilson"), std::string::npos) << summary;
  EXPECT_NE(
      html.find(
          "<li>1 turned back: 8 blind side-steps without getting forward (at stairs down)</li>"),
      std::string::npos)
      << html;
  EXPECT_NE(html.find("<li>1 fell: stepped into an unwarned stairs at y 24 m</li>"),
            std::string::npos);
  const std::string table = Between(html, "<table class=\"walkers\"", "</table>");
  EXPECT_NE(
      table.find(
          "title=\"8 blind side-steps without getting forward (at stairs down)\">turned back</td>"),
      std::string::npos)
      << table;
}

TEST(TrialReport, EmptyInputStillRenders) {
  ReportInput in;
  in.results = nlohmann::json::parse(R"({"summary": {"falls": 3}, "timing": [1, "x"]})");
  in.actuators = ActuatorPicture{};
  const std::string html = RenderTrialReport(in);
  EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_NE(html.find("<svg class=\"map\""), std::string::npos);
  EXPECT_NE(html.find("No trials."), std::string::npos);
  // An untyped summary block is not guessed at: the report shows the typed summary only.
  EXPECT_NE(html.find("No summary in the results."), std::string::npos);
  EXPECT_EQ(html.find(">falls<"), std::string::npos);
  EXPECT_EQ(Count(html, "class=\"walker\" stroke"), 1u) << "only the legend";
}

}  // namespace
}  // namespace etasim
