#include "detectors/seed003_matcher.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <opencv2/core/hal/intrin.hpp>
#include <opencv2/imgproc.hpp>
#include <vector>

namespace etasim {
namespace {

constexpr float kNone = std::numeric_limits<float>::quiet_NaN();

// Costs are kept for candidates in reversed order, t = D - d with D = count - 1 >= max_disparity,
// so that for a left pixel at column x the right pixels of t = 0..count-1 are the contiguous
// columns x - D .. x of the right image (padded by D columns on the left): one vector load per
// 16 candidates. count is a multiple of 16 (OpenCvDisparityCount).
//
// The SAD of a window is the sum of its columns' vertical SADs (over the window's rows), and
// neighbouring edge pixels share them: a column's vertical SADs are computed once per row, and
// updated from an earlier row by adding the rows that enter and removing those that leave when
// that is cheaper; an edge pixel's window sum is likewise updated from the previous edge pixel's
// of the row when it is near. The sums are exact integers, so every path gives the same SADs.
// OpenCV's 16-bit + and - saturate; neither does here: a column's SAD is at most 15 * 255 and a
// window's 15 * 15 * 255 < 65536, updates remove what leaves (part of the sum) before they add
// what enters.

// out[t] += (or -=) |left(y, x) - right(y, x + t - D)| for t = 0..count-1.
template <bool kAdd>
void AddRow(const uint8_t* left_row, const uint8_t* padded_right_row, int x, int count,
            uint16_t* out) {
  const cv::v_uint8x16 l = cv::v_setall_u8(left_row[x]);
  for (int t = 0; t < count; t += 16) {
    cv::v_uint16x8 a, b;
    cv::v_expand(cv::v_absdiff(l, cv::v_load(padded_right_row + x + t)), a, b);
    if constexpr (kAdd) {
      cv::v_store(out + t, cv::v_load(out + t) + a);
      cv::v_store(out + t + 8, cv::v_load(out + t + 8) + b);
    } else {
      cv::v_store(out + t, cv::v_load(out + t) - a);
      cv::v_store(out + t + 8, cv::v_load(out + t + 8) - b);
    }
  }
}

// The vertical SADs of column x over rows y - half .. y + half.
void ColumnCost(const cv::Mat& left, const cv::Mat& padded_right, int y, int half, int x, int count,
                uint16_t* out) {
  for (int t = 0; t < count; t += 16) {
    cv::v_uint16x8 lo = cv::v_setzero_u16(), hi = cv::v_setzero_u16();
    for (int dy = -half; dy <= half; ++dy) {
      const cv::v_uint8x16 l = cv::v_setall_u8(left.ptr<uint8_t>(y + dy)[x]);
      const cv::v_uint8x16 r = cv::v_load(padded_right.ptr<uint8_t>(y + dy) + x + t);
      cv::v_uint16x8 a, b;
      cv::v_expand(cv::v_absdiff(l, r), a, b);
      lo += a;
      hi += b;
    }
    cv::v_store(out + t, lo);
    cv::v_store(out + t + 8, hi);
  }
}

// sum[t] += (or -=) column[c][t] for c in [c0, c1).
template <bool kAdd>
void AddColumns(const uint16_t* columns, int c0, int c1, int count, uint16_t* sum) {
  for (int t = 0; t < count; t += 8) {
    cv::v_uint16x8 s = cv::v_load(sum + t);
    for (int c = c0; c < c1; ++c) {
      const cv::v_uint16x8 v = cv::v_load(columns + size_t(c) * count + t);
      if constexpr (kAdd)
        s += v;
      else
        s -= v;
    }
    cv::v_store(sum + t, s);
  }
}

// The t in [t_lo, count) of the smallest sum, the largest t (smallest d = D - t) of a tie: the
// minimum over whole vectors (lanes below t_lo masked to 0xFFFF), then the highest lane that
// holds it, searched from the top.
int WinnerTakesAll(const uint16_t* sum, int t_lo, int count) {
  alignas(16) static const uint16_t kBelow[8][8] = {
      {0, 0, 0, 0, 0, 0, 0, 0},
      {0xFFFF, 0, 0, 0, 0, 0, 0, 0},
      {0xFFFF, 0xFFFF, 0, 0, 0, 0, 0, 0},
      {0xFFFF, 0xFFFF, 0xFFFF, 0, 0, 0, 0, 0},
      {0xFFFF, 0xFFFF, 0xFFFF, 0xFFFF, 0, 0, 0, 0},
      {0xFFFF, 0xFFFF, 0xFFFF, 0xFFFF, 0xFFFF, 0, 0, 0},
      {0xFFFF, 0xFFFF, 0xFFFF, 0xFFFF, 0xFFFF, 0xFFFF, 0, 0},
      {0xFFFF, 0xFFFF, 0xFFFF, 0xFFFF, 0xFFFF, 0xFFFF, 0xFFFF, 0}};
  const int first = t_lo & ~7;
  cv::v_uint16x8 m = cv::v_load(sum + first) | cv::v_load(kBelow[t_lo - first]);
  for (int t = first + 8; t < count; t += 8) m = cv::v_min(m, cv::v_load(sum + t));
  const cv::v_uint16x8 best = cv::v_setall_u16(cv::v_reduce_min(m));
  for (int t = count - 8;; t -= 8) {
    int lanes = cv::v_signmask(cv::v_load(sum + t) == best);
    if (t < t_lo) lanes &= ~((1 << (t_lo - t)) - 1);
    if (lanes) return t + 31 - __builtin_clz(unsigned(lanes));
  }
}

// Stages 2 and 3 (seed 003 §IV c-d).
void Filter(const cv::Mat& grey, const StereoMatcherOptions& o, cv::Mat& filtered) {
  cv::bilateralFilter(grey, filtered, o.bilateral_diameter, o.bilateral_sigma_color,
                      o.bilateral_sigma_space);
}
void Edges(const cv::Mat& filtered, const StereoMatcherOptions& o, cv::Mat& edges) {
  cv::Canny(filtered, edges, o.canny_low, o.canny_high, 3);
}

}  // namespace

Seed003Matcher::Seed003Matcher(const StereoMatcherOptions& options) : o_(options) {
  o_.Validate();
}

cv::Mat Seed003Edges(const cv::Mat& grey, const StereoMatcherOptions& o) {
  cv::Mat filtered, edges;
  Filter(grey, o, filtered);
  Edges(filtered, o, edges);
  return edges;
}

cv::Mat Seed003Matcher::MatchEdges(const cv::Mat& left, const cv::Mat& right) {
  CheckStereoPair(left, right);
  Filter(left, o_, left_f_);
  Filter(right, o_, right_f_);
  Edges(left_f_, o_, edges_);

  const int W = left.cols, H = left.rows, half = o_.block_size / 2;
  const int count = OpenCvDisparityCount(o_.max_disparity), D = count - 1;
  // Padding on the left only: the largest right column read is x + t - D <= x.
  cv::copyMakeBorder(right_f_, padded_, 0, 0, D, 0, cv::BORDER_REPLICATE);
  cv::Mat out(H, W, CV_32F, cv::Scalar(kNone));
  std::vector<uint16_t> column_cost(size_t(W) * count), sum(count);
  std::vector<int> column_row(W, -1 - H), xs;  // the row each column's costs are for
  xs.reserve(W);
  for (int y = half; y < H - half; ++y) {
    const uint8_t* e = edges_.ptr<uint8_t>(y);
    xs.clear();
    for (int x = half; x < W - half; ++x)
      if (e[x]) xs.push_back(x);
    if (xs.empty()) continue;
    float* row = out.ptr<float>(y);
    int prev = -W;
    for (const int x : xs) {
      for (int c = x - half; c <= x + half; ++c) {
        const int k = y - column_row[c];  // rows since this column's costs were computed
        uint16_t* col = &column_cost[size_t(c) * count];
        if (k == 0) continue;
        if (k <= half) {  // 2k row updates instead of 2 half + 1 rows
          for (int r = column_row[c] + 1; r <= y; ++r) {
            AddRow<false>(left_f_.ptr<uint8_t>(r - half - 1), padded_.ptr<uint8_t>(r - half - 1), c,
                          count, col);
            AddRow<true>(left_f_.ptr<uint8_t>(r + half), padded_.ptr<uint8_t>(r + half), c, count,
                         col);
          }
        } else {
          ColumnCost(left_f_, padded_, y, half, c, count, col);
        }
        column_row[c] = y;
      }
      const int step = x - prev;
      if (step <= half) {  // slide the previous window: 2 step columns instead of 2 half + 1
        AddColumns<false>(column_cost.data(), prev - half, x - half, count, sum.data());
        AddColumns<true>(column_cost.data(), prev + half + 1, x + half + 1, count, sum.data());
      } else {
        std::fill(sum.begin(), sum.end(), uint16_t(0));
        AddColumns<true>(column_cost.data(), x - half, x + half + 1, count, sum.data());
      }
      prev = x;
      // Winner takes all over the candidates whose window lies inside the right image; the
      // first (smallest) d wins a tie.
      row[x] =
          float(D - WinnerTakesAll(sum.data(), D - std::min(o_.max_disparity, x - half), count));
    }
  }
  return out;
}

cv::Mat Seed003Matcher::Match(const cv::Mat& left, const cv::Mat& right) {
  cv::Mat sparse = MatchEdges(left, right);
  return FillDisparityBicubic(sparse, o_.fill_cell, o_.max_disparity);
}

cv::Mat FillDisparityBicubic(const cv::Mat& sparse, int cell, int max_disparity) {
  CV_Assert(sparse.type() == CV_32FC1 && cell >= 1);
  const int W = sparse.cols, H = sparse.rows;
  const int gw = (W + cell - 1) / cell, gh = (H + cell - 1) / cell;
  // Bucket the estimates by cell (counting sort), then each cell's median.
  std::vector<int> start(size_t(gw) * gh + 1, 0);
  for (int y = 0; y < H; ++y) {
    const float* s = sparse.ptr<float>(y);
    for (int x = 0; x < W; ++x)
      if (!std::isnan(s[x])) ++start[size_t(y / cell) * gw + x / cell + 1];
  }
  for (size_t i = 1; i < start.size(); ++i) start[i] += start[i - 1];
  if (start.back() == 0) return cv::Mat(H, W, CV_32F, cv::Scalar(kNone));
  std::vector<float> values(size_t(start.back()));
  std::vector<int> next(start.begin(), start.end() - 1);
  for (int y = 0; y < H; ++y) {
    const float* s = sparse.ptr<float>(y);
    for (int x = 0; x < W; ++x)
      if (!std::isnan(s[x])) values[size_t(next[size_t(y / cell) * gw + x / cell]++)] = s[x];
  }
  cv::Mat grid(gh, gw, CV_32F, cv::Scalar(kNone));
  for (int i = 0; i < gw * gh; ++i) {
    const int n = start[i + 1] - start[i];
    if (n == 0) continue;
    float* b = values.data() + start[i];
    std::nth_element(b, b + n / 2, b + n);
    grid.at<float>(i / gw, i % gw) = b[n / 2];
  }
  // Empty cells take the mean of their filled 8-neighbours, one ring per pass: a cell far from
  // any edge gets the disparity of the nearest filled cells, not a guess from across the image.
  for (bool changed = true; changed;) {
    changed = false;
    cv::Mat prev = grid.clone();
    for (int gy = 0; gy < gh; ++gy)
      for (int gx = 0; gx < gw; ++gx) {
        if (!std::isnan(prev.at<float>(gy, gx))) continue;
        float total = 0;
        int n = 0;
        for (int j = std::max(0, gy - 1); j <= std::min(gh - 1, gy + 1); ++j)
          for (int i = std::max(0, gx - 1); i <= std::min(gw - 1, gx + 1); ++i) {
            const float v = prev.at<float>(j, i);
            if (!std::isnan(v)) total += v, ++n;
          }
        if (n > 0) grid.at<float>(gy, gx) = total / float(n), changed = true;
      }
  }
  cv::Mat up;
  cv::resize(grid, up, cv::Size(gw * cell, gh * cell), 0, 0, cv::INTER_CUBIC);
  cv::Mat dense = up(cv::Rect(0, 0, W, H)).clone();
  for (int y = 0; y < H; ++y) {
    const float* s = sparse.ptr<float>(y);
    float* d = dense.ptr<float>(y);
    for (int x = 0; x < W; ++x)
      d[x] = std::isnan(s[x]) ? std::clamp(d[x], 0.0f, float(max_disparity)) : s[x];
  }
  return dense;
}

cv::Mat ScaleDisparity255(const cv::Mat& disparity, int max_disparity) {
  CV_Assert(disparity.type() == CV_32FC1 && max_disparity > 0);
  cv::Mat out(disparity.size(), CV_8U);
  const float k = 255.0f / float(max_disparity);
  for (int y = 0; y < disparity.rows; ++y) {
    const float* s = disparity.ptr<float>(y);
    uint8_t* o = out.ptr<uint8_t>(y);
    for (int x = 0; x < disparity.cols; ++x)
      o[x] = std::isnan(s[x]) ? 0 : uint8_t(std::clamp(std::lround(s[x] * k), 0L, 255L));
  }
  return out;
}

}  // namespace etasim
