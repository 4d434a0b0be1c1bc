#include "sim/cli/reproduce_command.h"

#include <tbb/global_control.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>

#include "detectors/evaluation.h"
#include "scenes/asset_paths.h"
#include "scenes/run_limits.h"
#include "sim/cli/cli_checks.h"
#include "sim/cli/progress.h"
#include "sim/cli/reproduce_lighting_command.h"
#include "sim/output/output_dir.h"
#include "sim/study/calibrate_file.h"
#include "sim/study/reproduce_runs.h"
#include "sim/study/reproduce_seed001_stairs.h"
#include "sim/study/reproduce_seed002_table6.h"
#include "sim/study/reproduce_seed003_decisions.h"
#include "sim/study/trial_replication.h"
#include "sim/version.h"

namespace etasim {
namespace {

namespace fs = std::filesystem;

const std::vector<std::string> kDetectors = {"plane_segmentation", "ransac_vlaminck"};
// Seed 004 Table I also runs the seed's own two approaches (detectors/walker_*.h), once with
// etasim's horizontal distance and once reporting what the seed printed: depth along the tilted
// optical axis (detectors/walker_distance.h).
struct Table1Column {
  std::string label, detector, options;
};
const std::vector<Table1Column> kTable1Columns = {
    {"plane_segmentation", "plane_segmentation", ""},
    {"ransac_vlaminck", "ransac_vlaminck", ""},
    {"walker_depth_column", "walker_depth_column", ""},
    {"walker_pointcloud", "walker_pointcloud", ""},
    {"depth_column camera_z", "walker_depth_column", "distance: camera_z\n"},
    {"pointcloud camera_z", "walker_pointcloud", "distance: camera_z\n"}};

void Reproduce(const ReproduceDetectionOptions& a) {
  std::optional<OutputFile> json;  // checked before the run, not after it
  if (!a.json.empty()) json.emplace(a.json, "--json");
  std::unique_ptr<tbb::global_control> threads;
  if (a.jobs > 0)
    threads =
        std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism, a.jobs);
  const auto set1 = ScenariosIn("scenarios/seed000_dataset1"),
             set2 = ScenariosIn("scenarios/seed000_dataset2");
  const auto situations = ScenariosIn("scenarios/seed004_table1");
  const size_t total = kDetectors.size() * (set1.size() + set2.size()) * size_t(a.frames) +
                       kTable1Columns.size() * situations.size() * size_t(a.situation_frames) +
                       Seed002Table6Frames(a) + Seed001StairFrames(a) + Seed003DecisionFrames(a);
  Progress bar("reproduce", total, a.quiet);
  ProgressCounter progress(bar.Callback(), total);
  nlohmann::json j = {{"etasim_version", kEtasimVersion}, {"frames_per_scenario", a.frames}};

  // Seed 000 Table 3: pixel and object level P/R/F per dataset and overall.
  std::map<std::string, std::map<std::string, EvaluationSummary>>
      table3;  // set -> detector -> summary
  for (const auto& det : kDetectors) {
    const auto e1 = RunSet(set1, det, a.frames, true, progress),
               e2 = RunSet(set2, det, a.frames, true, progress);
    std::vector<FrameEvaluation> all = e1;
    all.insert(all.end(), e2.begin(), e2.end());
    table3["Overall"][det] = Summarise(all);
    table3["Dataset1"][det] = Summarise(e1);
    table3["Dataset2"][det] = Summarise(e2);
  }
  // Seed 004 Table I: what each detector reports in each situation.
  struct Row {
    std::string name;
    std::map<std::string, std::string> reported;
    std::string actual;
  };
  std::vector<Row> rows;
  for (const auto& file : situations) {
    Row row;
    row.name = fs::path(file).stem().string();
    for (const auto& [det, detector, options] : kTable1Columns) {
      std::vector<Detections> d;
      const auto evals = RunSet({file}, detector, a.situation_frames, false, progress, &d, options);
      std::vector<double> dist;
      std::map<Warning::Class, int> classes;
      for (const auto& x : d) {
        ++classes[x.warning.cls];
        if (x.warning.cls != Warning::Class::kNone) dist.push_back(x.warning.distance);
      }
      const auto mode = std::max_element(classes.begin(), classes.end(), [](auto& p, auto& q) {
                          return p.second < q.second;
                        })->first;
      char text[96];
      if (mode == Warning::Class::kNone || dist.empty()) {
        std::snprintf(text, sizeof text, "*");
      } else {
        std::nth_element(dist.begin(), dist.begin() + dist.size() / 2, dist.end());
        std::snprintf(text, sizeof text, "%s %.0f cm", std::string(ToString(mode)).c_str(),
                      100 * dist[dist.size() / 2]);
      }
      row.reported[det] = text;
      if (row.actual.empty()) {
        const FrameEvaluation& e = evals.front();
        if (e.truth == Situation::kBarrierFree)
          row.actual = "*";
        else if (e.distance)
          std::snprintf(text, sizeof text, "%.0f cm", 100 * e.distance->truth), row.actual = text;
        else
          row.actual = std::string(ToString(e.truth));
      }
    }
    rows.push_back(row);
  }

  auto pct = [](double x) { return 100.0 * x; };
  std::printf(
      "\nSeed 000 Table 3 (reproduced): obstacle detection, Kinect v1 model, %d frames per "
      "scenario\n",
      a.frames);
  std::printf("%-9s %-20s %21s   %21s\n", "", "", "Pixel level", "Object level");
  std::printf("%-9s %-20s %6s %6s %6s   %6s %6s %6s\n", "", "", "P", "R", "F", "P", "R", "F");
  for (const char* set : {"Overall", "Dataset1", "Dataset2"}) {
    for (const auto& det : kDetectors) {
      const auto& s = table3[set][det];
      std::printf("%-9s %-20s %6.1f %6.1f %6.1f   %6.1f %6.1f %6.1f\n",
                  det == kDetectors.front() ? set : "",
                  det == "plane_segmentation" ? "Our (plane_seg.)" : "[24] (ransac)",
                  pct(s.pixel.precision()), pct(s.pixel.recall()), pct(s.pixel.f()),
                  pct(s.object.precision()), pct(s.object.recall()), pct(s.object.f()));
      j["table3"][set][det] = s.ToJson();
    }
  }
  std::printf(
      "Seed 000's own: Overall Our 76.9 80 78.4 | 63.5 73.4 68.1; [24] 81.9 73.7 77.6 | 61.9 66.9 "
      "64.3\n");
  std::printf(
      "                Dataset1 Our 68.3 73.6 70.9 | 51.7 56.2 53.8; [24] 69.9 66.9 68.3 | 46.8 "
      "54.9 50.6\n");
  std::printf(
      "                Dataset2 Our 85.6 85.9 85.8 | 75 92.5 82.8;   [24] 94.9 80.3 87 | 81.8 80.1 "
      "81\n");
  std::printf("\nSeed 004 Table I (reproduced): walker-mounted Kinect, %d frames per situation\n",
              a.situation_frames);
  std::printf("%-18s", "Obstacle type");
  for (const auto& c : kTable1Columns) std::printf(" %-22s", c.label.c_str());
  std::printf(" %-8s %s\n", "Actual", "seed 004 (approach 1 / 2 / actual)");
  const std::map<std::string, std::string> seed = {{"none", "* / * / *"},
                                                   {"wall", "130 / 120 / 128 cm"},
                                                   {"drop", "+ / + / +"},
                                                   {"stairwell_bottom", "129 / 119 / 125 cm"},
                                                   {"item", "187 / 172 / 182 cm"}};
  for (const auto& r : rows) {
    std::printf("%-18s", r.name.c_str());
    for (const auto& c : kTable1Columns) std::printf(" %-22s", r.reported.at(c.label).c_str());
    std::printf(" %-8s %s\n", r.actual.c_str(), seed.count(r.name) ? seed.at(r.name).c_str() : "");
    j["table1"][r.name] = {{"reported", r.reported}, {"actual", r.actual}};
    if (seed.count(r.name)) j["table1"][r.name]["seed004"] = seed.at(r.name);
  }
  // Like for like (detectors/README.md, seed 004 walker): the seed's figures are depth values
  // along its tilted optical axis, ours the horizontal distance from the sensor.
  std::printf(
      "Seed 004's errors: approach 1 (walker_depth_column) +2..+5 cm, approach 2 "
      "(walker_pointcloud) -6..-10 cm;\n"
      "its figures are depths along the tilted optical axis (the camera_z columns), the others "
      "horizontal\n"
      "distances from the sensor; Actual is the horizontal distance from the sensor.\n");
  std::fflush(stdout);
  // The tables that run every detector on its seed's own device.
  std::string text;
  j["table6"] = ReproduceSeed002Table6(a, progress, text);
  j["stairs"] = ReproduceSeed001Stairs(a, progress, text);
  j["decisions"] = ReproduceSeed003Decisions(a, progress, text);
  std::fputs(text.c_str(), stdout);
  if (json) json->Write(j.dump(2) + "\n");
}

}  // namespace

void AddReproduceCommand(CLI::App& app) {
  CLI::App* rep = app.add_subcommand("reproduce",
                                     "Reproduce the seeds' result tables from built-in scene sets");
  rep->require_subcommand(1);
  auto args = std::make_shared<ReproduceDetectionOptions>();
  CLI::App* det = rep->add_subcommand(
      "detection",
      "Seed 000 Table 3 (P/R/F per dataset, both detectors), seed 004 Table I, seed 002 Table 6 "
      "(situation confusion of every detector), seed 001 section 4.2.2 (stairs) and seed 003's "
      "decisions");
  det->add_option("--frames", args->frames,
                  "Frames per scenario of the seed 000 sets (5 scenarios each)")
      ->check(FiniteRange(1, 10000));
  det->add_option("--situation-frames", args->situation_frames, "Frames per seed 004 situation")
      ->check(FiniteRange(1, 10000));
  det->add_option("--table6-frames", args->table6_frames,
                  "Frames per seed 002 Table 6 scene and detector (8 scenes, 7 detectors)")
      ->check(FiniteRange(1, 10000));
  det->add_option(
         "--stair-frames", args->stair_frames,
         "Frames spread over each stair scene's walk, per stair detector (seed 001 section 4.2.2)")
      ->check(FiniteRange(1, 10000));
  det->add_option("--decision-frames", args->decision_frames, "Frames per seed 003 decision scene")
      ->check(FiniteRange(1, 10000));
  det->add_option("--jobs,-j", args->jobs, "Threads (default: all)")->check(FiniteRange(1, 1024));
  det->add_option("--json", args->json, "Also write the tables as JSON to this file");
  det->add_flag("--quiet,-q", args->quiet, "No progress output");
  det->callback([args] { Reproduce(*args); });
  AddLightingCommand(rep);

  struct TrialsArgs {
    TrialReplicationOptions o;
    std::string calibration;
    int jobs = 0;
    std::string json;
    bool quiet = false;
  };
  auto targs = std::make_shared<TrialsArgs>();
  CLI::App* tr = rep->add_subcommand(
      "trials",
      "Seed 003 section V (belt vs cane, 0/2/5 obstacles), seed 004 Table II (smart walker vs "
      "walker and cane) and seed 002 section 3.9 (cane vs cane + voice) with simulated walkers");
  tr->add_option("--walkers,-n", targs->o.walkers, "Walkers per condition (default 10)")
      ->check(FiniteRange(1, kMaxWalkers));
  tr->add_option("--only", targs->o.only, "Run only these experiments: seed003, seed004, seed002");
  tr->add_option("--jobs,-j", targs->jobs, "Threads (results do not depend on it)")
      ->check(FiniteRange(1, 1024));
  tr->add_option("--calibration", targs->calibration,
                 "calibration.yaml of `etasim calibrate`: its fitted free parameters over the "
                 "profiles' values");
  tr->add_option("--json", targs->json, "Also write the tables as JSON to this file");
  tr->add_flag("--quiet,-q", targs->quiet, "No progress output");
  tr->callback([targs] {
    if (!targs->calibration.empty())
      targs->o.calibration = LoadCalibration(targs->calibration).values;
    targs->o.Validate();
    std::optional<OutputFile> json;  // checked before the run, not after it
    if (!targs->json.empty()) json.emplace(targs->json, "--json");
    std::unique_ptr<tbb::global_control> threads;
    if (targs->jobs > 0)
      threads = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism,
                                                      targs->jobs);
    std::string text;
    nlohmann::json j;
    {
      Progress progress("reproduce", size_t(targs->o.TotalWalkers()), targs->quiet);
      j = ReplicateTrials(targs->o, progress.Callback(), &text);
    }
    j["etasim_version"] = kEtasimVersion;
    std::fputs(text.c_str(), stdout);
    if (json) json->Write(j.dump(2) + "\n");
  });
}

}  // namespace etasim
