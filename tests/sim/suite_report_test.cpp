// A suite's report (issue 14): one row per case with a link to its trial report, plots as
// embedded PNGs that are also files, nothing fetched from the network; the progress lines with
// their ETA; the `paper:` fields of the replication suite and their one-line errors.
#include "sim/study/suite_report.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <regex>

#include "scenes/input_error.h"
#include "scenes/suite_spec.h"
#include "sim/cli/progress.h"
#include "sim/study/suite_results.h"
#include "sim/study/suite_runner.h"
#include "test_support.h"

namespace etasim {
namespace {

namespace fs = std::filesystem;

std::string Suite(const std::string& name) {
  return std::string(ETASIM_SOURCE_DIR) + "/tests/data/suites/" + name;
}

SuiteSpec Parse(const std::string& text) {
  return ParseSuite(text, Suite("inline.yaml"));
}

size_t Count(const std::string& text, const std::string& part) {
  size_t n = 0;
  for (size_t at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) ++n;
  return n;
}

// Every match of the first group of `pattern` in `text`.
std::vector<std::string> Matches(const std::string& text, const std::string& pattern) {
  std::vector<std::string> out;
  const std::regex re(pattern);
  for (auto it = std::sregex_iterator(text.begin(), text.end(), re); it != std::sregex_iterator();
       ++it)
    out.push_back((*it)[1].str());
  return out;
}

TEST(Progress, DurationsAndTheEtaFromTheRateSoFar) {
  EXPECT_EQ(FormatDuration(0), "0s");
  EXPECT_EQ(FormatDuration(59.4), "59s");
  EXPECT_EQ(FormatDuration(65), "1m05s");
  EXPECT_EQ(FormatDuration(3725), "1h02m");
  EXPECT_EQ(FormatDuration(NAN), "--");
  EXPECT_EQ(FormatDuration(-1), "--");
  EXPECT_TRUE(std::isnan(EtaSeconds(0, 10, 5)));  // no rate before the first trial
  EXPECT_DOUBLE_EQ(EtaSeconds(2, 10, 4), 16);     // 2 s a trial, 8 to go
  EXPECT_DOUBLE_EQ(EtaSeconds(10, 10, 4), 0);
}

TEST(Progress, PlainLinesAndTheBar) {
  EXPECT_EQ(ProgressText("suite", 3, 10, 12, false), "suite: 3/10 (30%) 12s, eta 28s");
  EXPECT_EQ(ProgressText("suite", 0, 10, 1, false), "suite: 0/10 (0%) 1s, eta --");
  EXPECT_EQ(ProgressText("suite", 10, 10, 40, false), "suite: 10/10 (100%) 40s, done");
  EXPECT_EQ(ProgressText("suite", 5, 10, 90, true),
            "suite [###############               ] 5/10 1m30s eta 1m30s");
}

TEST(SuiteSpec, PaperFiguresAreReadPerCaseAndTheirErrorsAreOneLine) {
  const std::string head =
      "groups:\n  - scenarios: [short_corridor.yaml]\n    devices: [scenario, none]\n";
  const SuiteSpec s =
      Parse(head +
            "    cane_with_device: false\n"
            "    paper:\n"
            "      - {figure: walking_speed.mean, value: 0.61, source: seed 003 section V}\n"
            "      - {figure: time.mean, value: 167, source: seed 004 Table II, device: none}\n");
  ASSERT_EQ(s.cases.size(), 2u);
  ASSERT_EQ(s.cases[0].paper.size(), 1u);  // the device case: the figure for every case only
  EXPECT_EQ(s.cases[0].paper[0].figure, "walking_speed.mean");
  EXPECT_DOUBLE_EQ(s.cases[0].paper[0].value, 0.61);
  EXPECT_EQ(s.cases[0].paper[0].source, "seed 003 section V");
  EXPECT_EQ(s.cases[0].paper[0].line, 6);
  ASSERT_EQ(s.cases[1].paper.size(), 2u);  // and the one for `none`
  EXPECT_DOUBLE_EQ(s.cases[1].paper[1].value, 167);
  EXPECT_TRUE(s.cases[0].no_cane);   // the device case walks without the cane
  EXPECT_FALSE(s.cases[1].no_cane);  // walking without a device keeps it
  ValidateSuiteFigures(s);
  // One map instead of a list.
  EXPECT_EQ(
      Parse(head + "    paper: {figure: time.mean, value: 1, source: x}\n").cases[0].paper.size(),
      1u);
  EXPECT_TRUE(
      Contains(InputErrorOf([&] { Parse(head + "    paper: {figure: time.mean, source: x}\n"); }),
               "inline.yaml:4: groups[0].paper.value: missing"));
  EXPECT_TRUE(Contains(
      InputErrorOf([&] { Parse(head + "    paper: {figure: time.mean, value: x, source: x}\n"); }),
      "groups[0].paper.value"));
  EXPECT_TRUE(Contains(InputErrorOf([&] {
                         Parse(head +
                               "    paper: {figure: time.mean, value: 1, source: x, "
                               "devic: none}\n");
                       }),
                       "devic"));
  EXPECT_TRUE(Contains(
      InputErrorOf([&] {
        Parse(head + "    paper: {figure: time.mean, value: 1, source: x, device: seed003_belt}\n");
      }),
      "'seed003_belt' is not one of the group's devices"));
  EXPECT_TRUE(
      Contains(InputErrorOf([&] { Parse(head + "    paper: [1]\n"); }), "groups[0].paper[0]"));
  EXPECT_TRUE(
      Contains(InputErrorOf([&] {
                 ValidateSuiteFigures(
                     Parse(head + "    paper: {figure: walking_sped.mean, value: 1, source: x}\n"));
               }),
               "inline.yaml:4: paper.figure: 'walking_sped.mean' is not a figure"));
}

TEST(SuiteReport, OneRowPerCaseWithPlotsAndLinksToCaseReportsAndNoNetwork) {
  const std::string dir = test::TempDir("suite_report");
  std::string out;
  // Not quiet: stderr is a pipe here, so the progress comes as plain lines with their ETA.
  ASSERT_EQ(test::RunEtasim("suite " + Suite("tiny.yaml") + " --jobs 2 --out " + dir + "/o", &out),
            0)
      << out;
  EXPECT_TRUE(Contains(out, "suite: 12/12 (100%)"));
  EXPECT_TRUE(Contains(out, ", eta "));
  const std::string html = test::ReadFile(dir + "/o/report.html");
  const auto results = nlohmann::json::parse(test::ReadFile(dir + "/o/results.json"));
  ASSERT_EQ(results["cases"].size(), 4u);
  EXPECT_EQ(Count(html, "<tr><td>"), 4u);  // one row per case
  for (const auto& c : results["cases"])
    EXPECT_TRUE(Contains(html, "<tr><td>" + c["id"].get<std::string>() + "</td>"));
  // Plots: embedded, and the same PNGs as files for a paper.
  // (Found by hand: std::regex recurses per character and overflows on a PNG's base64.)
  std::vector<std::string> images;
  for (size_t at = html.find("<img "); at != std::string::npos; at = html.find("<img ", at + 1)) {
    EXPECT_EQ(html.compare(at, 37, "<img src=\"data:image/png;base64,iVBOR"), 0);  // a PNG
    const size_t code = html.find("<code>", at) + 6;
    images.push_back(html.substr(code, html.find("</code>", code) - code));
  }
  EXPECT_GE(images.size(), 4u);  // collisions, speed, and the three checks
  for (const auto& f : images) {
    EXPECT_TRUE(fs::is_regular_file(dir + "/o/" + f)) << f;
    EXPECT_EQ(test::ReadFile(dir + "/o/" + f).substr(1, 3), "PNG") << f;
  }
  EXPECT_TRUE(fs::exists(dir + "/o/plots/check_collisions_-_baseline.png"));
  // A trial report per case, linked relatively.
  const auto links = Matches(html, "<a href=\"([^\"]+)\">trial report</a>");
  ASSERT_EQ(links.size(), 4u);
  for (const auto& l : links) {
    ASSERT_TRUE(fs::is_regular_file(dir + "/o/" + l)) << l;
    const std::string page = test::ReadFile(dir + "/o/" + l);
    EXPECT_TRUE(Contains(page, "<svg"));  // the map of the walkers' paths
    // Self-contained: SVG's namespace is the only URL, nothing is fetched.
    for (const char* fetch : {"src=\"http", "href=\"http", "url(http", "@import"})
      EXPECT_EQ(page.find(fetch), std::string::npos) << l << " " << fetch;
  }
  EXPECT_EQ(html.find("http"), std::string::npos);
  // The case reports are what the run's trial lines give: a merge writes the same.
  EXPECT_EQ(links[0].rfind("cases/01_corridor-short_corridor-scenario-trained_vi_user/", 0), 0u);
}

TEST(SuiteReplication, LoadsValidatesAndRunsOneCaseWithThePapersFigure) {
  const SuiteSpec s = LoadSuite("replication");
  ValidateSuiteFigures(s);
  EXPECT_EQ(s.name, "replication");
  std::set<std::string> groups;
  size_t with_paper = 0;
  for (const auto& c : s.cases) groups.insert(c.group), with_paper += c.paper.empty() ? 0 : 1;
  EXPECT_EQ(groups, (std::set<std::string>{"seed000", "seed002", "seed003_belt", "seed003_cane",
                                           "seed004_empty", "seed004_obstacles"}));
  EXPECT_EQ(with_paper, s.cases.size() - 1);  // all but seed 000's (its figures are per side)
  // The smart walker replaced the cane; the walker-and-cane arm keeps it.
  for (const auto& c : s.cases) {
    if (c.group.rfind("seed004", 0) == 0) {
      EXPECT_EQ(c.no_cane, c.device == "seed004_walker");
    }
  }
  // One case at two walkers (one has no interval): the belt on the empty path, its paper figure
  // beside ours.
  SuiteSpec one = s;
  one.cases.clear();
  for (const auto& c : s.cases)
    if (c.id == "seed003_belt/obstacles_0/seed003_belt/trained_vi_user") one.cases.push_back(c);
  ASSERT_EQ(one.cases.size(), 1u);
  one.cases[0].walkers = 2;
  const std::string dir = test::TempDir("suite_replication");
  SuiteRunOptions o;
  o.quiet = true;
  o.out = dir + "/o";
  const int code = RunSuite(one, o);
  const auto results = nlohmann::json::parse(test::ReadFile(dir + "/o/results.json"));
  const auto& paper = results["cases"][0]["paper"][0];
  EXPECT_EQ(paper["figure"], "walking_speed.mean");
  EXPECT_DOUBLE_EQ(paper["paper"].get<double>(), 0.615);
  EXPECT_GT(paper["ours"].get<double>(), 0.3);
  ASSERT_TRUE(paper.contains("inside"));
  const std::string junit = test::ReadFile(dir + "/o/junit.xml");
  EXPECT_TRUE(Contains(junit, "<system-out>walking_speed.mean: paper 0.615 (seed 003 section V"));
  EXPECT_TRUE(Contains(junit, paper["inside"].get<bool>() ? ", inside" : ", outside"));
  EXPECT_TRUE(Contains(test::ReadFile(dir + "/o/report.html"), "paper 0.615"));
  EXPECT_TRUE(fs::exists(dir + "/o/plots/paper_walking_speed.mean.png"));
  EXPECT_EQ(code, results["pass"].get<bool>() ? 0 : 1);
}

}  // namespace
}  // namespace etasim
