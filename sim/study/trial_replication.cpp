#include "sim/study/trial_replication.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "scenes/asset_paths.h"
#include "scenes/input_error.h"
#include "scenes/scenario_loader.h"
#include "scenes/semantic_class.h"
#include "sim/engine/trial_runner.h"
#include "sim/report/html_text.h"
#include "sim/study/calibrate_figures.h"
#include "trials/free_parameters.h"
#include "trials/trial_summary.h"

namespace etasim {
namespace {

// One arm of an experiment: a scenario walked by one kind of person with or without the device.
struct Condition {
  std::string id;  ///< ReplicationArmIds(): names the arm in the JSON's "arms" and in figures
  std::string label;
  std::string scenario;  ///< relative to assets/
  std::string profile;
  bool device = true;
  bool cane = true;  ///< false: the profile's cane is taken away
  /// The seed's own device (assets/devices) worn in the device arm, replacing the scenario's.
  std::string device_preset;
};

struct Arm {
  Condition c;
  TrialPlan plan;
  std::vector<TrialRecord> records;
  /// As results.json states it (TrialSummary::Rounded()): tables and JSON show the same digits.
  TrialSummary summary;
};

// Obstacles the walker met: collisions with anything but walls, people and the floor.
bool IsObstacleHit(const TrialEvent& e) {
  if (e.type != TrialEvent::Type::kCollision) return false;
  const std::string w = e.what.substr(0, e.what.find(' '));
  return w != "wall" && w != "person" && w != "window" && w != "floor" && w != "ceiling" &&
         w != "stairs";
}

// Every arm that `reproduce trials` runs, once: the experiments below and `etasim calibrate`
// (sim/study/calibrate_fit.h) look them up by id, so both run the same trials.
const std::vector<Condition>& Conditions() {
  static const std::vector<Condition> c = [] {
    std::vector<Condition> v;
    for (int n : {0, 2, 5}) {
      const std::string file = "scenarios/seed003_path/obstacles_" + std::to_string(n) + ".yaml";
      v.push_back({"seed003_cane_" + std::to_string(n), "white cane (vi_cane_only)", file,
                   "vi_cane_only", false, true, ""});
      v.push_back({"seed003_belt_" + std::to_string(n), "belt + cane (seed003_belt)", file,
                   "trained_vi_user", true, true, "seed003_belt"});
    }
    // Seed 004's subjects pushed a rollator; the smart walker replaced the cane.
    for (const char* env : {"empty", "obstacles"}) {
      const std::string file = std::string("scenarios/seed004_table2/hallway_") + env + ".yaml";
      v.push_back({std::string("seed004_smart_") + env, "Smart Walker (seed004_walker)", file,
                   "blindfolded_walker_user", true, false, "seed004_walker"});
      v.push_back({std::string("seed004_cane_") + env, "Walker/Cane", file,
                   "blindfolded_walker_user", false, true, "seed004_walker"});
    }
    const std::string s002 = "scenarios/seed002_path/stairs_and_obstacles.yaml";
    v.push_back({"seed002_cane", "cane", s002, "blindfolded_sighted", false, true, ""});
    v.push_back({"seed002_system", "cane + system (seed002_voice)", s002, "blindfolded_sighted",
                 true, true, "seed002_voice"});
    // The seed's subjects: blindfolded, trained 30 min with the display, no cane mentioned.
    v.push_back({"seed000_tongue", "tongue (seed000_tongue), no cane",
                 "scenarios/seed000_avoidance/corridor.yaml", "blindfolded_sighted", true, false,
                 "seed000_tongue"});
    return v;
  }();
  return c;
}

const Condition& ConditionById(const std::string& id) {
  for (const auto& c : Conditions())
    if (c.id == id) return c;
  std::vector<std::string> ids;
  for (const auto& c : Conditions()) ids.push_back(c.id);
  ThrowInputError("reproduce trials", 0, id, "is not an arm (allowed: " + JoinNames(ids) + ")");
}

// The run's options and the summaries of the arms it has run (the JSON's "arms").
struct Replication {
  const TrialReplicationOptions& o;
  ProgressCounter& progress;
  nlohmann::json arms = nlohmann::json::object();
};

Arm Run(const std::string& id, Replication& x) {
  Arm a;
  const Condition& c = a.c = ConditionById(id);
  TrialOverrides ov;
  ov.walkers = x.o.walkers;
  ov.profile = c.profile;
  ov.no_device = !c.device;
  ov.no_cane = !c.cane;
  if (c.device && !c.device_preset.empty()) ov.device = c.device_preset;
  a.plan = MakeTrialPlan(LoadScenario(AssetPath(c.scenario)), ov);
  // The calibration's free parameters (trials/free_parameters.h) over the profile's own.
  ApplyProfileValues(x.o.calibration, &a.plan.setup.profile, "--calibration");
  const auto outcomes = RunTrials(a.plan, x.progress.Part());
  for (const auto& o : outcomes) a.records.push_back(o.record);
  a.summary = TrialSummary::Of(a.records).Rounded();
  x.arms[id] = a.summary.ToJson();
  return a;
}

int CountObstacles(const Arm& a) {
  return int(a.plan.scenario.obstacles.size());
}

// 1 - obstacles hit / obstacles met, over all walkers (the seed's "accuracy of avoiding").
double AvoidanceRate(const Arm& a) {
  const int n = CountObstacles(a);
  if (n == 0 || a.records.empty()) return std::nan("");
  int hit = 0;
  for (const auto& r : a.records) {
    std::set<int> ids;
    for (const auto& e : r.events)
      if (IsObstacleHit(e)) ids.insert(e.instance);
    hit += int(ids.size());
  }
  return 1.0 - double(hit) / double(n * a.records.size());
}

std::string MeanCiText(const MeanInterval& m, int decimals) {
  return Fmt(m.mean, decimals) + " [" + Fmt(m.lo, decimals) + ", " + Fmt(m.hi, decimals) + "]";
}

// "100% / 0%": reached goal / turned back of an arm, the columns every table here shows.
std::string CompletionCells(const Arm& a) {
  return Printf("%.0f%% / %.0f%%", 100 * a.summary.Completion(TrialOutcomeKind::kReachedGoal).p,
                100 * a.summary.Completion(TrialOutcomeKind::kTurnedBack).p);
}

// The warning and the turn-back reasons under a comparison of `arms`, as printed lines.
std::string CompletionNotes(const std::vector<const Arm*>& arms) {
  ArmSummaries s;
  for (const Arm* a : arms) s.emplace_back(a->c.label, a->summary);
  std::string out;
  const std::string warning = CompletionWarning(s);
  if (!warning.empty()) out += "  " + warning + "\n";
  for (const Arm* a : arms)
    for (const auto& why : NotReachedLines(a->summary))
      out += "  " + a->c.label + ": " + why + "\n";
  return out;
}

std::vector<double> MetricValues(const Arm& a, double TrialMetrics::*metric) {
  std::vector<double> v;
  for (const auto& r : a.records) v.push_back(r.metrics.*metric);
  return v;
}

std::string MinSec(double s) {
  const int t = int(std::lround(s));
  return Printf("%d:%02d", t / 60, t % 60);
}

nlohmann::json Seed003(Replication& x, std::string& out) {
  const int walkers = x.o.walkers;
  nlohmann::json j = {
      {"title", "seed 003 section V: 30 m path, 0 / 2 / 5 obstacles"},
      {"seed_reports",
       "with the belt: 0.60-0.63 m/s, ~95% of obstacles avoided; 63% faster and 72% better "
       "avoidance than the white cane (so the cane: ~0.37 m/s, ~55%)"}};
  out += "\nSeed 003 section V (replicated): 30 m path, " + std::to_string(walkers) +
         " walkers per cell\n";
  out += Printf("%-10s %-30s %-22s %-12s %-22s %s\n", "obstacles", "aid", "speed m/s [95% CI]",
                "avoided", "collisions/walker", "reached goal / turned back");
  for (int n : {0, 2, 5}) {
    std::vector<Arm> arms;
    for (const char* kind : {"seed003_cane_", "seed003_belt_"}) {
      const Arm& a = arms.emplace_back(Run(kind + std::to_string(n), x));
      const Condition& c = a.c;
      const double av = AvoidanceRate(a);
      out += Printf("%-10d %-30s %-22s %-12s %-22s %s\n", n, c.label.c_str(),
                    MeanCiText(a.summary.walking_speed, 2).c_str(),
                    std::isfinite(av) ? Printf("%.0f%%", 100 * av).c_str() : "-",
                    MeanCiText(a.summary.collisions, 2).c_str(), CompletionCells(a).c_str());
      j["cells"].push_back(
          {{"obstacles", n},
           {"aid", c.label},
           {"profile", c.profile},
           {"device", c.device},
           {"walking_speed", ToJson(a.summary.walking_speed)},
           {"collisions", ToJson(a.summary.collisions)},
           {"avoidance",
            std::isfinite(av) ? nlohmann::json(std::round(av * 1e4) / 1e4) : nlohmann::json()},
           {"reached_goal", a.summary.Completion(TrialOutcomeKind::kReachedGoal).p},
           {"completion", a.summary.CompletionToJson()}});
    }
    // Cane and belt users are different profiles (different people): Welch's test, not paired.
    const DifferenceTest speed = WelchT(MetricValues(arms[0], &TrialMetrics::walking_speed),
                                        MetricValues(arms[1], &TrialMetrics::walking_speed));
    out += Printf("  belt - cane speed %+.2f m/s [%+.2f, %+.2f], Welch %s\n", speed.mean, speed.lo,
                  speed.hi, PValueText(Rounded(speed).p).c_str());
    out += CompletionNotes({&arms[0], &arms[1]});
    j["welch_speed_belt_minus_cane"].push_back({{"obstacles", n}, {"difference", ToJson(speed)}});
    j["completion_warnings"].push_back(CompletionWarning(
        {{arms[0].c.label, arms[0].summary}, {arms[1].c.label, arms[1].summary}}));
  }
  out +=
      "Seed 003: belt 0.6 m/s, ~95% avoided; cane ~0.37 m/s and ~55% (derived from its +63% / "
      "+72%).\n";
  return j;
}

nlohmann::json Seed004(Replication& x, std::string& out) {
  const int walkers = x.o.walkers;
  nlohmann::json j = {{"title", "seed 004 Table II: hallway, smart walker vs walker and cane"},
                      {"seed_reports",
                       {{"smart_walker_empty", "2:47, 5 hits"},
                        {"smart_walker_obstacles", "3:37, 2 hits"},
                        {"walker_cane_empty", "3:02, 3 hits"},
                        {"walker_cane_obstacles", "1:53, 0 hits"}}}};
  out += "\nSeed 004 Table II (replicated): blindfolded sighted walkers, 30 m hallway, " +
         std::to_string(walkers) + " per cell\n";
  out += Printf("%-34s %-20s %-10s %-22s %-10s %-14s %s\n", "aid", "environment", "avg time",
                "time s [95% CI]", "avg hits", "seed 004", "reached goal / turned back");
  const std::pair<std::string, const char*> envs[] = {{"empty", "Empty Hallway"},
                                                      {"obstacles", "Hallway w/ Obstacles"}};
  const std::map<std::string, std::string> seed = {{"1empty", "2:47, 5"},
                                                   {"1obstacles", "3:37, 2"},
                                                   {"0empty", "3:02, 3"},
                                                   {"0obstacles", "1:53, 0"}};
  std::vector<Arm> arms;  // device and environment in the printed order
  for (bool device : {true, false})
    for (const auto& [env, label] : envs) {
      const Arm& a = arms.emplace_back(Run((device ? "seed004_smart_" : "seed004_cane_") + env, x));
      const Condition& c = a.c;
      const double t = a.summary.time.mean;
      out += Printf("%-34s %-20s %-10s %-22s %-10s %-14s %s\n", c.label.c_str(), label,
                    MinSec(t).c_str(), MeanCiText(a.summary.time, 0).c_str(),
                    Fmt(a.summary.collisions.mean, 1).c_str(),
                    seed.at(std::to_string(device) + env).c_str(), CompletionCells(a).c_str());
      j["cells"].push_back(
          {{"aid", c.label},
           {"environment", label},
           {"device", device},
           {"time", ToJson(a.summary.time)},
           {"hits", ToJson(a.summary.collisions)},
           {"reached_goal", a.summary.Completion(TrialOutcomeKind::kReachedGoal).p},
           {"completion", a.summary.CompletionToJson()}});
    }
  // The seed compares the aids within each environment: smart walker (arms 0, 1) vs walker and
  // cane (arms 2, 3).
  for (size_t e = 0; e < 2; ++e) {
    out += CompletionNotes({&arms[e], &arms[e + 2]});
    j["completion_warnings"].push_back(CompletionWarning(
        {{arms[e].c.label, arms[e].summary}, {arms[e + 2].c.label, arms[e + 2].summary}}));
  }
  return j;
}

nlohmann::json Seed002(Replication& x, std::string& out) {
  const int walkers = x.o.walkers;
  const Arm cane = Run("seed002_cane", x);
  const Arm both = Run("seed002_system", x);
  // The same walkers with both aids: the paired t test the seed used.
  const std::vector<double> t_cane = MetricValues(cane, &TrialMetrics::time),
                            t_both = MetricValues(both, &TrialMetrics::time);
  const DifferenceTest diff = PairedT(t_cane, t_both);
  // The seed's course (its Fig. 28) is not in its text, so our course is not its length: the
  // comparable figure is the change relative to the cane time, walker by walker (the seed's
  // -12.1 s of 176.5 s is -6.9 %).
  std::vector<double> relative, none;
  for (size_t i = 0; i < t_cane.size() && i < t_both.size(); ++i)
    if (t_cane[i] > 0) relative.push_back(t_both[i] / t_cane[i] - 1), none.push_back(0);
  const DifferenceTest rel = PairedT(none, relative);
  nlohmann::json j = {
      {"title",
       "seed 002 section 3.9: cane vs cane + system, stairs up and down, static and moving "
       "obstacles"},
      {"seed_reports",
       "time 176.5 s (cane) vs 164.4 s (cane + system), paired, p = 0.0015 (two-tailed)"},
      {"cane",
       {{"time", ToJson(cane.summary.time)},
        {"collisions", ToJson(cane.summary.collisions)},
        {"falls", ToJson(cane.summary.falls)},
        {"completion", cane.summary.CompletionToJson()}}},
      {"cane_and_system",
       {{"time", ToJson(both.summary.time)},
        {"collisions", ToJson(both.summary.collisions)},
        {"falls", ToJson(both.summary.falls)},
        {"completion", both.summary.CompletionToJson()}}},
      {"paired_time_difference_s", ToJson(diff)},
      {"paired_time_change_fraction", ToJson(rel)},
      {"completion_warning",
       CompletionWarning({{cane.c.label, cane.summary}, {both.c.label, both.summary}})}};
  out +=
      "\nSeed 002 section 3.9 (replicated): blindfolded walkers, stairs up and down, obstacles, a "
      "person; " +
      std::to_string(walkers) + " walkers\n";
  out += Printf("%-30s %-24s %-22s %-22s %s\n", "aid", "time s [95% CI]", "collisions/walker",
                "falls/walker", "reached goal / turned back");
  for (const Arm* a : {&cane, &both})
    out +=
        Printf("%-30s %-24s %-22s %-22s %s\n", a->c.label.c_str(),
               MeanCiText(a->summary.time, 1).c_str(), MeanCiText(a->summary.collisions, 2).c_str(),
               MeanCiText(a->summary.falls, 2).c_str(), CompletionCells(*a).c_str());
  out += Printf("paired (same walkers): system - cane time %+.1f s [%+.1f, %+.1f], paired t %s\n",
                diff.mean, diff.lo, diff.hi, PValueText(Rounded(diff).p).c_str());
  out += Printf(
      "relative to each walker's cane time: %+.1f %% [%+.1f, %+.1f] (the course is "
      "not the seed's: its Fig. 28 layout is not in the text)\n",
      100 * rel.mean, 100 * rel.lo, 100 * rel.hi);
  out += CompletionNotes({&cane, &both});
  out += "Seed 002: 176.5 s vs 164.4 s (-12.1 s, -7%), paired t-test p = 0.0015.\n";
  return j;
}

// Seed 000 section 4.6: avoidance by the obstacle's side of the walking line. An obstacle whose
// centre lies within kFrontHalfWidth of the line (x of start and goal) is "front"; else left or
// right. 0.15 m: half a fire extinguisher's width on either side, so a front obstacle is one the
// walker would meet with the middle of the body.
constexpr double kFrontHalfWidth = 0.15;

// The scene instance of each scenario obstacle (scenes/scene.cpp names them KIND_INDEX), -1
// where none is found.
std::vector<int> ObstacleInstanceIds(const Scenario& s, const Scene& scene) {
  std::vector<int> ids;
  for (size_t k = 0; k < s.obstacles.size(); ++k) {
    const std::string name = s.obstacles[k].kind + "_" + std::to_string(k);
    int id = -1;
    for (size_t i = 0; i < scene.instances.size(); ++i)
      if (scene.instances[i].name == name) id = int(i);
    ids.push_back(id);
  }
  return ids;
}

nlohmann::json Seed000(Replication& x, std::string& out) {
  const int walkers = x.o.walkers;
  const Arm a = Run("seed000_tongue", x);
  const Scenario& s = a.plan.scenario;
  const double line_x = s.walker.start[0];
  std::map<std::string, std::vector<int>> side;  // side -> obstacle indices
  for (size_t k = 0; k < s.obstacles.size(); ++k) {
    const double dx = s.obstacles[k].at[0] - line_x;
    side[std::abs(dx) <= kFrontHalfWidth ? "front" : dx < 0 ? "left" : "right"].push_back(int(k));
  }
  // Instance ids of the obstacles (the events name instances), in obstacle order.
  const auto instances = ObstacleInstanceIds(s, *a.plan.setup.scene);
  nlohmann::json j = {
      {"title", "seed 000 section 4.6: obstacle avoidance by position, tongue display, 9 subjects"},
      {"seed_reports", "front: \"really high\"; left and right: 45% to ~62% avoided"},
      {"held_out", true}};
  out +=
      "\nSeed 000 section 4.6 (predicted, held out): blindfolded walkers with the tongue "
      "display, " +
      std::to_string(walkers) + " walkers, " + std::to_string(s.obstacles.size()) + " obstacles\n";
  out += Printf("%-8s %-10s %-22s %s\n", "side", "met", "avoided [Wilson 95%]", "seed 000");
  for (const char* name : {"front", "left", "right"}) {
    int met = 0, avoided = 0;
    for (const auto& r : a.records) {
      std::set<int> hit;
      for (const auto& e : r.events)
        if (IsObstacleHit(e)) hit.insert(e.instance);
      for (int k : side[name]) {
        ++met;
        avoided += hit.count(instances[size_t(k)]) ? 0 : 1;
      }
    }
    const ProportionInterval w = Wilson95(avoided, met);
    const bool lateral = std::string(name) != "front";
    // The seed's range for the sides; for the front it gives no number ("really high").
    const bool inside = lateral && IntervalsMeet(w.lo, w.hi, 0.45, 0.62);
    out += Printf("%-8s %-10d %-22s %s\n", name, met,
                  Printf("%.0f%% [%.0f, %.0f]", 100 * w.p, 100 * w.lo, 100 * w.hi).c_str(),
                  lateral ? "45-62%" : "\"really high\"");
    j["sides"][name] = {{"obstacles_met", met}, {"avoided", ToJson(w)}};
    if (lateral) j["sides"][name]["interval_meets_seed_range"] = inside;
  }
  j["completion"] = a.summary.CompletionToJson();
  out += CompletionNotes({&a});
  out +=
      "Seed 000: warnings were pseudo-signals given by the experimenters; ours come from its own "
      "detector (a protocol difference).\n";
  return j;
}

}  // namespace

std::vector<std::string> TrialReplicationOptions::ExperimentIds() {
  return {"seed003", "seed004", "seed002", "seed000"};
}

void TrialReplicationOptions::Validate() const {
  if (walkers < 1) ThrowInputError("--walkers", 0, std::to_string(walkers), "must be >= 1");
  const auto ids = ExperimentIds();
  for (const auto& o : only)
    if (std::find(ids.begin(), ids.end(), o) == ids.end())
      ThrowInputError("--only", 0, o, "allowed: " + JoinNames(ids));
  CheckProfileValues(calibration, "--calibration");
}

std::vector<std::string> ReplicationArmIds() {
  std::vector<std::string> ids;
  for (const auto& c : Conditions()) ids.push_back(c.id);
  return ids;
}

bool ReplicationArmWearsDevice(const std::string& id) {
  return ConditionById(id).device;
}

nlohmann::json RunReplicationArm(const std::string& id, const TrialReplicationOptions& o,
                                 const ProgressCallback& report) {
  ProgressCounter progress(report, size_t(o.walkers));
  Replication x{o, progress};
  return Run(id, x).summary.ToJson();
}

int TrialReplicationOptions::TotalWalkers() const {
  auto on = [&](const char* id) {
    return only.empty() || std::find(only.begin(), only.end(), id) != only.end();
  };
  return walkers * ((on("seed003") ? 6 : 0) + (on("seed004") ? 4 : 0) + (on("seed002") ? 2 : 0) +
                    (on("seed000") ? 1 : 0));
}

nlohmann::json ReplicateTrials(const TrialReplicationOptions& o, const ProgressCallback& report,
                               std::string* text) {
  o.Validate();
  ProgressCounter progress(report, size_t(o.TotalWalkers()));
  auto on = [&](const char* id) {
    return o.only.empty() || std::find(o.only.begin(), o.only.end(), id) != o.only.end();
  };
  std::string out;
  nlohmann::json j = {{"walkers_per_condition", o.walkers}};
  if (!o.calibration.empty()) j["calibration"] = o.calibration;
  Replication x{o, progress};
  using Experiment = nlohmann::json (*)(Replication&, std::string&);
  const std::pair<const char*, Experiment> experiments[] = {
      {"seed003", Seed003}, {"seed004", Seed004}, {"seed002", Seed002}, {"seed000", Seed000}};
  for (const auto& [id, run] : experiments) {
    if (!on(id)) continue;
    j[id] = run(x, out);
    j["arms"] = x.arms;
    // The seed's figures next to the predictions, with the set's role (fit or held out) and
    // whether each figure falls inside the prediction's interval (sim/study/calibrate_figures.h).
    for (const auto& set : FigureSets())
      if (set.experiment == id) {
        out += FiguresText(j, set.id);
        j["figures"][set.id] = FiguresJson(j, set.id);
      }
  }
  if (text) *text = out;
  return j;
}

}  // namespace etasim
