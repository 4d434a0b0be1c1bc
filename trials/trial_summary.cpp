#include "trials/trial_summary.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

namespace etasim {
namespace {

double R(double v, double step = 1e-4) {
  const double inv = std::round(1.0 / step);
  return std::round(v * inv) / inv;
}

// A rounded number, or null where it is undefined (NaN) or infinite: JSON has neither.
nlohmann::json RoundedOrNull(double v, double step = 1e-4) {
  return std::isfinite(v) ? nlohmann::json(R(v, step)) : nlohmann::json();
}

}  // namespace

MeanInterval Summarise(const std::vector<double>& v, bool non_negative) {
  MeanInterval m = StudentT95(v);
  // Every trial metric is non-negative: the interval is clipped there (counts of a few rare
  // events would otherwise show impossible negative bounds).
  if (non_negative) m.lo = std::max(0.0, m.lo);
  return m;
}

nlohmann::json ToJson(const MeanInterval& m) {
  return {{"mean", R(m.mean)}, {"ci95", {R(m.lo), R(m.hi)}}, {"sd", R(m.sd)}, {"n", m.n}};
}

nlohmann::json ToJson(const ProportionInterval& p) {
  return {{"fraction", R(p.p)}, {"ci95", {R(p.lo), R(p.hi)}}, {"count", p.successes}, {"n", p.n}};
}

nlohmann::json ToJson(const DifferenceTest& d) {
  return {{"mean", R(d.mean)},       {"ci95", {R(d.lo), R(d.hi)}},
          {"t", RoundedOrNull(d.t)}, {"p", RoundedOrNull(d.p, 1e-6)},
          {"dof", R(d.dof, 1e-3)},   {"n", d.n}};
}

TrialOutcomeKind OutcomeOf(const TrialRecord& r) {
  if (r.metrics.reached_goal) return TrialOutcomeKind::kReachedGoal;
  if (r.metrics.turned_back) return TrialOutcomeKind::kTurnedBack;
  if (r.metrics.falls > 0) return TrialOutcomeKind::kFell;  // a fall ends the trial
  return TrialOutcomeKind::kTimedOut;  // none of the others: the time limit (a kTimeout event)
}

const std::vector<std::pair<const char*, const char*>>& CompletionRows() {
  static const std::vector<std::pair<const char*, const char*>> rows = {
      {"reached_goal", "reached goal"},
      {"turned_back", "turned back"},
      {"fell", "fell"},
      {"timed_out", "timed out"}};
  return rows;
}

namespace {

// Why a trial that did not reach the goal ended, in words that group walkers: positions to the
// metre, no times.
std::string WhyNotReached(const TrialRecord& r, TrialOutcomeKind k) {
  using Type = TrialEvent::Type;
  char b[160];
  switch (k) {
    case TrialOutcomeKind::kReachedGoal:
      return "";
    case TrialOutcomeKind::kTurnedBack:
      // The walker's own reason (trials/walker_agent.h turn_back_reason()).
      for (const auto& e : r.events)
        if (e.type == Type::kTurnedBack && !e.what.empty()) return e.what;
      return "no reason recorded";
    case TrialOutcomeKind::kFell:
      for (const auto& e : r.events)
        if (e.type == Type::kFall) {
          std::snprintf(b, sizeof b, "stepped into an unwarned %s at y %.0f m", e.what.c_str(),
                        e.y);
          return b;
        }
      return "no fall event recorded";
    case TrialOutcomeKind::kTimedOut: {
      // Where the time limit found them, whether they were still walking, and the last code
      // they understood (the time limit rarely falls on a walker still making progress).
      std::string code;
      for (const auto& e : r.events)
        if (e.type == Type::kWarningPerceived) code = e.what;
      const bool standing = r.path.empty() || r.path.back().speed < 0.05;
      std::snprintf(
          b, sizeof b, "%s at y %.0f m at the time limit, %s", standing ? "standing" : "walking",
          r.path.empty() ? 0.0 : r.path.back().y,
          code.empty() ? "no code perceived" : ("last code perceived '" + code + "'").c_str());
      return b;
    }
  }
  return "";
}

}  // namespace

nlohmann::json CompletionJson(const std::vector<TrialRecord>& records) {
  int count[4] = {0, 0, 0, 0};
  std::map<std::pair<int, std::string>, int> reasons;  // (outcome, reason) -> walkers
  for (const auto& r : records) {
    const TrialOutcomeKind k = OutcomeOf(r);
    ++count[int(k)];
    if (k != TrialOutcomeKind::kReachedGoal) ++reasons[{int(k), WhyNotReached(r, k)}];
  }
  const int n = int(records.size());
  nlohmann::json j;
  for (size_t k = 0; k < CompletionRows().size(); ++k)
    j[CompletionRows()[k].first] = ToJson(Wilson95(count[k], n));
  std::vector<std::pair<std::pair<int, std::string>, int>> sorted(reasons.begin(), reasons.end());
  std::stable_sort(sorted.begin(), sorted.end(),
                   [](const auto& a, const auto& b) { return a.second > b.second; });
  j["not_reached"] = nlohmann::json::array();
  for (const auto& [why, walkers] : sorted)
    j["not_reached"].push_back({{"outcome", CompletionRows()[why.first].first},
                                {"reason", why.second},
                                {"walkers", walkers}});
  return j;
}

std::string ProportionText(const nlohmann::json& completion, const char* key) {
  if (!completion.is_object() || !completion.contains(key)) return "-";
  const auto& p = completion[key];
  char b[64];
  std::snprintf(b, sizeof b, "%.0f%% [%.0f, %.0f]", 100 * p["fraction"].get<double>(),
                100 * p["ci95"][0].get<double>(), 100 * p["ci95"][1].get<double>());
  return b;
}

std::string PValueText(const nlohmann::json& p) {
  if (!p.is_number()) return "";
  const double v = p.get<double>();
  if (v < 0.001) return "p < 0.001";
  char b[32];
  std::snprintf(b, sizeof b, "p = %.3f", v);
  return b;
}

std::string CompletionWarning(const ArmSummaries& arms) {
  if (arms.size() < 2) return "";
  std::string differs;
  for (const auto& [key, label] : CompletionRows()) {
    double lo = 1, hi = 0;
    for (const auto& [name, s] : arms) {
      if (!s.contains("completion")) return "";  // an old results.json: nothing to compare
      const double f = s["completion"][key]["fraction"].get<double>();
      lo = std::min(lo, f), hi = std::max(hi, f);
    }
    if (hi - lo <= kCompletionTolerance + 1e-9) continue;
    differs += differs.empty() ? "" : "; ";
    differs += std::string(label) + ":";
    for (const auto& [name, s] : arms)
      differs += " " + name + " " + ProportionText(s["completion"], key);
  }
  if (differs.empty()) return "";
  return "warning: the arms differ in completion by more than " +
         std::to_string(int(100 * kCompletionTolerance)) + " points (" + differs +
         "); their other rows compare different walks";
}

std::vector<std::string> NotReachedLines(const nlohmann::json& summary) {
  std::vector<std::string> out;
  if (!summary.contains("completion") || !summary["completion"].contains("not_reached")) return out;
  for (const auto& r : summary["completion"]["not_reached"]) {
    std::string label = r["outcome"].get<std::string>();
    for (const auto& [key, text] : CompletionRows())
      if (label == key) label = text;
    out.push_back(std::to_string(r["walkers"].get<int>()) + " " + label + ": " +
                  r["reason"].get<std::string>());
  }
  return out;
}

nlohmann::json SummaryJson(const std::vector<TrialRecord>& records) {
  nlohmann::json j;
  auto add = [&](const char* name, auto get) {
    std::vector<double> v;
    for (const auto& r : records) v.push_back(double(get(r.metrics)));
    j[name] = ToJson(Summarise(v));
  };
  add("collisions", [](const TrialMetrics& m) { return m.collisions; });
  add("head_collisions", [](const TrialMetrics& m) { return m.head_collisions; });
  add("falls", [](const TrialMetrics& m) { return m.falls; });
  add("near_misses", [](const TrialMetrics& m) { return m.near_misses; });
  add("stops", [](const TrialMetrics& m) { return m.stops; });
  add("warnings_sent", [](const TrialMetrics& m) { return m.warnings_sent; });
  add("warnings_perceived", [](const TrialMetrics& m) { return m.warnings_perceived; });
  add("warnings_misread", [](const TrialMetrics& m) { return m.warnings_misread; });
  add("walking_speed", [](const TrialMetrics& m) { return m.walking_speed; });
  add("ppws", [](const TrialMetrics& m) { return m.ppws; });
  add("time", [](const TrialMetrics& m) { return m.time; });
  add("path_efficiency", [](const TrialMetrics& m) { return m.path_efficiency; });
  // The plain fractions stay (results.json contract, docs/ARCHITECTURE.md §7); "completion"
  // has them with their intervals, the other outcomes and why walkers turned back.
  j["completion"] = CompletionJson(records);
  j["reached_goal"] = j["completion"]["reached_goal"]["fraction"];
  j["turned_back"] = j["completion"]["turned_back"]["fraction"];
  return j;
}

nlohmann::json TrialJson(const TrialRecord& r) {
  const TrialMetrics& m = r.metrics;
  nlohmann::json j = {{"walker", r.walker},
                      {"seed", r.seed},
                      {"device_seed", r.device_seed},
                      {"profile", r.profile},
                      {"preferred_speed", R(r.preferred_speed)},
                      {"outcome", CompletionRows()[size_t(OutcomeOf(r))].first},
                      {"metrics",
                       {{"collisions", m.collisions},
                        {"head_collisions", m.head_collisions},
                        {"falls", m.falls},
                        {"near_misses", m.near_misses},
                        {"stops", m.stops},
                        {"warnings_sent", m.warnings_sent},
                        {"warnings_perceived", m.warnings_perceived},
                        {"warnings_misread", m.warnings_misread},
                        {"time", R(m.time, 1e-3)},
                        {"distance", R(m.distance, 1e-3)},
                        {"walking_speed", R(m.walking_speed)},
                        {"ppws", R(m.ppws, 1e-2)},
                        {"path_efficiency", R(m.path_efficiency)},
                        {"reached_goal", m.reached_goal},
                        {"turned_back", m.turned_back}}}};
  nlohmann::json ev = nlohmann::json::array();
  for (const auto& e : r.events)
    ev.push_back({{"t", R(e.t, 1e-3)},
                  {"type", ToString(e.type)},
                  {"x", R(e.x, 1e-3)},
                  {"y", R(e.y, 1e-3)},
                  {"instance", e.instance},
                  {"what", e.what}});
  j["events"] = ev;
  nlohmann::json path = nlohmann::json::array();
  double next = 0;
  for (const auto& p : r.path)
    if (p.t >= next - 1e-9) {
      path.push_back({R(p.t, 1e-2), R(p.x, 1e-3), R(p.y, 1e-3), R(p.speed, 1e-3)});
      next = p.t + 0.5;
    }
  j["path"] = path;  // [t, x, y, speed]
  return j;
}

}  // namespace etasim
