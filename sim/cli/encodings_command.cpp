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
#include "trials/trial_summary.h"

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

std::string Cell(const nlohmann::json& e, const char* what) {
  char b[64];
  const std::string w = what;
  if (w == "modality") return e["modality"].get<std::string>();
  if (!e.contains("codes")) return "-";
  if (w == "codes")
    return std::to_string(e["codes"].size()) + " on " + std::to_string(e["actuators"].get<int>());
  if (w == "bits") std::snprintf(b, sizeof b, "%.2f", e["bits_per_code"].get<double>());
  if (w == "mi")
    std::snprintf(b, sizeof b, "%.2f / %.2f", e["mutual_information_bits"]["trained"].get<double>(),
                  e["mutual_information_bits"]["novice"].get<double>());
  if (w == "acc")
    std::snprintf(b, sizeof b, "%.1f%% / %.1f%%", 100 * e["mean_accuracy"]["trained"].get<double>(),
                  100 * e["mean_accuracy"]["novice"].get<double>());
  if (w == "delivery")
    std::snprintf(b, sizeof b, "%.2f/%.2f/%.2f", e["delivery_s"]["min"].get<double>(),
                  e["delivery_s"]["mean"].get<double>(), e["delivery_s"]["max"].get<double>());
  return b;
}

void PrintMatrix(const nlohmann::json& e) {
  const auto& c = e["confusion"];
  std::printf("\n%s: predicted P(perceived | delivered), trained, %%\n%-16s",
              e["name"].get<std::string>().c_str(), "");
  for (size_t k = 0; k < c["columns"].size(); ++k) std::printf(" %5zu", k + 1);
  std::printf("\n");
  for (size_t i = 0; i < c["rows"].size(); ++i) {
    std::printf("%2zu %-13s", i + 1, c["rows"][i].get<std::string>().c_str());
    for (const auto& p : c["trained"][i]) {
      const double v = 100 * p.get<double>();
      if (v < 0.5)
        std::printf("     .");
      else
        std::printf(" %5.0f", v);
    }
    std::printf("\n");
  }
  std::printf("   (column %zu = missed)\n", c["columns"].size());
}

void PrintComparison(const nlohmann::json& j) {
  const auto& encs = j["encodings"];
  auto header = [&](const char* label) {
    std::printf("%-30s", label);
    for (const auto& e : encs) std::printf(" %22s", e["name"].get<std::string>().c_str());
    std::printf("\n");
  };
  auto line = [&](const char* label, const char* what) {
    std::printf("%-30s", label);
    for (const auto& e : encs) std::printf(" %22s", Cell(e, what).c_str());
    std::printf("\n");
  };
  header("predicted (layout only)");
  line("modality", "modality");
  line("codes on actuators", "codes");
  line("bits per code", "bits");
  line("information, trained/novice", "mi");
  line("mean accuracy, trained/novice", "acc");
  line("delivery s, min/mean/max", "delivery");
  for (const auto& e : encs) {
    if (!e.contains("codes")) continue;
    if (e["codes"].size() <= 12) {
      PrintMatrix(e);
    } else {
      std::printf("\n%s: top confusions (trained)\n", e["name"].get<std::string>().c_str());
      for (const auto& t : e["top_confusions"])
        std::printf("  %-18s -> %-18s %5.1f%%\n", t["delivered"].get<std::string>().c_str(),
                    t["perceived"].get<std::string>().c_str(), 100 * t["p"].get<double>());
    }
  }
  if (!encs.empty() && encs[0].contains("trial")) {
    std::printf("\n");
    char title[160];
    std::snprintf(title, sizeof title, "closed loop: %s, %d walkers",
                  j["scenario"].get<std::string>().c_str(), j["walkers"].get<int>());
    header(title);
    std::printf("%-30s", "device");
    for (const auto& e : encs) {
      const auto& d = e["trial"]["device"];
      std::printf(" %22s", d.is_null() ? "none"
                                       : (d["sensor"].get<std::string>() + "+" +
                                          d["detector"].get<std::string>())
                                             .substr(0, 22)
                                             .c_str());
    }
    std::printf("\n");
    // Completion first: the other rows compare walks only as far as the arms completed alike.
    for (const auto& [key, label] : CompletionRows()) {
      std::printf("%-30s", label);
      for (const auto& e : encs)
        std::printf(" %22s", ProportionText(e["trial"]["summary"]["completion"], key).c_str());
      std::printf("\n");
    }
    const std::pair<const char*, const char*> metrics[] = {{"collisions", "collisions /walker"},
                                                           {"head_collisions", "  of them head"},
                                                           {"falls", "falls /walker"},
                                                           {"near_misses", "near misses /walker"},
                                                           {"walking_speed", "walking speed m/s"},
                                                           {"ppws", "PPWS %"},
                                                           {"time", "time s"}};
    for (const auto& [key, label] : metrics) {
      std::printf("%-30s", label);
      for (const auto& e : encs) {
        const auto& s = e["trial"]["summary"][key];
        char b[64];
        std::snprintf(b, sizeof b, "%.2f [%.2f,%.2f]", s["mean"].get<double>(),
                      s["ci95"][0].get<double>(), s["ci95"][1].get<double>());
        std::printf(" %22s", b);
      }
      std::printf("\n");
    }
    for (const auto& e : encs) {
      for (const auto& why : NotReachedLines(e["trial"]["summary"]))
        std::printf("%s: %s\n", e["name"].get<std::string>().c_str(), why.c_str());
    }
    for (const auto& p : j["paired"]) {
      const auto& c = p["collisions"];
      const auto& v = p["walking_speed"];
      std::printf(
          "paired, same walkers: %s - %s collisions %+.2f [%+.2f, %+.2f] %s, speed %+.3f m/s "
          "[%+.3f, %+.3f] %s\n",
          p["b"].get<std::string>().c_str(), p["a"].get<std::string>().c_str(),
          c["mean"].get<double>(), c["ci95"][0].get<double>(), c["ci95"][1].get<double>(),
          PValueText(c["p"]).c_str(), v["mean"].get<double>(), v["ci95"][0].get<double>(),
          v["ci95"][1].get<double>(), PValueText(v["p"]).c_str());
    }
    if (j.contains("completion_warning") && !j["completion_warning"].get<std::string>().empty())
      std::printf("%s\n", j["completion_warning"].get<std::string>().c_str());
  }
}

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
  nlohmann::json j;
  {
    Progress progress("compare", size_t(a.walkers) * a.encodings.size(), a.quiet || a.walkers == 0);
    j = CompareEncodings(s, o, progress.Callback());
  }
  if (out) {
    WriteFileAtomic(out->Path("compare.json"), j.dump(2) + "\n");
    for (const auto& e : j["encodings"])
      if (e.contains("confusion"))
        WriteFileAtomic(out->Path("confusion_" + e["name"].get<std::string>() + ".csv"),
                        ConfusionCsv(e));
    WriteFileAtomic(out->Path("compare.html"), RenderComparisonHtml(j));
    out->Commit();
  }
  PrintComparison(j);
  if (out && !a.quiet)
    std::fprintf(stderr, "encodings: -> %s (compare.html)\n", out->final_path().c_str());
}

void List() {
  std::printf("%-16s %-16s %6s %10s %7s %13s %s\n", "name", "modality", "codes", "actuators",
              "bits", "info trained", "source");
  for (const auto& name : Encoding::BuiltinNames()) {
    const nlohmann::json e = PredictEncoding(name);
    std::printf("%-16s %-16s %6zu %10d %7.2f %13.2f %s\n", name.c_str(),
                e["modality"].get<std::string>().c_str(), e["codes"].size(),
                e["actuators"].get<int>(), e["bits_per_code"].get<double>(),
                e["mutual_information_bits"]["trained"].get<double>(),
                e["source"].get<std::string>().substr(0, 60).c_str());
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
    const nlohmann::json e = PredictEncoding(*show);
    nlohmann::json j = {{"encodings", {e}}};
    PrintComparison(j);
    if (e["codes"].size() > 12) PrintMatrix(e);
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
