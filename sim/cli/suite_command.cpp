#include "sim/cli/suite_command.h"

#include <cstdio>
#include <cstdlib>

#include "scenes/input_error.h"
#include "scenes/suite_spec.h"
#include "sim/cli/cli_checks.h"
#include "sim/cli/progress.h"
#include "sim/study/suite_runner.h"

namespace etasim {
namespace {

struct SuiteArgs {
  std::string suite, shard, out;
  int jobs = 0;
  bool resume = false, quiet = false;
};

struct MergeArgs {
  std::vector<std::string> dirs;
  std::string out;
  bool quiet = false;
};

// A failing case is exit 1, after every output is written (main() returns 0 otherwise).
void ExitWith(int code) {
  if (code == 0) return;
  std::fflush(stdout);
  std::fflush(stderr);
  std::exit(code);
}

}  // namespace

void AddSuiteCommand(CLI::App& app) {
  auto a = std::make_shared<SuiteArgs>();
  CLI::App* cmd = app.add_subcommand("suite",
                                     "Run a suite of trial cases with thresholds (CI gates, stress "
                                     "sweeps); exit 1 when a case fails");
  cmd->add_option(
         "suite", a->suite,
         "Suite YAML, or a built-in suite (scenes/suites: " + JoinNames(SuiteNames()) + ")")
      ->required();
  cmd->add_option("--jobs,-j", a->jobs, "Threads (results do not depend on it)")
      ->check(FiniteRange(1, 1024));
  cmd->add_option(
      "--shard", a->shard,
      "Run shard I of N (I/N, 0 <= I < N); default: SLURM_ARRAY_TASK_ID/SLURM_ARRAY_TASK_COUNT or "
      "JOB_COMPLETION_INDEX/ETASIM_SHARD_COUNT when set, else all. Merge the shards with etasim "
      "merge");
  cmd->add_flag("--resume", a->resume,
                "Finish an interrupted run in --out: keep its finished trials, run the rest");
  cmd->add_option("--out,-o", a->out,
                  "Output folder (trials.jsonl, suite.json, results.json, junit.xml, report.html)")
      ->required();
  cmd->add_flag("--quiet,-q", a->quiet, "No progress; the table only when a case fails");
  cmd->callback([a] {
    SuiteRunOptions o;
    o.jobs = a->jobs;
    o.shard = ResolveSuiteShard(a->shard);
    o.resume = a->resume;
    o.quiet = a->quiet;
    o.out = a->out;
    Progress bar("suite", 0, a->quiet);
    o.progress = bar.Callback();
    ExitWith(RunSuite(LoadSuite(a->suite), o));
  });
}

void AddMergeCommand(CLI::App& app) {
  auto a = std::make_shared<MergeArgs>();
  CLI::App* cmd = app.add_subcommand("merge",
                                     "Merge the output folders of a suite's shards: checks every "
                                     "trial is there once, writes the results");
  cmd->add_option("dirs", a->dirs, "The shards' --out folders")->required();
  cmd->add_option("--out,-o", a->out, "Output folder")->required();
  cmd->add_flag("--quiet,-q", a->quiet, "The table only when a case fails");
  cmd->callback([a] { ExitWith(MergeSuiteShards(a->dirs, a->out, a->quiet)); });
}

}  // namespace etasim
