#include "sim/cli/calibrate_command.h"

#include <tbb/global_control.h>

#include <chrono>
#include <cstdio>
#include <memory>
#include <optional>

#include "scenes/input_error.h"
#include "scenes/run_limits.h"
#include "sim/cli/cli_checks.h"
#include "sim/cli/progress.h"
#include "sim/output/output_dir.h"
#include "sim/report/html_text.h"
#include "sim/study/calibrate_file.h"
#include "sim/study/calibrate_fit.h"
#include "sim/study/trial_replication.h"
#include "sim/version.h"

namespace etasim {
namespace {

struct CalibrateArgs {
  CalibrateOptions o;
  std::string out;
  int jobs = 0;
  bool quiet = false;
};

void Calibrate(const CalibrateArgs& a) {
  a.o.Validate();
  std::optional<OutputDir> out;  // checked before the run, not after it
  if (!a.out.empty()) out.emplace(a.out, "--out");
  std::unique_ptr<tbb::global_control> threads;
  if (a.jobs > 0)
    threads =
        std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism, a.jobs);
  const auto t0 = std::chrono::steady_clock::now();
  const auto figures = LossFigures(a.o);
  std::printf("calibrate: fitting %s on %s (%zu figures from arms %s), %d walkers per arm\n",
              JoinNames(a.o.params).c_str(), JoinNames(a.o.fit).c_str(), figures.size(),
              a.o.device_arms ? "with and without a device" : "without a device", a.o.walkers);
  std::fflush(stdout);
  auto log = [&](const std::string& line) {
    if (!a.quiet) std::fprintf(stderr, "%s\n", line.c_str());
  };
  const CalibrationFit fit =
      FitFreeParameters(figures, ProfileFileValues(a.o.params), a.o.walkers, a.o.search, log);

  std::string text = "\nFitted (" + std::to_string(fit.evaluations) + " evaluations):\n";
  for (const auto& [k, v] : fit.fitted) {
    const FreeParameter& p = FindFreeParameter(k, "--params");
    text += Printf("  %-18s %8.3f %-10s (profile files: %.3f; range %g..%g)\n", k.c_str(), v,
                   p.unit.c_str(), fit.start.at(k), p.lo, p.hi);
  }
  text += Printf("  loss %.3f (profile files' values: %.3f)\n", fit.loss, fit.start_loss);
  text += "\nFit figures at the fitted values (arms with a device: not in the loss, '-'):\n";
  for (const auto& set : a.o.fit) text += FiguresText(fit.fitted_doc, set);
  std::fputs(text.c_str(), stdout);
  std::fflush(stdout);

  // The held-out sets, predicted with the fitted values by the code `reproduce trials` runs.
  TrialReplicationOptions test;
  test.walkers = a.o.walkers;
  test.calibration = fit.fitted;
  for (const auto& id : HeldOutSetIds())
    for (const auto& s : FigureSets())
      if (s.id == id) test.only.push_back(s.experiment);
  std::string tables;
  nlohmann::json held;
  {
    Progress progress("held-out", size_t(test.TotalWalkers()), a.quiet);
    held = ReplicateTrials(test, progress.Callback(), &tables);
  }
  std::printf("\nHeld-out predictions with the fitted values (%s):\n%s",
              JoinNames(HeldOutSetIds()).c_str(), tables.c_str());
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("\ncalibrate: %.0f s\n", wall);

  if (out) {
    Calibration c;
    c.values = fit.fitted;
    c.fitted_on = a.o.fit;
    c.walkers = a.o.walkers;
    c.loss = fit.loss;
    OutputFile(out->Path("calibration.yaml"), "--out").Write(CalibrationYaml(c));
    nlohmann::json j = {{"etasim_version", kEtasimVersion},
                        {"fit_sets", a.o.fit},
                        {"walkers", a.o.walkers},
                        {"device_arms", a.o.device_arms},
                        {"start", fit.start},
                        {"start_loss", fit.start_loss},
                        {"fitted", fit.fitted},
                        {"loss", fit.loss},
                        {"evaluations", fit.evaluations},
                        {"wall_s", wall},
                        {"held_out", held}};
    for (const auto& set : a.o.fit) j["fit_figures"][set] = FiguresJson(fit.fitted_doc, set);
    OutputFile(out->Path("calibration.json"), "--out").Write(j.dump(2) + "\n");
    out->Commit();
    std::printf("calibrate: %s (calibration.yaml: etasim reproduce trials --calibration FILE)\n",
                out->final_path().c_str());
  }
}

}  // namespace

void AddCalibrateCommand(CLI::App& app) {
  auto args = std::make_shared<CalibrateArgs>();
  CLI::App* cmd = app.add_subcommand(
      "calibrate",
      "Fit the walker model's free parameters on fit sets of seed figures, then predict the "
      "held-out sets (seed 002 Table 7, seed 000 section 4.6) with them");
  cmd->add_option("--fit", args->o.fit,
                  "Fit sets (default: " + JoinNames(FitSetIds()) + "); held-out sets are refused")
      ->delimiter(',');
  cmd->add_option("--params", args->o.params,
                  "Free parameters to fit (default: " + JoinNames(FreeParameterKeys()) + ")")
      ->delimiter(',');
  cmd->add_option("--walkers,-n", args->o.walkers, "Walkers per arm and evaluation (default 4)")
      ->check(FiniteRange(1, kMaxWalkers));
  cmd->add_option("--max-evaluations", args->o.search.max_evaluations,
                  "Loss evaluations of the search (default 30)")
      ->check(FiniteRange(1, 10000));
  cmd->add_flag("--device-arms", args->o.device_arms,
                "Also fit on the fit sets' arms with a device (slow: minutes per evaluation)");
  cmd->add_option("--out,-o", args->out, "Output folder: calibration.yaml and calibration.json");
  cmd->add_option("--jobs,-j", args->jobs, "Threads (results do not depend on it)")
      ->check(FiniteRange(1, 1024));
  cmd->add_flag("--quiet,-q", args->quiet, "No progress output");
  cmd->callback([args] { Calibrate(*args); });
}

}  // namespace etasim
