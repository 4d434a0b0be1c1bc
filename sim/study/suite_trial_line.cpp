#include "sim/study/suite_trial_line.h"

#include <cmath>
#include <stdexcept>

#include "scenes/input_error.h"
#include "sim/engine/trial_loop.h"
#include "trials/trial_summary.h"

namespace etasim {
namespace {

using Type = TrialEvent::Type;

// Seconds between the track's samples: a walk of 100 s is 100 samples, about 3 kB a line.
constexpr double kTrackStep = 1.0;

Type EventType(const std::string& name) {
  for (int t = 0; t <= int(TrialEvent::kLastType); ++t)
    if (ToString(Type(t)) == name) return Type(t);
  throw std::invalid_argument("unknown event type '" + name + "'");
}

TrialMetrics MetricsOf(const nlohmann::json& j) {
  TrialMetrics m;
  m.collisions = j.at("collisions").get<int>();
  m.head_collisions = j.at("head_collisions").get<int>();
  m.falls = j.at("falls").get<int>();
  m.near_misses = j.at("near_misses").get<int>();
  m.stops = j.at("stops").get<int>();
  m.warnings_sent = j.at("warnings_sent").get<int>();
  m.warnings_perceived = j.at("warnings_perceived").get<int>();
  m.warnings_misread = j.at("warnings_misread").get<int>();
  m.time = j.at("time").get<double>();
  m.distance = j.at("distance").get<double>();
  m.walking_speed = j.at("walking_speed").get<double>();
  m.ppws = j.at("ppws").get<double>();
  m.path_efficiency = j.at("path_efficiency").get<double>();
  m.reached_goal = j.at("reached_goal").get<bool>();
  m.turned_back = j.at("turned_back").get<bool>();
  return m;
}

}  // namespace

std::string SuiteTrialLine(const std::string& case_id, const TrialOutcome& o, bool device) {
  const TrialRecord& r = o.record;
  nlohmann::json j = {{"case", case_id},
                      {"walker", r.walker},
                      {"seed", r.seed},
                      {"device_seed", r.device_seed},
                      {"profile", r.profile},
                      {"preferred_speed", r.preferred_speed},
                      {"outcome", CompletionRows()[size_t(OutcomeOf(r))].first},
                      {"metrics", MetricsJson(r.metrics, /*rounded=*/false)},
                      {"simulated_s", o.simulated_s}};
  nlohmann::json ev = nlohmann::json::array();
  for (const auto& e : r.events)
    ev.push_back(
        {e.t, ToString(e.type), e.x, e.y, e.instance, e.what});  // [t, type, x, y, instance, what]
  j["events"] = ev;
  // The end exactly (summaries read it), and the way there every kTrackStep s at mm / ms for
  // the case's trial report (its map and speed profile); summaries never read the track.
  const PathSample* end = r.path.empty() ? nullptr : &r.path.back();
  j["end"] = end ? nlohmann::json::array({end->y, end->speed, end->t, end->x}) : nlohmann::json();
  nlohmann::json track = nlohmann::json::array();
  double next_t = -1;
  auto mm = [](double v) { return std::round(v * 1000) / 1000; };
  for (size_t i = 0; i + 1 < r.path.size(); ++i)
    if (r.path[i].t >= next_t) {
      const PathSample& p = r.path[i];
      track.push_back({mm(p.t), mm(p.x), mm(p.y), mm(p.speed)});
      next_t = p.t + kTrackStep;
    }
  j["track"] = track;
  if (device) {
    nlohmann::json frames = nlohmann::json::array();
    for (const auto& f : o.detection)
      frames.push_back({f.pixel_tp, f.pixel_fp, f.pixel_fn, f.object_tp, f.object_fp, f.object_fn,
                        f.distance ? nlohmann::json(std::abs(f.distance->error)) : nlohmann::json(),
                        int(f.false_warning), int(f.truth), int(f.predicted)});
    j["detection"] = frames;
  }
  return j.dump();
}

SuiteTrial ParseSuiteTrial(const std::string& text, const std::string& file, int line) {
  SuiteTrial t;
  try {
    const nlohmann::json j = nlohmann::json::parse(text);
    t.case_id = j.at("case").get<std::string>();
    t.walker = j.at("walker").get<int>();
    TrialRecord& r = t.record;
    r.walker = t.walker;
    r.seed = j.at("seed").get<uint64_t>();
    r.device_seed = j.at("device_seed").get<uint64_t>();
    r.profile = j.at("profile").get<std::string>();
    r.preferred_speed = j.at("preferred_speed").get<double>();
    r.metrics = MetricsOf(j.at("metrics"));
    for (const auto& e : j.at("events"))
      r.events.push_back({e.at(0).get<double>(), EventType(e.at(1).get<std::string>()),
                          e.at(2).get<double>(), e.at(3).get<double>(), e.at(4).get<int>(),
                          e.at(5).get<std::string>()});
    if (j.contains("track"))
      for (const auto& q : j["track"])
        r.path.push_back({.t = q.at(0).get<double>(),
                          .x = q.at(1).get<double>(),
                          .y = q.at(2).get<double>(),
                          .speed = q.at(3).get<double>()});
    if (!j.at("end").is_null()) {
      PathSample p;
      p.y = j["end"].at(0).get<double>();
      p.speed = j["end"].at(1).get<double>();
      if (j["end"].size() >= 4) p.t = j["end"][2].get<double>(), p.x = j["end"][3].get<double>();
      r.path.push_back(p);
    }
    t.simulated_s = j.at("simulated_s").get<double>();
    if (j.contains("detection")) {
      t.has_detection = true;
      for (const auto& f : j["detection"]) {
        FrameEvaluation e;
        e.pixel_tp = f.at(0).get<int64_t>(), e.pixel_fp = f.at(1).get<int64_t>(),
        e.pixel_fn = f.at(2).get<int64_t>();
        e.object_tp = f.at(3).get<int>(), e.object_fp = f.at(4).get<int>(),
        e.object_fn = f.at(5).get<int>();
        if (!f.at(6).is_null()) e.distance = DistanceCheck{.error = f[6].get<double>()};
        e.false_warning = f.at(7).get<int>() != 0;
        const int truth = f.at(8).get<int>(), predicted = f.at(9).get<int>();
        if (truth < 0 || truth >= kSituationCount || predicted < 0 || predicted >= kSituationCount)
          throw std::invalid_argument("situation out of range");
        e.truth = Situation(truth), e.predicted = Situation(predicted);
        t.frames.push_back(std::move(e));
      }
    }
  } catch (const std::invalid_argument& e) {
    ThrowInputError(file, line, "", std::string("not a trial line of a suite (") + e.what() + ")");
  } catch (const nlohmann::json::exception& e) {
    std::string what = e.what();
    if (const auto p = what.find("] "); p != std::string::npos) what = what.substr(p + 2);
    ThrowInputError(file, line, "", "not a trial line of a suite (" + what + ")");
  }
  return t;
}

}  // namespace etasim
