#include "sim/cli/encodings_command.h"

#include <tbb/global_control.h>

#include <cstdio>

#include "scenes/device_preset.h"
#include "scenes/input_error.h"
#include "scenes/run_limits.h"
#include "scenes/scenario_loader.h"
#include "sim/cli/cli_checks.h"
#include "sim/cli/progress.h"
#include "sim/output/output_dir.h"
#include "sim/study/encoding_comparison.h"
#include "trials/encoding.h"

namespace etasim {
namespace {

struct CompareArgs {
  std::vector<std::string> encodings;
  std::string scenario, profile, device, out;
  int walkers = 10;
  int64_t seed = -1;
  int jobs = 0;
  bool quiet = false;
};

void Compare(const CompareArgs& a) {
  EncodingComparisonOptions o;
  o.encodings = a.encodings;
  o.walkers = a.walkers;
  if (!a.profile.empty()) o.profile = a.profile;
  if (!a.device.empty()) o.device = a.device;
  if (a.seed >= 0) o.seed = uint64_t(a.seed);
  o.Validate();
  const Scenario s =
      a.scenario.empty() || a.scenario == "default" ? DefaultScenario() : LoadScenario(a.scenario);
  std::optional<OutputDir> out;
  if (!a.out.empty()) out.emplace(a.out);
  std::unique_ptr<tbb::global_control> threads;
  if (a.jobs > 0)
    threads =
        std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism, a.jobs);
  EncodingComparisonResult c;
  {
    Progress progress("compare", size_t(a.walkers) * a.encodings.size(), a.quiet || a.walkers == 0);
    c = CompareEncodings(s, o, progress.Callback());
  }
  if (out) {
    WriteFileAtomic(out->Path("compare.json"), c.ToJson().dump(2) + "\n");
    for (const auto& arm : c.arms)
      if (arm.prediction)
        WriteFileAtomic(out->Path("confusion_" + arm.name + ".csv"), ConfusionCsv(*arm.prediction));
    WriteFileAtomic(out->Path("compare.html"), RenderComparisonHtml(c));
    out->Commit();
  }
  std::fputs(c.Table().c_str(), stdout);
  if (out && !a.quiet)
    std::fprintf(stderr, "encodings: -> %s (compare.html)\n", out->final_path().c_str());
}

void List() {
  std::printf("%-16s %-16s %6s %10s %7s %13s %s\n", "name", "modality", "codes", "actuators",
              "bits", "info trained", "source");
  for (const auto& name : Encoding::BuiltinNames()) {
    const EncodingPrediction e = PredictEncoding(name);
    std::printf("%-16s %-16s %6zu %10d %7.2f %13.2f %s\n", name.c_str(), e.modality.c_str(),
                e.codes.size(), e.actuators, e.bits_per_code, e.information_trained,
                e.source.substr(0, 60).c_str());
  }
}

}  // namespace

void AddEncodingsCommand(CLI::App& app) {
  CLI::App* enc = app.add_subcommand(
      "encodings", "Haptic and voice encodings: list them, predict their perception, compare them");
  enc->require_subcommand(1);
  enc->add_subcommand(
         "list",
         "The shipped encodings (assets/encodings) with bits per code and predicted information")
      ->callback([] { List(); });

  auto show = std::make_shared<std::string>();
  CLI::App* sh = enc->add_subcommand(
      "show", "One encoding's predicted confusion matrix, information and delivery time");
  sh->add_option("encoding", *show, "Built-in name or YAML file")->required();
  sh->callback([show] {
    // The comparison table of this one encoding, without trials; its full matrix even where
    // the table lists only the top confusions.
    EncodingComparisonResult c;
    c.arms.push_back({});
    c.arms[0].prediction = PredictEncoding(*show);
    c.arms[0].name = c.arms[0].prediction->name;
    std::fputs(c.Table().c_str(), stdout);
    if (c.arms[0].prediction->codes.size() > 12)
      std::fputs(MatrixText(c.arms[0].name, *c.arms[0].prediction).c_str(), stdout);
  });

  auto args = std::make_shared<CompareArgs>();
  CLI::App* cmp = enc->add_subcommand(
      "compare",
      "Encodings side by side: predicted confusion, bits per code, delivery time, and closed-loop "
      "collisions and speed of the same simulated people with each ('none' = no device)");
  cmp->add_option(
         "encodings", args->encodings,
         "Arms: encodings (built-in names or YAML files), 'none' (walk without the device), or "
         "whole device presets (" +
             JoinNames(DevicePresetNames()) +
             ", or device:FILE): their own sensor, detector and encoding")
      ->required()
      ->expected(1, -1);
  cmp->add_option("--scenario,-s", args->scenario,
                  "Scenario of the closed-loop trials (default: the built-in default)");
  cmp->add_option("--walkers,-n", args->walkers,
                  "Walkers per encoding; 0 = prediction only (default 10)")
      ->check(FiniteRange(0, kMaxWalkers));
  cmp->add_option("--profile", args->profile, "Walker profile (default: the scenario's)");
  cmp->add_option("--device", args->device,
                  "Device preset the encoding arms wear (sensor, mount, detector; default: the "
                  "scenario's device)");
  cmp->add_option("--seed", args->seed, "Seed of the trials")
      ->check(FiniteRange(int64_t(0), int64_t(1) << 53));
  cmp->add_option("--jobs,-j", args->jobs, "Threads (results do not depend on it)")
      ->check(FiniteRange(1, 1024));
  cmp->add_option("--out,-o", args->out,
                  "Also write compare.json, confusion_<name>.csv and compare.html here");
  cmp->add_flag("--quiet,-q", args->quiet, "No progress");
  cmp->callback([args] { Compare(*args); });
}

}  // namespace etasim
