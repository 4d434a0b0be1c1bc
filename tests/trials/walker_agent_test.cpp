// The walker on its own: gait kinematics, falls, and how the cane, the hands and the eyes find
// a way round, against scenes whose answers are known by construction.
#include "trials/walker_agent.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "scenes/scenario_loader.h"
#include "sensors/ray_caster.h"
#include "test_support.h"
#include "trials/body_probe.h"
#include "trials/speed_law.h"
#include "trials/walker_profile.h"

namespace etasim {
namespace {

struct World {
  explicit World(const std::string& yaml)
      : scenario(ParseScenario(yaml, "test.yaml")),
        scene(std::make_shared<Scene>(BuildScene(scenario))),
        geometry(std::make_shared<SceneGeometry>(scene)),
        caster(geometry) {}
  Scenario scenario;
  std::shared_ptr<Scene> scene;
  std::shared_ptr<SceneGeometry> geometry;
  RayCaster caster;
  /// The last instance of class `cls` (0: none), e.g. the corridor's wall.
  InstanceId Last(SemanticClass cls) const {
    InstanceId found = 0;
    for (InstanceId id = 1; id < scene->instances.size(); ++id)
      if (scene->instances[id].cls == cls) found = id;
    return found;
  }
};

const char* kEmpty = R"(
name: empty
world: {corridor: {length: 30, width: 2.2}}
)";

WalkerProfile Steady(const std::string& name) {
  WalkerProfile p = LoadWalkerProfile(name);
  p.speed_sd = 0, p.reaction_sd = 0;
  return p;
}

// Walks until done or t_max; returns the time of the last step taken.
double Walk(WalkerAgent& a, std::vector<TrialEvent>& ev, double t_max = 120, double dt = 0.05) {
  double t = 0;
  for (int k = 0; t < t_max && !a.done(); t = ++k * dt) a.Step(t, dt, ev);
  return t;
}

TEST(WalkerAgent, StraightWalkFollowsTheGaitKinematics) {
  World w(kEmpty);
  const WalkerProfile p = Steady("sighted");
  WalkerAgent a(p, *w.scene, {0, 0.5}, {0, 20.5}, 1);
  std::vector<TrialEvent> ev;
  const double t = Walk(a, ev);
  ASSERT_TRUE(a.reached_goal());
  // Accelerating at 0.7 m/s^2 to the preferred speed, then steady, until 0.4 m from the goal.
  const double v = p.preferred_speed, d = 20.0 - 0.4;
  const double expected = v / 0.7 + (d - v * v / 1.4) / v;
  EXPECT_NEAR(t, expected, 0.1);
  EXPECT_NEAR(a.distance_walked(), d, 0.05);
  EXPECT_NEAR(a.position().x(), 0.0, 1e-9) << "a sighted walker does not drift";
  ASSERT_FALSE(ev.empty());
  EXPECT_EQ(ev.back().type, TrialEvent::Type::kGoal);
}

// Veering: without sight the believed position drifts; the walker steers by belief, so the
// true path wanders. The agent alone (no collisions here): walls are what the loop adds.
TEST(WalkerAgent, VeeringWalkersDriftOffTheLineAndACaneAtTheWallResetsIt) {
  World w(kEmpty);
  auto spread = [&](WalkerProfile p, bool* reset_seen) {
    double ss = 0;
    for (uint64_t seed = 1; seed <= 12; ++seed) {
      WalkerAgent a(p, *w.scene, {0, 0.5}, {0, 25.5}, seed);
      std::vector<TrialEvent> ev;
      double worst = 0;
      for (int k = 0; k < 400 && !a.done(); ++k) {
        const double x = a.position().x();
        a.Step(k * 0.05, 0.05, ev);
        worst = std::max(worst, std::abs(a.position().x()));
        // Within the cane's sideways sweep of a wall the walker knows where they are.
        if (p.cane && 1.1 - std::abs(x) < p.cane_reach * std::sin(0.7)) {
          EXPECT_EQ(a.lateral_error(), 0.0);
          *reset_seen = true;
        }
      }
      ss += worst * worst;
    }
    return std::sqrt(ss / 12);
  };
  bool reset = false;
  WalkerProfile steady = Steady("blindfolded_sighted");
  steady.cane = false;
  // Known clear far enough for the speed law to let them walk at the profile's speed: the
  // figure below is of 20 s at that speed (the profile's own 0.1 m would shuffle).
  steady.unaided_clear = 2.0;
  WalkerProfile straight = steady;
  straight.veer = 0;
  const double drift = spread(steady, &reset), none = spread(straight, &reset);
  // sd 0.15 sqrt(20 - 10 (1 - e^-2)) = 0.53 m after 20 s of walking: well over 0.2 m.
  EXPECT_GT(drift, 0.2);
  EXPECT_LT(none, 0.1) << "without veer the walker keeps its line";
  WalkerProfile with_cane = Steady("blindfolded_sighted");
  with_cane.cane_reach = 1.2;  // sweeps to within 0.33 m of the walls
  reset = false;
  (void)spread(with_cane, &reset);
  EXPECT_TRUE(reset) << "some walker drifts near enough to a wall for the cane to find it";
}

// A flight of stairs down whose first nosing is at y = 5 m.
const char* kStairsDownAt5 = R"(
name: stairs
world:
  corridor: {length: 20, width: 2.2}
  stairs: [{at: 5.0, direction: down, steps: 6, rise: 0.16, run: 0.30}]
)";

TEST(WalkerAgent, UnwarnedStepDownIsAFallAndAWarnedOneIsWalkedSlowly) {
  World w(kStairsDownAt5);
  const WalkerProfile p = Steady("vi_cane_only");
  {
    WalkerAgent a(p, *w.scene, {0, 0.5}, {0, 15}, 1);
    std::vector<TrialEvent> ev;
    Walk(a, ev);
    ASSERT_TRUE(a.fallen());
    EXPECT_EQ(ev.back().type, TrialEvent::Type::kFall);
    EXPECT_NEAR(ev.back().y, 5.0, 0.1) << "at the first nosing";
  }
  {
    WalkerAgent a(p, *w.scene, {0, 0.5}, {0, 15}, 1);
    Percept stairs_ahead;
    stairs_ahead.meaning.cls = Warning::Class::kStairsDown;
    stairs_ahead.meaning.level = Warning::Level::kNear;
    stairs_ahead.meaning.distance = 0.9;
    stairs_ahead.knows_distance = true;
    std::vector<TrialEvent> ev;
    double t = 0;
    for (int k = 0; t < 120 && !a.done(); t = ++k * 0.05) {
      if (a.position().y() > 4.0 && !a.knows_stairs() && a.position().y() < 4.2) {
        stairs_ahead.t = t;
        a.Perceive(stairs_ahead);
      }
      a.Step(t, 0.05, ev);
      if (a.position().y() > 5.2 && a.position().y() < 6.5) {
        EXPECT_LE(a.speed(), p.stairs_speed + 1e-9);
      }
    }
    EXPECT_FALSE(a.fallen());
    EXPECT_TRUE(a.reached_goal());
  }
}

TEST(WalkerAgent, TurningBackRecordsWhyAndWhere) {
  // The default scenario's belt walkers (issue 13): a head-height code at the top of the
  // stairs, again whenever they walk on, and nothing the cane could confirm.
  World w(kStairsDownAt5);
  const WalkerProfile p = Steady("trained_vi_user");
  WalkerAgent a(p, *w.scene, {0, 0.5}, {0, 15}, 1);
  Percept head;
  head.meaning.cls = Warning::Class::kStationary;
  head.meaning.level = Warning::Level::kFar;
  head.meaning.head_height = true;
  std::vector<TrialEvent> ev;
  double t = 0;
  for (int k = 0; t < 120 && !a.done(); t = ++k * 0.05) {
    if (a.position().y() > 3.5 && a.mode() == WalkerAgent::Mode::kWalking) {
      head.t = t;
      a.Perceive(head);
    }
    a.Step(t, 0.05, ev);
  }
  ASSERT_TRUE(a.turned_back());
  EXPECT_FALSE(a.fallen());
  EXPECT_EQ(
      a.turn_back_reason(),
      "8 blind side-steps without getting forward, last on device stationary front far head-height "
      "(at stairs down)");
  ASSERT_EQ(ev.back().type, TrialEvent::Type::kTurnedBack);
  EXPECT_EQ(ev.back().what, a.turn_back_reason()) << "the reason is the event's";
}

const char* kBoxAndSign = R"(
name: box-and-sign
world:
  corridor: {length: 20, width: 2.2}
  obstacles:
    - {kind: box, size: [0.5, 0.4, 0.5], at: [0.0, 1.7]}
    - {kind: sign, at: [0.0, 8.0], bottom: 1.55}
)";

TEST(BodyProbe, TheCaneFindsTheLowBoxNotTheHeadHeightSign) {
  World w(kBoxAndSign);
  const WalkerProfile p = Steady("vi_cane_only");
  BodyProbe probe(w.caster, p);
  const auto box = probe.Cane({0, 0.6}, 0, 0, 0);
  ASSERT_TRUE(box.has_value());
  EXPECT_EQ(box->meaning.cls, Warning::Class::kStationary);
  EXPECT_NEAR(box->meaning.distance, 1.5 - 0.6, 0.02) << "the box's near face is at y = 1.5";
  EXPECT_EQ(w.scene->instances.at(box->instance).name.find("box"), 0u)
      << w.scene->instances.at(box->instance).name;
  EXPECT_FALSE(probe.Cane({0, 7.3}, 0, 0, 0).has_value()) << "the sign is 1.55 m up";
  // Standing under the sign, the head touches it and the body below does not.
  const auto contacts = probe.Surroundings({0, 8.0}, 0, 0, 0.0);
  bool head = false;
  for (const auto& [id, c] : contacts)
    if (w.scene->instances.at(id).cls == SemanticClass::kSign) head = c.clearance < 0 && c.head;
  EXPECT_TRUE(head);
}

// The cane's exploration of a profile: below its height, `range` ahead.
BodyProbe::Scan CaneScan(const WalkerProfile& p, double range) {
  BodyProbe::Scan scan;
  scan.max_height = p.cane_height;
  scan.range = range;
  return scan;
}

TEST(BodyProbe, OpeningIsTheNearestLaneClearOfTheBoxOnThePreferredSide) {
  World w(kBoxAndSign);
  const WalkerProfile p = Steady("vi_cane_only");
  BodyProbe probe(w.caster, p);
  BodyProbe::Scan scan = CaneScan(p, 1.3);
  // The box spans |x| <= 0.25; the lane is the body plus 5 cm (0.27 m) each side: the first
  // clear centre on the 0.1 m lattice is 0.6.
  for (int side : {1, -1}) {
    scan.prefer_side = side;
    const auto x = probe.FindOpening({0, 0.6}, 0, scan);
    ASSERT_TRUE(x.has_value());
    EXPECT_NEAR(*x, 0.6 * side, 1e-9);
  }
  // Off to the side already: the lane straight ahead is clear.
  const auto here = probe.FindOpening({0.7, 0.6}, 0, scan);
  ASSERT_TRUE(here.has_value());
  EXPECT_NEAR(*here, 0.7, 1e-9);
  // The cane's exploration does not find the sign; hands and eyes (any height) do.
  EXPECT_NEAR(*probe.FindOpening({0, 7.0}, 0, scan), 0.0, 1e-9);
  scan.max_height = 2.5;
  EXPECT_GT(std::abs(*probe.FindOpening({0, 7.0}, 0, scan)), 0.3);
}

const char* kChair = R"(
name: chair
world:
  corridor: {length: 20, width: 4.57, left_side: open, right_side: open}
  obstacles:
    - {kind: chair, at: [0.2, 16.0]}
)";

TEST(BodyProbe, HeldAgainstAChairsLegsTheWalkerStillFindsTheWayRound) {
  // Seed 003's 5-obstacle path (assets/scenarios/seed003_path/obstacles_5.yaml): walls and boxes
  // stop the body, so a cane user who bumps the chair stands with the chest a few cm from (or
  // touching) its front legs. The shoulder's sideways sweep a hand's width ahead of the body
  // crossed those legs at every lane and the walker turned back after three scans.
  World w(kChair);
  const WalkerProfile p = Steady("vi_cane_only");
  BodyProbe probe(w.caster, p);
  BodyProbe::Scan scan = CaneScan(p, p.cane_reach + 0.3);
  scan.max_offset = 1.5;
  for (double y = 15.50; y <= 15.581; y += 0.02) {
    const auto x = probe.FindOpening({0.19, y}, 0, scan);
    ASSERT_TRUE(x.has_value()) << "at y " << y;
    EXPECT_GE(std::abs(*x - 0.2), 0.45) << "at y " << y << ": the lane clears the chair";
  }
}

TEST(WalkerAgent, CaneUserStepsRoundTheBoxAndWalksIntoTheSign) {
  World w(kBoxAndSign);
  const WalkerProfile p = Steady("vi_cane_only");
  BodyProbe probe(w.caster, p);
  WalkerAgent a(p, *w.scene, {0, 0.5}, {0, 12}, 3, &probe);
  std::vector<TrialEvent> ev;
  bool box_hit = false, sign_hit = false;
  double t = 0, next_cane = 0;
  for (int k = 0; t < 120 && !a.done(); t = ++k * 0.05) {
    if (t >= next_cane) {
      next_cane = t + 0.25;
      if (auto pc = probe.Cane(a.position(), a.heading(), a.floor_height(), t)) a.Perceive(*pc);
    }
    a.Step(t, 0.05, ev);
    for (const auto& [id, c] : probe.Surroundings(a.position(), a.heading(), a.floor_height(), 0)) {
      if (c.clearance >= 0) continue;
      const SemanticClass cls = w.scene->instances.at(id).cls;
      if (cls == SemanticClass::kSign)
        sign_hit = true;
      else
        box_hit = true, ADD_FAILURE() << w.scene->instances.at(id).name << " at "
                                      << a.position().transpose() << " t " << t;
    }
  }
  EXPECT_TRUE(a.reached_goal());
  EXPECT_FALSE(box_hit);
  EXPECT_TRUE(sign_hit);
}

// A device user (no probe: nothing to explore with) 3 s into a walk perceives one code.
struct Response {
  double speed_before = 0, speed_after = 0, x = 0, target = 0;
  int stops = 0;
};
Response RespondTo(Warning::Direction dir, Warning::Level level) {
  World w(kEmpty);
  WalkerProfile p = Steady("trained_vi_user");
  p.veer = 0;  // the rules alone: a drifting walker is off its line when the code comes
  WalkerAgent a(p, *w.scene, {0, 0.5}, {0, 25}, 7);
  a.SetDevicePreview(4.0, 1.5);  // as the trial loop does for a worn device
  std::vector<TrialEvent> ev;
  double t = 0;
  int k = 0;
  for (; t < 3; t = ++k * 0.05) a.Step(t, 0.05, ev);
  Response r;
  r.speed_before = a.speed();
  Percept pc;
  pc.t = t;
  pc.meaning.cls = Warning::Class::kStationary;
  pc.meaning.direction = dir;
  pc.meaning.level = level;
  a.Perceive(pc);
  for (int j = 0; j < 10; ++j, t = ++k * 0.05) a.Step(t, 0.05, ev);
  r.speed_after = a.speed(), r.x = a.position().x(), r.target = a.lateral_target();
  for (const auto& e : ev) r.stops += e.type == TrialEvent::Type::kStop;
  return r;
}

TEST(WalkerAgent, NearFrontStopsAndSidestepsSideWarningsSlowAndEdgeAwayFarOnesVeer) {
  const double sidestep = LoadWalkerProfile("trained_vi_user").sidestep;
  const Response front = RespondTo(Warning::Direction::kFront, Warning::Level::kNear);
  EXPECT_EQ(front.stops, 1);
  EXPECT_LT(front.speed_after, 0.05);
  EXPECT_NEAR(std::abs(front.target - 0.0), sidestep, 0.05) << "one sidestep, to either side";
  const Response left = RespondTo(Warning::Direction::kLeft, Warning::Level::kNear);
  EXPECT_EQ(left.stops, 0);
  EXPECT_LT(left.speed_after, 0.9 * left.speed_before) << "slows down";
  EXPECT_GT(left.target, 0.5 * sidestep) << "edges away to the right";
  const Response right = RespondTo(Warning::Direction::kRight, Warning::Level::kMedium);
  EXPECT_LT(right.target, -0.5 * sidestep) << "edges away to the left";
  const Response far = RespondTo(Warning::Direction::kFront, Warning::Level::kFar);
  EXPECT_EQ(far.stops, 0);
  EXPECT_NEAR(far.speed_after, far.speed_before, 1e-9) << "no slowing for a far warning";
  EXPECT_NEAR(std::abs(far.target), sidestep, 0.05) << "but an early veer";
}

// Told "obstacle ahead, near" again and again while going round on the left, the walker reaches
// the left wall; then the way round is on the right, not further into the wall (the walker used
// to stand at the wall, re-stepping left, until the trial timed out).
TEST(WalkerAgent, AtTheWallTheWayRoundIsTheOtherSide) {
  World w(kEmpty);
  WalkerProfile p = Steady("blindfolded_sighted");
  p.veer = 0;
  WalkerAgent a(p, *w.scene, {0, 0.5}, {0, 25}, 7);
  a.SetDevicePreview(3.0, 1.0);
  std::vector<TrialEvent> ev;
  std::vector<double> targets;  // the line after each warning has been acted on
  double t = 0;
  int k = 0;
  for (int warning = 0; warning < 6; ++warning) {
    Percept pc;
    pc.t = t;
    pc.meaning.cls = Warning::Class::kStationary;
    pc.meaning.level = Warning::Level::kNear;
    pc.knows_distance = true, pc.meaning.distance = 0.7;
    a.Perceive(pc);
    for (int j = 0; j < 60; ++j, t = ++k * 0.05) a.Step(t, 0.05, ev);
    targets.push_back(a.lateral_target());
  }
  const double limit = 2.2 / 2 - p.body_radius - 0.05 - 0.1;  // LineLimit
  std::string seen;
  for (double x : targets) seen += std::to_string(x) + " ";
  size_t at_wall = targets.size();
  for (size_t i = 0; i < targets.size() && at_wall == targets.size(); ++i)
    if (std::abs(targets[i]) > limit - 0.01) at_wall = i;
  ASSERT_LT(at_wall, targets.size() - 1)
      << "the repeated warnings take the line to a wall: " << seen;
  const double wall_side = targets[at_wall] > 0 ? 1 : -1;
  EXPECT_LT(wall_side * targets[at_wall + 1], limit - 0.05) << "then off it: " << seen;
  for (double x : targets) EXPECT_LE(std::abs(x), limit + 1e-9) << seen;
}

// A rollator user (seed 004): the frame goes 0.55 m ahead of the body and is 0.7 m wide. A box
// the body clears but the frame runs into is a contact (a collision in the trial loop); one
// beside the frame, clear of it, is not.
TEST(BodyProbe, TheRollatorsFrameTouchingABoxIsAContactTheBodyAloneWouldNotMake) {
  World w(kBoxAndSign);  // box |x| <= 0.25, y in [1.5, 1.9], 0.5 m high
  const WalkerProfile rollator = Steady("blindfolded_walker_user");
  ASSERT_NEAR(rollator.frame_width, 0.70, 1e-9);
  ASSERT_NEAR(rollator.frame_depth, 0.55, 1e-9);
  WalkerProfile body_only = rollator;
  body_only.frame_width = body_only.frame_depth = 0;
  auto box_clearance = [&](const WalkerProfile& p, Eigen::Vector2d at) {
    const BodyProbe probe(w.caster, p);
    for (const auto& [id, c] : probe.Surroundings(at, 0, 0, 0.3))
      if (w.scene->instances.at(id).name.find("box") == 0) return c.clearance;
    return 1e9;
  };
  // Body axis at y = 1.1: the body's front is at 1.32 (clear by 0.18 m), the frame's at 1.65.
  EXPECT_NEAR(box_clearance(body_only, {0, 1.1}), 1.5 - 1.1 - 0.22, 0.02);
  EXPECT_LT(box_clearance(rollator, {0, 1.1}), 0) << "the frame's front bar is inside the box";
  // Beside the box with the frame's side 0.1 m clear of it: no contact, a near miss.
  const double side = box_clearance(rollator, {0.25 + 0.35 + 0.1, 1.3});
  EXPECT_GT(side, 0.05);
  EXPECT_LT(side, 0.3);
  // The loop counts every instance at clearance < 0 as a collision; a start there is not free.
  EXPECT_EQ(BodyProbe(w.caster, body_only).Overlap({0, 1.1}, 0), 0u) << "the body alone is free";
  const InstanceId box = BodyProbe(w.caster, rollator).Overlap({0, 1.1}, 0);
  ASSERT_NE(box, 0u);
  EXPECT_EQ(w.scene->instances.at(box).name.find("box"), 0u);
}

// Veering's size: the heading carries a slow Ornstein-Uhlenbeck error (trials/walker_profile.h),
// so the lateral error's sd after T s tends to veer * sqrt(T - veer_time (1 - exp(-T / veer_time)))
// at the preferred speed (0.15 * 7.07 = 1.06 m at 60 s for the shipped profiles), and the path
// is smooth: the heading stays within a few degrees of the line. The earlier model, a random
// walk of the lateral position itself, turned the heading by 10-25 deg every few seconds, so that
// seed 004's walker Kinect saw the hallway's walls ahead of a straight-walking person.
TEST(WalkerAgent, VeerDriftsSmoothlyWithTheProfilesSize) {
  World w(R"(
name: long
world: {corridor: {length: 80, width: 2.2}}
)");
  for (const char* name : {"vi_cane_only", "trained_vi_user", "novice_vi_user",
                           "blindfolded_sighted", "blindfolded_walker_user"}) {
    WalkerProfile p = Steady(name);
    ASSERT_GT(p.veer, 0) << name << ": every profile without sight veers";
    p.cane = false;         // no shorelining resets: the drift alone
    p.unaided_clear = 3.0;  // walk at the preferred speed on the empty corridor
    double ss = 0, hh = 0;
    int n = 0, nh = 0;
    constexpr double kT = 60, kDt = 0.05;
    for (uint64_t seed = 1; seed <= 80; ++seed) {
      WalkerAgent a(p, *w.scene, {0, 0.5}, {0, 79}, seed);
      std::vector<TrialEvent> ev;
      for (int k = 0; k < int(kT / kDt) && !a.done(); ++k) {
        a.Step(k * kDt, kDt, ev);
        if (k >= 100 && k % 10 == 0) hh += a.heading() * a.heading(), ++nh;
      }
      ss += a.lateral_error() * a.lateral_error(), ++n;
    }
    const double sd = std::sqrt(ss / n), tau = p.veer_time;
    const double expected = p.veer * std::sqrt(kT - tau * (1 - std::exp(-kT / tau)));
    EXPECT_NEAR(sd, expected, 0.3 * expected) << name;
    const double heading_rms = std::sqrt(hh / nh);
    EXPECT_LT(heading_rms, 2 * VeerHeadingSd(p)) << name;
    EXPECT_LT(heading_rms, 0.1) << name << ": within 6 deg of the line";
  }
  EXPECT_EQ(LoadWalkerProfile("sighted").veer, 0.0) << "sight keeps the line";
}

// Seed 004's hallway, 1.8 m wide, and a stand-in for its walker Kinect: a band 0.8 m wide
// (the point-cloud approach's +-0.4 m pass-through) from 0.4 to 4 m ahead of the frame's front
// reports the nearest wall point in it as close (< 1 m), mid (< 2 m) or far, directionless,
// every 0.5 s, perceived 1 s later. A frame crossing a wall is a touch (the loop's collision).
const char* kHallway = R"(
name: hallway
world: {corridor: {length: 31, width: 1.8}}
)";

struct HallwayRun {
  bool reached = false;
  double time = 0;
  int stops = 0;
};

// The stand-in walker_handles code of the nearest thing `nearest` m into the band, perceived
// at t: directionless, close (< 1 m), mid (< 2 m) or far.
Percept HandlesCode(double t, double nearest) {
  Percept pc;
  pc.t = t;
  pc.knows_direction = false;  // walker_handles
  pc.meaning.cls = Warning::Class::kStationary;
  pc.meaning.level = nearest < 1   ? Warning::Level::kNear
                     : nearest < 2 ? Warning::Level::kMedium
                                   : Warning::Level::kFar;
  return pc;
}

// Hands the agent the percepts due by t.
void DeliverDue(WalkerAgent& a, std::vector<Percept>& due, double t) {
  for (auto it = due.begin(); it != due.end();)
    if (it->t <= t + 1e-9)
      a.Perceive(*it), it = due.erase(it);
    else
      ++it;
}

// The frame meeting the wall `wall` at t (the loop's collision percept).
Percept WallBump(double t, InstanceId wall) {
  Percept bump;
  bump.t = t, bump.source = Percept::Source::kTouch, bump.instance = wall;
  bump.knows_distance = true, bump.meaning.distance = 0.1;
  bump.meaning.cls = Warning::Class::kStationary, bump.meaning.level = Warning::Level::kNear;
  return bump;
}

HallwayRun WalkTheHallway(const World& w, const WalkerProfile& p, uint64_t seed, bool device) {
  constexpr double kDt = 0.05, kLatency = 1.0, kHalf = 0.9;
  WalkerAgent a(p, *w.scene, {0, 0.5}, {0, 29.5}, seed);
  if (device) a.SetDevicePreview(4.0, kLatency);
  const InstanceId wall = w.Last(SemanticClass::kWall);
  std::vector<TrialEvent> ev;
  std::vector<Percept> due;
  bool touching = false;
  const double limit = 3 * 29 / p.preferred_speed + 30;  // the trial loop's
  double t = 0;
  for (int k = 0; t <= limit && !a.done(); t = ++k * kDt) {
    const Eigen::Vector2d pos = a.position();
    const double h = a.heading();
    const Eigen::Vector2d fwd(-std::sin(h), std::cos(h)), right(std::cos(h), std::sin(h));
    if (device && k % 10 == 0) {
      double nearest = 1e9;
      for (double u = -0.4; u <= 0.41; u += 0.2)
        for (double z = 0.4; z <= 4.0 && z < nearest; z += 0.05)
          if (std::abs((pos + (p.frame_depth + z) * fwd + u * right).x()) >= kHalf) nearest = z;
      if (nearest < 4.0) due.push_back(HandlesCode(t + kLatency, nearest));
    }
    DeliverDue(a, due, t);
    a.Step(t, kDt, ev);
    const bool now = std::abs(a.position().x()) + p.frame_width / 2 > kHalf;
    if (now && !touching) {
      a.Perceive(WallBump(t, wall));
    }
    touching = now;
  }
  HallwayRun r;
  r.reached = a.reached_goal(), r.time = t;
  for (const auto& e : ev) r.stops += e.type == TrialEvent::Type::kStop;
  return r;
}

// The smart-walker arm: veering turns the frame towards a wall, whose near warning says
// neither where nor which way. Standing, the walker's heading does not change, so without a
// search the warning never clears and the walker stands until the time limit (80 % of seed 004
// smart walkers timed out so). Turning the frame in steps finds the free heading.
TEST(WalkerAgent, SmartWalkerTurnsTheFrameToAFreeHeadingAndWalksOn) {
  World w(kHallway);
  WalkerProfile searching = Steady("blindfolded_walker_user");
  searching.cane = false;
  ASSERT_GT(searching.rollator.search_step, 0) << "the shipped rollator user searches";
  WalkerProfile blind = searching;
  blind.rollator.search_step = 0;  // the blind side-step only
  int reached_search = 0, reached_blind = 0;
  std::vector<double> times;
  constexpr int kWalkers = 12;
  for (uint64_t seed = 1; seed <= kWalkers; ++seed) {
    const HallwayRun s = WalkTheHallway(w, searching, seed, true);
    reached_search += s.reached;
    times.push_back(s.reached ? s.time : 1e9);
    reached_blind += WalkTheHallway(w, blind, seed, true).reached;
  }
  // 10 of 12 with the shipped profile; the two others stand at a wall they have veered into
  // (the agent alone has no wall to stop it, so the frame can end up inside one).
  EXPECT_GE(reached_search, 3 * kWalkers / 4) << "searching, most walkers get through";
  EXPECT_LE(reached_blind, kWalkers / 2) << "without the search most stand facing the wall";
  std::sort(times.begin(), times.end());
  // The limit is 3 times the straight walk + 30 s; the median walker is well inside it.
  EXPECT_LT(times[kWalkers / 2], 3 * 29 / searching.preferred_speed)
      << "the median walker within 3 times the straight walk";
}

// The Walker/Cane arm (seed 004 section I: stop periodically and probe with the cane): the
// walker stops at the end of each probed stretch (cane_probe_reach - frame_depth), so over 29 m
// they stop about 29 / 0.85 times, and each stop costs its probing time (a walker probing for
// half as long is faster by half the probing time of every stop). A cane swept while walking
// never stops them.
TEST(WalkerAgent, RollatorAndCaneStopToProbeAtTheEndOfEachProbedStretch) {
  World w(kHallway);
  WalkerProfile probing = Steady("blindfolded_walker_user");
  probing.veer = 0;  // the stops alone
  ASSERT_TRUE(probing.cane);
  const RollatorOptions& r = probing.rollator;
  ASSERT_GT(r.cane_probe_time, 0);
  WalkerProfile sweeping = probing;
  sweeping.rollator.cane_probe_time = 0;
  const HallwayRun pr = WalkTheHallway(w, probing, 3, false);
  const HallwayRun sw = WalkTheHallway(w, sweeping, 3, false);
  ASSERT_TRUE(pr.reached && sw.reached);
  const double stretch = r.cane_probe_reach - probing.frame_depth;
  const double expected = 29 / stretch;
  EXPECT_NEAR(pr.stops, expected, 0.15 * expected);
  EXPECT_EQ(sw.stops, 0) << "sweeping while walking, nothing stops the walker";
  WalkerProfile quicker = probing;
  quicker.rollator.cane_probe_time = r.cane_probe_time / 2;
  const HallwayRun qk = WalkTheHallway(w, quicker, 3, false);
  ASSERT_TRUE(qk.reached);
  EXPECT_EQ(qk.stops, pr.stops) << "the stops are set by the probed stretch, not its time";
  const double saved = pr.stops * r.cane_probe_time / 2;
  EXPECT_NEAR(pr.time - qk.time, saved, 0.15 * saved);
}

// A row of items across a 3 m hallway with one 0.85 m gap, x in [-1.2, -0.35], its near face
// at y = 8: the stand-in Kinect (+-0.4 m pass-through band, as above) is quiet only with the
// frame's centre in [-0.8, -0.75], 5 cm that no heading within 45 deg and no blind 0.6 m
// side-step reaches.
struct RowRun {
  bool reached = false, turned_back = false;
  int row_hits = 0;  ///< 1: the frame was pushed into the row (the run ends there)
};

RowRun WalkPastTheRow(const WalkerProfile& p, uint64_t seed) {
  constexpr double kDt = 0.05, kLatency = 1.0, kHalf = 1.5, kGap0 = -1.2, kGap1 = -0.35;
  constexpr double kRow0 = 8.0, kRow1 = 8.4;
  World w(R"(
name: row
world: {corridor: {length: 20, width: 3.0}}
)");
  auto in_row = [&](const Eigen::Vector2d& q) {
    return q.y() >= kRow0 && q.y() <= kRow1 && (q.x() < kGap0 || q.x() > kGap1);
  };
  // Starting 1.5 m before the row, facing it: the first code is "close".
  WalkerAgent a(p, *w.scene, {0, 6.5}, {0, 14}, seed);
  a.SetDevicePreview(4.0, kLatency);
  const InstanceId wall = w.Last(SemanticClass::kWall);
  std::vector<TrialEvent> ev;
  std::vector<Percept> due;
  bool touching_wall = false;
  RowRun r;
  double t = 0;
  for (int k = 0; t <= 600 && !a.done(); t = ++k * kDt) {
    const Eigen::Vector2d pos = a.position();
    const double h = a.heading();
    const Eigen::Vector2d fwd(-std::sin(h), std::cos(h)), right(std::cos(h), std::sin(h));
    if (k % 10 == 0) {
      double nearest = 1e9;
      for (double u = -0.4; u <= 0.41; u += 0.05)
        for (double z = 0.4; z <= 4.0 && z < nearest; z += 0.05) {
          const Eigen::Vector2d q = pos + (p.frame_depth + z) * fwd + u * right;
          if (std::abs(q.x()) >= kHalf || in_row(q)) nearest = z;
        }
      if (nearest < 4.0) due.push_back(HandlesCode(t + kLatency, nearest));
    }
    DeliverDue(a, due, t);
    a.Step(t, kDt, ev);
    // The frame (its outline, 0.7 x 0.55 m) touching the row or a wall is a bump.
    const Eigen::Vector2d q = a.position();
    const Eigen::Vector2d f(-std::sin(a.heading()), std::cos(a.heading()));
    const Eigen::Vector2d s(f.y(), -f.x());
    bool row = false, at_wall = false;  // the frame's outline touching the row, a wall
    for (double u = -p.frame_width / 2; u <= p.frame_width / 2 + 1e-9; u += 0.05)
      for (double d : {0.0, p.frame_depth / 2, p.frame_depth}) {
        const Eigen::Vector2d c = q + d * f + u * s;
        row = row || in_row(c);
        at_wall = at_wall || std::abs(c.x()) > kHalf;
      }
    if (row) {  // pushed into the row: the walk has failed
      r.row_hits = 1;
      break;
    }
    if (at_wall && !touching_wall) {
      a.Perceive(WallBump(t, wall));
    }
    touching_wall = at_wall;
  }
  r.reached = a.reached_goal();
  r.turned_back = a.turned_back();
  return r;
}

// Seed 004 section V: the handles say neither where nor which way. With no free heading the
// rollator user shuffles the frame sideways, facing forward, until the handles go still, and
// walks through the gap; the heading search alone turns, steps aside blindly and gives up.
TEST(WalkerAgent, SmartWalkerShufflesTheFrameSidewaysToAGapAndWalksThrough) {
  WalkerProfile shuffling = Steady("blindfolded_walker_user");
  shuffling.cane = false, shuffling.veer = 0;
  ASSERT_GT(shuffling.rollator.search_shuffle_step, 0) << "the shipped rollator user shuffles";
  WalkerProfile turning = shuffling;
  turning.rollator.search_shuffle_step = 0;  // the heading search alone
  constexpr int kWalkers = 8;
  int through_shuffle = 0, through_turn = 0;
  for (uint64_t seed = 1; seed <= kWalkers; ++seed) {
    const RowRun s = WalkPastTheRow(shuffling, seed);
    through_shuffle += s.reached && s.row_hits == 0;
    const RowRun t = WalkPastTheRow(turning, seed);
    through_turn += t.reached && t.row_hits == 0;
  }
  // 3 of 8 walk through; the others find the gap too, but the walking frame's heading wander
  // brings the band's edge onto the row again in the gap, and turning there pushes it in.
  EXPECT_GE(through_shuffle, 3) << "shuffling, walkers find the gap and walk through";
  EXPECT_EQ(through_turn, 0) << "turning alone, the gap is not found";
}

// The Walker/Cane arm walked into what its probe stop should have found: the probe only timed
// the stop and declared the probed stretch clear (seed004 obstacles: 3.8 hits per walker, 18 of
// 38 on items the walking cane never met). Now the standing sweep looks: a box in the frame's
// lane is felt (86 % per stop), explored and stepped round; with a cane that feels nothing
// (detection 0, what the old probe amounted to) every walker pushes the frame into it.
TEST(WalkerAgent, RollatorAndCaneFindTheBoxInTheProbedStretchAndStepRoundIt) {
  World w(R"(
name: box
world:
  corridor: {length: 14, width: 2.2}
  obstacles:
    - {kind: box, size: [0.5, 0.4, 0.6], at: [0.0, 6.0]}
)");
  InstanceId box = 0;
  for (InstanceId id = 1; id < w.scene->instances.size(); ++id)
    if (w.scene->instances[id].cls != SemanticClass::kWall &&
        w.scene->instances[id].name.find("box") == 0)
      box = id;
  ASSERT_NE(box, 0u);
  constexpr int kWalkers = 20;
  auto hits = [&](const WalkerProfile& p) {
    BodyProbe probe(w.caster, p);
    int n = 0;
    for (uint64_t seed = 1; seed <= kWalkers; ++seed) {
      WalkerAgent a(p, *w.scene, {0, 0.5}, {0, 12}, seed, &probe);
      std::vector<TrialEvent> ev;
      bool hit = false;
      for (int k = 0; k < 4000 && !a.done() && !hit; ++k) {
        a.Step(k * 0.05, 0.05, ev);
        const auto around = probe.Surroundings(a.position(), a.heading(), 0, 0.0);
        const auto c = around.find(box);
        hit = c != around.end() && c->second.clearance < 0;
      }
      n += hit;
    }
    return n;
  };
  WalkerProfile p = Steady("blindfolded_walker_user");
  p.veer = 0;
  ASSERT_TRUE(p.cane && p.rollator.cane_probe_time > 0);
  WalkerProfile numb = p;
  numb.cane_detect_center = 0;
  // Here the box is in the probed stretch at one stop: 14.5 % of the walkers miss it there (2.9
  // of 20 expected; no walking cane in this test to find it as the frame closes in).
  EXPECT_LE(hits(p), kWalkers * 3 / 10) << "the probe finds the box";
  EXPECT_EQ(hits(numb), kWalkers) << "a probe that feels nothing walks every walker into it";
}

// CaneSpeed() memoises CaneLawSpeed (60 bisections) per walker: bit-identical to the direct
// call, and so is the law speed built on it.
TEST(WalkerAgent, CaneSpeedIsTheDirectCaneLawSpeedBitForBit) {
  World w(kEmpty);
  for (const char* name : {"vi_cane_only", "blindfolded_walker_user", "novice_vi_user"}) {
    WalkerProfile p = LoadWalkerProfile(name);
    p.rollator.cane_probe_time = 0;  // the walking cane's law
    if (!p.cane) continue;
    WalkerAgent a(p, *w.scene, {0, 0.5}, {0, 20}, 1);
    const double direct = CaneLawSpeed(p, a.FrontReach());
    EXPECT_EQ(a.CaneSpeed(), direct) << name;
    EXPECT_EQ(a.CaneSpeed(), direct) << name << ": the memo again";
    const double law =
        std::max(StoppingSpeed(p.unaided_clear, p.reaction_time, p.comfortable_decel), direct);
    EXPECT_EQ(a.LawSpeed(0), p.sighted ? a.LawSpeed(0) : law) << name;
  }
}

TEST(WalkerProfile, RollatorKeysAreReadAndRangeChecked) {
  const WalkerProfile p = ParseWalkerProfile(
      "preferred_speed: 0.7\nrollator: {search_step_deg: 20, cane_probe_time: 3}\n", "r.yaml");
  EXPECT_NEAR(p.rollator.search_step, 20 * std::numbers::pi / 180, 1e-12);
  EXPECT_EQ(p.rollator.cane_probe_time, 3.0);
  const std::string msg = InputErrorOf([] {
    ParseWalkerProfile("preferred_speed: 0.7\nrollator: {search_step_deg: 120}\n", "r.yaml");
  });
  EXPECT_NE(msg.find("search_step_deg"), std::string::npos) << msg;
  EXPECT_NE(msg.find("r.yaml"), std::string::npos) << msg;
}

}  // namespace
}  // namespace etasim
