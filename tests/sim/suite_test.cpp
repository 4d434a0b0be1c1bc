// Suites (issue 14): the strict suite schema, shards merged into the bytes of one run, resume
// after SIGKILL with no trial lost or run twice, failing thresholds as exit 1 and JUnit failures.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>

#include "scenes/input_error.h"
#include "scenes/suite_spec.h"
#include "sim/study/suite_results.h"
#include "test_support.h"

namespace etasim {
namespace {

namespace fs = std::filesystem;

std::string Suite(const std::string& name) {
  return std::string(ETASIM_SOURCE_DIR) + "/tests/data/suites/" + name;
}

// results.json without its timing block, the one part that measures the machine.
std::string ResultsWithoutTiming(const std::string& dir) {
  nlohmann::json j = nlohmann::json::parse(test::ReadFile(dir + "/results.json"));
  EXPECT_TRUE(j.contains("timing"));
  j.erase("timing");
  return j.dump(2);
}

std::vector<std::string> SortedLines(const std::string& path) {
  std::istringstream in(test::ReadFile(path));
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  std::sort(lines.begin(), lines.end());
  return lines;
}

SuiteSpec Parse(const std::string& text) {
  return ParseSuite(text, Suite("inline.yaml"));
}

TEST(SuiteSpec, CasesAreScenariosTimesDevicesTimesProfilesWithTheirBaseline) {
  const SuiteSpec s = LoadSuite(Suite("tiny.yaml"));
  ASSERT_EQ(s.cases.size(), 4u);
  EXPECT_EQ(s.trials(), 12u);
  EXPECT_EQ(s.cases[0].id, "corridor/short_corridor/scenario/trained_vi_user");
  EXPECT_EQ(s.cases[0].baseline, "corridor/short_corridor/none/trained_vi_user");
  EXPECT_TRUE(s.cases[2].is_baseline);
  EXPECT_TRUE(s.cases[2].expects.empty());   // a baseline is the reference, not checked itself
  ASSERT_EQ(s.cases[0].expects.size(), 3u);  // the suite's expect, then the group's
  EXPECT_EQ(s.cases[0].expects[0].figure, "falls.mean");
  EXPECT_TRUE(s.cases[0].expects[2].paired);
  // Seeds: a function of the suite seed and replicate only.
  EXPECT_EQ(s.cases[0].seed, SuiteCaseSeed(11, 0));
  EXPECT_NE(SuiteCaseSeed(11, 0), SuiteCaseSeed(11, 1));
  EXPECT_NE(SuiteCaseSeed(11, 0), SuiteCaseSeed(12, 0));
}

TEST(SuiteSpec, BadSuitesAreOneLineNamingFileLineAndKey) {
  const std::string head = "groups:\n  - scenarios: [short_corridor.yaml]\n";
  EXPECT_TRUE(Contains(InputErrorOf([&] { Parse("nme: x\n" + head); }), "nme"));
  EXPECT_TRUE(Contains(InputErrorOf([&] { Parse("name: x\n"); }), "groups: missing"));
  EXPECT_TRUE(Contains(InputErrorOf([&] { Parse(head + "    devices: [seed009_x]\n"); }),
                       "inline.yaml:3: groups[0].devices: 'seed009_x' is not a device preset"));
  EXPECT_TRUE(
      Contains(InputErrorOf([&] { Parse(head + "    expect: [\"collisions.mean =< 1\"]\n"); }),
               "inline.yaml:3: groups[0].expect: 'collisions.mean =< 1' has no comparison"));
  EXPECT_TRUE(
      Contains(InputErrorOf([&] { Parse(head + "    expect: [\"collisions.mean <= x\"]\n"); }),
               "does not end in a finite number"));
  EXPECT_TRUE(Contains(
      InputErrorOf([&] { Parse(head + "    expect: [\"collisions - baseline <= 0\"]\n"); }),
      "the group names none"));
  EXPECT_TRUE(Contains(InputErrorOf([&] { Parse("groups:\n  - scenarios: [missing.yaml]\n"); }),
                       "no such scenario file 'missing.yaml'"));
  EXPECT_TRUE(Contains(InputErrorOf([&] { Parse(head + "    walkers: 0\n"); }), "walkers"));
  EXPECT_TRUE(Contains(InputErrorOf([&] { Parse(head + "    baseline: seed003_belt\n"); }),
                       "is not one of the group's devices"));
  EXPECT_TRUE(
      Contains(InputErrorOf([&] {
                 Parse("groups:\n  - scenarios: [short_corridor.yaml, short_corridor.yaml]\n");
               }),
               "appears twice"));
  EXPECT_TRUE(
      Contains(InputErrorOf([&] { LoadSuite("no_such_suite"); }), "is not a built-in suite"));
}

TEST(SuiteSpec, UnknownFiguresAreRefusedBeforeAnyTrial) {
  const std::string head = "groups:\n  - scenarios: [short_corridor.yaml]\n";
  EXPECT_TRUE(Contains(InputErrorOf([&] {
                         ValidateSuiteFigures(
                             Parse(head + "    expect: [\"collision.mean <= 1\"]\n"));
                       }),
                       "inline.yaml:3: expect: 'collision.mean' in 'collision.mean <= 1' is not a "
                       "figure (allowed: "));
  EXPECT_TRUE(Contains(InputErrorOf([&] {
                         ValidateSuiteFigures(
                             Parse(head + "    expect: [\"detection.object.recal >= 0.7\"]\n"));
                       }),
                       "detection.object.recall"));  // the allowed list names the real one
  ValidateSuiteFigures(
      Parse(head +
            "    expect: [\"detection.object.recall >= 0.7\", \"walking_speed.ci95_lo >= 0.5\", "
            "\"reached_goal.fraction >= 0.9\"]\n"));
}

TEST(SuiteCli, ShardsMergedAreTheUnshardedRunByteForByte) {
  const std::string dir = test::TempDir("suite_shards");
  std::string out;
  ASSERT_EQ(
      test::RunEtasim("suite " + Suite("tiny.yaml") + " --jobs 2 -q --out " + dir + "/all", &out),
      0)
      << out;
  EXPECT_EQ(SortedLines(dir + "/all/trials.jsonl").size(), 12u);
  for (const char* f : {"results.json", "junit.xml", "report.html", "suite.json"})
    EXPECT_TRUE(fs::exists(dir + "/all/" + f)) << f;
  std::string shards;
  for (int i = 0; i < 3; ++i) {
    const std::string s = dir + "/s" + std::to_string(i);
    ASSERT_EQ(test::RunEtasim("suite " + Suite("tiny.yaml") + " --jobs 1 -q --shard " +
                                  std::to_string(i) + "/3 --out " + s,
                              &out),
              0)
        << out;
    EXPECT_FALSE(fs::exists(s + "/results.json"));  // a shard alone is no result
    EXPECT_EQ(SortedLines(s + "/trials.jsonl").size(), 4u);
    shards += " " + s;
  }
  ASSERT_EQ(test::RunEtasim("merge" + shards + " -q --out " + dir + "/merged", &out), 0) << out;
  EXPECT_EQ(ResultsWithoutTiming(dir + "/merged"), ResultsWithoutTiming(dir + "/all"));
  EXPECT_EQ(test::ReadFile(dir + "/merged/junit.xml"), test::ReadFile(dir + "/all/junit.xml"));
  EXPECT_EQ(SortedLines(dir + "/merged/trials.jsonl"), SortedLines(dir + "/all/trials.jsonl"));
  // Every trial exactly once: a missing shard and a shard given twice are refused by name.
  EXPECT_EQ(test::RunEtasim("merge " + dir + "/s0 " + dir + "/s1 --out " + dir + "/m2", &out), 2);
  EXPECT_TRUE(test::IsOneLine(out));
  EXPECT_TRUE(Contains(out, "walker 2 is missing"));
  EXPECT_EQ(test::RunEtasim("merge " + dir + "/s0 " + dir + "/s0 " + dir + "/s1 " + dir +
                                "/s2 --out " + dir + "/m3",
                            &out),
            2);
  EXPECT_TRUE(test::IsOneLine(out));
  EXPECT_TRUE(Contains(out, "a second time"));
  EXPECT_FALSE(fs::exists(dir + "/m2"));
  EXPECT_FALSE(fs::exists(dir + "/m3"));
  // The Slurm array's variables pick the same slice as --shard.
  ASSERT_EQ(
      test::RunShell("SLURM_ARRAY_TASK_ID=1 SLURM_ARRAY_TASK_COUNT=3 " ETASIM_BINARY " suite " +
                         Suite("tiny.yaml") + " -q --out " + dir + "/env1",
                     &out),
      0)
      << out;
  EXPECT_EQ(SortedLines(dir + "/env1/trials.jsonl"), SortedLines(dir + "/s1/trials.jsonl"));
}

TEST(SuiteCli, ResumeAfterSigkillLosesNoTrialAndRunsNoneTwice) {
  const std::string dir = test::TempDir("suite_resume");
  std::string out;
  ASSERT_EQ(
      test::RunEtasim("suite " + Suite("tiny.yaml") + " --jobs 1 -q --out " + dir + "/whole", &out),
      0)
      << out;
  // Kill it once some trials are logged, then cut the last line as a kill mid-write would.
  const std::string run =
      ETASIM_BINARY " suite " + Suite("tiny.yaml") + " --jobs 1 -q --out " + dir + "/killed";
  ASSERT_EQ(test::RunShell(
                run +
                    " & pid=$!\n"
                    "while [ \"$(cat " +
                    dir +
                    "/killed/trials.jsonl 2>/dev/null | wc -l)\" -lt 4 ]; do sleep 0.05; done\n"
                    "kill -9 $pid; wait $pid; printf '{\"case\": \"corridor/sho' >> " +
                    dir + "/killed/trials.jsonl\n",
                &out),
            0)
      << out;
  const auto partial = SortedLines(dir + "/killed/trials.jsonl");
  ASSERT_GE(partial.size(), 5u);
  ASSERT_LT(partial.size(), 13u);
  EXPECT_FALSE(fs::exists(dir + "/killed/results.json"));
  // Without --resume the folder is refused; with it the run finishes.
  EXPECT_EQ(test::RunEtasim("suite " + Suite("tiny.yaml") + " --out " + dir + "/killed", &out), 2);
  EXPECT_TRUE(test::IsOneLine(out));
  EXPECT_TRUE(Contains(out, "--resume"));
  ASSERT_EQ(
      test::RunEtasim(
          "suite " + Suite("tiny.yaml") + " --jobs 2 -q --resume --out " + dir + "/killed", &out),
      0)
      << out;
  EXPECT_EQ(SortedLines(dir + "/killed/trials.jsonl"), SortedLines(dir + "/whole/trials.jsonl"));
  EXPECT_EQ(ResultsWithoutTiming(dir + "/killed"), ResultsWithoutTiming(dir + "/whole"));
  // A resume of a finished run runs nothing more.
  ASSERT_EQ(test::RunEtasim("suite " + Suite("tiny.yaml") + " -q --resume --out " + dir + "/killed",
                            &out),
            0)
      << out;
  EXPECT_EQ(SortedLines(dir + "/killed/trials.jsonl").size(), 12u);
}

TEST(SuiteCli, AFailingThresholdIsExitOneWithTheTableAndAJunitFailure) {
  const std::string dir = test::TempDir("suite_fail");
  std::string out;
  ASSERT_EQ(test::RunEtasim("suite " + Suite("failing.yaml") + " -q --out " + dir + "/o", &out), 1)
      << out;
  EXPECT_TRUE(Contains(out, "1 failed"));
  EXPECT_TRUE(Contains(out, "time.mean <= 0.5"));
  const std::string junit = test::ReadFile(dir + "/o/junit.xml");
  EXPECT_TRUE(Contains(junit, "failures=\"1\""));
  EXPECT_TRUE(Contains(junit, "<failure message=\"time.mean &lt;= 0.5: "));
  EXPECT_EQ(junit.find("reached_goal &gt;= 0:"),
            std::string::npos);  // the passing check is no failure
  const auto results = nlohmann::json::parse(test::ReadFile(dir + "/o/results.json"));
  EXPECT_FALSE(results["pass"].get<bool>());
  EXPECT_FALSE(results["cases"][0]["checks"][0]["pass"].get<bool>());
  EXPECT_TRUE(results["cases"][0]["checks"][1]["pass"].get<bool>());
  EXPECT_GT(results["cases"][0]["checks"][0]["figure"].get<double>(), 0.5);
  EXPECT_TRUE(Contains(test::ReadFile(dir + "/o/report.html"), "FAIL"));
}

TEST(SuiteCli, BadSuitesAndFlagsExitTwoWithOneLineAndNoOutput) {
  const std::string dir = test::TempDir("suite_bad");
  std::string out;
  test::RunShell("printf 'groups:\\n  - scenarios: [" + Suite("short_corridor.yaml") +
                     "]\\n    expect: [\"collision.mean <= 1\"]\\n' > " + dir + "/bad.yaml",
                 &out);
  for (const std::string& args :
       {"suite " + dir + "/bad.yaml --out " + dir + "/o", "suite nosuch --out " + dir + "/o",
        "suite " + Suite("tiny.yaml") + " --shard 3/3 --out " + dir + "/o",
        "suite " + Suite("tiny.yaml") + " --shard x --out " + dir + "/o",
        "suite " + Suite("tiny.yaml") + " --jobs -1 --out " + dir + "/o",
        "merge " + dir + " --out " + dir + "/o"}) {
    EXPECT_EQ(test::RunEtasim(args, &out), 2) << args << "\n" << out;
    EXPECT_TRUE(test::IsOneLine(out)) << args;
    EXPECT_FALSE(fs::exists(dir + "/o")) << args;
  }
  EXPECT_EQ(test::RunEtasim("suite " + dir + "/bad.yaml --out " + dir + "/o", &out), 2);
  EXPECT_TRUE(Contains(out, "bad.yaml:3: expect: 'collision.mean'"));
}

}  // namespace
}  // namespace etasim
