#include "sim/report/interval_plot.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace etasim {
namespace {

// A tick step of 1, 2 or 5 x 10^k giving about `n` ticks over `span`.
double NiceStep(double span, int n) {
  const double raw = span / n, mag = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0})
    if (raw <= m * mag) return m * mag;
  return 10 * mag;
}

}  // namespace

cv::Mat DrawIntervalPlot(const IntervalPlot& p) {
  if (p.rows.empty()) throw std::invalid_argument("interval plot '" + p.title + "' has no rows");
  const auto font = cv::FONT_HERSHEY_SIMPLEX;
  int label_w = 0;
  for (const auto& r : p.rows)
    label_w = std::max(label_w, cv::getTextSize(r.label, font, 0.42, 1, nullptr).width);
  constexpr int kRowH = 24, kTop = 40, kBottom = 80, kRight = 30, kPlotW = 460;
  const int left = label_w + 20, w = left + kPlotW + kRight;
  const int h = kTop + kRowH * int(p.rows.size()) + kBottom;
  cv::Mat img(h, w, CV_8UC3, cv::Scalar(255, 255, 255));
  const cv::Rect area(left, kTop, kPlotW, kRowH * int(p.rows.size()));
  double x0 = INFINITY, x1 = -INFINITY;
  for (const auto& r : p.rows)
    for (double v : {r.value, r.lo, r.hi, r.bound, r.reference})
      if (std::isfinite(v)) x0 = std::min(x0, v), x1 = std::max(x1, v);
  if (!std::isfinite(x0)) x0 = 0, x1 = 1;
  if (x1 - x0 < 1e-9) x0 -= 0.5, x1 += 0.5;
  const double step = NiceStep(x1 - x0, 5);
  x0 = std::floor(x0 / step) * step, x1 = std::ceil(x1 / step) * step;
  auto px = [&](double x) {
    return area.x + int(std::lround(area.width * (0.04 + 0.92 * (x - x0) / (x1 - x0))));
  };
  const cv::Scalar grid(225, 225, 225), ink(40, 40, 40), red(40, 40, 200), blue(200, 90, 20),
      green(60, 140, 40);
  for (double x = x0; x <= x1 + step * 1e-6; x += step) {
    cv::line(img, {px(x), area.y}, {px(x), area.br().y}, grid, 1);
    char t[32];
    std::snprintf(t, sizeof t, "%g", std::abs(x) < step * 1e-6 ? 0.0 : x);
    const int tw = cv::getTextSize(t, font, 0.42, 1, nullptr).width;
    cv::putText(img, t, {px(x) - tw / 2, area.br().y + 18}, font, 0.42, ink, 1, cv::LINE_AA);
  }
  cv::rectangle(img, area, ink, 1);
  cv::putText(img, p.title, {10, 25}, font, 0.55, ink, 1, cv::LINE_AA);
  const int xw = cv::getTextSize(p.x_label, font, 0.45, 1, nullptr).width;
  cv::putText(img, p.x_label, {area.x + (area.width - xw) / 2, area.br().y + 40}, font, 0.45, ink,
              1, cv::LINE_AA);
  for (size_t i = 0; i < p.rows.size(); ++i) {
    const IntervalRow& r = p.rows[i];
    const int y = area.y + kRowH * int(i) + kRowH / 2;
    const int lw = cv::getTextSize(r.label, font, 0.42, 1, nullptr).width;
    cv::putText(img, r.label, {left - 10 - lw, y + 5}, font, 0.42, ink, 1, cv::LINE_AA);
    if (std::isfinite(r.bound)) cv::line(img, {px(r.bound), y - 9}, {px(r.bound), y + 9}, red, 2);
    const cv::Scalar dot = r.pass ? green : red;
    if (std::isfinite(r.lo) && std::isfinite(r.hi)) {
      cv::line(img, {px(r.lo), y}, {px(r.hi), y}, dot, 2, cv::LINE_AA);
      for (double e : {r.lo, r.hi}) cv::line(img, {px(e), y - 4}, {px(e), y + 4}, dot, 2);
    }
    if (std::isfinite(r.value))
      cv::circle(img, {px(r.value), y}, 5, dot, cv::FILLED, cv::LINE_AA);
    else
      cv::putText(img, "none", {area.x + 6, y + 5}, font, 0.4, ink, 1, cv::LINE_AA);
    if (std::isfinite(r.reference)) {
      const int cx = px(r.reference);
      const std::vector<cv::Point> d = {{cx, y - 7}, {cx + 6, y}, {cx, y + 7}, {cx - 6, y}};
      cv::fillConvexPoly(img, d, blue, cv::LINE_AA);
    }
  }
  // Legend under the axis label: what each mark means.
  int lx = area.x, ly = h - 14;
  auto legend = [&](const std::string& text, const std::function<void(cv::Point)>& mark) {
    mark({lx + 8, ly - 4});
    cv::putText(img, text, {lx + 20, ly}, font, 0.4, ink, 1, cv::LINE_AA);
    lx += 30 + cv::getTextSize(text, font, 0.4, 1, nullptr).width;
  };
  legend("ours, 95% interval", [&](cv::Point c) { cv::circle(img, c, 5, green, cv::FILLED); });
  bool bound = false, ref = false;
  for (const auto& r : p.rows) bound |= std::isfinite(r.bound), ref |= std::isfinite(r.reference);
  if (bound)
    legend("bound",
           [&](cv::Point c) { cv::line(img, c + cv::Point(0, -8), c + cv::Point(0, 8), red, 2); });
  if (ref)
    legend("paper", [&](cv::Point c) {
      cv::fillConvexPoly(
          img,
          std::vector<cv::Point>{{c.x, c.y - 7}, {c.x + 6, c.y}, {c.x, c.y + 7}, {c.x - 6, c.y}},
          blue, cv::LINE_AA);
    });
  return img;
}

}  // namespace etasim
