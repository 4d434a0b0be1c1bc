#include "sim/engine/trial_runner.h"

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <atomic>
#include <cmath>

#include "scenes/device_preset.h"
#include "scenes/input_error.h"
#include "scenes/yaml_reader.h"
#include "sim/engine/device_rig.h"
#include "sim/version.h"
#include "trials/body_probe.h"
#include "trials/trial_summary.h"

namespace etasim {

TrialPlan MakeTrialPlan(Scenario s, const TrialOverrides& ov) {
  TrialPlan plan;
  if (ov.device) {
    const DevicePreset preset = LoadDevicePreset(*ov.device);
    ApplyDevicePreset(s, preset);
    plan.device_preset = preset.name;
  }
  if (ov.seed) s.seed = *ov.seed;
  plan.seed = s.seed;
  plan.walkers = ov.walkers.value_or(s.walker.count);
  TrialSetup& t = plan.setup;
  t.profile =
      LoadWalkerProfile(ov.profile.value_or(s.walker.profile), ov.profile ? "--profile" : s.file);
  if (ov.no_cane) t.profile.cane = false;
  const DeviceRig rig = MakeDeviceRig(s);
  t.mount = rig.mount;
  t.rate = rig.rate;
  t.sensor = rig.sensor;  // until the detector is known: ForTrial below
  if (ov.compute_time) t.compute_time = *ov.compute_time;
  t.measured_compute_time = ov.measured_compute_time;
  t.detector = ov.detector.value_or(s.device.detector);
  if (!ov.detector || *ov.detector == s.device.detector)
    t.detector_options = s.device.detector_options;
  t.detector_file = s.device.file;
  const std::string encoding = ov.encoding.value_or(s.device.encoding);
  t.device = !ov.no_device && encoding != "none";
  if (t.device) {
    t.encoding = std::make_shared<Encoding>(
        Encoding::LoadByName(encoding, ov.encoding ? "--encoding" : s.file));
    // Build the detector once to validate its name and options.
    std::optional<YamlMap> opts;
    if (t.detector_options)
      opts.emplace(t.detector_options, s.device.file, "device.detector_options");
    (void)MakeDetector(t.detector, opts ? &*opts : nullptr, MountingOf(t),
                       ov.detector ? "--detector" : s.device.file,
                       ov.detector ? 0 : s.device.detector_line);
    // Render only what the detector reads (a trial's frames are never written out).
    t.sensor = ForTrial(rig.sensor, ov.full_resolution, FindDetector(t.detector)->reads);
  } else {
    t.sensor = ForTrial(rig.sensor, ov.full_resolution, {});
  }
  auto scene = std::make_shared<Scene>(BuildScene(s));
  t.scene = scene;
  t.geometry = std::make_shared<SceneGeometry>(scene);
  // An impossible goal: behind the start (walkers walk corridors along +y), outside the
  // corridor, inside an obstacle or a wall.
  const Eigen::Vector2d goal(s.walker.goal[0], s.walker.goal[1]);
  auto bad_goal = [&](const std::string& why) {
    std::string value = "[";
    value.append(FormatValue(goal.x()))
        .append(", ")
        .append(FormatValue(goal.y()))
        .append("] ")
        .append(why);
    ThrowInputError(s.file, 0, "walker.goal", value);
  };
  if (!(goal.y() > s.walker.start[1] + 0.5))
    bad_goal("is not ahead of walker.start (allowed: at least 0.5 m further along +y)");
  if (scene->corridor_width > 0 &&
      (std::abs(goal.x()) > scene->corridor_width / 2 - t.profile.body_radius ||
       goal.y() > scene->corridor_length))
    bad_goal("is outside the corridor (allowed: |x| <= width/2 - body radius, y <= length)");
  {
    RayCaster caster(t.geometry);
    const BodyProbe probe(caster, t.profile);
    if (const InstanceId id = probe.Overlap(goal, scene->floor.HeightAt(goal.y())))
      bad_goal("is inside '" + scene->instances.at(id).name +
               "' (allowed: a goal a walker can stand on)");
    const Eigen::Vector2d start(s.walker.start[0], s.walker.start[1]);
    if (const InstanceId id = probe.Overlap(start, scene->floor.HeightAt(start.y()))) {
      std::string value = "[";
      value.append(FormatValue(start.x()))
          .append(", ")
          .append(FormatValue(start.y()))
          .append("] is inside '");
      value.append(scene->instances.at(id).name)
          .append("' (allowed: a place a walker can stand on)");
      ThrowInputError(s.file, 0, "walker.start", value);
    }
  }
  plan.device_name =
      t.device ? std::string(ModelName(t.sensor)) + "+" + t.detector + "+" + t.encoding->name()
               : "none";
  plan.scenario = std::move(s);
  t.scenario = &plan.scenario;
  return plan;
}

std::vector<TrialOutcome> RunTrials(const TrialPlan& plan, const ProgressCallback& progress) {
  std::vector<TrialOutcome> out(size_t(plan.walkers));
  std::atomic<size_t> done{0};
  TrialSetup setup = plan.setup;
  setup.scenario = &plan.scenario;
  // With at least as many walkers as threads, each walker runs on one thread: its frames' row
  // loops then stay in that core's cache instead of being stolen by the thread of another
  // walker (which also made a walker's measured time include work of others).
  const bool one_thread_each = plan.walkers >= tbb::this_task_arena::max_concurrency();
  tbb::parallel_for(0, plan.walkers, [&](int i) {
    TrialSetup s = setup;
    if (i == 0) s.snapshots = 6;
    auto run = [&] {
      out[size_t(i)] =
          RunTrial(s, i, SeedsOf(plan.seed, plan.scenario.sha256, plan.device_name, i));
    };
    if (one_thread_each) {
      tbb::task_arena single(1);
      single.execute(run);
    } else {
      run();
    }
    if (progress) progress(++done, size_t(plan.walkers));
  });
  return out;
}

nlohmann::json ResultsJson(const TrialPlan& plan, const std::vector<TrialOutcome>& outcomes,
                           double wall_s) {
  std::vector<TrialRecord> records;
  EvaluationAccumulator acc;
  double simulated = 0, compute = 0;
  for (const auto& o : outcomes) {
    records.push_back(o.record);
    for (const auto& e : o.detection) acc.Add(e);
    simulated += o.simulated_s, compute += o.compute_s;
  }
  const Scenario& s = plan.scenario;
  nlohmann::json j = {{"scenario", s.name},      {"scenario_sha256", s.sha256},
                      {"seed", plan.seed},       {"etasim_version", kEtasimVersion},
                      {"walkers", plan.walkers}, {"profile", plan.setup.profile.name}};
  if (plan.setup.device)
    j["device"] = {
        {"preset",
         plan.device_preset.empty() ? nlohmann::json() : nlohmann::json(plan.device_preset)},
        {"sensor", ModelName(plan.setup.sensor)},
        {"resolution",
         {IntrinsicsOf(plan.setup.sensor).width, IntrinsicsOf(plan.setup.sensor).height}},
        {"mount", s.device.sensor.mount},
        {"detector", plan.setup.detector},
        {"encoding", plan.setup.encoding->name()},
        {"compute_time_s", plan.setup.measured_compute_time
                               ? nlohmann::json("measured")
                               : nlohmann::json(plan.setup.compute_time)}};
  else
    j["device"] = nullptr;
  j["summary"] = SummaryJson(records);
  if (acc.frames() > 0) {
    const auto sum = acc.Summary().ToJson();
    j["detection"] = {
        {"frames", sum["frames"]},         {"pixel", sum["pixel"]},
        {"object", sum["object"]},         {"distance_error_m", sum["distance_error_m"]},
        {"latency_ms", sum["latency_ms"]}, {"confusion", sum["confusion"]}};
  }
  // The only block that varies between identical runs: it measures this machine.
  j["timing"] = {
      {"wall_s", std::round(wall_s * 1000) / 1000},
      {"simulated_s", std::round(simulated * 1000) / 1000},
      {"compute_s", std::round(compute * 1000) / 1000},
      {"realtime_factor", compute > 0 ? std::round(simulated / compute * 10) / 10 : 0.0}};
  return j;
}

}  // namespace etasim
