#include "sim/study/suite_results.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>

#include "detectors/evaluation.h"
#include "scenes/input_error.h"
#include "sim/report/html_text.h"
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
  std::string testcases, rows;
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
    nlohmann::json checks = nlohmann::json::array();
    bool pass = true;
    std::string failure_text, check_cells;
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
      } else if (e.figure.rfind("detection.", 0) == 0) {
        // "detection.object.recall" -> "/object/recall" (no string concatenation: GCC 12's
        // -Wrestrict false positive on "/" + std::string).
        std::string path = e.figure.substr(9);
        std::replace(path.begin(), path.end(), '.', '/');
        const nlohmann::json::json_pointer ptr(path);
        if (detection && detection->contains(ptr)) tested = (*detection)[ptr].get<double>();
        check["figure"] = std::isfinite(tested) ? nlohmann::json(R(tested)) : nlohmann::json();
        shown = std::isfinite(tested) ? Num(tested) : "none (no device)";
      } else {
        tested = *summary.Figure(e.figure);
        check["figure"] = R(tested);
        shown = Num(tested);
      }
      const bool ok = e.Holds(R(tested));
      check["pass"] = ok;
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
      check_cells += Printf("<div class=\"%s\">%s: <b>%s</b></div>", ok ? "ok" : "bad",
                            Xml(e.text).c_str(), Xml(shown).c_str());
    }
    cj["checks"] = checks;
    cj["pass"] = pass;
    cases.push_back(cj);
    if (!pass) ++failed;
    const std::string group = cm["group"].get<std::string>();
    testcases +=
        "    <testcase classname=\"" + Xml(suite + "." + group) + "\" name=\"" + Xml(id) + "\"";
    if (pass) {
      testcases += "/>\n";
    } else {
      testcases += ">\n      <failure message=\"" +
                   Xml(failure_text.substr(0, failure_text.find('\n'))) + "\" type=\"threshold\">" +
                   Xml(failure_text) + "</failure>\n    </testcase>\n";
    }
    const auto& s = summary;
    rows += Printf(
        "<tr><td>%s</td><td "
        "class=\"%s\">%s</td><td>%s</td><td>%s</td><td>%s</td><td>%s</td><td>%s</td><td>%s</td>"
        "</tr>\n",
        Xml(id).c_str(),
        cm.at("is_baseline").get<bool>() ? "base"
        : pass                           ? "ok"
                                         : "bad",
        cm.at("is_baseline").get<bool>() ? "baseline"
        : pass                           ? "pass"
                                         : "FAIL",
        Xml(cm["device"].get<std::string>()).c_str(),
        Printf("%d", cm["walkers"].get<int>()).c_str(),
        (Num(s.collisions.mean) + " [" + Num(s.collisions.lo) + ", " + Num(s.collisions.hi) + "]")
            .c_str(),
        (Num(100 * s.completion[0].p) + "% [" + Num(100 * s.completion[0].lo) + ", " +
         Num(100 * s.completion[0].hi) + "]")
            .c_str(),
        (Num(s.walking_speed.mean) + " [" + Num(s.walking_speed.lo) + ", " +
         Num(s.walking_speed.hi) + "]")
            .c_str(),
        check_cells.empty() ? "-" : check_cells.c_str());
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
  out.html =
      "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>etasim suite " + Xml(suite) +
      "</title>\n<style>body{font-family:sans-serif;margin:2em}table{border-collapse:collapse}"
      "td,th{border:1px solid #ccc;padding:4px 8px;text-align:left;vertical-align:top}"
      ".ok{color:#060}.bad{color:#b00;font-weight:bold}.base{color:#555}</style></"
      "head><body>\n<h1>Suite " +
      Xml(suite) + "</h1>\n<p>" + Xml(manifest["description"].get<std::string>()) + "</p>\n<p>" +
      Printf("%d cases, %d failed; %s trials; seed %s; etasim %s.", n, failed,
             manifest["trials"].dump().c_str(), manifest["seed"].dump().c_str(), kEtasimVersion) +
      " Intervals are 95 % (Student t for means, Wilson for proportions); a paired check holds "
      "when the whole "
      "interval of the difference to the baseline case holds its bound.</p>\n"
      "<table><tr><th>case</th><th>result</th><th>device</th><th>walkers</th><th>collisions per "
      "walker</th>"
      "<th>reached goal</th><th>walking speed m/s</th><th>checks</th></tr>\n" +
      rows + "</table>\n</body></html>\n";
  return out;
}

}  // namespace etasim
