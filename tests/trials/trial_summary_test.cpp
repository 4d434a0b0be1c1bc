// The completion rows every comparison table shows (issue 13): how trials ended, with Wilson
// intervals, why walkers turned back, and the warning when arms did not complete alike.

#include "trials/trial_summary.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "test_support.h"

namespace etasim {
namespace {

TrialRecord Ended(TrialOutcomeKind k, const std::string& why = "") {
  TrialRecord r;
  switch (k) {
    case TrialOutcomeKind::kReachedGoal:
      r.metrics.reached_goal = true;
      break;
    case TrialOutcomeKind::kTurnedBack:
      r.metrics.turned_back = true;
      r.events.push_back({10.0, TrialEvent::Type::kTurnedBack, 0, 24.1, 0, why});
      break;
    case TrialOutcomeKind::kFell:
      r.metrics.falls = 1;
      r.events.push_back({30.0, TrialEvent::Type::kFall, 0, 24.2, 0, "drop"});
      break;
    case TrialOutcomeKind::kTimedOut:
      r.events.push_back({100.0, TrialEvent::Type::kWarningPerceived, 0, 20, 0, "head"});
      r.path.push_back({119.5, 0.1, 20.2, 0, 0});
      r.events.push_back({120.0, TrialEvent::Type::kTimeout, 0, 20.2, 0, ""});
      break;
  }
  return r;
}

// `reached` of 10 walkers reached the goal, the others turned back at the stairs.
TrialSummary Arm(int reached) {
  std::vector<TrialRecord> v;
  for (int i = 0; i < 10; ++i)
    v.push_back(i < reached ? Ended(TrialOutcomeKind::kReachedGoal)
                            : Ended(TrialOutcomeKind::kTurnedBack, "stairs"));
  return TrialSummary::Of(v);
}

TEST(TrialSummaryTest, TypedFiguresAreTheJsonOnesAndUnknownNamesAreNone) {
  std::vector<TrialRecord> v;
  for (int i = 0; i < 4; ++i) {
    TrialRecord r = Ended(i < 3 ? TrialOutcomeKind::kReachedGoal : TrialOutcomeKind::kFell);
    r.metrics.collisions = i;
    r.metrics.walking_speed = 0.5 + 0.1 * i;
    v.push_back(r);
  }
  const TrialSummary s = TrialSummary::Of(v);
  const nlohmann::json j = s.ToJson();
  EXPECT_EQ(j, SummaryJson(v));
  EXPECT_DOUBLE_EQ(*s.Figure("collisions.mean"), 1.5);
  EXPECT_EQ(*s.Figure("collisions.n"), 4);
  EXPECT_NEAR(*s.Figure("walking_speed.ci95_hi"), j["walking_speed"]["ci95"][1].get<double>(),
              1e-4);
  EXPECT_NEAR(*s.Figure("collisions.sd"), j["collisions"]["sd"].get<double>(), 1e-4);
  EXPECT_DOUBLE_EQ(*s.Figure("reached_goal"), 0.75);
  EXPECT_DOUBLE_EQ(*s.Figure("fell.count"), 1);
  EXPECT_NEAR(*s.Figure("reached_goal.ci95_lo"),
              j["completion"]["reached_goal"]["ci95"][0].get<double>(), 1e-4);
  EXPECT_FALSE(s.Figure("collision.mean"));
  EXPECT_FALSE(s.Figure("collisions.median"));
  EXPECT_FALSE(s.Figure("collisions"));  // a metric needs its statistic
  // Every listed name resolves.
  for (const auto& name : TrialSummary::FigureNames()) EXPECT_TRUE(s.Figure(name)) << name;
  // Rounded() holds the file's numbers exactly, and rounding them again changes nothing.
  const TrialSummary r = s.Rounded();
  EXPECT_EQ(r.walking_speed.hi, j["walking_speed"]["ci95"][1].get<double>());
  EXPECT_EQ(r.collisions.sd, j["collisions"]["sd"].get<double>());
  EXPECT_EQ(r.Completion(TrialOutcomeKind::kReachedGoal).lo,
            j["completion"]["reached_goal"]["ci95"][0].get<double>());
  EXPECT_EQ(r.ToJson(), j);
}

// Four walkers of every kind of ending, with spread in every metric.
std::vector<TrialRecord> Mixed() {
  std::vector<TrialRecord> v;
  const TrialOutcomeKind kinds[] = {TrialOutcomeKind::kReachedGoal, TrialOutcomeKind::kTurnedBack,
                                    TrialOutcomeKind::kFell, TrialOutcomeKind::kTimedOut,
                                    TrialOutcomeKind::kReachedGoal};
  for (int i = 0; i < 5; ++i) {
    TrialRecord r = Ended(kinds[i], "no way round");
    r.metrics.collisions = i % 3;
    r.metrics.walking_speed = 0.4 + 0.123457 * i;
    r.metrics.ppws = 70 + 3.33333 * i;
    r.metrics.time = 30 + 1.0 / 7 * i;
    r.metrics.path_efficiency = 0.9 - 0.0123456 * i;
    v.push_back(r);
  }
  return v;
}

TEST(TrialSummaryTest, FromJsonIsTheInverseOfToJson) {
  const TrialSummary s = TrialSummary::Of(Mixed());
  const nlohmann::json j = s.ToJson();
  // Through the file's text too: what a reader of results.json gets.
  const TrialSummary back = TrialSummary::FromJson(nlohmann::json::parse(j.dump(2)), "r.json");
  EXPECT_EQ(back.ToJson(), j);
  EXPECT_EQ(back.ToJson().dump(2), j.dump(2));
  // The typed figures are the file's, i.e. the rounded summary's.
  EXPECT_EQ(back.walking_speed.mean, s.Rounded().walking_speed.mean);
  EXPECT_EQ(back.ppws.hi, s.Rounded().ppws.hi);
  EXPECT_EQ(back.Completion(TrialOutcomeKind::kFell).successes, 1);
  EXPECT_EQ(back.Completion(TrialOutcomeKind::kReachedGoal).n, 5);
  ASSERT_EQ(back.not_reached.size(), 3u);
  EXPECT_EQ(NotReachedLines(back), NotReachedLines(s));
}

TEST(TrialSummaryTest, FromJsonRejectsAWrongOrMissingFieldInOneLine) {
  const nlohmann::json good = TrialSummary::Of(Mixed()).ToJson();
  auto error = [](const nlohmann::json& j) {
    return InputErrorOf([&] { (void)TrialSummary::FromJson(j, "out/results.json"); });
  };
  nlohmann::json j = good;
  j["collisions"]["mean"] = "0.5";
  EXPECT_EQ(error(j), "out/results.json: summary.collisions.mean: \"0.5\" is not a number");
  j = good;
  j["completion"]["fell"]["count"] = 1.5;
  EXPECT_EQ(error(j),
            "out/results.json: summary.completion.fell.count: 1.5 is not a whole number >= 0");
  j = good;
  j["walking_speed"]["ci95"] = {0.5};
  EXPECT_EQ(error(j), "out/results.json: summary.walking_speed.ci95: [0.5] is not [lo, hi]");
  j = good;
  j.erase("ppws");
  EXPECT_EQ(error(j), "out/results.json: summary.ppws: missing");
  j = good;
  j["speed"] = 1;
  EXPECT_NE(error(j).find("summary.speed: unknown key (allowed: collisions, "), std::string::npos);
  j = good;
  j["completion"]["not_reached"][0]["outcome"] = "reached_goal";
  EXPECT_NE(error(j).find("not_reached[0].outcome: \"reached_goal\" is not one of"),
            std::string::npos);
  j = good;
  j["reached_goal"] = 0.9;
  EXPECT_NE(error(j).find("summary.reached_goal: 0.9 is not summary.completion.reached_goal"),
            std::string::npos);
  EXPECT_EQ(error(nlohmann::json::array()), "out/results.json: summary: [] is not an object");
}

TEST(TrialSummaryTest, CompletionCountsEveryOutcomeWithItsWilsonInterval) {
  std::vector<TrialRecord> v;
  for (int i = 0; i < 5; ++i) v.push_back(Ended(TrialOutcomeKind::kReachedGoal));
  for (int i = 0; i < 3; ++i)
    v.push_back(Ended(TrialOutcomeKind::kTurnedBack, "8 blind side-steps (at stairs down)"));
  v.push_back(Ended(TrialOutcomeKind::kTurnedBack, "3 scans found no way round"));
  v.push_back(Ended(TrialOutcomeKind::kFell));
  v.push_back(Ended(TrialOutcomeKind::kTimedOut));
  v.push_back(Ended(TrialOutcomeKind::kTurnedBack));  // an old record: no reason in its event
  const nlohmann::json s = SummaryJson(v);
  const nlohmann::json& c = s["completion"];
  EXPECT_EQ(c["reached_goal"]["count"], 5);
  EXPECT_EQ(c["reached_goal"]["n"], 12);
  EXPECT_EQ(c["turned_back"]["count"], 5);
  EXPECT_EQ(c["fell"]["count"], 1);
  EXPECT_EQ(c["timed_out"]["count"], 1);
  // 5 of 12: Wilson [0.1933, 0.6805] (centre 0.4456, half 0.2436).
  EXPECT_NEAR(c["reached_goal"]["fraction"].get<double>(), 0.4167, 1e-4);
  EXPECT_NEAR(c["reached_goal"]["ci95"][0].get<double>(), 0.1933, 2e-4);
  EXPECT_NEAR(c["reached_goal"]["ci95"][1].get<double>(), 0.6805, 2e-4);
  // The plain fractions of the results.json contract stay.
  EXPECT_DOUBLE_EQ(s["reached_goal"].get<double>(), c["reached_goal"]["fraction"].get<double>());
  EXPECT_DOUBLE_EQ(s["turned_back"].get<double>(), c["turned_back"]["fraction"].get<double>());
  // Why the others did not reach the goal, most walkers first.
  ASSERT_EQ(c["not_reached"].size(), 5u);
  EXPECT_EQ(c["not_reached"][0]["outcome"], "turned_back");
  EXPECT_EQ(c["not_reached"][0]["reason"], "8 blind side-steps (at stairs down)");
  EXPECT_EQ(c["not_reached"][0]["walkers"], 3);
  const std::vector<std::string> lines = NotReachedLines(TrialSummary::FromJson(s, "test"));
  ASSERT_EQ(lines.size(), 5u);
  EXPECT_EQ(lines[0], "3 turned back: 8 blind side-steps (at stairs down)");
  auto has = [&](const std::string& line) {
    return std::find(lines.begin(), lines.end(), line) != lines.end();
  };
  EXPECT_TRUE(has("1 turned back: 3 scans found no way round"));
  EXPECT_TRUE(has("1 turned back: no reason recorded"));
  EXPECT_TRUE(has("1 fell: stepped into an unwarned drop at y 24 m"));
  EXPECT_TRUE(has("1 timed out: standing at y 20 m at the time limit, last code perceived 'head'"));
  EXPECT_EQ(
      ProportionText(TrialSummary::FromJson(s, "test").Completion(TrialOutcomeKind::kReachedGoal)),
      "42% [19, 68]");
  // The typed summary reads the same lines and text.
  const TrialSummary typed = TrialSummary::Of(v);
  EXPECT_EQ(NotReachedLines(typed), lines);
  EXPECT_EQ(ProportionText(typed.Completion(TrialOutcomeKind::kReachedGoal)), "42% [19, 68]");
  EXPECT_EQ(TrialJson(v[9])["outcome"], "fell");
  EXPECT_EQ(TrialJson(v[10])["outcome"], "timed_out");
}

TEST(TrialSummaryTest, WarnsWhenArmsDifferInCompletionByMoreThanTenPoints) {
  // 10 of 10 vs 9 of 10: 10 points, within the tolerance; vs 8 of 10: a warning naming both.
  EXPECT_EQ(CompletionWarning({{"tongue", Arm(10)}, {"belt", Arm(9)}}), "");
  const std::string w = CompletionWarning({{"tongue", Arm(10)}, {"belt", Arm(8)}});
  EXPECT_NE(w.find("warning:"), std::string::npos) << w;
  EXPECT_NE(w.find("reached goal: tongue 100% [72, 100] belt 80% [49, 94]"), std::string::npos)
      << w;
  EXPECT_NE(w.find("turned back: tongue 0% [0, 28] belt 20% [6, 51]"), std::string::npos) << w;
  // The default scenario's case of issue 13: every belt walker turned back.
  EXPECT_NE(CompletionWarning({{"tongue", Arm(10)}, {"belt", Arm(0)}, {"none", Arm(10)}})
                .find("belt 0% [0, 28]"),
            std::string::npos);
  EXPECT_EQ(CompletionWarning({{"only", Arm(0)}}), "");  // nothing to compare with
}

}  // namespace
}  // namespace etasim
