// The stereo matchers (bm, sgbm, seed 003's edge matcher) on synthetic pairs of known disparity,
// the fill and 0..255 scale of seed 003, the disparity metrics, and a real Middlebury pair.
#include "detectors/stereo_matcher.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "detectors/disparity_metrics.h"
#include "detectors/seed003_matcher.h"
#include "test_support.h"

namespace etasim {
namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr int kW = 640, kH = 480;
constexpr int kPad = 128;  // texture columns left of the image, for the left view's shift

// Smoothed uniform noise stretched to 0..255: texture at every pixel, at a scale a 9x9 window
// resolves.
cv::Mat RandomTexture(int w, int h, uint64_t seed) {
  cv::Mat n(h, w, CV_32F), out;
  cv::RNG rng(seed);
  rng.fill(n, cv::RNG::UNIFORM, 0.0, 1.0);
  cv::GaussianBlur(n, n, cv::Size(0, 0), 1.5);
  cv::normalize(n, n, 0, 255, cv::NORM_MINMAX);
  n.convertTo(out, CV_8U);
  return out;
}

// A rectified pair of `texture` (kPad columns wider than the views) with disparity d(y): the
// right view is the texture, the left the texture shifted right by d(y), so left(x) = right(x - d).
struct Pair {
  cv::Mat left, right, truth;  // truth: CV_32F, d at every pixel
};
Pair ShiftedPair(const cv::Mat& texture, const std::function<double(int)>& d_of_row) {
  Pair p;
  p.right = texture(cv::Rect(kPad, 0, kW, kH)).clone();
  cv::Mat map_x(kH, kW, CV_32F), map_y(kH, kW, CV_32F);
  p.truth.create(kH, kW, CV_32F);
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      map_x.at<float>(y, x) = float(kPad + x - d_of_row(y));
      map_y.at<float>(y, x) = float(y);
      p.truth.at<float>(y, x) = float(d_of_row(y));
    }
  cv::remap(texture, p.left, map_x, map_y, cv::INTER_LINEAR);
  return p;
}

// The pixels every matcher can answer: the window and all 0..111 candidates inside both views.
cv::Rect Interior() {
  return cv::Rect(120, 8, kW - 128, kH - 16);
}

// Fraction of the interior within `tol` px of the truth (no estimate counts as wrong).
double FractionWithin(const cv::Mat& d, const cv::Mat& truth, double tol) {
  const cv::Rect r = Interior();
  int ok = 0;
  for (int y = r.y; y < r.y + r.height; ++y)
    for (int x = r.x; x < r.x + r.width; ++x) {
      const float v = d.at<float>(y, x);
      ok += !std::isnan(v) && std::abs(v - truth.at<float>(y, x)) <= tol;
    }
  return double(ok) / r.area();
}

double ValidFraction(const cv::Mat& d) {
  int n = 0;
  for (int y = 0; y < d.rows; ++y)
    for (int x = 0; x < d.cols; ++x) n += !std::isnan(d.at<float>(y, x));
  return double(n) / double(d.total());
}

TEST(StereoMatcher, RegistryNamesAndRefusesUnknownOnes) {
  EXPECT_EQ(StereoMatcherNames(), (std::vector<std::string>{"seed003", "sgbm", "bm"}));
  for (const auto& n : StereoMatcherNames()) EXPECT_EQ(MakeStereoMatcher(n)->name(), n);
  const std::string msg = InputErrorOf([] { (void)MakeStereoMatcher("census"); });
  EXPECT_TRUE(
      Contains(msg, "--matcher: 'census' is not a stereo matcher (allowed: seed003, sgbm, bm)"));
  StereoMatcherOptions o;
  o.block_size = 8;
  EXPECT_TRUE(
      Contains(InputErrorOf([&] { (void)MakeStereoMatcher("bm", o); }), "block_size: 8 is even"));
  o.block_size = 9;
  o.max_disparity = 0;
  EXPECT_TRUE(Contains(InputErrorOf([&] { (void)MakeStereoMatcher("sgbm", o); }),
                       "max_disparity: 0 is out of range"));
}

TEST(StereoMatcher, RefusesColourAndMismatchedPairs) {
  const cv::Mat grey(48, 64, CV_8U, cv::Scalar(0)), colour(48, 64, CV_8UC3), small(40, 64, CV_8U);
  for (const auto& n : StereoMatcherNames()) {
    auto m = MakeStereoMatcher(n);
    EXPECT_THROW((void)m->Match(grey, colour), std::invalid_argument) << n;
    EXPECT_THROW((void)m->Match(grey, small), std::invalid_argument) << n;
  }
}

TEST(StereoMatcher, EveryMatcherRecoversAConstantShift) {
  const Pair p = ShiftedPair(RandomTexture(kW + kPad, kH, 1), [](int) { return 37.0; });
  for (const auto& n : StereoMatcherNames()) {
    const cv::Mat d = MakeStereoMatcher(n)->Match(p.left, p.right);
    ASSERT_EQ(d.type(), CV_32FC1);
    ASSERT_EQ(d.size(), p.left.size());
    EXPECT_GE(FractionWithin(d, p.truth, 1.0), 0.9) << n;
  }
}

// A slanted plane (disparity growing down the image, as a floor's does) with fractional values.
TEST(StereoMatcher, EveryMatcherRecoversAPlanarDisparity) {
  const Pair p =
      ShiftedPair(RandomTexture(kW + kPad, kH, 2), [](int y) { return 15.0 + 70.0 * y / kH; });
  for (const auto& n : StereoMatcherNames()) {
    const cv::Mat d = MakeStereoMatcher(n)->Match(p.left, p.right);
    EXPECT_GE(FractionWithin(d, p.truth, 1.0), 0.9) << n;
  }
}

// Disparities beyond max_disparity are not searched: a shift of 60 px with max 40 is not found.
TEST(StereoMatcher, SearchesOnlyUpToMaxDisparity) {
  const Pair p = ShiftedPair(RandomTexture(kW + kPad, kH, 3), [](int) { return 60.0; });
  StereoMatcherOptions o;
  o.max_disparity = 40;
  for (const auto& n : StereoMatcherNames()) {
    const cv::Mat d = MakeStereoMatcher(n, o)->Match(p.left, p.right);
    EXPECT_LT(FractionWithin(d, p.truth, 1.0), 0.01) << n;
    double lo, hi;
    cv::Mat valid = d == d;  // NaN != NaN
    cv::minMaxLoc(d, &lo, &hi, nullptr, nullptr, valid);
    if (cv::countNonZero(valid) > 0) {
      EXPECT_LE(hi, 40.0) << n;
    }
  }
}

// Passive stereo fails on a texture-less wall: a smooth vertical shading with faint sensor noise
// gives OpenCV's matchers mostly no estimate, and seed 003 no edge at all.
TEST(StereoMatcher, TexturelessPairGivesMostlyNoEstimate) {
  cv::Mat wall(kH, kW + kPad, CV_8U);
  for (int y = 0; y < kH; ++y) wall.row(y).setTo(100.0 + 40.0 * y / kH);
  Pair p = ShiftedPair(wall, [](int) { return 30.0; });
  cv::RNG rng(4);
  for (cv::Mat* view : {&p.left, &p.right}) {  // each camera's own noise
    cv::Mat noise(kH, kW, CV_32F), noisy;
    rng.fill(noise, cv::RNG::NORMAL, 0.0, 0.7);
    view->convertTo(noisy, CV_32F);
    noisy += noise;
    noisy.convertTo(*view, CV_8U);
  }
  for (const char* n : {"bm", "sgbm"})
    EXPECT_LT(ValidFraction(MakeStereoMatcher(n)->Match(p.left, p.right)), 0.2) << n;
  Seed003Matcher seed({});
  EXPECT_EQ(cv::countNonZero(Seed003Edges(p.left, {})), 0);
  EXPECT_EQ(ValidFraction(seed.Match(p.left, p.right)), 0.0);
}

// Before the fill, seed 003 answers at the left image's Canny edges and nowhere else, and there
// it is right: the fill only spreads what the edges found.
TEST(Seed003Matcher, EstimatesOnlyOnEdgesBeforeTheFill) {
  // Texture on a few blobs only, so that edges are a small part of the image.
  cv::Mat tex = RandomTexture(kW + kPad, kH, 5), mask(kH, kW + kPad, CV_8U, cv::Scalar(0));
  for (int i = 0; i < 6; ++i)
    cv::circle(mask, cv::Point(200 + 90 * i, 120 + 40 * (i % 3)), 30, 255, -1);
  cv::Mat blobs(kH, kW + kPad, CV_8U, cv::Scalar(128));
  tex.copyTo(blobs, mask);
  const Pair p = ShiftedPair(blobs, [](int) { return 25.0; });
  Seed003Matcher m({});
  const cv::Mat sparse = m.MatchEdges(p.left, p.right);
  const cv::Mat edges = Seed003Edges(p.left, {});
  EXPECT_EQ(cv::countNonZero(edges != m.edges()), 0) << "edges() is the left image's edge map";
  int on_edges = 0, off_edges = 0, right = 0;
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      const float v = sparse.at<float>(y, x);
      if (std::isnan(v)) continue;
      (edges.at<uint8_t>(y, x) ? on_edges : off_edges)++;
      right += std::abs(v - 25.0f) <= 1.0f;
    }
  EXPECT_EQ(off_edges, 0);
  EXPECT_GT(on_edges, 0.9 * cv::countNonZero(edges(Interior())));
  EXPECT_LT(on_edges, 0.3 * kW * kH) << "edges are a small part of this image";
  EXPECT_GT(right, 0.9 * on_edges);
  // The fill is dense and keeps the edge values.
  const cv::Mat dense = m.Match(p.left, p.right);
  EXPECT_EQ(ValidFraction(dense), 1.0);
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x)
      if (!std::isnan(sparse.at<float>(y, x))) {
        ASSERT_EQ(dense.at<float>(y, x), sparse.at<float>(y, x));
      }
}

// The matcher's incremental SADs (columns reused across rows, windows slid along a row) against
// the SAD of eq. 1 written out, window by window, at every edge pixel: the same winner, for the
// seed's 9x9 and the largest window (15x15, where 16-bit sums come closest to overflowing).
TEST(Seed003Matcher, IncrementalSadsEqualTheDirectSum) {
  const cv::Mat tex = RandomTexture(200 + kPad, 120, 6);
  cv::Mat left, right = tex(cv::Rect(kPad, 0, 200, 120)).clone();
  cv::Mat map_x(120, 200, CV_32F), map_y(120, 200, CV_32F);
  for (int y = 0; y < 120; ++y)
    for (int x = 0; x < 200; ++x)
      map_x.at<float>(y, x) = float(kPad + x - 12 - 10.0 * std::sin(x / 20.0) - y / 10.0),
                         map_y.at<float>(y, x) = float(y);
  cv::remap(tex, left, map_x, map_y, cv::INTER_LINEAR);
  for (const int block : {9, 15}) {
    StereoMatcherOptions o;
    o.block_size = block;
    o.max_disparity = 40;
    Seed003Matcher m(o);
    const cv::Mat sparse = m.MatchEdges(left, right);
    cv::Mat lf, rf;
    cv::bilateralFilter(left, lf, o.bilateral_diameter, o.bilateral_sigma_color,
                        o.bilateral_sigma_space);
    cv::bilateralFilter(right, rf, o.bilateral_diameter, o.bilateral_sigma_color,
                        o.bilateral_sigma_space);
    const int h = block / 2;
    int checked = 0;
    for (int y = h; y < 120 - h; ++y)
      for (int x = h; x < 200 - h; ++x) {
        if (!m.edges().at<uint8_t>(y, x)) continue;
        int best = INT32_MAX, best_d = -1;
        for (int d = 0; d <= std::min(o.max_disparity, x - h); ++d) {
          int sad = 0;
          for (int dy = -h; dy <= h; ++dy)
            for (int dx = -h; dx <= h; ++dx)
              sad += std::abs(int(lf.at<uint8_t>(y + dy, x + dx)) -
                              int(rf.at<uint8_t>(y + dy, x + dx - d)));
          if (sad < best) best = sad, best_d = d;
        }
        ASSERT_EQ(sparse.at<float>(y, x), float(best_d))
            << "block " << block << " at " << x << "," << y;
        ++checked;
      }
    EXPECT_GT(checked, 1000) << block;
  }
}

// The bicubic fill of a sparse planar field: cell medians, ring filling and INTER_CUBIC recover
// a plane between sparse samples, and an all-empty input stays empty.
TEST(Seed003Matcher, FillInterpolatesAPlaneFromSparseSamples) {
  cv::Mat sparse(120, 160, CV_32F, cv::Scalar(kNaN));
  for (int y = 0; y < 120; y += 5)
    for (int x = 0; x < 160; x += 7) sparse.at<float>(y, x) = float(10 + 0.2 * x + 0.1 * y);
  const cv::Mat dense = FillDisparityBicubic(sparse, 8, 110);
  for (int y = 8; y < 112; ++y)
    for (int x = 8; x < 152; ++x)
      ASSERT_NEAR(dense.at<float>(y, x), 10 + 0.2 * x + 0.1 * y, 1.0) << x << "," << y;
  EXPECT_EQ(ValidFraction(FillDisparityBicubic(cv::Mat(20, 20, CV_32F, cv::Scalar(kNaN)), 8, 110)),
            0.0);
}

TEST(Seed003Matcher, ScaleMapsMaxDisparityTo255) {
  cv::Mat d = (cv::Mat_<float>(1, 6) << 0.0f, 55.0f, 110.0f, 200.0f, -3.0f, kNaN);
  const cv::Mat s = ScaleDisparity255(d);
  ASSERT_EQ(s.type(), CV_8UC1);
  EXPECT_EQ(s.at<uint8_t>(0), 0);
  EXPECT_EQ(s.at<uint8_t>(1), 128);  // 55 * 255 / 110 = 127.5, rounded half away from zero
  EXPECT_EQ(s.at<uint8_t>(2), 255);
  EXPECT_EQ(s.at<uint8_t>(3), 255);
  EXPECT_EQ(s.at<uint8_t>(4), 0);
  EXPECT_EQ(s.at<uint8_t>(5), 0);
  EXPECT_EQ(ScaleDisparity255(d, 55).at<uint8_t>(1), 255);
}

TEST(DisparityMetrics, MatchesHandComputedValues) {
  // truth: 6 pixels with a value, 2 without; estimate misses one truth pixel.
  const cv::Mat truth = (cv::Mat_<float>(2, 4) << 10, 10, 10, 10, 20, 20, kNaN, kNaN);
  const cv::Mat est = (cv::Mat_<float>(2, 4) << 10, 11, 12.5, kNaN, 23, 20.5, 5, kNaN);
  const DisparityMetrics m = CompareDisparity(est, truth);
  EXPECT_EQ(m.truth_pixels, 6);
  EXPECT_EQ(m.both_pixels, 5);
  EXPECT_DOUBLE_EQ(m.coverage, 5.0 / 6.0);
  // errors 0, 1, 2.5, 3, 0.5: > 1 px: 2.5 and 3; > 2 px: the same two.
  EXPECT_DOUBLE_EQ(m.bad1, 2.0 / 5.0);
  EXPECT_DOUBLE_EQ(m.bad2, 2.0 / 5.0);
  EXPECT_DOUBLE_EQ(m.mean_abs_error_px, 7.0 / 5.0);
  const cv::Mat est2 = (cv::Mat_<float>(2, 4) << 11.5, 10, 10, 10, 20, 20, 0, 0);
  EXPECT_DOUBLE_EQ(CompareDisparity(est2, truth).bad1, 1.0 / 6.0);
  EXPECT_DOUBLE_EQ(CompareDisparity(est2, truth).bad2, 0.0);
  const DisparityMetrics none = CompareDisparity(cv::Mat(2, 4, CV_32F, cv::Scalar(kNaN)), truth);
  EXPECT_EQ(none.both_pixels, 0);
  EXPECT_EQ(none.coverage, 0.0);
  EXPECT_THROW((void)CompareDisparity(est, truth.colRange(0, 2)), std::invalid_argument);
}

// The Middlebury 2006 Aloe pair that opencv-doc ships (aloeL/R.jpg, aloeGT.png at full size,
// 1282x1110, GT value = disparity in px, 0 = unknown), at half size so its disparities fit in
// 0..110 as the seed's do: every matcher agrees with the truth on most pixels it answers.
TEST(StereoMatcher, RealAloePairAgreesWithTheTruth) {
  const std::string dir = "/usr/share/doc/opencv-doc/examples/data/";
  if (!std::filesystem::exists(dir + "aloeL.jpg")) GTEST_SKIP() << "opencv-doc is not installed";
  cv::Mat l = cv::imread(dir + "aloeL.jpg", cv::IMREAD_GRAYSCALE),
          r = cv::imread(dir + "aloeR.jpg", cv::IMREAD_GRAYSCALE);
  cv::Mat gt = cv::imread(dir + "aloeGT.png", cv::IMREAD_GRAYSCALE);
  ASSERT_FALSE(l.empty() || r.empty() || gt.empty());
  cv::resize(l, l, cv::Size(), 0.5, 0.5, cv::INTER_AREA);
  cv::resize(r, r, cv::Size(), 0.5, 0.5, cv::INTER_AREA);
  cv::Mat truth(l.size(), CV_32F);
  for (int y = 0; y < truth.rows; ++y)
    for (int x = 0; x < truth.cols; ++x) {
      const uint8_t v = gt.at<uint8_t>(2 * y, 2 * x);
      truth.at<float>(y, x) = v == 0 ? kNaN : v / 2.0f;
    }
  // Measured (half size, default options): bm covers 63 % with 1.6 % over 2 px, sgbm 73 % with
  // 5.9 %; seed 003's edges (13 % of the truth) 21 %, and its fill 38 % as it spreads them over
  // occlusions and depth edges (the seed has no left-right check). The bounds leave room.
  for (const char* n : {"bm", "sgbm"}) {
    const DisparityMetrics m = CompareDisparity(MakeStereoMatcher(n)->Match(l, r), truth);
    EXPECT_GT(m.coverage, 0.5) << n;
    EXPECT_LT(m.bad2, 0.1) << n;
  }
  Seed003Matcher seed({});
  const DisparityMetrics edges = CompareDisparity(seed.MatchEdges(l, r), truth);
  EXPECT_GT(edges.coverage, 0.08);
  EXPECT_LT(edges.bad2, 0.3);
  const DisparityMetrics dense = CompareDisparity(seed.Match(l, r), truth);
  EXPECT_EQ(dense.coverage, 1.0);
  EXPECT_LT(dense.bad2, 0.5);
}

}  // namespace
}  // namespace etasim
