// `etasim sweep` (sim/study/sweep_runner.h): the grid of --param values, their parsing and limits,
// each point's scenario through the strict loader, and a real sweep whose figures move with the
// swept key, written the same bytes at one and two jobs.
#include <gtest/gtest.h>

#include <sstream>

#include "scenes/asset_paths.h"
#include "scenes/run_limits.h"
#include "scenes/scenario_loader.h"
#include "sim/study/scenario_edit.h"
#include "sim/study/sweep_grid.h"
#include "test_support.h"

namespace etasim {
namespace {

std::vector<std::string> Split(const std::string& line, char sep = ',') {
  std::vector<std::string> out;
  std::stringstream in(line);
  for (std::string f; std::getline(in, f, sep);) out.push_back(f);
  if (!line.empty() && line.back() == sep) out.push_back("");
  return out;
}

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

TEST(SweepGrid, ParsesPathAndValuesListsIncluded) {
  const SweepParam p = ParseSweepParam("lighting.sun.irradiance=0, 300,1000");
  EXPECT_EQ(p.path, "lighting.sun.irradiance");
  EXPECT_EQ(p.values, (std::vector<std::string>{"0", "300", "1000"}));
  EXPECT_TRUE(p.numeric());
  // Commas inside brackets belong to one value.
  const SweepParam start = ParseSweepParam("walker.start=[0, 0.5],[0.5,0.5]");
  EXPECT_EQ(start.values, (std::vector<std::string>{"[0, 0.5]", "[0.5,0.5]"}));
  EXPECT_FALSE(start.numeric());
  EXPECT_EQ(ParseSweepParam("world.people.0.speed=1").path, "world.people.0.speed");
}

TEST(SweepGrid, BadParamFormsAreOneLineNamingTheParam) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"lighting.sun.irradiance", "no '='"},
      {"=1,2", "no key path"},
      {"lighting..irradiance=1", "empty key"},
      {"lighting.sun.=1", "empty key"},
      {"lighting.sun-x=1", "has a '-'"},
      {"lighting.sun.irradiance=", "empty value"},
      {"lighting.sun.irradiance=1,,2", "empty value"},
      {"lighting.sun.irradiance=1,1", "given twice"},
      {"walker.start=[0,1", "not closed"},
      {"walker.start=0]", "without its opening"},
  };
  for (const auto& [arg, why] : cases) {
    const std::string msg = InputErrorOf([&] { ParseSweepParam(arg); });
    EXPECT_TRUE(Contains(msg, "--param")) << arg;
    EXPECT_TRUE(Contains(msg, "'" + arg + "'")) << arg;
    EXPECT_TRUE(Contains(msg, why)) << arg;
  }
}

TEST(SweepGrid, IsTheProductLastParamFastest) {
  const SweepGrid g({ParseSweepParam("a=1,2"), ParseSweepParam("b=x,y,z")});
  ASSERT_EQ(g.size(), 6u);
  std::vector<std::string> seen;
  for (size_t i = 0; i < g.size(); ++i) seen.push_back(Describe(g.Point(i)));
  EXPECT_EQ(seen, (std::vector<std::string>{"a=1 b=x", "a=1 b=y", "a=1 b=z", "a=2 b=x", "a=2 b=y",
                                            "a=2 b=z"}));
  EXPECT_EQ(g.IndexOf(4, 0), 1u);
  EXPECT_EQ(g.IndexOf(4, 1), 1u);
  EXPECT_TRUE(Contains(InputErrorOf([] {
                         SweepGrid({ParseSweepParam("a=1"), ParseSweepParam("a=2")});
                       }),
                       "'a' is given twice"));
}

SweepParam Values(const std::string& path, size_t n) {
  SweepParam p{path, {}};
  for (size_t i = 0; i < n; ++i) p.values.push_back(std::to_string(i));
  return p;
}

TEST(SweepGrid, RefusesMoreThanTheLimitOfPointsUpFront) {
  EXPECT_EQ(SweepGrid({Values("a", 100), Values("b", 100)}).size(), kMaxSweepPoints);
  const std::string msg = InputErrorOf([] { SweepGrid({Values("a", 100), Values("b", 101)}); });
  EXPECT_TRUE(Contains(msg, "a grid of 100 x 101 = 10100 points (allowed: at most 10000"));
  // A product that would overflow size_t is refused the same way.
  EXPECT_TRUE(Contains(InputErrorOf([] { SweepGrid({Values("a", 10001)}); }), "at most 10000"));
  EXPECT_TRUE(Contains(InputErrorOf([] {
                         SweepGrid({Values("a", 5000), Values("b", 5000), Values("c", 5000)});
                       }),
                       "5000 x 5000 x 5000 = 125000000000 points"));
}

TEST(ScenarioEdit, SetsKeysCreatesMissingMappingsAndTheLoaderReadsThem) {
  const std::string text = DefaultScenarioText(), name = AssetPath("scenarios/default.yaml");
  const Scenario s = ParseScenario(ApplyAssignments(text, {{"lighting.sun.irradiance", "900"},
                                                           {"device.sensor.pitch_deg", "-20"},
                                                           {"world.people.0.speed", "0.7"},
                                                           {"world.clutter.posters.per_10m", "3"}}),
                                   name);
  EXPECT_EQ(s.lighting.sun.irradiance, 900);
  ASSERT_TRUE(s.device.sensor.pitch.has_value());
  EXPECT_NEAR(*s.device.sensor.pitch, -20 * M_PI / 180, 1e-12);
  ASSERT_FALSE(s.people.empty());
  EXPECT_EQ(s.people[0].speed, 0.7);
  ASSERT_TRUE(s.clutter.has_value());
  EXPECT_EQ(s.clutter->posters.per_10m, 3);
  // The rest is the scenario as written.
  const Scenario d = DefaultScenario();
  EXPECT_EQ(s.obstacles.size(), d.obstacles.size());
  EXPECT_EQ(s.walker.goal, d.walker.goal);
  // A key the format does not have is added to the tree and refused by the loader.
  EXPECT_TRUE(
      Contains(InputErrorOf([&] {
                 ParseScenario(ApplyAssignments(text, {{"lighting.sun.brightness", "1"}}), name);
               }),
               "brightness"));
}

TEST(ScenarioEdit, RefusesPathsThroughValuesPastListsAndWholeLists) {
  const std::string text = DefaultScenarioText();
  EXPECT_TRUE(Contains(
      InputErrorOf([&] {
        ApplyAssignments(text, {{"world.people", "3"}});
      }),
      "--param world.people=3: 'world.people' is a list of entries (allowed: a key of one entry"));
  EXPECT_TRUE(Contains(InputErrorOf([&] {
                         ApplyAssignments(text, {{"world.people.5.speed", "1"}});
                       }),
                       "'world.people' has 1 entries (allowed index 0..0)"));
  EXPECT_TRUE(Contains(InputErrorOf([&] {
                         ApplyAssignments(text, {{"world.people.x.speed", "1"}});
                       }),
                       "'world.people' is a list"));
  EXPECT_TRUE(Contains(InputErrorOf([&] {
                         ApplyAssignments(text, {{"seed.value", "1"}});
                       }),
                       "'seed' is a value"));
  EXPECT_TRUE(Contains(InputErrorOf([&] {
                         ApplyAssignments(text, {{"lighting.indoor", "[1"}});
                       }),
                       "is not a YAML value"));
}

// The CLI's errors: exit 2, one line naming the --param, nothing written.
TEST(SweepCli, BadParamsExitTwoWithOneLineNamingTheParam) {
  const std::string base = test::TempDir("sweep_bad");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"--param lighting.sun.brightness=1",
       "--param lighting.sun.brightness=1: lighting.sun.brightness: unknown key (allowed: "
       "azimuth_deg"},
      {"--param lighting.sun.irradiance=0,2000",
       "--param lighting.sun.irradiance=2000: lighting.sun.irradiance:"},
      {"--param device.sensor.pitch_deg=-10,abc",
       "--param device.sensor.pitch_deg=abc: device.sensor.pitch_deg:"},
      {"--param world.people=0,2", "'world.people' is a list of entries"},
      {"--param lighting.sun.irradiance", "no '='"},
      {"--param a=1,2 --param b=1", "--param a=1: a: unknown key"},
  };
  int k = 0;
  for (const auto& [args, expect] : cases) {
    const std::string out_dir = base + "/o" + std::to_string(k++);
    std::string out;
    EXPECT_EQ(test::RunEtasim("sweep default " + args + " --walkers 1 -q --out " + out_dir, &out),
              2)
        << out;
    EXPECT_TRUE(test::IsOneLine(out)) << out;
    EXPECT_TRUE(Contains(out, expect)) << args;
  }
  EXPECT_TRUE(test::List(base).empty());  // no output folder, no partial one
  std::string values;                     // 101 x 100: refused before any scenario work
  for (int i = 0; i < 101; ++i) values.append(i ? "," : "").append(std::to_string(i));
  std::string out;
  EXPECT_EQ(test::RunEtasim("sweep default --param a=" + values + " --param b=" +
                                values.substr(0, values.rfind(',')) + " --out " + base + "/big",
                            &out),
            2);
  EXPECT_TRUE(test::IsOneLine(out)) << out;
  EXPECT_TRUE(Contains(out, "= 10100 points (allowed: at most 10000")) << out;
  // 11 points of 10 000 walkers: more trials than one sweep runs, refused before any walker.
  EXPECT_EQ(
      test::RunEtasim(
          "sweep default --param lighting.sun.irradiance=0,1,2,3,4,5,6,7,8,9,10 --walkers 10000 "
          "--out " +
              base + "/many",
          &out),
      2);
  EXPECT_TRUE(test::IsOneLine(out)) << out;
  EXPECT_TRUE(
      Contains(out, "a sweep of 11 points and 110000 trials (allowed: at most 100000 trials"))
      << out;
  EXPECT_TRUE(test::List(base).empty());
}

// A real sweep: the sun on the lighting scene (a walker approaching a sunlit wall), dark and
// full. More sun drowns the Kinect's pattern: valid depth falls, which only happens if the
// swept value reaches the trial. Two jobs give the same bytes as one.
TEST(SweepCli, SunSweepLosesValidDepthAndIsTheSameBytesAtOneAndTwoJobs) {
  const std::string base = test::TempDir("sweep_sun");
  const std::string args =
      "sweep " + AssetPath("scenarios/lighting/wall_ahead.yaml") +
      " --param lighting.sun.irradiance=0,1000 --param device.sensor.pitch_deg=-10"
      " --walkers 1 -q ";
  std::string out;
  ASSERT_EQ(test::RunEtasim(args + "--jobs 1 --out " + base + "/a", &out), 0) << out;
  ASSERT_EQ(test::RunEtasim(args + "--jobs 2 --out " + base + "/b", &out), 0) << out;
  const std::string csv = test::ReadFile(base + "/a/sweep.csv");
  const std::vector<std::string> lines = Lines(csv);
  ASSERT_EQ(lines.size(), 3u) << csv;
  std::vector<std::string> header = {"lighting.sun.irradiance", "device.sensor.pitch_deg",
                                     "walkers"};
  for (const char* m : {"valid_depth", "recall", "warning_latency_s", "collisions",
                        "walking_speed_m_s", "ppws", "reached_goal"})
    for (const char* f : {"_mean", "_ci_lo", "_ci_hi"}) header.push_back(std::string(m) + f);
  EXPECT_EQ(Split(lines[0]), header);
  const auto dark = Split(lines[1]), sun = Split(lines[2]);
  ASSERT_EQ(dark.size(), header.size());
  ASSERT_EQ(sun.size(), header.size());
  EXPECT_EQ(dark[0], "0");
  EXPECT_EQ(sun[0], "1000");
  EXPECT_EQ(dark[1], "-10");
  EXPECT_EQ(dark[2], "1");
  const double valid_dark = std::stod(dark[3]), valid_sun = std::stod(sun[3]);
  EXPECT_GT(valid_dark, 0.8) << csv;
  EXPECT_LT(valid_sun, valid_dark - 0.05) << csv;
  // Every row has its walking speed and reached goal.
  for (const auto& row : {dark, sun}) {
    EXPECT_FALSE(row[15].empty()) << csv;
    EXPECT_FALSE(row[21].empty()) << csv;
  }
  EXPECT_EQ(csv, test::ReadFile(base + "/b/sweep.csv"));
  EXPECT_EQ(test::ReadFile(base + "/a/sweep.html"), test::ReadFile(base + "/b/sweep.html"));
  // The plots: each figure over the key with more than one value, linked from the page.
  const std::vector<std::string> plots = test::List(base + "/a/plots");
  EXPECT_EQ(plots.size(), 7u);
  EXPECT_TRUE(Contains(test::ReadFile(base + "/a/plots/valid_depth_vs_lighting.sun.irradiance.png"),
                       "PNG"));
  const std::string html = test::ReadFile(base + "/a/sweep.html");
  for (const std::string& p : plots) {
    EXPECT_TRUE(Contains(html, "plots/" + p));
    EXPECT_EQ(test::ReadFile(base + "/a/plots/" + p), test::ReadFile(base + "/b/plots/" + p)) << p;
  }
}

}  // namespace
}  // namespace etasim
