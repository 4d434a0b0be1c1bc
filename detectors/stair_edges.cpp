#include "detectors/stair_edges.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <opencv2/imgproc.hpp>
#include <opencv2/ximgproc.hpp>

namespace etasim {
namespace {

using Clock = std::chrono::steady_clock;

double Ms(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double, std::milli>(b - a).count();
}

// ln(linear intensity) of each 8-bit sRGB grey level: edges become contrast ratios, so one
// threshold holds from a dim stairwell to sunlight. The floor keeps camera noise in the
// blacks from looking like contrast.
const cv::Mat& LogLinearLut() {
  static const cv::Mat lut = [] {
    cv::Mat t(1, 256, CV_32F);
    for (int i = 0; i < 256; ++i) {
      const double s = i / 255.0;
      const double lin = s <= 0.04045 ? s / 12.92 : std::pow((s + 0.055) / 1.055, 2.4);
      t.at<float>(i) = float(std::log(lin + 0.004));
    }
    return t;
  }();
  return lut;
}

// A quadrature pair at orientation theta (theta = pi/2: the wave runs along y, it answers
// horizontal edges) with a round Gaussian envelope, as four 1-D kernels: the complex Gabor
// exp(-r^2/2s^2) exp(i k.r) is the product of an x and a y factor, so
//   even = Cx*Cy - Sx*Sy,  odd = Sx*Cy + Cx*Sy  (C: Gaussian x cos, S: Gaussian x sin),
// 4 separable passes instead of two 21x21 ones (12x fewer operations). Cy is made zero-mean so
// neither part answers flat areas; both are scaled so a unit step gives an odd response ~1.
struct GaborBank1D {
  cv::Mat cx, sx, cy, sy;
};
GaborBank1D GaborPair(double theta, double lambda) {
  const double sigma = 0.5 * lambda, k = 2 * std::numbers::pi / lambda;
  const int half = int(std::ceil(2.5 * sigma)), size = 2 * half + 1;
  GaborBank1D g;
  g.cx.create(size, 1, CV_32F), g.sx.create(size, 1, CV_32F), g.cy.create(size, 1, CV_32F),
      g.sy.create(size, 1, CV_32F);
  const double kx = k * std::cos(theta), ky = k * std::sin(theta);
  for (int i = 0; i < size; ++i) {
    const double t = i - half, w = std::exp(-t * t / (2 * sigma * sigma));
    g.cx.at<float>(i) = float(w * std::cos(kx * t)),
    g.sx.at<float>(i) = float(w * std::sin(kx * t));
    g.cy.at<float>(i) = float(w * std::cos(ky * t)),
    g.sy.at<float>(i) = float(w * std::sin(ky * t));
  }
  g.cy -= cv::mean(g.cy)[0];
  double positive = 0;
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x)
      positive += std::max(
          0.0f, g.sx.at<float>(x) * g.cy.at<float>(y) + g.cx.at<float>(x) * g.sy.at<float>(y));
  g.cy /= positive, g.sy /= positive;
  return g;
}

double OverlapX(const EdgeLine& p, const EdgeLine& q) {
  return std::min(p.b.x, q.b.x) - std::max(p.a.x, q.a.x);
}

double AngleDiff(double a, double b) {
  double d = std::abs(a - b);
  return std::min(d, std::numbers::pi - d);
}

// Joins collinear pieces of one edge (Hough breaks an edge where a person or a bin covers it).
std::vector<EdgeLine> MergeCollinear(std::vector<EdgeLine> lines, double tol, double row_tol,
                                     double gap) {
  for (bool merged = true; merged;) {
    merged = false;
    for (size_t i = 0; i < lines.size() && !merged; ++i)
      for (size_t j = i + 1; j < lines.size() && !merged; ++j) {
        const EdgeLine &p = lines[i], &q = lines[j];
        if (AngleDiff(p.angle(), q.angle()) > tol || OverlapX(p, q) < -gap) continue;
        const double x = 0.5 * (std::max(p.a.x, q.a.x) + std::min(p.b.x, q.b.x));
        if (std::abs(p.RowAt(x) - q.RowAt(x)) > row_tol) continue;
        EdgeLine m{p.a.x <= q.a.x ? p.a : q.a, p.b.x >= q.b.x ? p.b : q.b};
        lines[i] = m;
        lines.erase(lines.begin() + long(j));
        merged = true;
      }
  }
  return lines;
}

}  // namespace

const OptionTable<StairEdgeOptions>& StairEdgeOptions::Table() {
  using S = StairEdgeOptions;
  static const auto t = OptionTable<S>()
                            .Integer("work_width", &S::work_width, "px", Range::Between(80, 1920),
                                     "processing width of the colour stage")
                            .Number("gabor_wavelength", &S::gabor_wavelength, "px",
                                    Range::Between(3, 40), "Gabor wavelength at the working width")
                            .Integer("gabor_orientations", &S::gabor_orientations, "",
                                     Range::Between(1, 9), "orientations in the Gabor bank")
                            .Angle("gabor_spread_deg", &S::gabor_spread, {0, 45, false},
                                   "angle between neighbouring Gabor orientations")
                            .Number("edge_threshold", &S::edge_threshold, "ln ratio", {0, 5, true},
                                    "Gabor energy of an edge pixel")
                            .Number("local_max_ratio", &S::local_max_ratio, "", {0, 1, false},
                                    "share of the local vertical maximum")
                            .Integer("hough_votes", &S::hough_votes, "px", Range::Between(2, 1000),
                                     "Hough accumulator threshold")
                            .Integer("min_line_length", &S::min_line_length, "px",
                                     Range::Between(2, 2000), "shortest Hough segment")
                            .Integer("max_line_gap", &S::max_line_gap, "px", Range::Between(0, 200),
                                     "largest gap inside a Hough segment")
                            .Angle("max_line_tilt_deg", &S::max_line_tilt, {0, 60, true},
                                   "stair edges within this of horizontal")
                            .Angle("parallel_tolerance_deg", &S::parallel_tolerance, {0, 30, true},
                                   "lines of one group within this angle")
                            .Number("min_overlap", &S::min_overlap, "", {0, 1, false},
                                    "horizontal overlap with the group's longest line")
                            .Integer("min_group_lines", &S::min_group_lines, "lines",
                                     Range::Between(2, 100), "lines of a chirp group")
                            .Number("max_gap_ratio", &S::max_gap_ratio, "", Range::Between(1, 10),
                                    "gap above / gap below, at most")
                            .Number("min_gap", &S::min_gap, "px", Range::Between(0, 100),
                                    "lines closer than this are one edge")
                            .Number("max_gap_fraction", &S::max_gap_fraction, "", {0, 1, true},
                                    "largest gap as a share of the image height");
  return t;
}

double EdgeLine::angle() const {
  return std::atan2(b.y - a.y, b.x - a.x);
}
double EdgeLine::length() const {
  return std::hypot(b.x - a.x, b.y - a.y);
}
double EdgeLine::RowAt(double x) const {
  const double dx = b.x - a.x;
  return std::abs(dx) < 1e-6 ? 0.5 * (a.y + b.y) : a.y + (x - a.x) * (b.y - a.y) / dx;
}

std::optional<ChirpGroup> FindChirpGroup(const std::vector<EdgeLine>& lines, int image_rows,
                                         const StairEdgeOptions& o) {
  std::vector<size_t> order(lines.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(),
            [&](size_t p, size_t q) { return lines[p].length() > lines[q].length(); });
  std::optional<ChirpGroup> best;
  double best_length = 0;
  const double max_gap = o.max_gap_fraction * image_rows;
  for (size_t s : order) {
    const EdgeLine& seed = lines[s];
    const double xc = 0.5 * (seed.a.x + seed.b.x);
    // Members: parallel to the seed and mostly within its columns; top first, one per edge.
    std::vector<std::pair<double, size_t>> rows;
    for (size_t i = 0; i < lines.size(); ++i) {
      const EdgeLine& l = lines[i];
      if (AngleDiff(l.angle(), seed.angle()) > o.parallel_tolerance) continue;
      if (OverlapX(l, seed) < o.min_overlap * (l.b.x - l.a.x)) continue;
      rows.push_back({l.RowAt(xc), i});
    }
    std::sort(rows.begin(), rows.end());
    std::vector<std::pair<double, size_t>> uniq;
    for (const auto& r : rows)
      if (uniq.empty() || r.first - uniq.back().first >= o.min_gap)
        uniq.push_back(r);
      else if (lines[r.second].length() > lines[uniq.back().second].length())
        uniq.back() = r;
    const int n = int(uniq.size());
    if (n < o.min_group_lines) continue;
    // Longest run of neighbouring lines, top -> bottom, whose gaps are in range and do not
    // shrink downward by more than max_gap_ratio (spacing grows towards the camera).
    int best_first = 0, best_len = 0;
    for (int first = 0, len = 1; first + len <= n;) {
      const int j = first + len;  // the candidate next line
      bool ok = j < n;
      if (ok) {
        const double g = uniq[size_t(j)].first - uniq[size_t(j - 1)].first;
        ok = g >= o.min_gap && g <= max_gap;
        if (ok && len >= 2)
          ok = uniq[size_t(j - 1)].first - uniq[size_t(j - 2)].first <= o.max_gap_ratio * g;
      }
      if (ok) {
        ++len;
        continue;
      }
      if (len > best_len) best_len = len, best_first = first;
      first = std::max(first + 1, j - 1), len = 1;  // restart from the last line that broke the run
      if (first >= n) break;
    }
    if (best_len < o.min_group_lines) continue;
    std::vector<int> chain;
    for (int k = best_first; k < best_first + best_len; ++k) chain.push_back(k);
    ChirpGroup g;
    double total = 0;
    for (int c : chain) {
      g.lines.push_back(lines[uniq[size_t(c)].second]);
      total += g.lines.back().length();
    }
    g.x_min = seed.a.x, g.x_max = seed.b.x;
    if (!best || g.lines.size() > best->lines.size() ||
        (g.lines.size() == best->lines.size() && total > best_length))
      best = std::move(g), best_length = total;
  }
  return best;
}

StairEdges FindStairEdges(const cv::Mat& image, const StairEdgeOptions& o) {
  StairEdges out;
  auto t0 = Clock::now();
  cv::Mat grey;
  if (image.type() == CV_8UC3)
    cv::cvtColor(image, grey, cv::COLOR_BGR2GRAY);
  else
    grey = image;
  const double scale = double(image.cols) / double(std::min(o.work_width, image.cols));
  cv::Mat small;
  if (scale > 1)
    cv::resize(grey, small,
               cv::Size(int(std::lround(image.cols / scale)), int(std::lround(image.rows / scale))),
               0, 0, cv::INTER_AREA);
  else
    small = grey;
  cv::Mat logi;
  cv::LUT(small, LogLinearLut(), logi);
  auto t1 = Clock::now();
  out.timings_ms.emplace_back("grey", Ms(t0, t1));

  // Gabor bank: energy (even^2 + odd^2) of the strongest orientation.
  cv::Mat energy = cv::Mat::zeros(logi.size(), CV_32F), even, odd, e2, tmp;
  for (int k = 0; k < o.gabor_orientations; ++k) {
    const double theta =
        std::numbers::pi / 2 + (k - 0.5 * (o.gabor_orientations - 1)) * o.gabor_spread;
    const GaborBank1D g = GaborPair(theta, o.gabor_wavelength);
    cv::sepFilter2D(logi, even, CV_32F, g.cx, g.cy, cv::Point(-1, -1), 0, cv::BORDER_REFLECT);
    cv::sepFilter2D(logi, odd, CV_32F, g.cx, g.sy, cv::Point(-1, -1), 0, cv::BORDER_REFLECT);
    if (cv::norm(g.sx, cv::NORM_INF) > 1e-6) {  // kx = 0 at theta = pi/2: these two vanish
      cv::sepFilter2D(logi, tmp, CV_32F, g.sx, g.sy, cv::Point(-1, -1), 0, cv::BORDER_REFLECT);
      even -= tmp;
      cv::sepFilter2D(logi, tmp, CV_32F, g.sx, g.cy, cv::Point(-1, -1), 0, cv::BORDER_REFLECT);
      odd += tmp;
    }
    cv::multiply(even, even, e2);
    cv::accumulateSquare(odd, e2);
    cv::max(energy, e2, energy);
  }
  auto t2 = Clock::now();
  out.timings_ms.emplace_back("gabor", Ms(t1, t2));

  // Threshold: above edge_threshold and near the strongest response within half a wavelength
  // above or below, so the ridges of neighbouring step edges stay apart for the thinning.
  cv::Mat local_max, binary, strong;
  const int reach = std::max(1, int(std::lround(o.gabor_wavelength / 2)));
  cv::dilate(energy, local_max,
             cv::getStructuringElement(cv::MORPH_RECT, cv::Size(1, 2 * reach + 1)));
  cv::compare(energy, local_max * (o.local_max_ratio * o.local_max_ratio), binary, cv::CMP_GE);
  cv::compare(energy, o.edge_threshold * o.edge_threshold, strong, cv::CMP_GT);
  binary &= strong;
  cv::ximgproc::thinning(binary, out.edges, cv::ximgproc::THINNING_ZHANGSUEN);
  auto t3 = Clock::now();
  out.timings_ms.emplace_back("threshold_thinning", Ms(t2, t3));

  std::vector<cv::Vec4i> segments;
  cv::HoughLinesP(out.edges, segments, 1, std::numbers::pi / 180, o.hough_votes, o.min_line_length,
                  o.max_line_gap);
  for (const auto& s : segments) {
    cv::Point2f a(float((s[0] + 0.5) * scale), float((s[1] + 0.5) * scale)),
        b(float((s[2] + 0.5) * scale), float((s[3] + 0.5) * scale));
    if (a.x > b.x) std::swap(a, b);
    EdgeLine l{a, b};
    if (std::abs(l.angle()) <= o.max_line_tilt) out.lines.push_back(l);
  }
  out.lines = MergeCollinear(std::move(out.lines), o.parallel_tolerance, 2.0 * scale,
                             3.0 * o.max_line_gap * scale);
  auto t4 = Clock::now();
  out.timings_ms.emplace_back("hough", Ms(t3, t4));

  out.group = FindChirpGroup(out.lines, image.rows, o);
  out.timings_ms.emplace_back("chirp", Ms(t4, Clock::now()));
  return out;
}

}  // namespace etasim
