// `etasim trial` as a user runs it: its outputs, their byte-stability across --jobs, and its
// one-line exit-2 answers to bad input.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "scenes/isa_path.h"
#include "test_support.h"

namespace etasim {
namespace {

namespace fs = std::filesystem;

std::string Data(const std::string& name) {
  return std::string(ETASIM_SOURCE_DIR) + "/tests/data/trials/" + name;
}

std::string Slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(TrialCli, WritesResultsTrialsAndReportAndPrintsTheTable) {
  const std::string dir = test::TempDir("trial") + "/out";
  std::string out;
  ASSERT_EQ(
      test::RunEtasim("trial " + Data("cane_sign_box.yaml") + " --walkers 2 --out " + dir, &out), 0)
      << out;
  for (const char* label : {"collisions", "of them head", "falls", "near misses", "walking speed",
                            "PPWS", "reached goal", "turned back", "timed out", "realtime factor"})
    EXPECT_NE(out.find(label), std::string::npos) << label << "\n" << out;
  const auto r = nlohmann::json::parse(Slurp(dir + "/results.json"));
  for (const char* k : {"scenario", "scenario_sha256", "seed", "walkers", "profile", "device",
                        "summary", "detection", "timing"})
    EXPECT_TRUE(r.contains(k)) << k;
  EXPECT_EQ(r["walkers"], 2);
  const auto& c = r["summary"]["collisions"];
  EXPECT_TRUE(c.contains("mean") && c.contains("ci95") && c["ci95"].size() == 2);
  EXPECT_LE(c["ci95"][0].get<double>(), c["mean"].get<double>());
  EXPECT_GT(r["timing"]["realtime_factor"].get<double>(), 1.0);
  // Completion: the outcomes of the 2 walkers add up, each with its Wilson interval.
  int ended = 0;
  for (const char* k : {"reached_goal", "turned_back", "fell", "timed_out"}) {
    const auto& p = r["summary"]["completion"][k];
    ended += p["count"].get<int>();
    EXPECT_LE(p["ci95"][0].get<double>(), p["fraction"].get<double>()) << k;
    EXPECT_GE(p["ci95"][1].get<double>(), p["fraction"].get<double>()) << k;
  }
  EXPECT_EQ(ended, 2);
  std::ifstream lines(dir + "/trials.jsonl");
  int n = 0;
  for (std::string line; std::getline(lines, line); ++n) {
    const auto j = nlohmann::json::parse(line);
    for (const char* k : {"walker", "seed", "profile", "outcome", "metrics", "events", "path"})
      EXPECT_TRUE(j.contains(k)) << k;
    EXPECT_EQ(j["walker"], n);
  }
  EXPECT_EQ(n, 2);
  const std::string html = Slurp(dir + "/report.html");
  EXPECT_NE(html.find("<svg"), std::string::npos);
  EXPECT_NE(html.find("cane-sign-box"), std::string::npos);
}

TEST(TrialCli, SameSeedSameTrialsBytesAtOneAndTwoJobs) {
  const std::string base = test::TempDir("trial_jobs");
  std::string out;
  const std::string args = "trial " + Data("cane_sign_box.yaml") + " --walkers 4 -q --seed 11 ";
  ASSERT_EQ(test::RunEtasim(args + "--jobs 1 --out " + base + "/a", &out), 0) << out;
  ASSERT_EQ(test::RunEtasim(args + "--jobs 2 --out " + base + "/b", &out), 0) << out;
  const std::string a = Slurp(base + "/a/trials.jsonl"), b = Slurp(base + "/b/trials.jsonl");
  ASSERT_FALSE(a.empty());
  EXPECT_EQ(a, b);
  // results.json too, but for its wall-clock measurements.
  auto strip = [](nlohmann::json j) {
    j.erase("timing");
    j["detection"].erase("latency_ms");
    return j.dump();
  };
  EXPECT_EQ(strip(nlohmann::json::parse(Slurp(base + "/a/results.json"))),
            strip(nlohmann::json::parse(Slurp(base + "/b/results.json"))));
}

// The default trial's records are the same bytes on the AVX-512 path and on the path of a CPU
// without AVX-512 (scenes/isa_path.h): each run is a child with ETASIM_ISA set.
TEST(TrialCli, SameTrialsBytesOnTheAvx512AndAvx2Paths) {
  if (CpuIsa() < IsaPath::kAvx512)
    GTEST_SKIP() << "this CPU has no AVX-512: only its own path runs";
  const std::string base = test::TempDir("trial_isa");
  const char* saved = std::getenv("ETASIM_ISA");
  const std::string restore = saved ? saved : "";
  std::string out;
  const std::string args = "trial default --walkers 2 --jobs 2 -q --seed 5 ";
  setenv("ETASIM_ISA", "avx512", 1);
  const int native = test::RunEtasim(args + "--out " + base + "/avx512", &out);
  setenv("ETASIM_ISA", "avx2", 1);
  const int baseline = test::RunEtasim(args + "--out " + base + "/avx2", &out);
  if (saved)
    setenv("ETASIM_ISA", restore.c_str(), 1);
  else
    unsetenv("ETASIM_ISA");
  ASSERT_EQ(native, 0);
  ASSERT_EQ(baseline, 0) << out;
  const std::string a = Slurp(base + "/avx512/trials.jsonl"),
                    b = Slurp(base + "/avx2/trials.jsonl");
  ASSERT_FALSE(a.empty());
  EXPECT_EQ(a, b);
}

struct BadTrial {
  std::string name, args, expect;
};

class TrialBadInput : public ::testing::TestWithParam<BadTrial> {};

TEST_P(TrialBadInput, ExitsTwoWithOneLineAndWritesNothing) {
  const std::string base = test::TempDir("trial_bad_" + GetParam().name);
  std::ofstream(base + "/broken_encoding.yaml")
      << "name: broken\nmodality: vibrotactile\nactuators: [\n";
  std::ofstream(base + "/goal_in_box.yaml")
      << "name: goal-in-box\nworld:\n  corridor: {length: 10, width: 2}\n"
         "  obstacles: [{kind: box, size: [0.6, 0.6, 0.8], at: [0.0, 6.0]}]\n"
         "walker: {start: [0.0, 0.5], goal: [0.0, 6.0]}\n";
  std::ofstream(base + "/goal_behind.yaml")
      << "name: goal-behind\nworld: {corridor: {length: 10, width: 2}}\n"
         "walker: {start: [0.0, 5.0], goal: [0.0, 1.0]}\n";
  std::ofstream(base + "/goal_outside.yaml")
      << "name: goal-outside\nworld: {corridor: {length: 10, width: 2}}\n"
         "walker: {start: [0.0, 0.5], goal: [3.0, 5.0]}\n";
  std::ofstream(base + "/start_in_box.yaml")
      << "name: start-in-box\nworld:\n  corridor: {length: 10, width: 2}\n"
         "  obstacles: [{kind: box, size: [0.6, 0.6, 0.8], at: [0.0, 6.0]}]\n"
         "walker: {start: [0.0, 6.0], goal: [0.0, 9.0]}\n";
  std::string args = GetParam().args;
  for (size_t at; (at = args.find("$D")) != std::string::npos;) args.replace(at, 2, base);
  std::string out;
  EXPECT_EQ(test::RunEtasim("trial " + args + " --out " + base + "/out", &out), 2) << out;
  EXPECT_NE(out.find(GetParam().expect), std::string::npos) << out;
  EXPECT_EQ(std::count(out.begin(), out.end(), '\n'), 1) << out;
  EXPECT_FALSE(fs::exists(base + "/out"));
}

INSTANTIATE_TEST_SUITE_P(
    Trials, TrialBadInput,
    ::testing::Values(
        BadTrial{"profile", "default --profile astronaut",
                 "unknown profile 'astronaut' (allowed: blindfolded_sighted, "
                 "blindfolded_walker_user, novice_vi_user"},
        BadTrial{"encoding", "default --encoding smell",
                 "unknown encoding 'smell' (allowed: tongue_matrix"},
        BadTrial{"encoding_yaml", "default --encoding $D/broken_encoding.yaml",
                 "broken_encoding.yaml:"},
        BadTrial{"goal_inside", "$D/goal_in_box.yaml", "walker.goal: [0, 6] is inside 'box"},
        BadTrial{"goal_outside", "$D/goal_outside.yaml",
                 "walker.goal: [3, 5] is outside the corridor"},
        BadTrial{"start_inside", "$D/start_in_box.yaml", "walker.start: [0, 6] is inside 'box"},
        BadTrial{"goal_behind", "$D/goal_behind.yaml",
                 "walker.goal: [0, 1] is not ahead of walker.start"},
        BadTrial{"detector", "default --detector sonar", "'sonar' is not a detector"}),
    [](const auto& info) { return info.param.name; });

}  // namespace
}  // namespace etasim
