#include "trials/trial_summary.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <tuple>

#include "scenes/input_error.h"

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

DifferenceTest Rounded(const DifferenceTest& d) {
  DifferenceTest r = d;
  r.mean = R(d.mean), r.lo = R(d.lo), r.hi = R(d.hi), r.dof = R(d.dof, 1e-3);
  // Null in the JSON (RoundedOrNull): NaN here.
  r.t = std::isfinite(d.t) ? R(d.t) : std::nan("");
  r.p = std::isfinite(d.p) ? R(d.p, 1e-6) : std::nan("");
  return r;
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
  return TrialSummary::Of(records).CompletionToJson();
}

namespace {

std::string ProportionText(double p, double lo, double hi) {
  char b[64];
  std::snprintf(b, sizeof b, "%.0f%% [%.0f, %.0f]", 100 * p, 100 * lo, 100 * hi);
  return b;
}

std::string NotReachedLine(const std::string& outcome, const std::string& reason, int walkers) {
  std::string label = outcome;
  for (const auto& [key, text] : CompletionRows())
    if (label == key) label = text;
  return std::to_string(walkers) + " " + label + ": " + reason;
}

}  // namespace

std::string ProportionText(const ProportionInterval& p) {
  return ProportionText(R(p.p), R(p.lo), R(p.hi));
}

std::string PValueText(double p) {
  if (!std::isfinite(p)) return "";
  if (p < 0.001) return "p < 0.001";
  char b[32];
  std::snprintf(b, sizeof b, "p = %.3f", p);
  return b;
}

std::string CompletionWarning(const ArmSummaries& arms) {
  if (arms.size() < 2) return "";
  std::string differs;
  for (size_t k = 0; k < CompletionRows().size(); ++k) {
    // The fractions as results.json rounds them: the warning agrees with the file.
    double lo = 1, hi = 0;
    for (const auto& [name, s] : arms) {
      const double f = R(s.completion[k].p);
      lo = std::min(lo, f), hi = std::max(hi, f);
    }
    if (hi - lo <= kCompletionTolerance + 1e-9) continue;
    differs += differs.empty() ? "" : "; ";
    differs += std::string(CompletionRows()[k].second) + ":";
    for (const auto& [name, s] : arms)
      differs += " " + name + " " + ProportionText(s.completion[k]);
  }
  if (differs.empty()) return "";
  return "warning: the arms differ in completion by more than " +
         std::to_string(int(100 * kCompletionTolerance)) + " points (" + differs +
         "); their other rows compare different walks";
}

std::vector<std::string> NotReachedLines(const TrialSummary& summary) {
  std::vector<std::string> out;
  for (const auto& n : summary.not_reached)
    out.push_back(NotReachedLine(n.outcome, n.reason, n.walkers));
  return out;
}

const std::vector<TrialSummary::Metric>& TrialSummary::Metrics() {
  using T = TrialSummary;
  using M = TrialMetrics;
  static const std::vector<Metric> metrics = {
      {"collisions", &T::collisions, [](const M& m) { return double(m.collisions); }},
      {"head_collisions", &T::head_collisions,
       [](const M& m) { return double(m.head_collisions); }},
      {"falls", &T::falls, [](const M& m) { return double(m.falls); }},
      {"near_misses", &T::near_misses, [](const M& m) { return double(m.near_misses); }},
      {"stops", &T::stops, [](const M& m) { return double(m.stops); }},
      {"warnings_sent", &T::warnings_sent, [](const M& m) { return double(m.warnings_sent); }},
      {"warnings_perceived", &T::warnings_perceived,
       [](const M& m) { return double(m.warnings_perceived); }},
      {"warnings_misread", &T::warnings_misread,
       [](const M& m) { return double(m.warnings_misread); }},
      {"walking_speed", &T::walking_speed, [](const M& m) { return m.walking_speed; }},
      {"ppws", &T::ppws, [](const M& m) { return m.ppws; }},
      {"time", &T::time, [](const M& m) { return m.time; }},
      {"path_efficiency", &T::path_efficiency, [](const M& m) { return m.path_efficiency; }},
  };
  return metrics;
}

TrialSummary TrialSummary::Of(const std::vector<TrialRecord>& records) {
  TrialSummary s;
  for (const Metric& m : Metrics()) {
    std::vector<double> v;
    for (const auto& r : records) v.push_back(m.value(r.metrics));
    s.*m.summary = Summarise(v);
  }
  int count[4] = {0, 0, 0, 0};
  std::map<std::pair<int, std::string>, int> reasons;  // (outcome, reason) -> walkers
  for (const auto& r : records) {
    const TrialOutcomeKind k = OutcomeOf(r);
    ++count[int(k)];
    if (k != TrialOutcomeKind::kReachedGoal) ++reasons[{int(k), WhyNotReached(r, k)}];
  }
  for (size_t k = 0; k < 4; ++k) s.completion[k] = Wilson95(count[k], int(records.size()));
  std::vector<std::pair<std::pair<int, std::string>, int>> sorted(reasons.begin(), reasons.end());
  std::stable_sort(sorted.begin(), sorted.end(),
                   [](const auto& a, const auto& b) { return a.second > b.second; });
  for (const auto& [why, walkers] : sorted)
    s.not_reached.push_back({CompletionRows()[size_t(why.first)].first, why.second, walkers});
  return s;
}

nlohmann::json TrialSummary::CompletionToJson() const {
  nlohmann::json j;
  for (size_t k = 0; k < CompletionRows().size(); ++k)
    j[CompletionRows()[k].first] = etasim::ToJson(completion[k]);
  j["not_reached"] = nlohmann::json::array();
  for (const auto& n : not_reached)
    j["not_reached"].push_back(
        {{"outcome", n.outcome}, {"reason", n.reason}, {"walkers", n.walkers}});
  return j;
}

nlohmann::json TrialSummary::ToJson() const {
  nlohmann::json j;
  for (const Metric& m : Metrics()) j[m.name] = etasim::ToJson(this->*m.summary);
  // The plain fractions stay (results.json contract, docs/ARCHITECTURE.md §7); "completion"
  // has them with their intervals, the other outcomes and why walkers turned back.
  j["completion"] = CompletionToJson();
  j["reached_goal"] = j["completion"]["reached_goal"]["fraction"];
  j["turned_back"] = j["completion"]["turned_back"]["fraction"];
  return j;
}

namespace {

// Reads a summary block strictly, naming the key path of the first bad value (FromJson).
class StrictReader {
 public:
  explicit StrictReader(std::string where) : where_(std::move(where)) {}

  // `j` must be an object with exactly `keys`.
  void Object(const nlohmann::json& j, const std::string& path,
              const std::vector<std::string>& keys) const {
    if (!j.is_object()) Fail(path, j, "an object");
    for (const auto& k : keys)
      if (!j.contains(k)) ThrowInputError(where_, 0, Join(path, k), "missing");
    for (const auto& [k, v] : j.items())
      if (std::find(keys.begin(), keys.end(), k) == keys.end())
        ThrowInputError(where_, 0, Join(path, k), "unknown key (allowed: " + JoinNames(keys) + ")");
  }
  double Number(const nlohmann::json& j, const std::string& path) const {
    if (!j.is_number()) Fail(path, j, "a number");
    return j.get<double>();
  }
  int Int(const nlohmann::json& j, const std::string& path) const {
    if (!j.is_number_integer() || j.get<int64_t>() < 0 || j.get<int64_t>() > (int64_t(1) << 31) - 1)
      Fail(path, j, "a whole number >= 0");
    return j.get<int>();
  }
  std::string String(const nlohmann::json& j, const std::string& path) const {
    if (!j.is_string()) Fail(path, j, "a string");
    return j.get<std::string>();
  }
  // {.., ci95: [lo, hi]}: the interval of `j`.
  std::pair<double, double> Interval(const nlohmann::json& j, const std::string& path) const {
    if (!j.is_array() || j.size() != 2) Fail(path, j, "[lo, hi]");
    return {Number(j[0], path + "[0]"), Number(j[1], path + "[1]")};
  }
  MeanInterval Mean(const nlohmann::json& j, const std::string& path) const {
    Object(j, path, {"mean", "ci95", "sd", "n"});
    MeanInterval m;
    m.mean = Number(j["mean"], path + ".mean");
    std::tie(m.lo, m.hi) = Interval(j["ci95"], path + ".ci95");
    m.sd = Number(j["sd"], path + ".sd");
    m.n = Int(j["n"], path + ".n");
    return m;
  }
  ProportionInterval Proportion(const nlohmann::json& j, const std::string& path) const {
    Object(j, path, {"fraction", "ci95", "count", "n"});
    ProportionInterval p;
    p.p = Number(j["fraction"], path + ".fraction");
    std::tie(p.lo, p.hi) = Interval(j["ci95"], path + ".ci95");
    p.successes = Int(j["count"], path + ".count");
    p.n = Int(j["n"], path + ".n");
    return p;
  }
  [[noreturn]] void Fail(const std::string& path, const nlohmann::json& value,
                         const std::string& allowed) const {
    std::string shown = value.dump();
    if (shown.size() > 40) shown = shown.substr(0, 37) + "...";
    ThrowInputError(where_, 0, path, shown + " is not " + allowed);
  }

 private:
  static std::string Join(const std::string& path, const std::string& key) {
    return path.empty() ? key : path + "." + key;
  }
  std::string where_;
};

}  // namespace

TrialSummary TrialSummary::FromJson(const nlohmann::json& j, const std::string& where) {
  const StrictReader in(where);
  std::vector<std::string> keys;
  for (const Metric& m : Metrics()) keys.push_back(m.name);
  keys.insert(keys.end(), {"completion", "reached_goal", "turned_back"});
  in.Object(j, "summary", keys);
  TrialSummary s;
  for (const Metric& m : Metrics())
    s.*m.summary = in.Mean(j[m.name], std::string("summary.") + m.name);
  const nlohmann::json& c = j["completion"];
  std::vector<std::string> outcomes;
  for (const auto& [key, label] : CompletionRows()) outcomes.push_back(key);
  keys = outcomes;
  keys.push_back("not_reached");
  in.Object(c, "summary.completion", keys);
  for (size_t k = 0; k < outcomes.size(); ++k)
    s.completion[k] = in.Proportion(c[outcomes[k]], "summary.completion." + outcomes[k]);
  const nlohmann::json& nr = c["not_reached"];
  if (!nr.is_array()) in.Fail("summary.completion.not_reached", nr, "an array");
  for (size_t i = 0; i < nr.size(); ++i) {
    const std::string path = "summary.completion.not_reached[" + std::to_string(i) + "]";
    in.Object(nr[i], path, {"outcome", "reason", "walkers"});
    NotReached n;
    n.outcome = in.String(nr[i]["outcome"], path + ".outcome");
    if (std::find(outcomes.begin() + 1, outcomes.end(), n.outcome) == outcomes.end())
      in.Fail(path + ".outcome", nr[i]["outcome"], "one of turned_back, fell, timed_out");
    n.reason = in.String(nr[i]["reason"], path + ".reason");
    n.walkers = in.Int(nr[i]["walkers"], path + ".walkers");
    s.not_reached.push_back(std::move(n));
  }
  // The plain fractions repeat the completion block's (ToJson()); a file where they differ was
  // not written by it.
  for (const auto* key : {"reached_goal", "turned_back"})
    if (in.Number(j[key], std::string("summary.") + key) != c[key]["fraction"].get<double>())
      in.Fail(std::string("summary.") + key, j[key],
              "summary.completion." + std::string(key) + ".fraction");
  return s;
}

std::optional<double> TrialSummary::Figure(const std::string& name) const {
  const size_t dot = name.find('.');
  const std::string head = name.substr(0, dot),
                    tail = dot == std::string::npos ? "" : name.substr(dot + 1);
  for (const Metric& m : Metrics()) {
    if (head != m.name) continue;
    const MeanInterval& v = this->*m.summary;
    if (tail == "mean") return v.mean;
    if (tail == "sd") return v.sd;
    if (tail == "n") return double(v.n);
    if (tail == "ci95_lo") return v.lo;
    if (tail == "ci95_hi") return v.hi;
    return std::nullopt;
  }
  for (size_t k = 0; k < CompletionRows().size(); ++k) {
    if (head != CompletionRows()[k].first) continue;
    const ProportionInterval& p = completion[k];
    if (tail.empty() || tail == "fraction") return p.p;
    if (tail == "count") return double(p.successes);
    if (tail == "n") return double(p.n);
    if (tail == "ci95_lo") return p.lo;
    if (tail == "ci95_hi") return p.hi;
  }
  return std::nullopt;
}

std::vector<std::string> TrialSummary::FigureNames() {
  std::vector<std::string> names;
  for (const Metric& m : Metrics())
    for (const char* f : {"mean", "sd", "n", "ci95_lo", "ci95_hi"})
      names.push_back(std::string(m.name) + "." + f);
  for (const auto& [key, label] : CompletionRows()) {
    names.push_back(key);
    for (const char* f : {"fraction", "count", "n", "ci95_lo", "ci95_hi"})
      names.push_back(std::string(key) + "." + f);
  }
  return names;
}

TrialSummary TrialSummary::Rounded() const {
  TrialSummary s = *this;
  for (const Metric& m : Metrics()) {
    MeanInterval& v = s.*m.summary;
    v.mean = R(v.mean), v.lo = R(v.lo), v.hi = R(v.hi), v.sd = R(v.sd);
  }
  for (auto& p : s.completion) p.p = R(p.p), p.lo = R(p.lo), p.hi = R(p.hi);
  return s;
}

nlohmann::json SummaryJson(const std::vector<TrialRecord>& records) {
  return TrialSummary::Of(records).ToJson();
}

nlohmann::json MetricsJson(const TrialMetrics& m, bool rounded) {
  auto r = [rounded](double v, double step = 1e-4) { return rounded ? R(v, step) : v; };
  return {{"collisions", m.collisions},
          {"head_collisions", m.head_collisions},
          {"falls", m.falls},
          {"near_misses", m.near_misses},
          {"stops", m.stops},
          {"warnings_sent", m.warnings_sent},
          {"warnings_perceived", m.warnings_perceived},
          {"warnings_misread", m.warnings_misread},
          {"time", r(m.time, 1e-3)},
          {"distance", r(m.distance, 1e-3)},
          {"walking_speed", r(m.walking_speed)},
          {"ppws", r(m.ppws, 1e-2)},
          {"path_efficiency", r(m.path_efficiency)},
          {"reached_goal", m.reached_goal},
          {"turned_back", m.turned_back}};
}

nlohmann::json TrialJson(const TrialRecord& r) {
  nlohmann::json j = {{"walker", r.walker},
                      {"seed", r.seed},
                      {"device_seed", r.device_seed},
                      {"profile", r.profile},
                      {"preferred_speed", R(r.preferred_speed)},
                      {"outcome", CompletionRows()[size_t(OutcomeOf(r))].first},
                      {"metrics", MetricsJson(r.metrics)}};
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
