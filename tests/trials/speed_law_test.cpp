// The walking-speed law (trials/speed_law.h): the stopping speed against its closed form, and the
// walker it drives: a short preview walks slower than a long one, a device's range makes a cane
// user faster, a warning costs speed and its clearing gives it back; the two-point touch cane's
// preview loses the step walked since the tip last crossed the walking line, and walking's
// dual-task cost lengthens its latency.
#include "trials/speed_law.h"

#include <gtest/gtest.h>

#include <cmath>

#include "scenes/person.h"
#include "scenes/scenario_loader.h"
#include "trials/long_cane.h"
#include "trials/walker_agent.h"
#include "trials/walker_profile.h"

namespace etasim {
namespace {

TEST(SpeedLaw, StoppingSpeedStopsExactlyWithinTheClearDistance) {
  // v t_r + v^2 / (2 a) = D at t_r = 0.5 s, a = 0.5 m/s^2, D = 1 m: v^2 + 0.5 v - 1 = 0,
  // v = (-0.5 + sqrt(4.25)) / 2 = 0.78078 m/s.
  EXPECT_NEAR(StoppingSpeed(1.0, 0.5, 0.5), (-0.5 + std::sqrt(4.25)) / 2, 1e-12);
  for (double d : {0.3, 1.0, 3.0, 7.0}) {
    const double v = StoppingSpeed(d, 0.55, 0.4);
    EXPECT_NEAR(StoppingDistance(v, 0.55, 0.4), d, 1e-9) << d;
  }
  // No latency: v = sqrt(2 a D).
  EXPECT_NEAR(StoppingSpeed(2.0, 0.0, 0.4), std::sqrt(1.6), 1e-12);
  EXPECT_EQ(StoppingSpeed(0.0, 0.5, 0.5), 0.0);
  EXPECT_EQ(StoppingSpeed(-1.0, 0.5, 0.5), 0.0);
  EXPECT_LT(StoppingSpeed(1.0, 1.0, 0.5), StoppingSpeed(1.0, 0.5, 0.5))
      << "a slower reaction costs speed";
}

TEST(SpeedLaw, TheCanesPreviewLosesTheHalfStrideWalkedSinceTheTipLastCrossedTheLine) {
  // At the returned speed the stopping distance plus half a stride is exactly the reach.
  for (double reach : {0.5, 0.78, 1.2, 3.0}) {
    const double v = CaneStoppingSpeed(reach, 0.43, 0.4, 1.75);
    EXPECT_NEAR(StoppingDistance(v, 0.43, 0.4) + StrideLength(v, 1.75) / 2, reach, 1e-9) << reach;
    EXPECT_LT(v, StoppingSpeed(reach, 0.43, 0.4)) << "the step since the last pass costs speed";
  }
  // Closed form where the stride is linear (0.75 v + 0.45 m, scenes/person.h):
  // 1.25 v^2 + (0.43 + 0.375) v + 0.225 - 0.78 = 0.
  EXPECT_NEAR(CaneStoppingSpeed(0.78, 0.43, 0.4, 1.75),
              (-0.805 + std::sqrt(0.805 * 0.805 + 4 * 1.25 * 0.555)) / 2.5, 1e-9);
  // A taller walker takes longer steps, so walks slower behind the same reach.
  EXPECT_LT(CaneStoppingSpeed(0.78, 0.43, 0.4, 1.95), CaneStoppingSpeed(0.78, 0.43, 0.4, 1.55));
  // Less reach beyond the front than the shortest half-stride (0.3 m): the cane gives no speed.
  EXPECT_EQ(CaneStoppingSpeed(0.29, 0.43, 0.4, 1.75), 0.0);
  EXPECT_GT(CaneStoppingSpeed(0.35, 0.43, 0.4, 1.75), 0.0);
}

TEST(SpeedLaw, WalkingsDualTaskCostSlowsTheCaneUser) {
  WalkerProfile p = LoadWalkerProfile("vi_cane_only");
  p.comfortable_decel = 0.4;  // the numbers below, whatever the calibration fitted
  EXPECT_NEAR(CaneLatencyWhileWalking(p), kCaneFeelTime + 0.13, 1e-12) << "Bao et al. 2019";
  const double loaded = CaneLawSpeed(p, p.body_radius);
  p.perception_load.walking_rt = 0;
  EXPECT_GT(CaneLawSpeed(p, p.body_radius), loaded + 0.02);
  // vi_cane_only: 0.78 m beyond the body, 0.43 s, 0.4 m/s^2: 0.418 m/s (seed 003: ~0.37 with
  // the cane, over its obstacle conditions).
  EXPECT_NEAR(loaded, 0.418, 0.002);
  // A rollator's frame 0.55 m ahead leaves 0.55 m of a 1.1 m cane: far slower.
  WalkerProfile r = LoadWalkerProfile("blindfolded_walker_user");
  r.comfortable_decel = 0.4;
  EXPECT_LT(CaneLawSpeed(r, r.frame_depth), 0.75 * loaded);
}

struct Corridor {
  Corridor()
      : scenario(ParseScenario("name: empty\nworld: {corridor: {length: 40, width: 2.2}}\n",
                               "test.yaml")),
        scene(BuildScene(scenario)) {}
  Scenario scenario;
  Scene scene;
};

WalkerProfile CaneUser(double reach) {
  WalkerProfile p = LoadWalkerProfile("vi_cane_only");
  p.speed_sd = 0, p.reaction_sd = 0, p.veer = 0;
  p.preferred_speed = 2.0;  // the law, not the cap, sets the speed
  p.cane_reach = reach;
  p.comfortable_decel = 0.4;  // the numbers below, whatever the calibration fitted
  return p;
}

// Cruising speed after 20 s on an empty corridor (nothing met: the preview alone sets it).
double Cruise(WalkerAgent& a) {
  std::vector<TrialEvent> ev;
  for (int k = 0; k < 400 && !a.done(); ++k) a.Step(k * 0.05, 0.05, ev);
  return a.speed();
}

TEST(SpeedLaw, AWalkerWithOneMetreOfPreviewWalksSlowerThanOneWithThree) {
  Corridor c;
  const WalkerProfile short_cane = CaneUser(1.0), long_cane = CaneUser(3.0);
  WalkerAgent a(short_cane, c.scene, {0, 0.5}, {0, 39}, 1),
      b(long_cane, c.scene, {0, 0.5}, {0, 39}, 1);
  const double v1 = Cruise(a), v3 = Cruise(b);
  // The analytic stopping speed of what each knows clear ahead of the body.
  const double a_dec = short_cane.comfortable_decel;
  const double t_r = CaneLatencyWhileWalking(short_cane);
  const double expect1 = CaneStoppingSpeed(1.0 - short_cane.body_radius, t_r, a_dec, 1.75);
  const double expect3 = CaneStoppingSpeed(3.0 - long_cane.body_radius, t_r, a_dec, 1.75);
  EXPECT_NEAR(v1, expect1, 1e-6);
  EXPECT_NEAR(v3, expect3, 1e-6);
  EXPECT_LT(v1, 0.8 * v3);
  EXPECT_NEAR(v1, 0.418, 0.01) << "vi_cane_only's law: 0.78 m reach, half a stride, 0.43 s";
}

TEST(SpeedLaw, ADeviceRangeMakesACaneUserFasterAndAWarningCostsSpeedUntilCleared) {
  Corridor c;
  WalkerProfile p = CaneUser(1.0);
  p.preferred_speed = 0.9;
  WalkerAgent cane_only(p, c.scene, {0, 0.5}, {0, 39}, 1),
      with_device(p, c.scene, {0, 0.5}, {0, 39}, 1);
  with_device.SetDevicePreview(4.0, 1.5);
  const double v_cane = Cruise(cane_only), v_device = Cruise(with_device);
  EXPECT_NEAR(v_device, 0.9, 1e-6) << "4 m of warned range: the preferred speed caps it";
  EXPECT_LT(v_cane, 0.7 * v_device);
  // A medium warning in front (about 1.5 m): the way is known clear only up to it.
  Percept warn;
  warn.t = 20;
  warn.meaning.cls = Warning::Class::kStationary;
  warn.meaning.direction = Warning::Direction::kFront;
  warn.meaning.level = Warning::Level::kMedium;
  with_device.Perceive(warn);
  const double warned = with_device.LawSpeed(20.0);
  EXPECT_NEAR(warned,
              std::max(StoppingSpeed(1.5 - p.body_radius, 1.5, p.comfortable_decel),
                       CaneLawSpeed(p, p.body_radius)),
              1e-9);
  EXPECT_LT(warned, 0.75 * v_device);
  // The device says the way is clear again: the speed comes back.
  Percept clear = warn;
  clear.t = 20.5;
  clear.meaning = Warning{};
  with_device.Perceive(clear);
  EXPECT_GT(with_device.LawSpeed(20.5), 0.9);
  // Unrefreshed, a warning's hold lapses after `memory` s.
  warn.t = 21;
  with_device.Perceive(warn);
  EXPECT_LT(with_device.LawSpeed(21.0 + p.memory - 0.1), 0.75 * v_device);
  EXPECT_GT(with_device.LawSpeed(21.0 + p.memory + 0.1), 0.9);
}

}  // namespace
}  // namespace etasim
