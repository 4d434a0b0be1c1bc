// `etasim calibrate` (sim/study/calibrate_fit.h): the optimiser, the recovery of a known parameter,
// the fit / held-out split that cannot be crossed, and calibration.yaml read back strictly.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "sim/study/calibrate_figures.h"
#include "sim/study/calibrate_file.h"
#include "sim/study/calibrate_fit.h"
#include "sim/study/nelder_mead.h"
#include "sim/study/trial_replication.h"
#include "test_support.h"
#include "trials/free_parameters.h"
#include "trials/walker_profile.h"

namespace etasim {
namespace {

TEST(NelderMead, FindsTheMinimumOfAQuadraticValley) {
  int calls = 0;
  auto f = [&](const std::vector<double>& x) {
    ++calls;
    const double a = x[0] - 0.3, b = x[1] + 0.5;
    return a * a + 10 * b * b + 2 * a * b;  // tilted: the axes are not its principal directions
  };
  NelderMeadOptions o;
  o.max_evaluations = 200;
  o.tolerance = 1e-4;
  const auto r = MinimiseNelderMead(f, {0.9, 0.9}, {-1, -1}, {1, 1}, o);
  EXPECT_NEAR(r.x[0], 0.3, 2e-3);
  EXPECT_NEAR(r.x[1], -0.5, 2e-3);
  EXPECT_LT(r.f, 1e-5);
  EXPECT_EQ(r.evaluations, calls);  // each point once
  EXPECT_LE(r.evaluations, 200 + 3);
}

TEST(NelderMead, StaysInTheBoxWhenTheMinimumIsOutside) {
  auto f = [](const std::vector<double>& x) { return (x[0] - 2) * (x[0] - 2); };
  NelderMeadOptions o;
  o.max_evaluations = 60;
  o.tolerance = 1e-4;
  const auto r = MinimiseNelderMead(f, {0.2}, {0}, {1}, o);
  EXPECT_NEAR(r.x[0], 1.0, 1e-3);
}

TEST(NelderMead, KeepsToItsBudget) {
  int calls = 0;
  auto f = [&](const std::vector<double>& x) {
    ++calls;
    return std::cos(7 * x[0]) + x[1] * x[1];
  };
  NelderMeadOptions o;
  o.max_evaluations = 12;
  o.tolerance = 0;
  MinimiseNelderMead(f, {0.5, 0.5}, {0, -1}, {1, 1}, o);
  EXPECT_LE(calls, 12 + 3);  // an iteration started under the budget may finish (d + 1 points)
}

TEST(Calibrate, RecoversAKnownDecelerationFromTheSpeedItProduces) {
  // The "paper": the cane speed that comfortable_decel 0.25 gives 2 walkers on seed 003's empty
  // path. Fitting from 0.6 must find 0.25 again (the same walkers' seeds every evaluation).
  TrialReplicationOptions truth;
  truth.walkers = 2;
  truth.calibration = {{"comfortable_decel", 0.25}};
  const auto summary = RunReplicationArm("seed003_cane_0", truth, nullptr);
  const double speed = summary["walking_speed"]["mean"].get<double>();
  SeedFigure fake;
  fake.set = "fake";
  fake.name = "cane speed";
  fake.arm = "seed003_cane_0";
  fake.pointer = "/arms/seed003_cane_0/walking_speed";
  fake.paper_lo = fake.paper_hi = speed;
  fake.scale = 0.01;
  NelderMeadOptions search;
  search.max_evaluations = 25;
  search.tolerance = 0.002;
  int lines = 0;
  const CalibrationFit fit = FitFreeParameters({fake}, {{"comfortable_decel", 0.6}}, 2, search,
                                               [&](const std::string&) { ++lines; });
  EXPECT_NEAR(fit.fitted.at("comfortable_decel"), 0.25, 0.03);
  EXPECT_LT(fit.loss, 0.05);
  EXPECT_GT(fit.start_loss, 1.0);     // 0.6 walks visibly faster: the target was not trivial
  EXPECT_EQ(lines, fit.evaluations);  // progress: one line per evaluation
  EXPECT_LE(fit.evaluations, 25 + 2);
}

TEST(Calibrate, RefusesAHeldOutSetWithOneLine) {
  CalibrateOptions o;
  o.fit = {"seed003_table4", "seed002_table7"};
  const std::string msg = InputErrorOf([&] { o.Validate(); });
  EXPECT_TRUE(Contains(msg, "--fit: seed002_table7: is a held-out test set"));
  std::string out;
  EXPECT_EQ(test::RunEtasim("calibrate --fit seed000_s4_6", &out), 2);
  EXPECT_TRUE(Contains(out, "seed000_s4_6: is a held-out test set"));
  EXPECT_EQ(std::count(out.begin(), out.end(), '\n'), 1) << out;
}

TEST(Calibrate, FitAndHeldOutSetsAreDisjointByConstruction) {
  const auto fit = FitSetIds(), held = HeldOutSetIds();
  ASSERT_FALSE(fit.empty());
  ASSERT_FALSE(held.empty());
  for (const auto& h : held) EXPECT_EQ(std::count(fit.begin(), fit.end(), h), 0) << h;
  // No arm predicts a figure of both kinds: a value fitted on an arm is never tested on it.
  std::set<std::string> fit_arms, held_arms;
  const auto arms = ReplicationArmIds();
  for (const auto& set : FigureSets())
    for (const auto& f : FiguresOf(set.id)) {
      if (!f.arm.empty()) {
        EXPECT_EQ(std::count(arms.begin(), arms.end(), f.arm), 1) << f.arm;
        (set.held_out ? held_arms : fit_arms).insert(f.arm);
      }
      EXPECT_TRUE(f.paper_lo <= f.paper_hi && f.scale > 0) << f.name;
    }
  for (const auto& a : held_arms) EXPECT_EQ(fit_arms.count(a), 0u) << a;
  // Whatever the --fit list, the loss holds fit figures only.
  CalibrateOptions o;
  o.device_arms = true;
  for (const auto& f : LossFigures(o)) EXPECT_EQ(std::count(fit.begin(), fit.end(), f.set), 1);
  // Default: the arms without a device only (seed 003's cane, seed 004's walker and cane).
  o.device_arms = false;
  for (const auto& f : LossFigures(o)) EXPECT_FALSE(ReplicationArmWearsDevice(f.arm)) << f.arm;
  EXPECT_EQ(LossFigures(o).size(), 7u);
}

TEST(Calibrate, FileRoundTripsThroughTheStrictLoader) {
  Calibration c;
  c.values = {{"comfortable_decel", 0.271}, {"veer", 0.33}};
  c.fitted_on = {"seed003_table4", "seed004_table2"};
  c.walkers = 4;
  c.loss = 12.5;
  const Calibration back = ParseCalibration(CalibrationYaml(c), "calibration.yaml");
  EXPECT_EQ(back.values, c.values);
  EXPECT_EQ(back.fitted_on, c.fitted_on);
  EXPECT_EQ(back.walkers, 4);
  EXPECT_DOUBLE_EQ(back.loss, 12.5);

  const std::string head = "fitted_on: \"seed003_table4\"\nparameters:\n";
  auto error = [](const std::string& text) {
    return InputErrorOf([&] { ParseCalibration(text, "c.yaml"); });
  };
  EXPECT_TRUE(Contains(error(head + "  veer: 0.3\nextra: 1\n"), "extra"));
  EXPECT_TRUE(Contains(error(head + "  scan_time: 2\n"), "scan_time: is not a free parameter"));
  EXPECT_TRUE(Contains(error(head + "  veer: 3\n"), "veer"));
  EXPECT_TRUE(Contains(error("fitted_on: \"seed003_table4\"\nparameters: {}\n"),
                       "parameters: missing or empty"));
  EXPECT_TRUE(Contains(error("fitted_on: \"seed002_table7\"\nparameters:\n  veer: 0.3\n"),
                       "seed002_table7: is a held-out test set"));
  for (const auto& msg : {error(head + "  veer: 3\n"), error(head + "  scan_time: 2\n")})
    EXPECT_TRUE(Contains(msg, "c.yaml")) << msg;
}

TEST(FreeParameters, EachIsOneValueSharedByItsProfilesAndWithinItsRange) {
  for (const auto& p : FreeParameters()) {
    ASSERT_FALSE(p.profiles.empty()) << p.key;
    const double v = LoadWalkerProfile(p.profiles.front()).*p.member;
    EXPECT_TRUE(v >= p.lo && v <= p.hi) << p.key << " = " << v;
    for (const auto& name : p.profiles)
      EXPECT_EQ(LoadWalkerProfile(name).*p.member, v) << p.key << " in " << name;
    const auto fit_sets = FitSetIds();
    ASSERT_FALSE(p.fitted_on.empty()) << p.key;
    for (const auto& set : p.fitted_on)
      EXPECT_EQ(std::count(fit_sets.begin(), fit_sets.end(), set), 1) << p.key << ": " << set;
  }
  // A calibration sets the profiles listed and leaves the others: the sighted walker keeps
  // its line (veer 0) whatever the fit says.
  WalkerProfile sighted = LoadWalkerProfile("sighted"), cane = LoadWalkerProfile("vi_cane_only");
  ApplyProfileValues({{"veer", 0.4}}, &sighted, "test");
  ApplyProfileValues({{"veer", 0.4}}, &cane, "test");
  EXPECT_EQ(sighted.veer, 0.0);
  EXPECT_EQ(cane.veer, 0.4);
}

}  // namespace
}  // namespace etasim
