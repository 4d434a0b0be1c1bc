#include "sim/cli/sweep_command.h"

#include <tbb/global_control.h>

#include <chrono>
#include <cstdio>
#include <memory>

#include "scenes/run_limits.h"
#include "sim/cli/cli_checks.h"
#include "sim/cli/progress.h"
#include "sim/output/output_dir.h"
#include "sim/study/sweep_outputs.h"
#include "sim/study/sweep_runner.h"

namespace etasim {
namespace {

struct SweepArgs {
  std::string scenario;
  std::vector<std::string> params;
  int walkers = 0;
  int64_t seed = -1;
  int jobs = 0;
  std::string out;
  bool quiet = false;
};

void PrintTable(const SweepResult& r) {
  std::printf("%s, device %s, %zu points\n", r.scenario.c_str(), r.device.c_str(), r.rows.size());
  for (const SweepRow& row : r.rows) {
    std::printf("  %s (%d walkers)\n", Describe(row.point).c_str(), row.walkers);
    for (const SweepMetric& m : SweepMetrics()) {
      const SweepFigure f = m.of(row);
      if (f.n == 0)
        std::printf("    %-24s %8s\n", m.label, "-");
      else
        std::printf("    %-24s %8.3f   [%7.3f, %7.3f] %s\n", m.label, f.mean, f.lo, f.hi, m.unit);
    }
  }
}

void Sweep(const SweepArgs& a) {
  SweepOptions o;
  o.scenario = a.scenario;
  for (const std::string& p : a.params) o.params.push_back(ParseSweepParam(p));
  if (a.walkers > 0) o.walkers = a.walkers;
  if (a.seed >= 0) o.seed = uint64_t(a.seed);
  OutputDir out(a.out);  // checked before the run, not after it
  std::unique_ptr<tbb::global_control> threads;
  if (a.jobs > 0)
    threads =
        std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism, a.jobs);
  const auto t0 = std::chrono::steady_clock::now();
  Progress bar("sweep", 0, a.quiet);
  o.progress = bar.Callback();
  const SweepResult r = RunSweep(o);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  WriteSweepOutputs(r, out);
  out.Commit();
  if (!a.quiet) {
    PrintTable(r);
    std::fprintf(stderr, "sweep: %zu points in %.1f s -> %s (sweep.csv, sweep.html)\n",
                 r.rows.size(), wall, out.final_path().c_str());
  }
}

}  // namespace

void AddSweepCommand(CLI::App& app) {
  auto args = std::make_shared<SweepArgs>();
  CLI::App* cmd = app.add_subcommand(
      "sweep",
      "Trials over a grid of scenario keys: sweep.csv, plots of each figure (valid depth, recall, "
      "warning latency, collisions, walking speed, PPWS, reached goal) over each key with 95 % "
      "bands, sweep.html");
  cmd->footer(
      "PATH is a scenario key path as the scenario file writes it: lighting.sun.irradiance,\n"
      "lighting.indoor, device.sensor.pitch_deg, device.sensor.height,\n"
      "world.clutter.posters.per_10m, world.clutter.people.count, world.corridor.width,\n"
      "world.people.0.speed (a number indexes a list; a whole list of entries such as\n"
      "world.people cannot be set). Each value is YAML ([0, 1] is one value). The grid is the\n"
      "product of all --param lists, the last fastest; at most " +
      std::to_string(kMaxSweepPoints) + " points and " + std::to_string(kMaxSweepTrials) +
      " trials.\nEvery point's walkers are the same people: the curves compare like with like.\n"
      "Example: etasim sweep default --param lighting.sun.irradiance=0,300,600,1000 --walkers 2 "
      "--out sun");
  cmd->add_option("scenario", args->scenario, "Scenario YAML, or 'default' for the built-in one")
      ->required();
  cmd->add_option("--param,-p", args->params,
                  "PATH=v1,v2,...: a scenario key and its values (repeatable)")
      ->required()
      ->expected(1)  // one PATH=LIST per --param: the scenario after it is not a value
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  cmd->add_option("--walkers,-n", args->walkers,
                  "Walkers per point (default: the scenario's walker.count)")
      ->check(FiniteRange(1, kMaxWalkers));
  cmd->add_option("--seed", args->seed, "Seed of the trials")
      ->check(FiniteRange(int64_t(0), int64_t(1) << 53));
  cmd->add_option("--jobs,-j", args->jobs, "Threads (results do not depend on it)")
      ->check(FiniteRange(1, 1024));
  cmd->add_option("--out,-o", args->out, "Output folder")->required();
  cmd->add_flag("--quiet,-q", args->quiet, "No progress or table");
  cmd->callback([args] { Sweep(*args); });
}

}  // namespace etasim
