#include "sim/study/nelder_mead.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <stdexcept>

namespace etasim {

NelderMeadResult MinimiseNelderMead(const std::function<double(const std::vector<double>&)>& f,
                                    std::vector<double> x0, const std::vector<double>& lo,
                                    const std::vector<double>& hi, const NelderMeadOptions& o) {
  const size_t d = x0.size();
  if (d == 0 || lo.size() != d || hi.size() != d)
    throw std::invalid_argument("MinimiseNelderMead: x0, lo and hi differ in size");
  using Point = std::vector<double>;
  auto clamp = [&](Point x) {
    for (size_t i = 0; i < d; ++i) x[i] = std::clamp(x[i], lo[i], hi[i]);
    return x;
  };
  std::map<Point, double> seen;  // projection onto the box repeats points: evaluate each once
  NelderMeadResult best;
  best.f = INFINITY;
  auto eval = [&](const Point& x) {
    if (auto it = seen.find(x); it != seen.end()) return it->second;
    const double v = f(x);
    seen[x] = v;
    if (v < best.f) best.f = v, best.x = x;
    return v;
  };
  // The standard coefficients: reflection 1, expansion 2, contraction 1/2, shrink 1/2.
  std::vector<std::pair<double, Point>> s;
  x0 = clamp(x0);
  s.emplace_back(eval(x0), x0);
  for (size_t i = 0; i < d; ++i) {
    Point x = x0;
    const double step = o.initial_step * (hi[i] - lo[i]);
    x[i] = x0[i] + step <= hi[i] ? x0[i] + step : x0[i] - step;
    x = clamp(x);
    s.emplace_back(eval(x), x);
  }
  auto small = [&] {
    for (size_t i = 0; i < d; ++i) {
      double a = INFINITY, b = -INFINITY;
      for (const auto& v : s) a = std::min(a, v.second[i]), b = std::max(b, v.second[i]);
      if (b - a > o.tolerance * (hi[i] - lo[i])) return false;
    }
    return true;
  };
  auto along = [&](const Point& c, const Point& w, double t) {  // c + t (c - w)
    Point x(d);
    for (size_t i = 0; i < d; ++i) x[i] = c[i] + t * (c[i] - w[i]);
    return clamp(x);
  };
  while (int(seen.size()) < o.max_evaluations && !small()) {
    std::stable_sort(s.begin(), s.end(), [](auto& a, auto& b) { return a.first < b.first; });
    Point c(d, 0.0);  // centroid of all but the worst
    for (size_t k = 0; k < d; ++k)
      for (size_t i = 0; i < d; ++i) c[i] += s[k].second[i] / double(d);
    const Point& worst = s[d].second;
    const Point r = along(c, worst, 1.0);
    const double fr = eval(r);
    if (fr < s[0].first) {
      const Point e = along(c, worst, 2.0);
      const double fe = eval(e);
      s[d] = fe < fr ? std::pair{fe, e} : std::pair{fr, r};
    } else if (fr < s[d - 1].first) {
      s[d] = {fr, r};
    } else {
      const bool outside = fr < s[d].first;
      const Point k = along(c, worst, outside ? 0.5 : -0.5);
      const double fk = eval(k);
      if (fk < std::min(fr, s[d].first)) {
        s[d] = {fk, k};
      } else {  // shrink towards the best
        for (size_t j = 1; j <= d; ++j) {
          Point x(d);
          for (size_t i = 0; i < d; ++i)
            x[i] = s[0].second[i] + 0.5 * (s[j].second[i] - s[0].second[i]);
          x = clamp(x);
          s[j] = {eval(x), x};
        }
      }
    }
  }
  best.evaluations = int(seen.size());
  return best;
}

}  // namespace etasim
