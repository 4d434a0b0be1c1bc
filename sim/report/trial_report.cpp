#include "sim/report/trial_report.h"

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <limits>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <string_view>

#include "scenes/semantic_class.h"
#include "sim/output/output_dir.h"
#include "sim/report/detection_overlay.h"
#include "sim/report/html_text.h"
#include "trials/trial_summary.h"

namespace etasim {
std::string Base64(const std::vector<unsigned char>& data) {
  static constexpr char kAlphabet[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((data.size() + 2) / 3 * 4);
  size_t i = 0;
  for (; i + 2 < data.size(); i += 3) {
    const uint32_t v = (data[i] << 16) | (data[i + 1] << 8) | data[i + 2];
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += kAlphabet[(v >> 6) & 63];
    out += kAlphabet[v & 63];
  }
  if (i + 1 == data.size()) {
    const uint32_t v = data[i] << 16;
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += "==";
  } else if (i + 2 == data.size()) {
    const uint32_t v = (data[i] << 16) | (data[i + 1] << 8);
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += kAlphabet[(v >> 6) & 63];
    out += '=';
  }
  return out;
}

namespace {

using Type = TrialEvent::Type;

constexpr int kShownWalkers = 5;         // timelines and speed profiles
constexpr int kMaxSnapshots = 12;        // sensor frames of the first walker
constexpr int kSnapshotWidth = 320;      // px
constexpr int kPathPointBudget = 20000;  // map polyline points over all walkers
constexpr double kHeadHeight = 1.0;      // m: obstacles whose bottom is higher are drawn dashed

/// An SVG coordinate.
std::string C(double v) {
  return Printf("%.1f", std::isfinite(v) ? v : 0.0);
}

std::string JsonScalar(const nlohmann::json& j) {
  if (j.is_string()) return Esc(j.get<std::string>());
  if (j.is_boolean()) return j.get<bool>() ? "yes" : "no";
  if (j.is_number_integer() || j.is_number_unsigned()) return Esc(j.dump());
  if (j.is_number()) return Esc(Printf("%.4g", j.get<double>()));
  if (j.is_null()) return "\u2013";
  return Esc(j.dump());
}

// ---------------------------------------------------------------------------------------------
// Colours.

std::string WalkerColor(size_t i) {
  static constexpr const char* kTab10[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#9467bd", "#8c564b",
                                           "#e377c2", "#17becf", "#bcbd22", "#7f7f7f", "#d62728"};
  if (i < std::size(kTab10)) return kTab10[i];
  return Printf("hsl(%.0f,65%%,42%%)", std::fmod(i * 137.508, 360.0));
}

std::string ClassFill(const std::string& cls) {
  const auto c = ClassFromName(cls);
  if (!c || *c == SemanticClass::kNone) return "#9e9e9e";
  const auto rgb = ClassColor(*c);
  return Printf("#%02x%02x%02x", rgb[0], rgb[1], rgb[2]);
}

/// Tick step of about range / target in 1-2-5 steps.
double NiceStep(double range, int target) {
  const double raw = std::max(range, 1e-9) / std::max(target, 1);
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  for (const double f : {1.0, 2.0, 5.0})
    if (f * mag >= raw) return f * mag;
  return 10 * mag;
}

/// Indices of at most max_points samples, evenly strided, always with the last.
std::vector<size_t> Decimate(size_t n, size_t max_points) {
  std::vector<size_t> idx;
  if (n == 0) return idx;
  const size_t stride = std::max<size_t>(1, (n + max_points - 1) / std::max<size_t>(max_points, 1));
  for (size_t i = 0; i < n; i += stride) idx.push_back(i);
  if (idx.back() != n - 1) idx.push_back(n - 1);
  return idx;
}

std::string WarningText(const Warning& w) {
  if (w.cls == Warning::Class::kNone) return "no warning";
  std::string s = std::string(ToString(w.cls)) + " " + std::string(ToString(w.direction)) + " " +
                  std::string(ToString(w.level)) + ", " + Fmt(w.distance, 2) + " m";
  if (w.head_height) s += " (head height)";
  return s;
}

double TrialEnd(const TrialRecord& r) {
  double t = r.metrics.time;
  if (!r.path.empty()) t = std::max(t, r.path.back().t);
  for (const auto& e : r.events) t = std::max(t, e.t);
  return std::isfinite(t) ? t : 0.0;
}

// ---------------------------------------------------------------------------------------------
// SVG marks shared by the map, the timeline and the legends.

std::string CollisionMark(double x, double y, double s = 5) {
  return Printf("<path d=\"M%.1f %.1fL%.1f %.1fM%.1f %.1fL%.1f %.1f\" class=\"col\"/>", x - s,
                y - s, x + s, y + s, x - s, y + s, x + s, y - s);
}
std::string FallMark(double x, double y, double s = 6) {
  return Printf("<path d=\"M%.1f %.1fL%.1f %.1fL%.1f %.1fZ\" class=\"fall\"/>", x, y - s, x + s,
                y + s * 0.75, x - s, y + s * 0.75);
}
std::string NearMissMark(double x, double y) {
  return Printf("<circle cx=\"%.1f\" cy=\"%.1f\" r=\"4.5\" class=\"near\"/>", x, y);
}
std::string CaneMark(double x, double y) {
  return Printf("<circle cx=\"%.1f\" cy=\"%.1f\" r=\"1.8\" class=\"cane\"/>", x, y);
}
std::string StartMark(double x, double y) {
  return Printf("<circle cx=\"%.1f\" cy=\"%.1f\" r=\"6\" class=\"start\"/>", x, y);
}
std::string GoalMark(double x, double y) {
  return Printf(
      "<circle cx=\"%.1f\" cy=\"%.1f\" r=\"7\" class=\"goal\"/>"
      "<circle cx=\"%.1f\" cy=\"%.1f\" r=\"2.5\" class=\"goal-in\"/>",
      x, y, x, y);
}

std::string Title(const std::string& text) {
  return "<title>" + Esc(text) + "</title>";
}

// ---------------------------------------------------------------------------------------------
// 1. Header and summary.

void RenderSummary(const std::optional<TrialSummary>& typed, const nlohmann::json& results,
                   std::string& out) {
  struct Metric {
    const char* key;
    const char* label;
    const char* unit;
    int decimals;
  };
  static constexpr Metric kMetrics[] = {
      {"collisions", "collisions", "per walker", 2},   {"falls", "falls", "per walker", 2},
      {"near_misses", "near misses", "per walker", 2}, {"walking_speed", "walking speed", "m/s", 2},
      {"ppws", "PPWS", "% of preferred", 1},           {"time", "time", "s", 1},
  };
  out += "<h2>Summary</h2>\n";
  if (!typed) {
    out += "<p class=\"note\">No summary in the results.</p>\n";
  } else {
    // The figures as results.json states them: the page shows the file's digits.
    const TrialSummary s = typed->Rounded();
    auto member = [](const std::string& key) {
      for (const auto& m : TrialSummary::Metrics())
        if (key == m.name) return m.summary;
      return static_cast<MeanInterval TrialSummary::*>(nullptr);
    };
    out +=
        "<table class=\"summary\"><tr><th class=\"l\">metric</th><th>mean</th><th>95% interval</th>"
        "<th class=\"l\">unit</th></tr>\n";
    auto row = [&](const std::string& key, const std::string& label, const std::string& unit,
                   int decimals) {
      const MeanInterval& v = s.*member(key);
      out += "<tr><td class=\"l\">" + Esc(label) + "</td><td>" + Fmt(v.mean, decimals) +
             "</td><td>" + Fmt(v.lo, decimals) + " \u2013 " + Fmt(v.hi, decimals) +
             "</td><td class=\"l\">" + Esc(unit) + "</td></tr>\n";
    };
    std::vector<std::string> others;  // the metrics without a row of their own
    for (const auto& m : TrialSummary::Metrics()) others.push_back(m.name);
    for (const auto& m : kMetrics) {
      others.erase(std::find(others.begin(), others.end(), m.key));
      row(m.key, m.label, m.unit, m.decimals);
    }
    // Every outcome with its Wilson interval (trials/trial_summary.h CompletionJson).
    for (size_t k = 0; k < CompletionRows().size(); ++k) {
      const ProportionInterval& c = s.completion[k];
      out += "<tr><td class=\"l\">" + Esc(CompletionRows()[k].second) + "</td><td>" +
             Fmt(100 * c.p, 0) + "</td><td>" + Fmt(100 * c.lo, 0) + " \u2013 " +
             Fmt(100 * c.hi, 0) + "</td><td class=\"l\">% of walkers (" +
             std::to_string(c.successes) + " of " + std::to_string(c.n) + "), Wilson</td></tr>\n";
    }
    // The others by name, the order results.json lists them in.
    std::sort(others.begin(), others.end());
    for (const auto& key : others) row(key, key, "", 3);
    out += "</table>\n";
    // Why walkers did not reach the goal (trials/trial_summary.h CompletionJson).
    if (!s.not_reached.empty()) {
      out += "<p>Did not reach the goal:</p><ul>\n";
      for (const auto& line : NotReachedLines(s)) out += "<li>" + Esc(line) + "</li>\n";
      out += "</ul>\n";
    }
  }

  // Everything else in results.json, flattened to dotted keys.
  std::vector<std::pair<std::string, std::string>> rows;
  auto flatten = [&](auto&& self, const std::string& prefix, const nlohmann::json& j) -> void {
    if (rows.size() >= 60) return;
    if (j.is_object()) {
      for (const auto& [k, v] : j.items()) {
        if (prefix.empty() && k == "summary") continue;
        self(self, prefix.empty() ? k : prefix + "." + k, v);
      }
    } else if (j.is_array()) {
      const bool scalars =
          std::all_of(j.begin(), j.end(), [](const auto& e) { return e.is_primitive(); });
      if (scalars && j.size() <= 8) {
        std::string s = "[";
        for (size_t i = 0; i < j.size(); ++i) s += (i ? ", " : "") + JsonScalar(j[i]);
        rows.emplace_back(prefix, s + "]");
      } else {
        rows.emplace_back(prefix, Printf("(%zu items)", j.size()));
      }
    } else {
      rows.emplace_back(prefix, JsonScalar(j));
    }
  };
  if (results.is_object()) flatten(flatten, "", results);
  if (!rows.empty()) {
    out += "<details><summary>Run details (results.json)</summary>\n<table class=\"kv\">\n";
    for (const auto& [k, v] : rows)
      out += "<tr><td class=\"l\">" + Esc(k) + "</td><td class=\"l\">" + v + "</td></tr>\n";
    out += "</table></details>\n";
  }
}

// ---------------------------------------------------------------------------------------------
// 2. Top-down map. World y runs to the right; world x runs down the page, so the walker's left
// side is the top edge, as on a map seen from above with the walking direction to the right.

struct MapView {
  double y_min = 0, x_min = 0, scale = 1, left = 0, top = 0;
  double PxY(double y) const { return left + (y - y_min) * scale; }  // page x of world y
  double PxX(double x) const { return top + (x - x_min) * scale; }   // page y of world x
};

struct Legend {
  std::string svg;
  double x = 0, y = 0, width = 0;
  void Add(const std::string& icon_at_origin_center, const std::string& label, double w = 0) {
    const double item = w > 0 ? w : 34 + 6.2 * label.size();
    if (x + item > width && x > 0) {
      x = 0;
      y += 18;
    }
    svg += Printf("<g transform=\"translate(%.1f,%.1f)\">", x + 10, y) + icon_at_origin_center +
           Printf("<text x=\"16\" y=\"4\">%s</text></g>", Esc(label).c_str());
    x += item;
  }
};

void SideLine(const std::string& kind, double x0, double x1, double y, std::string& out) {
  if (kind == "open") {
    out += Printf("<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" class=\"open\"/>", x0, y,
                  x1, y);
  } else if (kind == "windows") {
    out += Printf("<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" class=\"win\"/>", x0, y,
                  x1, y);
  } else {
    out += Printf("<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" class=\"wall\"/>", x0, y,
                  x1, y);
  }
}

void RenderMap(const ReportInput& in, std::string& out) {
  const ReportScene& s = in.scene;
  const double half = std::max(s.width, 0.1) / 2;
  const double length = std::max(s.length, 1.0);
  // Extent: the corridor plus whatever lies a little outside it (open sides, people).
  double x_lo = -half - 0.3, x_hi = half + 0.3, y_lo = std::min(0.0, s.start[1]) - 0.6,
         y_hi = std::max(length, s.goal[1]) + 0.6;
  auto include = [&](double x, double y) {
    if (!std::isfinite(x) || !std::isfinite(y)) return;
    x_lo = std::min(x_lo, std::max(x - 0.3, -half - 4.0));
    x_hi = std::max(x_hi, std::min(x + 0.3, half + 4.0));
    y_lo = std::min(y_lo, std::max(y - 0.6, -5.0));
    y_hi = std::max(y_hi, std::min(y + 0.6, length + 5.0));
  };
  for (const auto& o : s.obstacles) {
    include(o.x0, o.y0);
    include(o.x1, o.y1);
  }
  for (const auto& p : s.people)
    for (const auto& q : p.path) include(q[0], q[1]);
  for (const auto& r : in.trials)
    for (const auto& p : r.path) include(p.x, p.y);

  constexpr double kWidth = 1000, kMargin = 20, kRow = 12;
  constexpr size_t kLabelRows = 4;
  MapView v;
  v.y_min = y_lo;
  v.x_min = x_lo;
  v.scale = (kWidth - 2 * kMargin) / (y_hi - y_lo);
  v.left = kMargin;

  // Obstacle labels go outside the corridor (left-side ones above, the others below) in
  // staggered rows, each joined to its obstacle by a thin leader. Place them first: the rows
  // used set the margins.
  struct Label {
    std::string text;
    double x;
    bool above;
    size_t row;
  };
  std::vector<Label> labels(s.obstacles.size());
  std::vector<size_t> order(s.obstacles.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    return std::min(s.obstacles[a].y0, s.obstacles[a].y1) <
           std::min(s.obstacles[b].y0, s.obstacles[b].y1);
  });
  std::vector<double> row_end_top(kLabelRows, -1e9), row_end_bottom(kLabelRows, -1e9);
  size_t rows_top = 0, rows_bottom = 0;
  for (const size_t i : order) {
    const auto& o = s.obstacles[i];
    Label& l = labels[i];
    l.text = o.name.empty() ? o.cls : o.name;
    if (o.bottom > kHeadHeight) l.text += " \u2191head";
    if (o.moving) l.text += " (moving)";
    l.x = v.PxY((o.y0 + o.y1) / 2);
    l.above = (o.x0 + o.x1) / 2 < 0;
    const double w = 5.6 * l.text.size() + 6;
    auto& rows = l.above ? row_end_top : row_end_bottom;
    l.row = 0;
    while (l.row + 1 < rows.size() && rows[l.row] > l.x - w / 2) ++l.row;
    rows[l.row] = std::max(rows[l.row], l.x + w / 2);
    (l.above ? rows_top : rows_bottom) = std::max(l.above ? rows_top : rows_bottom, l.row + 1);
  }
  v.top = 10 + rows_top * kRow;
  const double map_bottom = v.PxX(x_hi);
  const double label_bottom = map_bottom + 4;
  const double axis_y = label_bottom + rows_bottom * kRow + 16;

  std::string svg;
  // Corridor floor.
  svg += Printf("<rect x=\"%.1f\" y=\"%.1f\" width=\"%.1f\" height=\"%.1f\" class=\"floor\"/>",
                v.PxY(0), v.PxX(-half), length * v.scale, 2 * half * v.scale);
  // Stairs: hatched bands across the corridor, labelled near the left wall (walkers keep to
  // the middle).
  for (const auto& st : s.stairs) {
    const double a = std::min(st.y0, st.y1), b = std::max(st.y0, st.y1);
    const std::string label = st.down ? "stairs down" : "stairs up";
    svg += Printf("<rect x=\"%.1f\" y=\"%.1f\" width=\"%.1f\" height=\"%.1f\" class=\"stairs\">",
                  v.PxY(a), v.PxX(-half), (b - a) * v.scale, 2 * half * v.scale) +
           Title(label + Printf(", y %.2f\u2013%.2f m", a, b)) + "</rect>";
    svg += Printf("<text x=\"%.1f\" y=\"%.1f\" class=\"halo mid\">%s %s</text>", v.PxY((a + b) / 2),
                  v.PxX(-half) + 13, label.c_str(), st.down ? "\u2193" : "\u2191");
  }
  // Walls; the left side (x < 0) is the top edge.
  SideLine(s.left_side, v.PxY(0), v.PxY(length), v.PxX(-half), svg);
  SideLine(s.right_side, v.PxY(0), v.PxY(length), v.PxX(half), svg);
  if (s.end != "open")
    svg += Printf("<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" class=\"wall\"/>",
                  v.PxY(length), v.PxX(-half), v.PxY(length), v.PxX(half));

  // Obstacles: class colour; head-height ones dashed and pale, moving ones dotted.
  std::string label_svg;
  for (size_t i = 0; i < s.obstacles.size(); ++i) {
    const auto& o = s.obstacles[i];
    const double ya = std::min(o.y0, o.y1), yb = std::max(o.y0, o.y1);
    const double xa = std::min(o.x0, o.x1), xb = std::max(o.x0, o.x1);
    std::string cls = "obst";
    if (o.bottom > kHeadHeight) cls += " head";
    if (o.moving) cls += " moving";
    std::string tip =
        o.name + " (" + o.cls + ")" + Printf(", %.2f\u2013%.2f m above the floor", o.bottom, o.top);
    if (o.moving) tip += ", moving";
    svg += Printf(
               "<rect x=\"%.1f\" y=\"%.1f\" width=\"%.1f\" height=\"%.1f\" fill=\"%s\" "
               "class=\"%s\">",
               v.PxY(ya), v.PxX(xa), std::max((yb - ya) * v.scale, 1.0),
               std::max((xb - xa) * v.scale, 1.0), ClassFill(o.cls).c_str(), cls.c_str()) +
           Title(tip) + "</rect>";
    const Label& l = labels[i];
    const double ty = l.above ? v.top - 4 - l.row * kRow : label_bottom + 9 + l.row * kRow;
    const double edge = l.above ? v.PxX(xa) : v.PxX(xb);
    label_svg += Printf("<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" class=\"leader\"/>",
                        l.x, l.above ? ty + 2 : ty - 9, l.x, edge);
    label_svg +=
        Printf("<text x=\"%.1f\" y=\"%.1f\" class=\"mid\">%s</text>", l.x, ty, Esc(l.text).c_str());
  }
  svg += label_svg;

  // Scripted people.
  for (size_t i = 0; i < s.people.size(); ++i) {
    const auto& p = s.people[i].path;
    if (p.empty()) continue;
    std::string pts;
    for (const auto& q : p) pts += C(v.PxY(q[1])) + "," + C(v.PxX(q[0])) + " ";
    svg += "<polyline points=\"" + pts + "\" class=\"person\" marker-end=\"url(#arrow)\">" +
           Title(Printf("scripted person %zu", i + 1)) + "</polyline>";
    svg += Printf("<circle cx=\"%.1f\" cy=\"%.1f\" r=\"2.5\" class=\"person-start\"/>",
                  v.PxY(p[0][1]), v.PxX(p[0][0]));
  }

  // Walkers' paths, then their events on top.
  const size_t per_walker =
      std::clamp<size_t>(kPathPointBudget / std::max<size_t>(in.trials.size(), 1), 50, 300);
  for (size_t w = 0; w < in.trials.size(); ++w) {
    const auto& r = in.trials[w];
    if (r.path.empty()) continue;
    std::string pts;
    for (const size_t k : Decimate(r.path.size(), per_walker))
      pts += C(v.PxY(r.path[k].y)) + "," + C(v.PxX(r.path[k].x)) + " ";
    svg += "<polyline points=\"" + pts + "\" class=\"walker\" stroke=\"" + WalkerColor(w) + "\">" +
           Title(Printf("walker %d", r.walker)) + "</polyline>";
  }
  std::string cane, marks;
  for (const auto& r : in.trials) {
    for (const auto& e : r.events) {
      const double px = v.PxY(e.y), py = v.PxX(e.x);
      const std::string tip = Printf("walker %d, t = %.1f s: %s", r.walker, e.t,
                                     std::string(ToString(e.type)).c_str()) +
                              (e.what.empty() ? "" : " (" + e.what + ")");
      switch (e.type) {
        case Type::kCollision:
          marks += "<g>" + Title(tip) + CollisionMark(px, py) + "</g>";
          break;
        case Type::kFall:
          marks += "<g>" + Title(tip) + FallMark(px, py) + "</g>";
          break;
        case Type::kNearMiss:
          marks += "<g>" + Title(tip) + NearMissMark(px, py) + "</g>";
          break;
        case Type::kCaneContact:
          cane += CaneMark(px, py);
          break;
        default:
          break;
      }
    }
  }
  svg += cane + marks;
  svg += StartMark(v.PxY(s.start[1]), v.PxX(s.start[0]));
  svg += GoalMark(v.PxY(s.goal[1]), v.PxX(s.goal[0]));

  // Distance axis along the corridor.
  const double step = NiceStep(y_hi - y_lo, 12);
  for (double y = std::ceil(y_lo / step) * step; y <= y_hi + 1e-9; y += step) {
    svg += Printf("<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" class=\"axis\"/>",
                  v.PxY(y), axis_y - 12, v.PxY(y), axis_y - 8);
    svg += Printf("<text x=\"%.1f\" y=\"%.1f\" class=\"mid\">%s</text>", v.PxY(y), axis_y + 2,
                  (Fmt(std::abs(y) < 1e-9 ? 0.0 : y, step < 1 ? 1 : 0) + " m").c_str());
  }
  svg += Printf(
      "<text x=\"%.1f\" y=\"%.1f\" class=\"end-anchor\">walking direction \u2192 "
      "(world y)</text>",
      kWidth - kMargin, axis_y + 16);
  svg += Printf(
      "<text x=\"%.1f\" y=\"%.1f\">top edge: left side (%s) \u00b7 bottom edge: right "
      "side (%s)</text>",
      kMargin, axis_y + 16, Esc(s.left_side).c_str(), Esc(s.right_side).c_str());

  // Legend.
  Legend lg;
  lg.width = kWidth - 2 * kMargin;
  lg.Add("<line x1=\"-8\" y1=\"0\" x2=\"8\" y2=\"0\" class=\"wall\"/>", "wall");
  lg.Add("<line x1=\"-8\" y1=\"0\" x2=\"8\" y2=\"0\" class=\"win\"/>", "windows");
  lg.Add("<line x1=\"-8\" y1=\"0\" x2=\"8\" y2=\"0\" class=\"open\"/>", "open side");
  lg.Add("<rect x=\"-8\" y=\"-5\" width=\"16\" height=\"10\" class=\"stairs\"/>", "stairs");
  lg.Add("<rect x=\"-7\" y=\"-5\" width=\"14\" height=\"10\" fill=\"#bbb\" class=\"obst\"/>",
         "obstacle");
  lg.Add("<rect x=\"-7\" y=\"-5\" width=\"14\" height=\"10\" fill=\"#bbb\" class=\"obst head\"/>",
         "head height (bottom > 1 m)");
  lg.Add("<line x1=\"-8\" y1=\"0\" x2=\"8\" y2=\"0\" class=\"person\"/>", "scripted person");
  lg.Add("<line x1=\"-8\" y1=\"0\" x2=\"8\" y2=\"0\" class=\"walker\" stroke=\"#1f77b4\"/>",
         "walker path");
  lg.Add(StartMark(0, 0), "start");
  lg.Add(GoalMark(0, 0), "goal");
  lg.Add(CollisionMark(0, 0), "collision");
  lg.Add(FallMark(0, 0), "fall");
  lg.Add(NearMissMark(0, 0), "near miss");
  lg.Add(CaneMark(0, 0), "cane contact");
  // Classes present, in their colours.
  std::vector<std::string> classes;
  for (const auto& o : s.obstacles)
    if (std::find(classes.begin(), classes.end(), o.cls) == classes.end()) classes.push_back(o.cls);
  if (!classes.empty()) {
    lg.x = 0;
    lg.y += 18;
    for (const auto& c : classes)
      lg.Add("<rect x=\"-7\" y=\"-5\" width=\"14\" height=\"10\" fill=\"" + ClassFill(c) +
                 "\" class=\"obst\"/>",
             c);
  }
  const double legend_top = axis_y + 40;
  const double height = legend_top + lg.y + 12;
  out += "<h2>Map</h2>\n";
  out += Printf(
      "<svg class=\"map\" xmlns=\"http://www.w3.org/2000/svg\" width=\"%.0f\" "
      "height=\"%.0f\" viewBox=\"0 0 %.0f %.0f\">\n",
      kWidth, height, kWidth, height);
  out +=
      "<defs><pattern id=\"hatch\" width=\"6\" height=\"6\" patternUnits=\"userSpaceOnUse\" "
      "patternTransform=\"rotate(45)\"><rect width=\"6\" height=\"6\" fill=\"#f3ead7\"/>"
      "<line x1=\"0\" y1=\"0\" x2=\"0\" y2=\"6\" stroke=\"#a08850\" stroke-width=\"2\"/>"
      "</pattern><marker id=\"arrow\" viewBox=\"0 0 10 10\" refX=\"9\" refY=\"5\" "
      "markerWidth=\"7\" markerHeight=\"7\" orient=\"auto\"><path d=\"M0 1L10 5L0 9Z\" "
      "fill=\"#7b4fa0\"/></marker></defs>\n";
  out += svg + "\n";
  out += Printf("<g transform=\"translate(%.1f,%.1f)\">", kMargin, legend_top) + lg.svg + "</g>\n";
  out += "</svg>\n";
  out += Printf(
      "<p class=\"note\">%zu walker%s; paths drawn with at most %zu points each. "
      "Hover a mark for its walker and time.</p>\n",
      in.trials.size(), in.trials.size() == 1 ? "" : "s", per_walker);
}

// ---------------------------------------------------------------------------------------------
// 3. Warning timelines.

struct TimeAxis {
  double t_max = 1, left = 110, width = 870;
  double X(double t) const { return left + std::clamp(t / t_max, 0.0, 1.0) * width; }
  std::string Svg(double y) const {
    std::string s = Printf("<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" class=\"axis\"/>",
                           left, y, left + width, y);
    const double step = NiceStep(t_max, 10);
    for (double t = 0; t <= t_max + 1e-9; t += step) {
      s += Printf("<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" class=\"axis\"/>", X(t), y,
                  X(t), y + 4);
      s += Printf("<text x=\"%.1f\" y=\"%.1f\" class=\"mid\">%s</text>", X(t), y + 14,
                  (Fmt(t, step < 1 ? 1 : 0) + " s").c_str());
    }
    return s;
  }
};

void RenderTimelines(const ReportInput& in, std::string& out) {
  const size_t n = std::min<size_t>(in.trials.size(), kShownWalkers);
  if (n == 0) return;
  TimeAxis axis;
  axis.t_max = 1;
  for (size_t w = 0; w < n; ++w) axis.t_max = std::max(axis.t_max, TrialEnd(in.trials[w]));

  struct Lane {
    const char* label;
    const char* color;
    std::vector<Type> types;
  };
  const std::vector<Lane> lanes = {
      {"warning sent", "#1f77b4", {Type::kWarningSent}},
      {"perceived", "#2ca02c", {Type::kWarningPerceived}},
      {"misread", "#d62728", {Type::kMisread}},
      {"stop", "#555555", {Type::kStop}},
      {"hazards", "", {Type::kCollision, Type::kFall, Type::kNearMiss, Type::kCaneContact}},
  };
  constexpr double kLane = 17, kTop = 4;
  const double height = kTop + lanes.size() * kLane + 22;

  out += "<h2>Warning timeline</h2>\n";
  if (in.trials.size() > n)
    out += Printf("<p class=\"note\">The first %zu of %zu walkers.</p>\n", n, in.trials.size());
  for (size_t w = 0; w < n; ++w) {
    const auto& r = in.trials[w];
    out += Printf("<h3><span class=\"swatch\" style=\"background:%s\"></span>walker %d</h3>\n",
                  WalkerColor(w).c_str(), r.walker);
    out += Printf(
        "<svg class=\"timeline\" xmlns=\"http://www.w3.org/2000/svg\" width=\"1000\" "
        "height=\"%.0f\" viewBox=\"0 0 1000 %.0f\">\n",
        height, height);
    for (size_t l = 0; l < lanes.size(); ++l) {
      const double y0 = kTop + l * kLane, mid = y0 + kLane / 2;
      out +=
          Printf("<rect x=\"%.1f\" y=\"%.1f\" width=\"%.1f\" height=\"%.1f\" class=\"lane%zu\"/>",
                 axis.left, y0, axis.width, kLane, l % 2);
      out += Printf("<text x=\"%.1f\" y=\"%.1f\" class=\"end-anchor\">%s</text>", axis.left - 6,
                    mid + 4, lanes[l].label);
      double label_end = -1e9;
      std::string last_label, labels;
      for (const auto& e : r.events) {
        if (std::find(lanes[l].types.begin(), lanes[l].types.end(), e.type) == lanes[l].types.end())
          continue;
        const double x = axis.X(e.t);
        const std::string tip =
            Printf("t = %.2f s: %s", e.t, std::string(ToString(e.type)).c_str()) +
            (e.what.empty() ? "" : " " + e.what);
        out += "<g>" + Title(tip);
        switch (e.type) {
          case Type::kCollision:
            out += CollisionMark(x, mid, 4);
            break;
          case Type::kFall:
            out += FallMark(x, mid, 5);
            break;
          case Type::kNearMiss:
            out += NearMissMark(x, mid);
            break;
          case Type::kCaneContact:
            out += CaneMark(x, mid);
            break;
          default:
            out += Printf(
                "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"%s\" "
                "class=\"tick\"/>",
                x, y0 + 2, x, y0 + kLane - 2, lanes[l].color);
        }
        out += "</g>";
        // Label by code when it changed and there is room.
        if (!e.what.empty() && e.what != last_label && x + 3 > label_end &&
            x + 3 + 5.4 * e.what.size() < axis.left + axis.width + 20) {
          labels += Printf("<text x=\"%.1f\" y=\"%.1f\" class=\"code\">%s</text>", x + 3, mid + 3.5,
                           Esc(e.what).c_str());
          label_end = x + 3 + 5.4 * e.what.size() + 4;
          last_label = e.what;
        }
      }
      out += labels;  // over the ticks
    }
    out += axis.Svg(kTop + lanes.size() * kLane);
    out += "</svg>\n";
  }
}

// ---------------------------------------------------------------------------------------------
// 4. Speed profiles.

void RenderSpeed(const ReportInput& in, std::string& out) {
  const size_t n = std::min<size_t>(in.trials.size(), kShownWalkers);
  if (n == 0) return;
  TimeAxis axis;
  axis.left = 50;
  axis.width = 930;
  double v_max = 0.5;
  for (size_t w = 0; w < n; ++w) {
    axis.t_max = std::max(axis.t_max, TrialEnd(in.trials[w]));
    for (const auto& p : in.trials[w].path)
      if (std::isfinite(p.speed)) v_max = std::max(v_max, p.speed);
    if (std::isfinite(in.trials[w].preferred_speed))
      v_max = std::max(v_max, in.trials[w].preferred_speed);
  }
  const double v_step = NiceStep(v_max * 1.1, 5);
  v_max = std::ceil(v_max * 1.1 / v_step) * v_step;
  constexpr double kTop = 10, kPlot = 180;
  auto Y = [&](double v) { return kTop + kPlot * (1 - std::clamp(v / v_max, 0.0, 1.0)); };

  out += "<h2>Speed profile</h2>\n";
  const double height = kTop + kPlot + 44;
  out += Printf(
      "<svg class=\"speed\" xmlns=\"http://www.w3.org/2000/svg\" width=\"1000\" "
      "height=\"%.0f\" viewBox=\"0 0 1000 %.0f\">\n",
      height, height);
  for (double v = 0; v <= v_max + 1e-9; v += v_step) {
    out += Printf("<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" class=\"grid\"/>",
                  axis.left, Y(v), axis.left + axis.width, Y(v));
    out += Printf("<text x=\"%.1f\" y=\"%.1f\" class=\"end-anchor\">%s</text>", axis.left - 5,
                  Y(v) + 4, Fmt(v, v_step < 0.1 ? 2 : 1).c_str());
  }
  out += Printf(
      "<text x=\"12\" y=\"%.1f\" class=\"mid\" transform=\"rotate(-90 12 %.1f)\">"
      "speed, m/s</text>",
      kTop + kPlot / 2, kTop + kPlot / 2);
  for (size_t w = 0; w < n; ++w) {
    const auto& r = in.trials[w];
    const std::string color = WalkerColor(w);
    if (r.preferred_speed > 0 && std::isfinite(r.preferred_speed))
      out += Printf(
          "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"%s\" "
          "class=\"pref\"/>",
          axis.left, Y(r.preferred_speed), axis.left + axis.width, Y(r.preferred_speed),
          color.c_str());
    if (r.path.empty()) continue;
    std::string pts;
    for (const size_t k : Decimate(r.path.size(), 500))
      pts += C(axis.X(r.path[k].t)) + "," + C(Y(r.path[k].speed)) + " ";
    out += "<polyline points=\"" + pts + "\" stroke=\"" + color + "\" class=\"speedline\">" +
           Title(Printf("walker %d", r.walker)) + "</polyline>";
  }
  out += axis.Svg(kTop + kPlot);
  // Legend.
  double lx = axis.left;
  const double ly = kTop + kPlot + 36;
  for (size_t w = 0; w < n; ++w) {
    out += Printf(
        "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"%s\" "
        "class=\"speedline\"/><text x=\"%.1f\" y=\"%.1f\">walker %d</text>",
        lx, ly - 4, lx + 16, ly - 4, WalkerColor(w).c_str(), lx + 20, ly, in.trials[w].walker);
    lx += 90;
  }
  out += Printf(
      "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"#555\" "
      "class=\"pref\"/><text x=\"%.1f\" y=\"%.1f\">preferred speed</text>",
      lx, ly - 4, lx + 16, ly - 4, lx + 20, ly);
  out += "</svg>\n";
}

// ---------------------------------------------------------------------------------------------
// 5. Sensor frames.

std::string PngDataUri(const cv::Mat& image) {
  cv::Mat img = image;
  if (img.depth() != CV_8U) {
    cv::Mat tmp;
    cv::normalize(img, tmp, 0, 255, cv::NORM_MINMAX, CV_8U);
    img = tmp;
  }
  if (img.cols > kSnapshotWidth) {
    cv::Mat small;
    const int h =
        std::max(1, static_cast<int>(std::lround(img.rows * double(kSnapshotWidth) / img.cols)));
    cv::resize(img, small, cv::Size(kSnapshotWidth, h), 0, 0, cv::INTER_AREA);
    img = small;
  }
  std::vector<uchar> png;
  if (!cv::imencode(".png", img, png)) return {};
  return "data:image/png;base64," + Base64(png);
}

void RenderSnapshots(const ReportInput& in, std::string& out) {
  if (in.trials.empty()) return;
  const auto& r = in.trials.front();
  std::vector<const FrameSnapshot*> shots;
  for (const auto& s : r.snapshots)
    if (s.frame.intrinsics.width > 0) shots.push_back(&s);
  out += Printf("<h2>Sensor frames of walker %d</h2>\n", r.walker);
  if (shots.empty()) {
    out += "<p class=\"note\">No frames were kept.</p>\n";
    return;
  }
  const size_t total = shots.size();
  if (total > kMaxSnapshots) {
    std::vector<const FrameSnapshot*> some;
    for (int i = 0; i < kMaxSnapshots; ++i)
      some.push_back(shots[i * (total - 1) / (kMaxSnapshots - 1)]);
    shots = some;
    out += Printf("<p class=\"note\">%d of %zu frames, evenly spaced.</p>\n", kMaxSnapshots, total);
  }
  out += "<div class=\"frames\">\n";
  for (const auto* s : shots) {
    const std::string uri =
        PngDataUri(DetectionOverlay(s->frame, s->detections, s->near_m, s->far_m));
    if (uri.empty()) continue;
    const std::string caption = Printf("t = %.2f s", s->t) + " \u00b7 " + WarningText(s->warning);
    out += "<figure><img src=\"" + uri + "\" width=\"" + std::to_string(kSnapshotWidth) +
           "\" alt=\"" + Esc(caption) + "\"><figcaption>" + Esc(caption) +
           "</figcaption></figure>\n";
  }
  out += "</div>\n";
}

// ---------------------------------------------------------------------------------------------
// 6. Actuator patterns.

void RenderActuators(const ActuatorPicture& a, std::string& out) {
  out += "<h2>Actuator patterns" + (a.title.empty() ? "" : ": " + Esc(a.title)) + "</h2>\n";
  if (a.actuators.empty()) {
    out += "<p class=\"note\">No actuators.</p>\n";
    return;
  }
  double x_lo = 1e300, x_hi = -1e300, y_lo = 1e300, y_hi = -1e300;
  for (const auto& p : a.actuators) {
    x_lo = std::min(x_lo, p[0]);
    x_hi = std::max(x_hi, p[0]);
    y_lo = std::min(y_lo, p[1]);
    y_hi = std::max(y_hi, p[1]);
  }
  double spacing = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < a.actuators.size(); ++i)
    for (size_t j = i + 1; j < a.actuators.size(); ++j)
      spacing = std::min(spacing, std::hypot(a.actuators[i][0] - a.actuators[j][0],
                                             a.actuators[i][1] - a.actuators[j][1]));
  constexpr double kCell = 150, kPad = 16;
  const double extent = std::max({x_hi - x_lo, y_hi - y_lo, 1e-6});
  const double scale = a.actuators.size() > 1 ? (kCell - 2 * kPad) / extent : 1.0;
  const double radius =
      std::isfinite(spacing) && spacing > 0 ? std::clamp(0.42 * spacing * scale, 3.0, 12.0) : 10;
  const double cx = (x_lo + x_hi) / 2, cy = (y_lo + y_hi) / 2;
  auto PX = [&](double x) { return kCell / 2 + (x - cx) * scale; };
  auto PY = [&](double y) { return kCell / 2 - (y - cy) * scale; };
  double i_max = 0;
  for (const auto& c : a.codes)
    for (const double v : c.intensity)
      if (std::isfinite(v)) i_max = std::max(i_max, v);
  auto name = [&](size_t i) {
    return i < a.actuator_names.size() && !a.actuator_names[i].empty() ? a.actuator_names[i]
                                                                       : std::to_string(i);
  };

  out += "<div class=\"cells\">\n";
  // The layout with each actuator's name.
  out += Printf("<figure><svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%.0f\" height=\"%.0f\">",
                kCell, kCell);
  for (size_t i = 0; i < a.actuators.size(); ++i) {
    const double x = PX(a.actuators[i][0]), y = PY(a.actuators[i][1]);
    out += Printf("<circle cx=\"%.1f\" cy=\"%.1f\" r=\"%.1f\" fill=\"#fff\" class=\"act\">", x, y,
                  radius) +
           Title(name(i)) + "</circle>";
    if (a.actuators.size() <= 32)
      out += Printf("<text x=\"%.1f\" y=\"%.1f\" class=\"mid act-name\">%s</text>", x, y + 3,
                    Esc(name(i)).c_str());
  }
  out += "</svg><figcaption><b>layout</b><br>" + std::to_string(a.actuators.size()) +
         " actuators</figcaption></figure>\n";
  for (const auto& c : a.codes) {
    out += Printf(
        "<figure><svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%.0f\" "
        "height=\"%.0f\">",
        kCell, kCell);
    for (size_t i = 0; i < a.actuators.size(); ++i) {
      const double v = i < c.intensity.size() && std::isfinite(c.intensity[i]) ? c.intensity[i] : 0;
      const double f = i_max > 0 ? std::clamp(v / i_max, 0.0, 1.0) : 0;
      const std::string fill =
          v > 0 ? Printf("rgb(%d,%d,%d)", static_cast<int>(std::lround(255 - f * (255 - 178))),
                         static_cast<int>(std::lround(255 - f * (255 - 24))),
                         static_cast<int>(std::lround(255 - f * (255 - 43))))
                : std::string("#fff");
      out += Printf("<circle cx=\"%.1f\" cy=\"%.1f\" r=\"%.1f\" fill=\"%s\" class=\"%s\">",
                    PX(a.actuators[i][0]), PY(a.actuators[i][1]), radius, fill.c_str(),
                    v > 0 ? "act on" : "act") +
             Title(name(i) + ": " + Printf("%.3g", v)) + "</circle>";
    }
    out += "</svg><figcaption><b>" + Esc(c.name) + "</b><br>" + Fmt(c.duration_s, 2) +
           " s</figcaption></figure>\n";
  }
  out += "</div>\n";
  out +=
      "<p class=\"note\">Filled: active; the darkest red is the strongest intensity of all "
      "codes" +
      (i_max > 0 ? " (" + Esc(Printf("%.3g", i_max)) + ")" : std::string()) +
      ". Forward is up. Hover an actuator for its name and intensity.</p>\n";
}

// ---------------------------------------------------------------------------------------------
// 7. Per-walker table.

void RenderWalkerTable(const ReportInput& in, std::string& out) {
  out += "<h2>Walkers</h2>\n";
  if (in.trials.empty()) {
    out += "<p class=\"note\">No trials.</p>\n";
    return;
  }
  out +=
      "<table class=\"walkers\"><tr><th>walker</th><th>seed</th><th class=\"l\">profile</th>"
      "<th>preferred m/s</th><th>time s</th><th>speed m/s</th><th>PPWS %</th>"
      "<th>collisions (head)</th><th>falls</th><th>near misses</th><th class=\"l\">outcome</th>"
      "</tr>\n";
  for (size_t w = 0; w < in.trials.size(); ++w) {
    const auto& r = in.trials[w];
    const auto& m = r.metrics;
    const bool bad = m.collisions > 0 || m.falls > 0;
    out += Printf(
        "<tr%s><td><span class=\"swatch\" style=\"background:%s\"></span>%d</td>"
        "<td>%llu</td>",
        bad ? " class=\"bad\"" : "", WalkerColor(w).c_str(), r.walker,
        static_cast<unsigned long long>(r.seed));
    out += "<td class=\"l\">" + Esc(r.profile) + "</td>";
    out += "<td>" + Fmt(r.preferred_speed, 2) + "</td><td>" + Fmt(m.time, 1) + "</td><td>" +
           Fmt(m.walking_speed, 2) + "</td><td>" + Fmt(m.ppws, 0) + "</td>";
    std::string why;  // the turn-back reason, as a tooltip
    for (const auto& e : r.events)
      if (e.type == Type::kTurnedBack && !e.what.empty()) why = " title=\"" + Esc(e.what) + "\"";
    out += Printf("<td>%d (%d)</td><td>%d</td><td>%d</td><td class=\"l\"%s>%s</td></tr>\n",
                  m.collisions, m.head_collisions, m.falls, m.near_misses, why.c_str(),
                  CompletionRows()[size_t(OutcomeOf(r))].second);
  }
  out += "</table>\n";
}

constexpr const char* kStyle = R"(
body{font:14px/1.45 system-ui,-apple-system,"Segoe UI",Helvetica,Arial,sans-serif;color:#222;
  max-width:1020px;margin:16px auto;padding:0 10px}
h1{font-size:22px;margin:0 0 4px}h2{font-size:17px;margin:26px 0 6px;border-bottom:1px solid #ccc}
h3{font-size:13px;margin:10px 0 2px}
.meta{color:#444;margin:0 0 8px}.note{color:#666;font-size:12px;margin:4px 0}
table{border-collapse:collapse;font-size:13px}
th,td{padding:2px 8px;border-bottom:1px solid #e2e2e2;text-align:right;white-space:nowrap}
th{background:#f2f2f2;font-weight:600}td.l,th.l{text-align:left}tr.bad td{background:#fdecea}
details{margin-top:8px;font-size:13px}
svg{max-width:100%;height:auto;display:block}
svg text{font-size:10px;fill:#333}
.swatch{display:inline-block;width:10px;height:10px;border-radius:2px;margin-right:5px}
.floor{fill:#fafafa}.wall{stroke:#333;stroke-width:3}
.win{stroke:#3b7dd8;stroke-width:3;stroke-dasharray:8 4}
.open{stroke:#999;stroke-width:1;stroke-dasharray:2 3}
.stairs{fill:url(#hatch);stroke:#a08850;stroke-width:1}
.obst{stroke:#333;stroke-width:1;fill-opacity:.85}
.obst.head{stroke-dasharray:4 2;fill-opacity:.35;stroke-width:1.5}
.obst.moving{stroke-dasharray:1 2}
.leader{stroke:#aaa;stroke-width:.6}
.person{fill:none;stroke:#7b4fa0;stroke-width:1;stroke-dasharray:5 2}
.person-start{fill:#7b4fa0}
.walker{fill:none;stroke-width:1.6;stroke-opacity:.6;stroke-linejoin:round}
.col{stroke:#d62728;stroke-width:2.2;fill:none}.fall{fill:#111}
.near{fill:none;stroke:#f28e00;stroke-width:1.8}.cane{fill:#888}
.start{fill:#2ca02c;stroke:#fff;stroke-width:1.5}.goal{fill:none;stroke:#111;stroke-width:2}
.goal-in{fill:#111}
.axis{stroke:#666;stroke-width:1}.grid{stroke:#e5e5e5;stroke-width:1}
.mid{text-anchor:middle}.end-anchor{text-anchor:end}
.halo{paint-order:stroke;stroke:#fff;stroke-width:3px;stroke-linejoin:round;font-weight:600}
.lane0{fill:#f7f7f7}.lane1{fill:#fff}.tick{stroke-width:2}
svg text.code{font-size:9px;fill:#444;paint-order:stroke;stroke:#fff;stroke-width:2.5px;
  stroke-linejoin:round}
.speedline{fill:none;stroke-width:1.5;stroke-opacity:.85}
.pref{stroke-width:1;stroke-dasharray:4 3;stroke-opacity:.6}
.frames,.cells{display:flex;flex-wrap:wrap;gap:10px}
figure{margin:0}figcaption{font-size:12px;color:#444;max-width:320px}
.frames img{display:block;border:1px solid #ccc}
.cells figure{border:1px solid #ddd;border-radius:4px;padding:4px;text-align:center}
.cells figcaption{text-align:center}
.act{stroke:#999;stroke-width:1}.act.on{stroke:#7b241c;stroke-width:1.2}
svg text.act-name{font-size:7px;fill:#555}
)";

}  // namespace

std::string RenderTrialReport(const ReportInput& in) {
  std::string out;
  out.reserve(64 * 1024);
  const std::string title = in.title.empty() ? "etasim trial report" : in.title;
  out += "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
  out += "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n";
  out += "<title>" + Esc(title) + "</title>\n<style>" + kStyle + "</style>\n</head>\n<body>\n";
  out += "<h1>" + Esc(title) + "</h1>\n<p class=\"meta\">";
  out += "Scenario: <b>" + Esc(in.scenario_name.empty() ? "\u2013" : in.scenario_name) + "</b>";
  out += " \u00b7 Device: <b>" + Esc(in.device_summary.empty() ? "\u2013" : in.device_summary) +
         "</b>";
  out += Printf(" \u00b7 Walkers: <b>%zu</b></p>\n", in.trials.size());
  RenderSummary(in.summary, in.results, out);
  RenderMap(in, out);
  RenderTimelines(in, out);
  RenderSpeed(in, out);
  RenderSnapshots(in, out);
  if (in.actuators) RenderActuators(*in.actuators, out);
  RenderWalkerTable(in, out);
  out += "</body>\n</html>\n";
  return out;
}

void WriteTrialReport(const ReportInput& input, const std::string& path) {
  WriteFileAtomic(path, RenderTrialReport(input));
}

}  // namespace etasim
