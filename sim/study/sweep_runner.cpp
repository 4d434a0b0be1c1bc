#include "sim/study/sweep_runner.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cctype>
#include <fstream>
#include <sstream>

#include "scenes/asset_paths.h"
#include "scenes/input_error.h"
#include "scenes/run_limits.h"
#include "scenes/scenario_loader.h"
#include "sim/engine/trial_runner.h"
#include "sim/study/device_metrics.h"
#include "sim/study/scenario_edit.h"

namespace etasim {
namespace {

constexpr const char* kBuiltIn = "<built-in default>";

struct Base {
  std::string text, name;  ///< name: the file the loader reads it as (relative paths resolve there)
  Scenario scenario;
};

Base LoadBase(const std::string& scenario) {
  Base b;
  if (scenario.empty() || scenario == "default") {
    b.text = DefaultScenarioText();
    b.name = AssetPath("scenarios/default.yaml");  // as DefaultScenario() reads it
    b.scenario = DefaultScenario();
    return b;
  }
  b.scenario = LoadScenario(scenario);  // a missing or bad file: the loader's own message
  std::ifstream in(scenario, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  b.text = text.str();
  b.name = scenario;
  return b;
}

// The loader's message without its leading "FILE[:LINE]: ": the line is of the edited text,
// not of the user's file, and `where` names what the user gave instead.
[[noreturn]] void Rethrow(const InputError& e, const std::string& where, const Base& b) {
  std::string msg = e.what();
  for (const std::string& file : {b.name, std::string(kBuiltIn)}) {
    if (msg.rfind(file + ":", 0) != 0) continue;
    size_t i = file.size() + 1;
    while (i < msg.size() && std::isdigit(static_cast<unsigned char>(msg[i]))) ++i;
    if (i < msg.size() && msg[i] == ':') ++i;
    while (i < msg.size() && msg[i] == ' ') ++i;
    msg.erase(0, i);
    break;
  }
  throw InputError(where + ": " + msg);
}

// The point's scenario, read by the strict loader.
Scenario PointScenario(const Base& b, const SweepPoint& point) {
  const std::string where = "--param " + Describe(point);
  try {
    Scenario s = ParseScenario(ApplyAssignments(b.text, point), b.name);
    if (b.scenario.file == kBuiltIn) s.file = kBuiltIn;
    s.sha256 = b.scenario.sha256;  // the same people at every point (header)
    return s;
  } catch (const InputError& e) {
    if (std::string(e.what()).rfind("--param ", 0) == 0) throw;  // ApplyAssignments' own
    Rethrow(e, where, b);
  }
}

TrialPlan PointPlan(const Base& b, const SweepPoint& point, const TrialOverrides& ov) {
  Scenario s = PointScenario(b, point);
  try {
    return MakeTrialPlan(std::move(s), ov);
  } catch (const InputError& e) {
    Rethrow(e, "--param " + Describe(point), b);
  }
}

SweepFigure OfMean(const MeanInterval& m) {
  return {m.mean, m.lo, m.hi, m.n};
}

}  // namespace

const std::vector<SweepMetric>& SweepMetrics() {
  static const std::vector<SweepMetric> metrics = {
      {"valid_depth", "valid depth", "fraction", true,
       [](const SweepRow& r) { return OfMean(r.valid_depth); }},
      {"recall", "recall (obstacle ahead)", "fraction", true,
       [](const SweepRow& r) { return OfMean(r.recall); }},
      {"warning_latency_s", "warning latency", "s", false,
       [](const SweepRow& r) { return OfMean(r.warning_latency); }},
      {"collisions", "collisions", "per walker", false,
       [](const SweepRow& r) { return OfMean(r.summary.collisions); }},
      {"walking_speed_m_s", "walking speed", "m/s", false,
       [](const SweepRow& r) { return OfMean(r.summary.walking_speed); }},
      {"ppws", "PPWS", "% of preferred", false,
       [](const SweepRow& r) { return OfMean(r.summary.ppws); }},
      {"reached_goal", "reached goal", "fraction", true,
       [](const SweepRow& r) {
         const ProportionInterval& p = r.summary.completion[int(TrialOutcomeKind::kReachedGoal)];
         return SweepFigure{p.p, p.lo, p.hi, p.n};
       }},
  };
  return metrics;
}

SweepResult RunSweep(const SweepOptions& o) {
  const SweepGrid grid(o.params);  // its size first: nothing is loaded for a grid refused
  const Base base = LoadBase(o.scenario);
  TrialOverrides ov;
  ov.walkers = o.walkers;
  ov.seed = o.seed;
  // Each value on its own, so that the message names the one --param value at fault: first
  // through the loader (cheap), then every point's scenario (values fine alone may not be
  // together) and the total of trials, and last each value through the whole plan (sensor keys,
  // detector options, the goal), which builds its scene.
  for (const SweepParam& p : grid.params())
    for (const std::string& v : p.values) (void)PointScenario(base, {{p.path, v}});
  size_t trials = 0;
  for (size_t i = 0; i < grid.size(); ++i)
    trials += size_t(o.walkers.value_or(PointScenario(base, grid.Point(i)).walker.count));
  if (trials > kMaxSweepTrials)
    ThrowInputError("--param", 0, "",
                    "a sweep of " + std::to_string(grid.size()) + " points and " +
                        std::to_string(trials) + " trials (allowed: at most " +
                        std::to_string(kMaxSweepTrials) + " trials; fewer --walkers or values)");
  std::string device;
  for (const SweepParam& p : grid.params())
    for (const std::string& v : p.values) {
      const TrialPlan plan = PointPlan(base, {{p.path, v}}, ov);
      if (device.empty()) device = plan.device_name;
    }

  SweepResult out;
  out.scenario = base.scenario.name;
  out.scenario_file = base.scenario.file;
  out.seed = o.seed.value_or(base.scenario.seed);
  out.params = grid.params();
  out.rows.resize(grid.size());
  ProgressCounter progress(o.progress, trials);
  // Points in parallel as well as their walkers: a sweep of one walker per point still fills
  // every core. Each point builds its own plan, so only the points in flight hold a scene.
  tbb::parallel_for(size_t(0), grid.size(), [&](size_t i) {
    SweepRow& row = out.rows[i];
    row.point = grid.Point(i);
    const TrialPlan plan = PointPlan(base, row.point, ov);
    const std::vector<TrialOutcome> outcomes = RunTrials(plan, progress.Part());
    row.walkers = plan.walkers;
    std::vector<double> valid, recall, latency;
    std::vector<TrialRecord> records;
    for (const TrialOutcome& t : outcomes) {
      const DeviceMetrics m = DeviceMetricsOf(t, plan.setup);
      valid.push_back(m.valid_depth), recall.push_back(m.recall),
          latency.push_back(m.warning_latency);
      records.push_back(t.record);
    }
    row.valid_depth = SummariseFinite(valid), row.recall = SummariseFinite(recall);
    row.warning_latency = SummariseFinite(latency);
    for (MeanInterval* f : {&row.valid_depth, &row.recall}) f->hi = std::min(f->hi, 1.0);
    row.summary = TrialSummary::Of(records);
  });
  out.device = device;
  return out;
}

}  // namespace etasim
