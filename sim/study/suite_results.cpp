#include "sim/study/suite_results.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>

#include "detectors/evaluation.h"
#include "scenes/input_error.h"
#include "sim/report/html_text.h"
#include "sim/study/suite_report.h"
#include "sim/version.h"
#include "trials/statistics.h"
#include "trials/trial_summary.h"

namespace etasim {
namespace {

// The detection block of a case: the figures of detectors/evaluation.h over every frame of its
// trials, without the measured latency (it depends on the machine: results.json must not).
nlohmann::json DetectionJson(const EvaluationSummary& s) {
  nlohmann::json j = s.ToJson();
  j.erase("latency_ms");
  return j;
}

// Numeric leaves of a JSON object as dotted names ("object.recall"); arrays are not figures.
void Leaves(const nlohmann::json& j, const std::string& prefix, std::vector<std::string>& out) {
  for (auto it = j.begin(); it != j.end(); ++it) {
    const std::string name = prefix + it.key();
    if (it->is_object())
      Leaves(*it, name + ".", out);
    else if (it->is_number())
      out.push_back(name);
  }
}

std::vector<std::string> DetectionFigureNames() {
  std::vector<std::string> names;
  Leaves(DetectionJson(EvaluationSummary{}), "detection.", names);
  return names;
}

// A trial's value of a metric, or of a completion outcome as 0 / 1, for paired comparisons.
bool PairedMetric(const std::string& name) {
  for (const auto& m : TrialSummary::Metrics())
    if (name == m.name) return true;
  for (const auto& [key, label] : CompletionRows())
    if (name == key) return true;
  return false;
}
double TrialValue(const std::string& name, const TrialRecord& r) {
  for (const auto& m : TrialSummary::Metrics())
    if (name == m.name) return m.value(r.metrics);
  for (size_t k = 0; k < CompletionRows().size(); ++k)
    if (name == CompletionRows()[k].first) return OutcomeOf(r) == TrialOutcomeKind(k) ? 1.0 : 0.0;
  return NAN;
}

double R(double v) {
  return std::round(v * 1e4) / 1e4;
}

std::string Num(double v) {
  return std::isfinite(v) ? FormatValue(R(v)) : "-";
}

// The 95 % interval of a summary figure: "METRIC.mean" its Student t interval, "OUTCOME" or
// "OUTCOME.fraction" its Wilson interval; none for the other figures (sd, n, detection).
std::optional<std::pair<double, double>> FigureInterval(const TrialSummary& s,
                                                        const std::string& figure) {
  std::string base = figure;
  if (const size_t dot = figure.rfind('.'); dot != std::string::npos) {
    const std::string tail = figure.substr(dot + 1);
    if (tail != "mean" && tail != "fraction") return std::nullopt;
    base = figure.substr(0, dot);
  }
  const auto lo = s.Figure(base + ".ci95_lo"), hi = s.Figure(base + ".ci95_hi");
  // One walker has no interval (the t interval is NaN): not one that contains nothing.
  if (!lo || !hi || !std::isfinite(*lo) || !std::isfinite(*hi)) return std::nullopt;
  return std::make_pair(*lo, *hi);
}

nlohmann::json IntervalJson(const std::optional<std::pair<double, double>>& ci) {
  return ci ? nlohmann::json::array({R(ci->first), R(ci->second)}) : nlohmann::json();
}

struct CaseData {
  nlohmann::json meta;
  std::vector<TrialRecord> records;  // walker order
  EvaluationAccumulator detection;
  bool has_detection = false;
  double simulated_s = 0;
};

// Junit and HTML text: XML escapes are HTML's.
std::string Xml(const std::string& s) {
  return Esc(s);
}

}  // namespace

nlohmann::json SuiteManifest(const SuiteSpec& spec, int shard_index, int shard_count) {
  nlohmann::json cases = nlohmann::json::array();
  for (const auto& c : spec.cases) {
    nlohmann::json expects = nlohmann::json::array();
    for (const auto& e : c.expects) expects.push_back({{"text", e.text}, {"line", e.line}});
    cases.push_back({{"id", c.id},
                     {"group", c.group},
                     {"scenario", c.scenario},
                     {"device", c.device},
                     {"profile", c.profile},
                     {"replicate", c.replicate},
                     {"walkers", c.walkers},
                     {"seed", c.seed},
                     {"baseline", c.baseline},
                     {"is_baseline", c.is_baseline},
                     {"expect", expects}});
    // Only when used: the manifests of suites without them stay as they were.
    if (c.no_cane) cases.back()["no_cane"] = true;
    for (const auto& pp : c.paper)
      cases.back()["paper"].push_back(
          {{"figure", pp.figure}, {"value", pp.value}, {"source", pp.source}, {"line", pp.line}});
  }
  return {{"suite", spec.name},
          {"description", spec.description},
          {"file", spec.file},
          {"suite_sha256", spec.sha256},
          {"seed", spec.seed},
          {"etasim_version", kEtasimVersion},
          {"trials", spec.trials()},
          {"cases", cases},
          {"shard", {shard_index, shard_count}}};
}

void ValidateSuiteFigures(const SuiteSpec& spec) {
  std::vector<std::string> names = TrialSummary::FigureNames();
  const std::vector<std::string> detection = DetectionFigureNames();
  names.insert(names.end(), detection.begin(), detection.end());
  std::vector<std::string> metrics;
  for (const auto& m : TrialSummary::Metrics()) metrics.push_back(m.name);
  for (const auto& [key, label] : CompletionRows()) metrics.push_back(key);
  for (const auto& c : spec.cases)
    for (const auto& p : c.paper)
      if (std::find(names.begin(), names.end(), p.figure) == names.end())
        ThrowInputError(p.file, p.line, "paper.figure",
                        "'" + p.figure + "' is not a figure (allowed: " + JoinNames(names) + ")");
  for (const auto& c : spec.cases)
    for (const auto& e : c.expects) {
      if (e.paired ? PairedMetric(e.figure)
                   : std::find(names.begin(), names.end(), e.figure) != names.end())
        continue;
      ThrowInputError(e.file, e.line, "expect",
                      "'" + e.figure + "' in '" + e.text + "' is not a figure (allowed: " +
                          JoinNames(e.paired ? metrics : names) + ")");
    }
}

SuiteResults ComputeSuiteResults(const nlohmann::json& manifest, std::vector<SuiteTrial> trials) {
  const std::string file = manifest.at("file").get<std::string>();
  std::map<std::string, CaseData> data;
  for (const auto& c : manifest.at("cases")) data[c.at("id").get<std::string>()].meta = c;
  std::sort(trials.begin(), trials.end(), [](const SuiteTrial& a, const SuiteTrial& b) {
    return std::tie(a.case_id, a.walker) < std::tie(b.case_id, b.walker);
  });
  for (auto& t : trials) {
    CaseData& d = data.at(t.case_id);
    d.records.push_back(std::move(t.record));
    d.has_detection = d.has_detection || t.has_detection;
    for (const auto& f : t.frames) d.detection.Add(f);
    d.simulated_s += t.simulated_s;
  }
  SuiteResults out;
  nlohmann::json cases = nlohmann::json::array();
  const std::string suite = manifest.at("suite").get<std::string>();
  std::string testcases;
  int failed = 0;
  for (const auto& cm : manifest.at("cases")) {
    const std::string id = cm.at("id").get<std::string>();
    const CaseData& d = data.at(id);
    const TrialSummary summary = TrialSummary::Of(d.records);
    nlohmann::json cj = {
        {"id", id},
        {"group", cm["group"]},
        {"scenario", std::filesystem::path(cm["scenario"].get<std::string>()).stem().string()},
        {"device", cm["device"]},
        {"profile", cm["profile"]},
        {"replicate", cm["replicate"]},
        {"walkers", cm["walkers"]},
        {"seed", cm["seed"]},
        {"summary", summary.ToJson()}};
    std::optional<nlohmann::json> detection;
    if (d.has_detection) detection = DetectionJson(d.detection.Summary());
    if (detection) cj["detection"] = *detection;
    if (cm.at("is_baseline").get<bool>()) cj["baseline_of_group"] = true;
    if (cm.value("no_cane", false)) cj["no_cane"] = true;
    // A figure of this case (NaN when it has none, e.g. detection without a device) and how the
    // tables show it.
    auto figure = [&](const std::string& name) -> std::pair<double, std::string> {
      if (name.rfind("detection.", 0) == 0) {
        // "detection.object.recall" -> "/object/recall" (no string concatenation: GCC 12's
        // -Wrestrict false positive on "/" + std::string).
        std::string path = name.substr(9);
        std::replace(path.begin(), path.end(), '.', '/');
        const nlohmann::json::json_pointer ptr(path);
        if (detection && detection->contains(ptr)) {
          const double v = (*detection)[ptr].get<double>();
          return {v, Num(v)};
        }
        return {NAN, "none (no device)"};
      }
      const double v = *summary.Figure(name);
      return {v, Num(v)};
    };
    nlohmann::json checks = nlohmann::json::array();
    bool pass = true;
    std::string failure_text;
    for (const auto& ej : cm.at("expect")) {
      const SuiteExpect e = ParseSuiteExpect(ej.at("text").get<std::string>(), file,
                                             ej.at("line").get<int>(), "expect");
      nlohmann::json check = {{"expect", e.text}, {"bound", e.bound}, {"op", e.op}};
      double tested = NAN;
      std::string shown;
      if (e.paired) {
        const std::string base_id = cm.at("baseline").get<std::string>();
        const CaseData& b = data.at(base_id);
        std::vector<double> va, vb;
        const size_t n = std::min(b.records.size(), d.records.size());
        for (size_t i = 0; i < n; ++i) {
          va.push_back(TrialValue(e.figure, b.records[i]));
          vb.push_back(TrialValue(e.figure, d.records[i]));
        }
        const DifferenceTest diff = PairedT(va, vb);
        // The bound must hold for the whole interval: its upper end for <= and <, its lower for >=
        // and >.
        tested = e.op[0] == '<' ? diff.hi : diff.lo;
        check["baseline"] = base_id;
        check["difference"] = ToJson(diff);
        check["figure"] = R(tested);
        shown = "difference " + Num(diff.mean) + " [" + Num(diff.lo) + ", " + Num(diff.hi) + "]";
      } else {
        std::tie(tested, shown) = figure(e.figure);
        check["figure"] = std::isfinite(tested) ? nlohmann::json(R(tested)) : nlohmann::json();
        if (const auto ci = FigureInterval(summary, e.figure)) check["ci95"] = IntervalJson(ci);
      }
      const bool ok = e.Holds(R(tested));
      check["pass"] = ok;
      check["shown"] = shown;
      checks.push_back(check);
      if (!ok) {
        pass = false;
        const std::string by = std::isfinite(tested) ? Printf("%+g", R(tested - e.bound)) : "-";
        out.failures.push_back(Printf("%-44s %-36s %-28s bound %s %s, by %s", id.c_str(),
                                      e.text.c_str(), shown.c_str(), e.op.c_str(),
                                      Num(e.bound).c_str(), by.c_str()));
        failure_text +=
            e.text + ": " + shown + ", bound " + e.op + " " + Num(e.bound) + " (by " + by + ")\n";
      }
    }
    cj["checks"] = checks;
    // The published figures beside ours: reported, never a pass or a fail.
    std::string paper_text;
    if (cm.contains("paper")) {
      nlohmann::json papers = nlohmann::json::array();
      for (const auto& pm : cm["paper"]) {
        const std::string name = pm.at("figure").get<std::string>();
        const double value = pm.at("value").get<double>();
        const auto [ours, shown] = figure(name);
        const auto ci = FigureInterval(summary, name);
        nlohmann::json pj = {
            {"figure", name},
            {"paper", value},
            {"source", pm.at("source")},
            {"ours", std::isfinite(ours) ? nlohmann::json(R(ours)) : nlohmann::json()},
            {"ci95", IntervalJson(ci)}};
        std::string where = "no interval";
        if (ci) {
          const bool inside = value >= R(ci->first) && value <= R(ci->second);
          pj["inside"] = inside;
          where = inside ? "inside" : "outside";
        }
        const std::string line =
            name + ": paper " + Num(value) + " (" + pm["source"].get<std::string>() + "), ours " +
            shown + (ci ? " [" + Num(ci->first) + ", " + Num(ci->second) + "]" : "") + ", " + where;
        pj["text"] = line;
        paper_text += line + "\n";
        papers.push_back(pj);
      }
      cj["paper"] = papers;
    }
    cj["pass"] = pass;
    cases.push_back(cj);
    out.case_records.push_back(d.records);
    if (!pass) ++failed;
    const std::string group = cm["group"].get<std::string>();
    testcases +=
        "    <testcase classname=\"" + Xml(suite + "." + group) + "\" name=\"" + Xml(id) + "\"";
    if (pass && paper_text.empty()) {
      testcases += "/>\n";
      continue;
    }
    testcases += ">\n";
    if (!pass)
      testcases += "      <failure message=\"" +
                   Xml(failure_text.substr(0, failure_text.find('\n'))) + "\" type=\"threshold\">" +
                   Xml(failure_text) + "</failure>\n";
    if (!paper_text.empty())
      testcases += "      <system-out>" + Xml(paper_text) + "</system-out>\n";
    testcases += "    </testcase>\n";
  }
  out.pass = failed == 0;
  const int n = int(cases.size());
  out.results = {{"suite", suite},
                 {"suite_sha256", manifest["suite_sha256"]},
                 {"seed", manifest["seed"]},
                 {"etasim_version", kEtasimVersion},
                 {"trials", manifest["trials"]},
                 {"cases", cases},
                 {"cases_failed", failed},
                 {"pass", out.pass}};
  out.junit =
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n" +
      Printf("<testsuites name=\"etasim suite %s\" tests=\"%d\" failures=\"%d\">\n",
             Xml(suite).c_str(), n, failed) +
      Printf("  <testsuite name=\"%s\" tests=\"%d\" failures=\"%d\" errors=\"0\" skipped=\"0\">\n",
             Xml(suite).c_str(), n, failed) +
      testcases + "  </testsuite>\n</testsuites>\n";
  const SuiteReport report = RenderSuiteReport(out.results, manifest);
  out.html = report.html;
  out.plots = report.plots;
  return out;
}

}  // namespace etasim
