#include "sim/cli/trial_command.h"

#include <tbb/global_control.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>

#include "scenes/device_preset.h"
#include "scenes/input_error.h"
#include "scenes/run_limits.h"
#include "scenes/scenario_loader.h"
#include "sim/cli/cli_checks.h"
#include "sim/cli/progress.h"
#include "sim/output/output_dir.h"
#include "sim/report/trial_outputs.h"
#include "trials/trial_summary.h"

namespace etasim {
namespace {

struct TrialArgs {
  std::string scenario;
  std::string device;
  int walkers = 0;
  std::string profile, encoding, detector;
  int64_t seed = -1;
  bool no_device = false;
  bool no_cane = false;
  std::string compute_time;
  bool vga = false;
  int jobs = 0;
  std::string out;
  bool quiet = false;
};

// The table of a run: `r` is its results.json (scenario, device, timing), `summary` the typed
// summary of its trials (results.json's "summary" block is its ToJson()).
void PrintTable(const nlohmann::json& r, const TrialSummary& summary) {
  // The digits results.json has.
  const TrialSummary s = summary.Rounded();
  auto row = [&](const char* label, const MeanInterval& m, const char* unit) {
    std::printf("  %-20s %8.2f   [%6.2f, %6.2f] %s\n", label, m.mean, m.lo, m.hi, unit);
  };
  std::printf("%s, %d walkers (%s), device %s\n", r["scenario"].get<std::string>().c_str(),
              r["walkers"].get<int>(), r["profile"].get<std::string>().c_str(),
              r["device"].is_null() ? "none"
                                    : (r["device"]["detector"].get<std::string>() + " + " +
                                       r["device"]["encoding"].get<std::string>())
                                          .c_str());
  std::printf("  %-20s %8s   %-16s\n", "metric", "mean", "95% interval");
  row("collisions", s.collisions, "per walker");
  row("  of them head", s.head_collisions, "per walker");
  row("falls", s.falls, "per walker");
  row("near misses", s.near_misses, "per walker");
  row("walking speed", s.walking_speed, "m/s");
  row("PPWS", s.ppws, "% of preferred");
  row("time", s.time, "s");
  // Completion: % of walkers with its Wilson interval, and why the others did not reach the goal.
  for (size_t k = 0; k < CompletionRows().size(); ++k) {
    const ProportionInterval& p = s.completion[k];
    std::printf("  %-20s %7.0f%%   [%5.0f%%, %5.0f%%] of walkers\n", CompletionRows()[k].second,
                100 * p.p, 100 * p.lo, 100 * p.hi);
  }
  for (const auto& why : NotReachedLines(s)) std::printf("    %s\n", why.c_str());
  std::printf("  realtime factor %.1f x per walker (one core), wall %.1f s\n",
              r["timing"]["realtime_factor"].get<double>(), r["timing"]["wall_s"].get<double>());
}

void Trial(const TrialArgs& a) {
  TrialOverrides ov;
  if (!a.device.empty()) ov.device = a.device;
  if (!a.profile.empty()) ov.profile = a.profile;
  if (!a.encoding.empty()) ov.encoding = a.encoding;
  if (!a.detector.empty()) ov.detector = a.detector;
  if (a.walkers > 0) ov.walkers = a.walkers;
  if (a.seed >= 0) ov.seed = uint64_t(a.seed);
  if (a.compute_time == "measured") {
    ov.measured_compute_time = true;
  } else if (!a.compute_time.empty()) {
    char* end = nullptr;
    const double v = std::strtod(a.compute_time.c_str(), &end);
    if (end == a.compute_time.c_str() || *end != '\0' || !(v >= 0 && v <= 10))
      ThrowInputError("--compute-time", 0, a.compute_time,
                      "a time in s from 0 to 10, or 'measured'");
    ov.compute_time = v;
  }
  ov.no_device = a.no_device;
  ov.no_cane = a.no_cane;
  ov.full_resolution = a.vga;
  Scenario s =
      a.scenario.empty() || a.scenario == "default" ? DefaultScenario() : LoadScenario(a.scenario);
  const TrialPlan plan = MakeTrialPlan(std::move(s), ov);
  OutputDir out(a.out);
  std::unique_ptr<tbb::global_control> threads;
  if (a.jobs > 0)
    threads =
        std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism, a.jobs);
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<TrialOutcome> outcomes;
  {
    Progress progress("trial", size_t(plan.walkers), a.quiet);
    outcomes = RunTrials(plan, progress.Callback());
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const nlohmann::json results = WriteTrialOutputs(plan, outcomes, wall, out);
  out.Commit();
  if (!a.quiet) {
    std::vector<TrialRecord> records;
    for (const auto& o : outcomes) records.push_back(o.record);
    PrintTable(results, TrialSummary::Of(records));
    std::fprintf(stderr, "trial: %d walkers -> %s (report.html)\n", plan.walkers,
                 out.final_path().c_str());
  }
}

}  // namespace

void AddTrialCommand(CLI::App& app) {
  auto args = std::make_shared<TrialArgs>();
  CLI::App* cmd = app.add_subcommand(
      "trial", "Closed-loop trials: simulated walkers wearing the device walk the scenario");
  cmd->add_option("scenario", args->scenario,
                  "Scenario YAML (default: the built-in default scenario)");
  cmd->add_option("--walkers,-n", args->walkers, "Walkers (default: the scenario's walker.count)")
      ->check(FiniteRange(1, kMaxWalkers));
  cmd->add_option(
      "--profile", args->profile,
      "Walker profile (assets/walkers: " + JoinNames(WalkerProfileNames()) + ") or its YAML file");
  cmd->add_flag("--no-device", args->no_device,
                "Walk without the device (the profile's own senses only)");
  cmd->add_flag("--no-cane", args->no_cane,
                "The walker carries no white cane, whatever the profile says");
  cmd->add_option(
      "--device", args->device,
      "Device preset (assets/devices: " + JoinNames(DevicePresetNames()) +
          ") or its YAML file: sensor, "
          "mount, detector and encoding of a seed's system, replacing the scenario's device");
  cmd->add_option("--encoding", args->encoding,
                  "Encoding: a built-in name (assets/encodings) or a YAML file");
  cmd->add_option("--detector", args->detector, "Detector name");
  cmd->add_option("--seed", args->seed, "Seed of the trial")
      ->check(FiniteRange(int64_t(0), int64_t(1) << 53));
  cmd->add_option("--compute-time", args->compute_time,
                  "Detector compute time on the device, s (default 0.2: a laptop at 5 Hz; 1.0: a "
                  "Raspberry Pi at 1 Hz), "
                  "or 'measured': the detector's own time on this machine, frame by frame (then "
                  "not reproducible)");
  cmd->add_flag("--vga", args->vga,
                "Render 640x480 frames instead of the Kinect's 320x240 mode (4x slower)");
  cmd->add_option("--jobs,-j", args->jobs, "Threads (results do not depend on it)")
      ->check(FiniteRange(1, 1024));
  cmd->add_option("--out,-o", args->out, "Output folder")->required();
  cmd->add_flag("--quiet,-q", args->quiet, "No progress or table");
  cmd->callback([args] { Trial(*args); });
}

}  // namespace etasim
