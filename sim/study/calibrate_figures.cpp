#include "sim/study/calibrate_figures.h"

#include <algorithm>
#include <cmath>

#include "scenes/input_error.h"
#include "sim/report/html_text.h"

namespace etasim {

const std::vector<FigureSet>& FigureSets() {
  static const std::vector<FigureSet> sets = {
      {"seed003_table4", "seed003", "seed 003 Table 4 (speeds)", false},
      {"seed004_table2", "seed004", "seed 004 Table II", false},
      {"seed002_table7", "seed002", "seed 002 Table 7", true},
      {"seed000_s4_6", "seed000", "seed 000 section 4.6 (left and right)", true},
  };
  return sets;
}

namespace {

std::vector<std::string> SetIds(bool held_out) {
  std::vector<std::string> ids;
  for (const auto& s : FigureSets())
    if (s.held_out == held_out) ids.push_back(s.id);
  return ids;
}

SeedFigure ArmFigure(std::string set, std::string name, std::string arm, const char* metric,
                     double lo, double hi, std::string text, double scale) {
  std::string pointer = "/arms/" + arm + "/" + metric;
  return {
      std::move(set), std::move(name), std::move(arm), std::move(pointer), lo, hi, std::move(text),
      scale};
}

// 10 % of a speed or time; a count of hits by its Poisson sd (SeedFigure::scale).
double TenPercent(double v) {
  return 0.1 * v;
}
double HitsScale(double n) {
  return std::sqrt(std::max(n, 1.0));
}

std::vector<SeedFigure> AllFigures() {
  std::vector<SeedFigure> f;
  // Seed 003 Table 4: 0.60-0.63 m/s with the belt (its three age groups), averaged over the
  // conditions of its Fig. 9; the cane's speed is derived from "63 % improvement" (section V):
  // 0.60-0.63 / 1.63. Each of our obstacle cells predicts it.
  for (int n : {0, 2, 5}) {
    const std::string cells = ", " + std::to_string(n) + " obstacles (m/s)";
    f.push_back(ArmFigure("seed003_table4", "cane speed" + cells,
                          "seed003_cane_" + std::to_string(n), "walking_speed", 0.60 / 1.63,
                          0.63 / 1.63, "~0.37 (0.60-0.63 / 1.63)", TenPercent(0.615 / 1.63)));
    f.push_back(ArmFigure("seed003_table4", "belt speed" + cells,
                          "seed003_belt_" + std::to_string(n), "walking_speed", 0.60, 0.63,
                          "0.60-0.63", TenPercent(0.615)));
  }
  // Seed 004 Table II: average time (m:ss) and obstacles hit per aid and hallway.
  struct Cell {
    const char *arm, *what;
    double time_s, hits;
    const char* text;
  };
  for (const Cell& c : {Cell{"seed004_smart_empty", "smart walker, empty", 167, 5, "2:47"},
                        Cell{"seed004_smart_obstacles", "smart walker, obstacles", 217, 2, "3:37"},
                        Cell{"seed004_cane_empty", "walker/cane, empty", 182, 3, "3:02"},
                        Cell{"seed004_cane_obstacles", "walker/cane, obstacles", 113, 0, "1:53"}}) {
    f.push_back(ArmFigure("seed004_table2", std::string(c.what) + " time (s)", c.arm, "time",
                          c.time_s, c.time_s, Printf("%.0f (%s)", c.time_s, c.text),
                          TenPercent(c.time_s)));
    f.push_back(ArmFigure("seed004_table2", std::string(c.what) + " hits", c.arm, "collisions",
                          c.hits, c.hits, Fmt(c.hits, 0), HitsScale(c.hits)));
  }
  // Seed 002 Table 7: 39 observations each; sd sqrt(310.1) and sqrt(213.6) s.
  f.push_back(ArmFigure("seed002_table7", "cane time (s)", "seed002_cane", "time", 176.5, 176.5,
                        "176.5 (sd 17.6)", TenPercent(176.5)));
  f.push_back(ArmFigure("seed002_table7", "cane + system time (s)", "seed002_system", "time", 164.4,
                        164.4, "164.4 (sd 14.6)", TenPercent(164.4)));
  f.push_back({"seed002_table7", "system - cane, paired (s)", "",
               "/seed002/paired_time_difference_s", -12.1, -12.1, "-12.1 (p = 0.0015)",
               TenPercent(176.5)});
  // The same as a fraction of the cane time: the seed's course is not in its text, so the
  // absolute times depend on our course's length and the fraction is what carries over.
  f.push_back({"seed002_table7", "system - cane, paired (fraction)", "",
               "/seed002/paired_time_change_fraction", 164.4 / 176.5 - 1, 164.4 / 176.5 - 1,
               "-0.069 (-12.1 / 176.5)", 0.1});
  // Seed 000 section 4.6: left and right obstacles avoided by 45 % to ~62 %; the front is
  // "really high", no number, so it is no figure.
  for (const char* side : {"left", "right"})
    f.push_back({"seed000_s4_6", std::string(side) + " avoided (fraction)", "",
                 std::string("/seed000/sides/") + side + "/avoided", 0.45, 0.62, "0.45-0.62", 0.1});
  return f;
}

}  // namespace

std::vector<std::string> FitSetIds() {
  return SetIds(false);
}
std::vector<std::string> HeldOutSetIds() {
  return SetIds(true);
}

const FigureSet& FindFitSet(const std::string& id, const std::string& where) {
  for (const auto& s : FigureSets())
    if (s.id == id) {
      if (s.held_out)
        ThrowInputError(where, 0, id,
                        "is a held-out test set: no parameter is tuned on a test figure (fit "
                        "sets: " +
                            JoinNames(FitSetIds()) + ")");
      return s;
    }
  ThrowInputError(where, 0, id,
                  "is not a figure set (fit sets: " + JoinNames(FitSetIds()) +
                      "; held out: " + JoinNames(HeldOutSetIds()) + ")");
}

std::vector<SeedFigure> FiguresOf(const std::string& set) {
  static const std::vector<SeedFigure> all = AllFigures();
  std::vector<SeedFigure> out;
  for (const auto& f : all)
    if (f.set == set) out.push_back(f);
  return out;
}

FigurePrediction Predicted(const nlohmann::json& replication, const SeedFigure& f) {
  const nlohmann::json::json_pointer ptr(f.pointer);
  if (!replication.contains(ptr)) return {};
  const auto& n = replication.at(ptr);
  const auto& m = n.contains("mean") ? n["mean"] : n["fraction"];
  if (!m.is_number() || !n["ci95"][0].is_number() || !n["ci95"][1].is_number()) return {};
  return {true, m.get<double>(), n["ci95"][0].get<double>(), n["ci95"][1].get<double>()};
}

bool IntervalsMeet(double lo, double hi, double a, double b) {
  return lo <= b && a <= hi;
}

double SquaredNormalisedDifference(const SeedFigure& f, const FigurePrediction& p) {
  if (!p.found) return 0;
  const double d = (p.mean - std::clamp(p.mean, f.paper_lo, f.paper_hi)) / f.scale;
  return d * d;
}

namespace {

const FigureSet* SetById(const std::string& id) {
  for (const auto& s : FigureSets())
    if (s.id == id) return &s;
  return nullptr;
}

int Decimals(const SeedFigure& f) {
  return f.scale >= 5 ? 0 : f.scale >= 0.5 ? 1 : 2;
}

}  // namespace

std::string FiguresText(const nlohmann::json& replication, const std::string& set) {
  const FigureSet* s = SetById(set);
  if (!s) return "";
  std::string out = Printf("  vs %s [%s: %s]\n", s->title.c_str(), s->id.c_str(),
                           s->held_out ? "held out, never tuned on" : "fit set");
  out +=
      Printf("  %-36s %-26s %-26s %s\n", "figure", "paper", "predicted [95% CI]", "paper inside");
  for (const auto& f : FiguresOf(set)) {
    const FigurePrediction p = Predicted(replication, f);
    const int d = Decimals(f);
    const std::string pred =
        p.found ? Fmt(p.mean, d) + " [" + Fmt(p.lo, d) + ", " + Fmt(p.hi, d) + "]" : "-";
    out += Printf("  %-36s %-26s %-26s %s\n", f.name.c_str(), f.paper_text.c_str(), pred.c_str(),
                  !p.found                                            ? "-"
                  : IntervalsMeet(p.lo, p.hi, f.paper_lo, f.paper_hi) ? "inside"
                                                                      : "outside");
  }
  return out;
}

nlohmann::json FiguresJson(const nlohmann::json& replication, const std::string& set) {
  const FigureSet* s = SetById(set);
  nlohmann::json j = {{"held_out", s && s->held_out}, {"figures", nlohmann::json::array()}};
  for (const auto& f : FiguresOf(set)) {
    const FigurePrediction p = Predicted(replication, f);
    nlohmann::json row = {{"figure", f.name}, {"paper", {f.paper_lo, f.paper_hi}}};
    if (p.found) {
      row["predicted"] = {{"mean", p.mean}, {"ci95", {p.lo, p.hi}}};
      row["paper_inside"] = IntervalsMeet(p.lo, p.hi, f.paper_lo, f.paper_hi);
    }
    j["figures"].push_back(row);
  }
  return j;
}

}  // namespace etasim
