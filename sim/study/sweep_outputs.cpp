#include "sim/study/sweep_outputs.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <map>
#include <numeric>
#include <opencv2/imgcodecs.hpp>

#include "sim/output/output_dir.h"
#include "sim/report/html_text.h"
#include "sim/report/sweep_plot.h"
#include "sim/version.h"

namespace etasim {
namespace {

constexpr size_t kMaxCurves = 10;  // per plot: more lines cannot be told apart
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string Num(double v) {
  return std::isfinite(v) ? Printf("%.6g", v) : "";
}

// RFC 4180: a field with a comma, quote or newline is quoted, its quotes doubled.
std::string CsvField(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string out = "\"";
  for (const char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string PlotFile(const SweepMetric& m, const SweepParam& p) {
  return std::string("plots/") + m.name + "_vs_" + p.path + ".png";
}

// 1-2-5 steps: the smallest of 1, 2, 5 x 10^k at least v (1 for v <= 0).
double NiceCeil(double v) {
  if (!(v > 0)) return 1;
  const double mag = std::pow(10.0, std::floor(std::log10(v)));
  for (const double f : {1.0, 2.0, 5.0, 10.0})
    if (f * mag >= v * (1 - 1e-12)) return f * mag;
  return 10 * mag;
}

cv::Scalar CurveColor(size_t i) {  // matplotlib's tab10, BGR
  static const cv::Scalar kTab10[] = {
      {180, 119, 31}, {14, 127, 255},  {44, 160, 44},   {40, 39, 214},  {189, 103, 148},
      {75, 86, 140},  {194, 119, 227}, {127, 127, 127}, {34, 189, 188}, {207, 190, 23}};
  return kTab10[i % std::size(kTab10)];
}

// "pitch_deg=-10": a curve's legend, which has room for the key's last segment only.
std::string ShortName(const SweepAssignment& a) {
  return a.path.substr(a.path.rfind('.') + 1) + "=" + a.value;
}

// An axis of one value has no curve to draw.
bool Plotted(const SweepParam& p) {
  return p.values.size() > 1;
}

// The plot of metric `m` over axis `a`.
cv::Mat Plot(const SweepResult& r, const SweepMetric& m, size_t a) {
  const SweepParam& axis = r.params[a];
  const bool numeric = axis.numeric();
  std::vector<size_t> order(axis.values.size());
  std::iota(order.begin(), order.end(), 0);
  if (numeric)
    std::sort(order.begin(), order.end(), [&](size_t i, size_t j) {
      return std::strtod(axis.values[i].c_str(), nullptr) <
             std::strtod(axis.values[j].c_str(), nullptr);
    });
  SweepPlot p;
  // The unit in the title: the y label's corner has room for a word, not "% of preferred".
  p.title = std::string(m.label) + " (" + m.unit + ") over " + axis.path;
  p.x_label = axis.path;
  for (size_t k = 0; k < order.size(); ++k) {
    p.x.push_back(numeric ? std::strtod(axis.values[order[k]].c_str(), nullptr) : double(k));
    p.x_ticks.push_back(axis.values[order[k]]);
  }
  // Curves: one per combination of the other axes' values, in grid order.
  std::map<std::string, size_t> curve_of;
  std::vector<std::string> names;
  double top = 0;
  for (const SweepRow& row : r.rows) {
    std::string others;
    for (size_t k = 0; k < row.point.size(); ++k)
      if (k != a) others.append(others.empty() ? "" : " ").append(ShortName(row.point[k]));
    auto [it, fresh] = curve_of.emplace(others, names.size());
    if (fresh) names.push_back(others);
    if (it->second >= kMaxCurves) continue;
    if (fresh) {
      PlotSeries s{others.empty() ? m.label : others,
                   CurveColor(it->second),
                   false,
                   std::vector<double>(order.size(), kNaN),
                   std::vector<double>(order.size(), kNaN),
                   std::vector<double>(order.size(), kNaN)};
      p.series.push_back(std::move(s));
    }
    const size_t value =
        size_t(std::find(axis.values.begin(), axis.values.end(), row.point[a].value) -
               axis.values.begin());
    const size_t x = size_t(std::find(order.begin(), order.end(), value) - order.begin());
    const SweepFigure f = m.of(row);
    if (f.n == 0) continue;
    PlotSeries& s = p.series[it->second];
    s.values[x] = f.mean, s.band_lo[x] = f.lo, s.band_hi[x] = f.hi;
    top = std::max({top, f.mean, f.hi});
  }
  if (names.size() > kMaxCurves)
    p.title += Printf(" (first %zu of %zu curves)", kMaxCurves, names.size());
  p.y_max = m.fraction ? 1.0 : NiceCeil(top);
  return DrawSweepPlot(p);
}

std::string Cell(const SweepFigure& f, int decimals) {
  if (f.n == 0) return "\u2013";
  if (f.lo == f.mean && f.hi == f.mean) return Fmt(f.mean, decimals);  // one walker: no interval
  return Fmt(f.mean, decimals) + " <span class=\"ci\">[" + Fmt(f.lo, decimals) + ", " +
         Fmt(f.hi, decimals) + "]</span>";
}

std::string Html(const SweepResult& r) {
  std::string grid;
  for (const auto& p : r.params)
    grid += (grid.empty() ? "" : " &times; ") + Printf("%zu", p.values.size());
  std::string out =
      "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>etasim sweep " +
      Esc(r.scenario) +
      "</title>\n<style>body{font-family:sans-serif;margin:2em}table{border-collapse:collapse}"
      "td,th{border:1px solid #ccc;padding:4px 8px;text-align:right}th{text-align:left}"
      ".ci{color:#666;font-size:90%}img{max-width:100%}</style></head><body>\n<h1>Sweep of " +
      Esc(r.scenario) + "</h1>\n<p>" +
      Printf("Scenario %s, device %s, seed %llu, etasim %s. A grid of %s = %zu points; ",
             Esc(r.scenario_file).c_str(), Esc(r.device).c_str(),
             static_cast<unsigned long long>(r.seed), kEtasimVersion, grid.c_str(), r.rows.size()) +
      "every point's walkers are the same people (seeds of the base scenario). Intervals are 95 % "
      "(Student t over walkers for means, Wilson for reached goal).</p>\n"
      "<p>Valid depth: in-range pixels the depth sensor measures within 1 px of the true "
      "disparity. "
      "Recall: frames whose truth is an obstacle ahead within 3 m whose warning announces one. "
      "Warning latency: from an obstacle coming ahead within 3 m (its first frame) to the warning "
      "that announces it, compute time included. Walkers without a figure (no depth sensor, "
      "nothing "
      "ahead, never warned) are left out of it.</p>\n<table><tr>";
  for (const auto& p : r.params) out += "<th>" + Esc(p.path) + "</th>";
  out += "<th>walkers</th>";
  for (const auto& m : SweepMetrics())
    out += "<th>" + Esc(m.label) + "<br>" + Esc(m.unit) + "</th>";
  out += "</tr>\n";
  for (const SweepRow& row : r.rows) {
    out += "<tr>";
    for (const auto& a : row.point) out += "<td>" + Esc(a.value) + "</td>";
    out += Printf("<td>%d</td>", row.walkers);
    for (const auto& m : SweepMetrics())
      out += "<td>" + Cell(m.of(row), m.fraction ? 3 : 2) + "</td>";
    out += "</tr>\n";
  }
  out += "</table>\n<p>The rows as numbers: <a href=\"sweep.csv\">sweep.csv</a>.</p>\n";
  for (size_t a = 0; a < r.params.size(); ++a) {
    if (!Plotted(r.params[a])) continue;
    out += "<h2>Over " + Esc(r.params[a].path) + "</h2>\n";
    for (const auto& m : SweepMetrics())
      out += "<img src=\"" + Esc(PlotFile(m, r.params[a])) + "\" alt=\"" + Esc(m.label) +
             "\" width=\"760\">\n";
  }
  return out + "</body></html>\n";
}

}  // namespace

std::string SweepCsv(const SweepResult& r) {
  std::string out;
  for (const auto& p : r.params) out += CsvField(p.path) + ",";
  out += "walkers";
  for (const auto& m : SweepMetrics())
    out += Printf(",%s_mean,%s_ci_lo,%s_ci_hi", m.name, m.name, m.name);
  out += "\n";
  for (const SweepRow& row : r.rows) {
    for (const auto& a : row.point) out += CsvField(a.value) + ",";
    out += std::to_string(row.walkers);
    for (const auto& m : SweepMetrics()) {
      const SweepFigure f = m.of(row);
      for (const double v : {f.mean, f.lo, f.hi}) out.append(",").append(f.n == 0 ? "" : Num(v));
    }
    out += "\n";
  }
  return out;
}

std::vector<std::string> SweepPlotFiles(const SweepResult& r) {
  std::vector<std::string> out;
  for (const auto& p : r.params)
    if (Plotted(p))
      for (const auto& m : SweepMetrics()) out.push_back(PlotFile(m, p));
  return out;
}

void WriteSweepOutputs(const SweepResult& r, const OutputDir& dir) {
  WriteFileAtomic(dir.Path("sweep.csv"), SweepCsv(r));
  for (size_t a = 0; a < r.params.size(); ++a)
    for (const auto& m : SweepMetrics()) {
      if (!Plotted(r.params[a])) break;
      const std::string path = dir.Path(PlotFile(m, r.params[a]));
      if (!cv::imwrite(path, Plot(r, m, a))) throw std::runtime_error("cannot write " + path);
    }
  WriteFileAtomic(dir.Path("sweep.html"), Html(r));
}

}  // namespace etasim
