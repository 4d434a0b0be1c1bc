#include "sim/report/sweep_plot.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace etasim {

cv::Mat DrawSweepPlot(const SweepPlot& p) {
  for (const auto& s : p.series)
    if (s.values.size() != p.x.size() || s.band_lo.size() != s.band_hi.size() ||
        (!s.band_lo.empty() && s.band_lo.size() != p.x.size()))
      throw std::invalid_argument("plot series '" + s.name + "' has the wrong length");
  if (!(p.y_max > p.y_min)) throw std::invalid_argument("plot: y_max <= y_min");
  if (p.x.size() != p.x_ticks.size() || p.x.empty())
    throw std::invalid_argument("plot: one tick label per x position");
  constexpr int kW = 760, kH = 460, kLeft = 70, kRight = 210, kTop = 40, kBottom = 70;
  cv::Mat img(kH, kW, CV_8UC3, cv::Scalar(255, 255, 255));
  const cv::Rect area(kLeft, kTop, kW - kLeft - kRight, kH - kTop - kBottom);
  const double x0 = p.x.front(), x1 = p.x.back() > x0 ? p.x.back() : x0 + 1;
  // A margin of 5 % inside the frame so the end points are not on the axes.
  auto px = [&](double x) {
    return area.x + int(std::lround(area.width * (0.05 + 0.9 * (x - x0) / (x1 - x0))));
  };
  auto py = [&](double y) {
    const double f = (y - p.y_min) / (p.y_max - p.y_min);
    return area.y + int(std::lround(area.height * (1.0 - std::clamp(f, 0.0, 1.0))));
  };
  const auto font = cv::FONT_HERSHEY_SIMPLEX;
  const cv::Scalar grid(225, 225, 225), ink(40, 40, 40);
  // Decimals enough to tell the five steps apart: 1 for 0..1 (steps of 0.2).
  const double step = (p.y_max - p.y_min) / 5;
  const int decimals = std::clamp(int(-std::floor(std::log10(step))), 0, 6);
  for (int k = 0; k <= 5; ++k) {
    const double y = p.y_min + step * k;
    cv::line(img, {area.x, py(y)}, {area.br().x, py(y)}, grid, 1);
    char t[32];
    std::snprintf(t, sizeof t, "%.*f", decimals, y);
    cv::putText(img, t, {area.x - 40, py(y) + 5}, font, 0.45, ink, 1, cv::LINE_AA);
  }
  for (size_t i = 0; i < p.x.size(); ++i) {
    cv::line(img, {px(p.x[i]), area.y}, {px(p.x[i]), area.br().y}, grid, 1);
    const int w = cv::getTextSize(p.x_ticks[i], font, 0.42, 1, nullptr).width;
    cv::putText(img, p.x_ticks[i], {px(p.x[i]) - w / 2, area.br().y + 20}, font, 0.42, ink, 1,
                cv::LINE_AA);
  }
  cv::rectangle(img, area, ink, 1);
  cv::putText(img, p.title, {kLeft, 25}, font, 0.55, ink, 1, cv::LINE_AA);
  cv::putText(img, p.x_label, {area.x + area.width / 2 - 80, kH - 18}, font, 0.48, ink, 1,
              cv::LINE_AA);
  cv::putText(img, p.y_label, {8, area.y - 10}, font, 0.45, ink, 1, cv::LINE_AA);
  // Bands first, under every line: each series' interval as a translucent polygon, one per run
  // of positions where both bounds are known.
  for (const PlotSeries& s : p.series) {
    std::vector<cv::Point> upper, lower;
    auto flush = [&] {
      if (upper.size() >= 2) {
        std::vector<cv::Point> poly(upper);
        poly.insert(poly.end(), lower.rbegin(), lower.rend());
        cv::Mat layer = img.clone();
        cv::fillPoly(layer, std::vector<std::vector<cv::Point>>{poly}, s.color, cv::LINE_AA);
        cv::addWeighted(layer, 0.2, img, 0.8, 0, img);
      }
      upper.clear(), lower.clear();
    };
    for (size_t i = 0; i < s.band_lo.size(); ++i) {
      if (!std::isfinite(s.band_lo[i]) || !std::isfinite(s.band_hi[i])) {
        flush();
        continue;
      }
      upper.push_back({px(p.x[i]), py(s.band_hi[i])});
      lower.push_back({px(p.x[i]), py(s.band_lo[i])});
    }
    flush();
  }
  for (size_t k = 0; k < p.series.size(); ++k) {
    const PlotSeries& s = p.series[k];
    std::vector<cv::Point> pts;
    for (size_t i = 0; i < p.x.size(); ++i)
      if (std::isfinite(s.values[i])) pts.push_back({px(p.x[i]), py(s.values[i])});
    for (size_t i = 1; i < pts.size(); ++i) {
      if (!s.dashed) {
        cv::line(img, pts[i - 1], pts[i], s.color, 2, cv::LINE_AA);
        continue;
      }
      const cv::Point2d a = pts[i - 1], b = pts[i];
      const double len = cv::norm(b - a);
      for (double t = 0; t < len; t += 12)  // 7 px dashes, 5 px gaps
        cv::line(img, a + (b - a) * (t / len), a + (b - a) * (std::min(t + 7, len) / len), s.color,
                 2, cv::LINE_AA);
    }
    for (const auto& q : pts) cv::circle(img, q, 4, s.color, cv::FILLED, cv::LINE_AA);
    // Legend, right of the plot.
    const int ly = area.y + 12 + 24 * int(k);
    cv::line(img, {area.br().x + 12, ly}, {area.br().x + 40, ly}, s.color, 2, cv::LINE_AA);
    if (s.dashed)
      cv::line(img, {area.br().x + 22, ly}, {area.br().x + 28, ly}, cv::Scalar(255, 255, 255), 2);
    cv::putText(img, s.name, {area.br().x + 46, ly + 5}, font, 0.42, ink, 1, cv::LINE_AA);
  }
  return img;
}

}  // namespace etasim
