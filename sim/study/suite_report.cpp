#include "sim/study/suite_report.h"

#include <cmath>
#include <deque>
#include <map>
#include <opencv2/imgcodecs.hpp>

#include "sim/report/html_text.h"
#include "sim/report/interval_plot.h"
#include "sim/report/trial_report.h"
#include "sim/version.h"
#include "trials/trial_summary.h"

namespace etasim {
namespace {

// A file name from any text: letters, digits, '.', '_' and '-' kept, '/' as '-', the rest '_'.
std::string Slug(const std::string& s) {
  std::string out;
  for (const char c : s) {
    if (std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '-')
      out += c;
    else
      out += c == '/' ? '-' : '_';
  }
  return out.substr(0, 120);
}

double Num(const nlohmann::json& j) {
  return j.is_number() ? j.get<double>() : NAN;
}

std::string Cell(double v) {
  return std::isfinite(v) ? Printf("%.4g", v) : "-";
}

// "mean [lo, hi]" of a summary figure; `scale` 100 for percentages.
std::string MeanCi(double mean, double lo, double hi, double scale, const char* unit) {
  return Cell(scale * mean) + unit + " [" + Cell(scale * lo) + ", " + Cell(scale * hi) + "]";
}
std::string MeanCi(const MeanInterval& m) {
  return MeanCi(m.mean, m.lo, m.hi, 1, "");
}

IntervalRow SummaryRow(const std::string& id, const MeanInterval& m) {
  IntervalRow r;
  r.label = id;
  r.value = m.mean, r.lo = m.lo, r.hi = m.hi;
  return r;
}

}  // namespace

std::string CaseReportPath(size_t index, const std::string& case_id) {
  return Printf("cases/%02zu_", index + 1) + Slug(case_id) + "/report.html";
}

SuiteReport RenderSuiteReport(const nlohmann::json& results, const nlohmann::json& manifest) {
  const nlohmann::json& cases = results.at("cases");
  const std::string suite = results.at("suite").get<std::string>();
  // The plots, in the order shown: per-case figures, then each checked figure, then each paper
  // figure (a std::map would sort them by name; the suite's own order reads better). A deque:
  // the references plot() hands out stay valid as plots are added.
  std::deque<std::pair<std::string, IntervalPlot>> plots;
  auto plot = [&](const std::string& name, const std::string& title,
                  const std::string& x_label) -> IntervalPlot& {
    for (auto& [n, p] : plots)
      if (n == name) return p;
    plots.push_back({name, {title, x_label, {}}});
    return plots.back().second;
  };
  IntervalPlot& collisions =
      plot("collisions", "Collisions per walker, mean and 95% interval", "collisions per walker");
  IntervalPlot& speed =
      plot("walking_speed", "Walking speed, mean and 95% interval", "walking speed, m/s");
  // The paper column only when the suite has one (most do not).
  bool any_paper = false;
  for (const auto& c : cases) any_paper = any_paper || c.contains("paper");
  std::string rows;
  for (size_t i = 0; i < cases.size(); ++i) {
    const nlohmann::json& c = cases[i];
    const std::string id = c["id"].get<std::string>();
    // The case's summary as results.json states it (the plots and table show the file's digits).
    const TrialSummary s =
        TrialSummary::FromJson(c["summary"], "results.json case " + id).Rounded();
    collisions.rows.push_back(SummaryRow(id, s.collisions));
    speed.rows.push_back(SummaryRow(id, s.walking_speed));
    std::string checks;
    for (const auto& k : c["checks"]) {
      const bool ok = k["pass"].get<bool>();
      checks += Printf("<div class=\"%s\">%s: <b>%s</b></div>", ok ? "ok" : "bad",
                       Esc(k["expect"].get<std::string>()).c_str(),
                       Esc(k["shown"].get<std::string>()).c_str());
      const bool paired = k.contains("difference");
      // One plot per checked quantity: "collisions.mean", "collisions - baseline", ...
      std::string text = k["expect"].get<std::string>();
      const std::string quantity = text.substr(0, text.find_last_of("<>") - 1);
      IntervalPlot& p = plot("check_" + Slug(quantity), "Check: " + quantity + " against its bound",
                             paired ? quantity + " (paired difference, 95% interval)" : quantity);
      IntervalRow r;
      r.label = id, r.bound = Num(k["bound"]), r.pass = ok;
      if (paired) {
        r.value = Num(k["difference"]["mean"]);
        r.lo = Num(k["difference"]["ci95"][0]), r.hi = Num(k["difference"]["ci95"][1]);
      } else {
        r.value = Num(k["figure"]);
        if (k.contains("ci95")) r.lo = Num(k["ci95"][0]), r.hi = Num(k["ci95"][1]);
      }
      p.rows.push_back(r);
    }
    std::string paper;
    for (const auto& pj : c.value("paper", nlohmann::json::array())) {
      const bool known = pj.contains("inside");
      const bool inside = known && pj["inside"].get<bool>();
      paper += Printf("<div class=\"%s\">%s</div>",
                      !known   ? ""
                      : inside ? "ok"
                               : "bad",
                      Esc(pj["text"].get<std::string>()).c_str());
      const std::string figure = pj["figure"].get<std::string>();
      IntervalPlot& p = plot("paper_" + Slug(figure), "Paper against ours: " + figure, figure);
      IntervalRow r;
      r.label = id, r.value = Num(pj["ours"]), r.reference = Num(pj["paper"]), r.pass = inside;
      if (pj["ci95"].is_array()) r.lo = Num(pj["ci95"][0]), r.hi = Num(pj["ci95"][1]);
      p.rows.push_back(r);
    }
    const bool base = c.value("baseline_of_group", false), pass = c["pass"].get<bool>();
    const ProportionInterval& goal = s.Completion(TrialOutcomeKind::kReachedGoal);
    rows += Printf(
        "<tr><td>%s</td><td class=\"%s\">%s</td><td>%s%s</td><td>%d</td><td>%s</td><td>%s</td>"
        "<td>%s</td><td>%s</td>%s<td><a href=\"%s\">trial report</a></td></tr>\n",
        Esc(id).c_str(),
        base   ? "base"
        : pass ? "ok"
               : "bad",
        base   ? "baseline"
        : pass ? "pass"
               : "FAIL",
        Esc(c["device"].get<std::string>()).c_str(), c.value("no_cane", false) ? " (no cane)" : "",
        c["walkers"].get<int>(), MeanCi(s.collisions).c_str(),
        MeanCi(goal.p, goal.lo, goal.hi, 100, "%").c_str(), MeanCi(s.walking_speed).c_str(),
        checks.empty() ? "-" : checks.c_str(),
        !any_paper      ? ""
        : paper.empty() ? "<td>-</td>"
                        : ("<td>" + paper + "</td>").c_str(),
        Esc(CaseReportPath(i, id)).c_str());
  }
  SuiteReport out;
  std::string figures;
  for (const auto& [name, p] : plots) {
    std::vector<unsigned char> png;
    cv::imencode(".png", DrawIntervalPlot(p), png);
    const std::string file = "plots/" + name + ".png";
    out.plots.emplace_back(file, std::string(png.begin(), png.end()));
    figures += "<figure><img src=\"data:image/png;base64," + Base64(png) + "\" alt=\"" +
               Esc(p.title) + "\"><figcaption>" + Esc(p.title) + " (also <code>" + Esc(file) +
               "</code>)</figcaption></figure>\n";
  }
  const int n = int(cases.size()), failed = results.at("cases_failed").get<int>();
  out.html =
      "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>etasim suite " + Esc(suite) +
      "</title>\n<style>body{font-family:sans-serif;margin:2em}table{border-collapse:collapse}"
      "td,th{border:1px solid #ccc;padding:4px 8px;text-align:left;vertical-align:top}"
      ".ok{color:#060}.bad{color:#b00;font-weight:bold}.base{color:#555}"
      "figure{display:inline-block;margin:1em 1em 1em 0}img{max-width:100%}</style></"
      "head><body>\n<h1>Suite " +
      Esc(suite) + "</h1>\n<p>" + Esc(manifest.value("description", "")) + "</p>\n<p>" +
      Printf("%d cases, %d failed; %s trials; seed %s; etasim %s.", n, failed,
             results["trials"].dump().c_str(), results["seed"].dump().c_str(), kEtasimVersion) +
      " Intervals are 95 % (Student t for means, Wilson for proportions); a paired check holds "
      "when the whole interval of the difference to the baseline case holds its bound." +
      (any_paper ? " A paper figure is <span class=\"ok\">inside</span> or <span "
                   "class=\"bad\">outside</span> our interval; it is shown, never checked."
                 : "") +
      "</p>\n<table><tr><th>case</th><th>result</th><th>device</th><th>walkers</th><th>collisions "
      "per walker</th><th>reached goal</th><th>walking speed m/s</th><th>checks</th>" +
      (any_paper ? "<th>paper</th>" : "") + "<th>case</th></tr>\n" + rows +
      "</table>\n<h2>Plots</h2>\n" + figures + "</body></html>\n";
  return out;
}

}  // namespace etasim
