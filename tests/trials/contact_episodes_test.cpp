// Hits as contacts started, on a real corridor (scenes/corridor.cpp): a scripted body bumps,
// steps back and bumps again, slides along a wall, or passes close; and the body is stopped at
// a wall (BodyProbe::Reachable) instead of walking through it.
#include "trials/contact_episodes.h"

#include <gtest/gtest.h>

#include <vector>

#include "scenes/scenario_loader.h"
#include "sensors/ray_caster.h"
#include "trials/body_probe.h"
#include "trials/walker_profile.h"

namespace etasim {
namespace {

// Seed 004 Table II's empty hallway (assets/scenarios/seed004_table2/hallway_empty.yaml): walls
// at x = +-0.9 m, an end wall at y = 31 m.
struct Hallway {
  Hallway()
      : scenario(ParseScenario(
            "name: hallway\nworld: {corridor: {length: 31, width: 1.8, height: 2.6, end: wall}}\n",
            "hallway.yaml")),
        scene(std::make_shared<Scene>(BuildScene(scenario))),
        geometry(std::make_shared<SceneGeometry>(scene)),
        caster(geometry),
        profile(LoadWalkerProfile("sighted")),
        probe(caster, profile) {}
  std::map<InstanceId, Contact> At(double x, double y) const {
    return probe.Surroundings({x, y}, 0, 0, 0.3);  // the trial loop's near-miss margin
  }
  // x of the body's centre touching the right wall.
  double Touch() const { return 0.9 - profile.body_radius; }
  Scenario scenario;
  std::shared_ptr<Scene> scene;
  std::shared_ptr<SceneGeometry> geometry;
  RayCaster caster;
  WalkerProfile profile;
  BodyProbe probe;
};

// Feeds a path of body centres (x, y) to the episodes, facing +y.
int Hits(const Hallway& h, ContactEpisodes& e, const std::vector<Eigen::Vector2d>& path) {
  for (const auto& p : path) e.Update(h.At(p.x(), p.y()), p);
  return e.hits();
}

// From x0 to x1 in 1 cm steps at y (a walk towards or away from the right wall).
void Line(std::vector<Eigen::Vector2d>& path, double x0, double x1, double y) {
  const int n = int(std::abs(x1 - x0) / 0.01);
  for (int i = 0; i <= n; ++i) path.emplace_back(x0 + (x1 - x0) * i / n, y);
}

TEST(ContactEpisodes, BumpStepBackBeyondTheReleaseAndBumpAgainIsTwoHits) {
  const Hallway h;
  const double touch = h.Touch();
  std::vector<Eigen::Vector2d> path;
  Line(path, 0.0, touch + 0.02, 5.0);
  Line(path, touch + 0.02, touch - kReleaseClearance - 0.05, 5.2);  // a step away
  Line(path, touch - kReleaseClearance - 0.05, touch + 0.02, 5.4);  // veered back into it
  ContactEpisodes e;
  EXPECT_EQ(Hits(h, e, path), 2);
  EXPECT_EQ(e.NearMisses(0.3), 0) << "the wall was hit: not a near miss";
  // Backing off less than the release clearance is the same contact.
  std::vector<Eigen::Vector2d> rub;
  Line(rub, 0.0, touch + 0.02, 5.0);
  Line(rub, touch + 0.02, touch - kReleaseClearance / 2, 5.2);
  Line(rub, touch - kReleaseClearance / 2, touch + 0.02, 5.4);
  ContactEpisodes f;
  EXPECT_EQ(Hits(h, f, rub), 1);
}

TEST(ContactEpisodes, SlidingAlongTheWallIsOneHit) {
  const Hallway h;
  std::vector<Eigen::Vector2d> path;
  // 8 m along the wall, rubbing in and out of contact by a few millimetres.
  for (int i = 0; i < 400; ++i)
    path.emplace_back(h.Touch() + (i % 3 == 0 ? -0.01 : 0.01), 2.0 + 0.02 * i);
  ContactEpisodes e;
  const std::vector<Contact> first = e.Update(h.At(h.Touch() + 0.01, 1.9), {h.Touch() + 0.01, 1.9});
  ASSERT_EQ(first.size(), 1u);
  EXPECT_EQ(h.scene->instances.at(first[0].instance).name, "wall_right");
  EXPECT_EQ(Hits(h, e, path), 1);
}

TEST(ContactEpisodes, AThingTheRaysLoseWhileTheBodyStandsIsTheSameContact) {
  // The probe's rays miss a thin chair leg at some headings: the body has not moved away.
  const Hallway h;
  const Eigen::Vector2d at(h.Touch() + 0.01, 3.0);
  ContactEpisodes e;
  for (int i = 0; i < 10; ++i)
    e.Update(i % 2 ? std::map<InstanceId, Contact>{} : h.At(at.x(), at.y()), at);
  EXPECT_EQ(e.hits(), 1);
}

TEST(ContactEpisodes, PassingCloseIsANearMissNotAHit) {
  const Hallway h;
  std::vector<Eigen::Vector2d> path;
  for (int i = 0; i < 100; ++i) path.emplace_back(h.Touch() - 0.15, 2.0 + 0.05 * i);
  ContactEpisodes e;
  EXPECT_EQ(Hits(h, e, path), 0);
  EXPECT_EQ(e.NearMisses(0.3), 1);
  EXPECT_EQ(e.NearMisses(0.1), 0);
}

TEST(BodyProbe, AWallStopsTheBodyWhichSlidesAlongIt) {
  const Hallway h;
  const double touch = h.Touch();
  // Into the side wall at a slant: the part along the wall is walked, the part into it not.
  const Eigen::Vector2d from(touch - 0.01, 5.0), into(touch + 0.05, 5.04);
  const Eigen::Vector2d got = h.probe.Reachable(from, into, 0, h.At(into.x(), into.y()));
  EXPECT_LE(got.x(), touch + 0.005);
  EXPECT_NEAR(got.y(), 5.04, 1e-9);
  EXPECT_GE(h.probe.Penetration(h.At(got.x(), got.y())), -0.005);
  // Head-on into the end wall: stopped, and set back by the bump's recoil (8 cm).
  const double end = 31 - h.profile.body_radius;
  const Eigen::Vector2d before(0, end - 0.02), through(0, end + 0.3);
  const Eigen::Vector2d held = h.probe.Reachable(before, through, 0, h.At(0, end + 0.3));
  EXPECT_NEAR(held.y(), end - 0.10, 1e-9);
  EXPECT_NEAR(held.x(), 0, 1e-9);
  EXPECT_GT(h.probe.Penetration(h.At(held.x(), held.y())), -1e-9);
  // A free step is walked as it is.
  const Eigen::Vector2d free_to(0.1, 10.05);
  EXPECT_EQ(h.probe.Reachable({0.1, 10}, free_to, 0, h.At(0.1, 10.05)), free_to);
}

}  // namespace
}  // namespace etasim
