#include "trials/trial_summary.h"

#include <algorithm>
#include <cmath>

namespace etasim {
namespace {

// Two-sided 95 % Student t quantiles for 1..30 degrees of freedom; 1.96 beyond.
double T95(int dof) {
  static const double t[] = {12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228,
                             2.201,  2.179, 2.160, 2.145, 2.131, 2.120, 2.110, 2.101, 2.093, 2.086,
                             2.080,  2.074, 2.069, 2.064, 2.060, 2.056, 2.052, 2.048, 2.045, 2.042};
  return dof >= 1 && dof <= 30 ? t[dof - 1] : 1.96;
}

double R(double v, double step = 1e-4) {
  const double inv = std::round(1.0 / step);
  return std::round(v * inv) / inv;
}

}  // namespace

MeanCi Summarise(const std::vector<double>& v, bool non_negative) {
  MeanCi m;
  m.n = int(v.size());
  if (v.empty()) return m;
  for (double x : v) m.mean += x;
  m.mean /= m.n;
  if (m.n > 1) {
    double ss = 0;
    for (double x : v) ss += (x - m.mean) * (x - m.mean);
    m.sd = std::sqrt(ss / (m.n - 1));
  }
  const double half = m.n > 1 ? T95(m.n - 1) * m.sd / std::sqrt(double(m.n)) : 0.0;
  // Every trial metric is non-negative: the interval is clipped there (counts of a few rare
  // events would otherwise show impossible negative bounds).
  m.lo = non_negative ? std::max(0.0, m.mean - half) : m.mean - half, m.hi = m.mean + half;
  return m;
}

nlohmann::json ToJson(const MeanCi& m) { return {{"mean", R(m.mean)}, {"ci95", {R(m.lo), R(m.hi)}}, {"sd", R(m.sd)}, {"n", m.n}}; }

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
  int reached = 0;
  for (const auto& r : records) reached += r.metrics.reached_goal;
  j["reached_goal"] = records.empty() ? 0.0 : R(double(reached) / double(records.size()));
  int turned = 0;
  for (const auto& r : records) turned += r.metrics.turned_back;
  j["turned_back"] = records.empty() ? 0.0 : R(double(turned) / double(records.size()));
  return j;
}

nlohmann::json TrialJson(const TrialRecord& r) {
  const TrialMetrics& m = r.metrics;
  nlohmann::json j = {{"walker", r.walker},
                      {"seed", r.seed},
                      {"device_seed", r.device_seed},
                      {"profile", r.profile},
                      {"preferred_speed", R(r.preferred_speed)},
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
    ev.push_back({{"t", R(e.t, 1e-3)}, {"type", ToString(e.type)}, {"x", R(e.x, 1e-3)}, {"y", R(e.y, 1e-3)},
                  {"instance", e.instance}, {"what", e.what}});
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
