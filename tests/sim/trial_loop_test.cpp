// The closed loop against answers known by construction: who hits what, whether the device
// helps, the timing chain from capture to action, the gait's speed, and determinism.
#include "sim/engine/trial_loop.h"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <cmath>

#include "scenes/asset_paths.h"
#include "scenes/scenario_loader.h"
#include "sim/engine/trial_runner.h"
#include "trials/trial_summary.h"

namespace etasim {
namespace {

std::string Data(const std::string& name) {
  return std::string(ETASIM_SOURCE_DIR) + "/tests/data/trials/" + name;
}

TrialPlan Plan(const std::string& file, TrialOverrides ov = {}) {
  return MakeTrialPlan(LoadScenario(Data(file)), ov);
}

TEST(TrialLoop, CaneOnlyWalkerMeetsTheHeadHeightSignAndNotTheLowBox) {
  TrialOverrides ov;
  ov.no_device = true;
  TrialPlan plan = Plan("cane_sign_box.yaml", ov);
  ASSERT_EQ(plan.setup.profile.name, "vi_cane_only");
  // The cane's reach and height alone: a cane that feels every contact (the profile's feels
  // 55-62 %, trials/long_cane.h, tested in tests/trials/long_cane_test.cpp).
  // veer = 0: on its line (vi_cane_only veers since issue 13, and a drifted walker meets the
  // box's corner beside the sweep).
  plan.setup.profile.cane_detect_center = plan.setup.profile.cane_detect_side = 1.0;
  plan.setup.profile.veer = 0;
  const auto outcomes = RunTrials(plan, nullptr);
  ASSERT_EQ(outcomes.size(), 6u);
  for (const auto& o : outcomes) {
    const TrialRecord& r = o.record;
    EXPECT_TRUE(r.metrics.reached_goal) << r.walker;
    EXPECT_EQ(r.metrics.collisions, 1) << r.walker;
    EXPECT_EQ(r.metrics.head_collisions, 1) << r.walker;
    int box_found = 0;
    for (const auto& e : r.events) {
      if (e.type == TrialEvent::Type::kCollision) {
        EXPECT_EQ(e.what, "sign (head)") << r.walker;
      }
      box_found += e.type == TrialEvent::Type::kCaneContact && e.what == "stationary";
    }
    EXPECT_GE(box_found, 1) << "the cane finds the box, walker " << r.walker;
  }
}

TEST(TrialLoop, TheDeviceCutsCollisionsWithHeadHeightSigns) {
  TrialOverrides none;
  none.no_device = true;
  const auto without = RunTrials(Plan("head_height_signs.yaml", none), nullptr);
  const auto with = RunTrials(Plan("head_height_signs.yaml"), nullptr);
  int hits_without = 0, hits_with = 0, sent = 0;
  for (const auto& o : without) hits_without += o.record.metrics.collisions;
  for (const auto& o : with)
    hits_with += o.record.metrics.collisions, sent += o.record.metrics.warnings_sent;
  EXPECT_GE(hits_without, 2 * int(without.size())) << "a cane user meets the signs";
  EXPECT_LE(hits_with, hits_without / 3) << "the belt's head-height alert makes them step aside";
  EXPECT_GT(sent, 0);
}

TEST(TrialLoop, TimingChainIsCaptureComputeDeliveryReaction) {
  for (double compute : {0.2, 1.0}) {
    TrialOverrides ov;
    ov.walkers = 1;
    ov.compute_time = compute;
    TrialPlan plan = Plan("head_height_signs.yaml", ov);
    plan.setup.profile.reaction_sd = 0;
    plan.setup.profile.reaction_time = 0.5;
    // No load on perception (trials/perception_load.h): the reaction is exactly the profile's.
    plan.setup.profile.perception_load.walking_rt = 0;
    plan.setup.profile.perception_load.processing_time = 0;
    const auto out = RunTrials(plan, nullptr);
    const TrialOutcome& o = out.at(0);
    // The pipeline takes a frame only when free: max(1 / rate, compute time) apart.
    const double period = std::max(1.0 / plan.setup.rate, compute);
    EXPECT_NEAR(double(o.detection.size()), std::ceil(o.simulated_s / period), 2.0) << compute;
    const Encoding& enc = *plan.setup.encoding;
    std::vector<const TrialEvent*> sent;
    for (const auto& e : o.record.events)
      if (e.type == TrialEvent::Type::kWarningSent) sent.push_back(&e);
    ASSERT_FALSE(sent.empty());
    EXPECT_GE(sent.front()->t, compute - 1e-9) << "no warning before the first frame is processed";
    int matched = 0;
    for (const auto& e : o.record.events) {
      if (e.type != TrialEvent::Type::kWarningPerceived) continue;
      // Understood when the code it was delivered as ends, plus the reaction time.
      bool found = false;
      for (const TrialEvent* s : sent)
        found = found || std::abs(s->t + enc.EncodeCode(s->what).duration + 0.5 - e.t) < 1e-6;
      EXPECT_TRUE(found) << e.what << " at " << e.t;
      matched += found;
    }
    EXPECT_GT(matched, 0);
  }
}

TEST(TrialLoop, VeeringWalkersWithoutACaneMeetTheHallwayWallsAndWithOneDoNot) {
  auto wall_hits = [](bool cane, bool probe_from_stops = false) {
    TrialOverrides ov;
    ov.walkers = 10;
    ov.no_device = true;
    ov.no_cane = !cane;
    TrialPlan plan =
        MakeTrialPlan(LoadScenario(AssetPath("scenarios/seed004_table2/hallway_empty.yaml")), ov);
    // Unaided, they time out after 10-28 m and meet a wall late in the walk: held at the
    // deceleration the counts below were measured with, whatever the calibration fits.
    plan.setup.profile.comfortable_decel = 0.4;
    if (!probe_from_stops) plan.setup.profile.rollator.cane_probe_time = 0;
    int hits = 0;
    for (const auto& o : RunTrials(plan, nullptr))
      for (const auto& e : o.record.events)
        if (e.type == TrialEvent::Type::kCollision) {
          EXPECT_EQ(e.what, "wall") << "an empty hallway has only walls to hit";
          ++hits;
        }
    return hits;
  };
  // Unaided walkers veer (a heading error of ~2.7 deg sd, trials/walker_profile.h) in a 1.8 m
  // hallway: some reach a wall (2 of 10 since veering became a smooth heading error; the lateral
  // drift grows with the distance walked, and unaided walkers walk slowly).
  EXPECT_GE(wall_hits(false), 2);
  // A cane swept while walking finds the wall first (shorelining) and the walker corrects.
  EXPECT_EQ(wall_hits(true), 0);
  // Pushing the rollator with both hands, the shipped profile sweeps the cane only at stops
  // (RollatorOptions::cane_probe_time, seed 004 section I) and across the frame's path: a walker
  // veers into a wall between probes (seed 004 Table II: Walker/Cane 3 hits in the empty hallway).
  EXPECT_GE(wall_hits(true, true), 1);
}

TEST(TrialLoop, AWalkerAimedIntoAWallIsHeldAtItNotWalkedThrough) {
  // Blind, no cane, no device, the goal 2 m beyond the end wall (set after the plan's goal
  // check): the walker walks into the wall and presses on it until the time runs out.
  TrialOverrides ov;
  ov.walkers = 3;
  ov.profile = "vi_cane_only";
  ov.no_cane = true;
  TrialPlan plan = MakeTrialPlan(ParseScenario(R"(
name: into-the-end-wall
seed: 5
world: {corridor: {length: 6, width: 2.2, end: wall}}
device: {encoding: none}
walker: {start: [0.0, 0.5], goal: [0.0, 5.0]}
)",
                                               "into-the-end-wall.yaml"),
                                 ov);
  plan.scenario.walker.goal = {0.0, 8.0};
  plan.setup.time_limit = 60;  // unaided, they walk ~0.2 m/s
  const double r = plan.setup.profile.body_radius;
  for (const auto& o : RunTrials(plan, nullptr)) {
    const TrialRecord& rec = o.record;
    ASSERT_FALSE(rec.path.empty());
    double farthest = 0;
    for (const auto& s : rec.path) {
      farthest = std::max(farthest, s.y);
      EXPECT_LE(std::abs(s.x), 1.1 - r + 0.01) << "a side wall, walker " << rec.walker;
    }
    EXPECT_LE(farthest, 6.0 - r + 0.01) << "walker " << rec.walker;
    EXPECT_GT(farthest, 6.0 - r - 0.1) << "walked up to the wall, walker " << rec.walker;
    EXPECT_FALSE(rec.metrics.reached_goal);
    // Pressing on the wall after the bump's stop is the same contact: one hit on the end wall.
    int end_hits = 0;
    for (const auto& e : rec.events)
      end_hits += e.type == TrialEvent::Type::kCollision && e.y > 5.0;
    EXPECT_EQ(end_hits, 1) << "walker " << rec.walker;
  }
}

TEST(TrialLoop, DeviceLatencyIncludesWalkingsDualTaskCost) {
  const TrialPlan plan = Plan("head_height_signs.yaml");
  ASSERT_TRUE(plan.setup.encoding);
  WalkerProfile p = plan.setup.profile;
  p.perception_load.walking_rt = 0;
  const double without = DeviceLatency(plan.setup, p);
  p.perception_load.walking_rt = 0.3;
  EXPECT_NEAR(DeviceLatency(plan.setup, p) - without, 0.3, 1e-12);
  // The rest: a frame (or the compute time), a near code's delivery and the reaction.
  EXPECT_GT(without, p.reaction_time + std::max(1 / plan.setup.rate, plan.setup.compute_time));
}

TEST(TrialLoop, MeasuredComputeTimeIsTheDetectorsOwnEachFrame) {
  TrialOverrides ov;
  ov.walkers = 1;
  ov.measured_compute_time = true;
  TrialPlan plan = Plan("head_height_signs.yaml", ov);
  const auto out = RunTrials(plan, nullptr);
  const TrialOutcome& o = out.at(0);
  // The detector takes milliseconds here, far under the sensor's 0.1 s frame period: frames
  // come at the sensor's 10 Hz, not at the default 0.2 s compute time's 5 Hz.
  ASSERT_GT(o.simulated_s, 10.0);
  EXPECT_NEAR(double(o.detection.size()), std::ceil(o.simulated_s * plan.setup.rate), 3.0);
  double slowest = 0;
  for (const auto& e : o.detection) slowest = std::max(slowest, e.total_ms / 1000);
  EXPECT_LT(slowest, 1.0 / plan.setup.rate);
}

TEST(TrialLoop, StraightWalkSpeedAndPpwsFollowTheGait) {
  const TrialPlan plan = Plan("straight_walk.yaml");
  ASSERT_FALSE(plan.setup.device);
  for (const auto& o : RunTrials(plan, nullptr)) {
    const TrialRecord& r = o.record;
    ASSERT_TRUE(r.metrics.reached_goal);
    const double v = r.preferred_speed,
                 d = 20.0 - 0.4;                       // the goal counts as reached 0.4 m before it
    const double t = v / 0.7 + (d - v * v / 1.4) / v;  // 0.7 m/s^2 up to speed, then steady
    EXPECT_NEAR(r.metrics.time, t, 0.12);
    EXPECT_NEAR(r.metrics.walking_speed, d / r.metrics.time, 0.01);
    EXPECT_NEAR(r.metrics.ppws, 100 * r.metrics.walking_speed / v, 1e-9);
    EXPECT_GT(r.metrics.ppws, 90.0);
    EXPECT_LT(r.metrics.ppws, 100.0);
    EXPECT_EQ(r.metrics.collisions, 0);
    EXPECT_NEAR(r.metrics.path_efficiency, 1.0, 1e-3);
  }
}

TEST(TrialLoop, SameSeedSameTrialsWhateverTheThreadCount) {
  TrialOverrides ov;
  ov.walkers = 3;
  const TrialPlan plan = Plan("cane_sign_box.yaml", ov);
  auto dump = [&](int threads) {
    tbb::global_control c(tbb::global_control::max_allowed_parallelism, threads);
    std::string s;
    for (const auto& o : RunTrials(plan, nullptr)) s += TrialJson(o.record).dump() + "\n";
    return s;
  };
  const std::string one = dump(1), two = dump(2);
  EXPECT_EQ(one, two);
  ov.seed = plan.seed + 1;
  const TrialPlan other = Plan("cane_sign_box.yaml", ov);
  std::string s;
  for (const auto& o : RunTrials(other, nullptr)) s += TrialJson(o.record).dump() + "\n";
  EXPECT_NE(s, one) << "another seed, other people";
}

}  // namespace
}  // namespace etasim

namespace etasim {
namespace {

TEST(TrialLoop, BeltUsersHeldAtTheChairFollowTheWayTouchFoundAndReachTheGoal) {
  // Seed 003's 5-obstacle path with its belt (assets/scenarios/seed003_path/obstacles_5.yaml):
  // walkers 5 and 8 bump the chair at y 16 m, their hands and cane find the way round, and the
  // belt's codes (turn left, turn right: the stereo path finder at 1 Hz) arrive while they step
  // there. Followed, they moved the walker to and fro at the chair until the time limit (both
  // timed out); the side step to the lane touch found now ends before a code redirects it.
  TrialOverrides ov;
  ov.device = "seed003_belt";
  ov.profile = "trained_vi_user";
  const TrialPlan plan =
      MakeTrialPlan(LoadScenario(std::string(ETASIM_SOURCE_DIR) +
                                 "/assets/scenarios/seed003_path/obstacles_5.yaml"),
                    ov);
  for (int i : {5, 8}) {
    const TrialOutcome o =
        RunTrial(plan.setup, i, SeedsOf(plan.seed, plan.scenario.sha256, plan.device_name, i));
    EXPECT_TRUE(o.record.metrics.reached_goal)
        << "walker " << i << ": time " << o.record.metrics.time << " s, stopped at y "
        << (o.record.path.empty() ? 0.0 : o.record.path.back().y);
  }
}

}  // namespace
}  // namespace etasim
