// The typed comparison of `etasim encodings compare` (sim/study/encoding_comparison.h): its one
// ToJson() (compare.json) and the table and page drawn from the typed result, not from JSON.
#include "sim/study/encoding_comparison.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace etasim {
namespace {

// `reached` of 10 walkers reached the goal, the others turned back at the stairs; walker i has
// i % 3 collisions and walks at 0.4 + 0.01 i (+ `faster`) m/s.
std::vector<TrialRecord> Walkers(int reached, double faster) {
  std::vector<TrialRecord> v;
  for (int i = 0; i < 10; ++i) {
    TrialRecord r;
    r.metrics.reached_goal = i < reached;
    r.metrics.turned_back = i >= reached;
    if (r.metrics.turned_back)
      r.events.push_back({10.0, TrialEvent::Type::kTurnedBack, 0, 24.1, 0, "stairs ahead"});
    r.metrics.collisions = i % 3;
    r.metrics.walking_speed = 0.4 + 0.01 * i + faster;
    r.metrics.time = 60;
    v.push_back(r);
  }
  return v;
}

// A comparison of "none" (all reached the goal) against the tongue (6 of 10), made by hand the
// way CompareEncodings() makes it (no trials run here).
EncodingComparisonResult Example() {
  EncodingComparisonResult c;
  c.scenario = "corridor";
  c.walkers = 10;
  c.profile = "trained_vi_user";
  c.seed = 7;
  c.detector = "plane_segmentation";
  const auto none = Walkers(10, 0), tongue = Walkers(6, 0.05);
  ComparisonArm a;
  a.name = "none";
  a.trial = ComparisonArm::Trial{TrialSummary::Of(none), nullptr, "", "", 10.0, std::nullopt};
  ComparisonArm b;
  b.prediction = PredictEncoding("tongue_matrix");
  b.name = b.prediction->name;
  b.trial = ComparisonArm::Trial{TrialSummary::Of(tongue),
                                 {{"sensor", "kinect_v1"}, {"detector", "plane_segmentation"}},
                                 "kinect_v1",
                                 "plane_segmentation",
                                 8.0,
                                 std::nullopt};
  c.completion_warning =
      CompletionWarning({{a.name, a.trial->summary}, {b.name, b.trial->summary}});
  EncodingComparisonResult::Paired p{"none", "tongue_matrix", {}};
  auto diff = [&](auto value) {
    std::vector<double> va, vb;
    for (size_t i = 0; i < none.size(); ++i)
      va.push_back(value(none[i].metrics)), vb.push_back(value(tongue[i].metrics));
    return PairedT(va, vb);
  };
  for (const char* key :
       {"collisions", "head_collisions", "falls", "near_misses", "walking_speed", "ppws", "time"})
    for (const auto& m : TrialSummary::Metrics())
      if (std::string(key) == m.name) p.differences.push_back(diff(m.value));
  c.paired.push_back(p);
  c.arms = {a, b};
  return c;
}

TEST(EncodingComparison, ToJsonIsCompareJsonWithTypedSummaries) {
  const EncodingComparisonResult c = Example();
  const nlohmann::json j = c.ToJson();
  for (const char* key : {"scenario", "walkers", "profile", "seed", "detector", "encodings",
                          "paired", "completion_warning"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_FALSE(j.contains("device")) << "no --device given";
  ASSERT_EQ(j["encodings"].size(), 2u);
  // "none": no prediction, its trials with a null device.
  const auto& none = j["encodings"][0];
  EXPECT_EQ(none["name"], "none");
  EXPECT_EQ(none["modality"], "none");
  EXPECT_FALSE(none.contains("codes"));
  EXPECT_TRUE(none["trial"]["device"].is_null());
  // Each arm's summary is TrialSummary::ToJson(), and reads back as the same typed summary.
  const auto& tongue = j["encodings"][1];
  EXPECT_EQ(tongue["trial"]["summary"], c.arms[1].trial->summary.ToJson());
  EXPECT_EQ(TrialSummary::FromJson(tongue["trial"]["summary"], "compare.json").ToJson(),
            tongue["trial"]["summary"]);
  EXPECT_EQ(tongue["codes"].size(), 30u);
  EXPECT_EQ(tongue["confusion"]["trained"].size(), 30u);
  EXPECT_EQ(tongue["trial"]["device"]["sensor"], "kinect_v1");
  // The paired differences, b - a, with their interval and test.
  const auto& p = j["paired"][0];
  EXPECT_EQ(p["a"], "none");
  EXPECT_EQ(p["b"], "tongue_matrix");
  for (const char* key :
       {"collisions", "head_collisions", "falls", "near_misses", "walking_speed", "ppws", "time"})
    for (const char* f : {"mean", "ci95", "t", "p", "dof", "n"})
      EXPECT_TRUE(p[key].contains(f)) << key << "." << f;
  EXPECT_DOUBLE_EQ(p["walking_speed"]["mean"].get<double>(), 0.05);
  EXPECT_EQ(p["walking_speed"]["n"], 10);
  EXPECT_NE(j["completion_warning"].get<std::string>().find("reached goal: none 100%"),
            std::string::npos)
      << j["completion_warning"];
}

TEST(EncodingComparison, TableShowsCompletionRowsPairedDifferencesAndTheWarning) {
  const std::string t = Example().Table();
  // The completion rows, one per outcome, each arm's proportion with its Wilson interval.
  // (Columns: the label in 30, each arm in 22, right-aligned.)
  for (const char* row : {"\nreached goal                           100% [72, 100]"
                          "           60% [31, 83]\n",
                          "\nturned back                                0% [0, 28]"
                          "           40% [17, 69]\n",
                          "\nfell                                       0% [0, 28]"
                          "             0% [0, 28]\n",
                          "\ntimed out                                  0% [0, 28]"
                          "             0% [0, 28]\n"})
    EXPECT_NE(t.find(row), std::string::npos) << row << "\n" << t;
  EXPECT_NE(t.find("closed loop: corridor, 10 walkers"), std::string::npos) << t;
  EXPECT_NE(t.find("kinect_v1+plane_segmen"), std::string::npos) << "22 columns\n" << t;
  EXPECT_NE(t.find("tongue_matrix: 4 turned back: stairs ahead\n"), std::string::npos) << t;
  EXPECT_NE(t.find("paired, same walkers: tongue_matrix - none collisions +0.00 [+0.00, +0.00] "
                   "p = 1.000, speed +0.050 m/s"),
            std::string::npos)
      << t;
  EXPECT_NE(t.find("\nwarning: the arms differ in completion"), std::string::npos) << t;
  // The prediction rows: "-" for the arm without a device.
  EXPECT_NE(
      t.find("codes on actuators                                  -               30 on 25\n"),
      std::string::npos)
      << t;
  // Completion comes before the metrics it qualifies.
  EXPECT_LT(t.find("timed out"), t.find("collisions /walker"));
}

TEST(EncodingComparison, HtmlIsDrawnFromTheTypedResult) {
  const std::string h = RenderComparisonHtml(Example());
  EXPECT_NE(h.find("<td class=l>reached goal (% of walkers, Wilson 95%)</td><td>100% [72, "
                   "100]</td><td>60% [31, 83]</td>"),
            std::string::npos)
      << h;
  EXPECT_NE(h.find("<td class=l>modality</td><td>\u2013</td><td>electrotactile</td>"),
            std::string::npos);
  EXPECT_NE(h.find("<p style=\"color:#b00\"><b>warning: the arms differ"), std::string::npos);
  EXPECT_NE(h.find("<p>tongue_matrix: 4 turned back: stairs ahead</p>"), std::string::npos);
  EXPECT_NE(h.find("<td class=l>none</td><td class=l>tongue_matrix</td><td>0.00 [0.00, 0.00], "
                   "p = 1.000</td>"),
            std::string::npos)
      << h;
  EXPECT_NE(h.find("<h2>tongue_matrix: predicted confusion, trained user</h2>"), std::string::npos);
}

}  // namespace
}  // namespace etasim
