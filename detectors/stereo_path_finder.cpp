#include "detectors/stereo_path_finder.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "detectors/seed003_matcher.h"
#include "detectors/stage_timer.h"
#include "detectors/stereo_matcher.h"
#include "detectors/stereo_rectifier.h"
#include "scenes/input_error.h"

namespace etasim {
namespace {

cv::Rect Scaled(const cv::Size& s, int r0, int r1, int c0, int c1) {
  const double sx = s.width / 640.0, sy = s.height / 480.0;
  const int x0 = int(std::lround(c0 * sx)), x1 = int(std::lround(c1 * sx));
  const int y0 = int(std::lround(r0 * sy)), y1 = int(std::lround(r1 * sy));
  return cv::Rect(x0, y0, std::max(1, x1 - x0), std::max(1, y1 - y0)) & cv::Rect({0, 0}, s);
}

double DistanceOf(int mode, double focal_baseline, const StereoPathFinderOptions& o) {
  const double d = mode * o.max_disparity / 255.0;
  return d > 0 ? focal_baseline / d : std::numeric_limits<double>::infinity();
}

std::vector<std::pair<std::string, std::string>> NamedChoices(
    const std::vector<std::string>& names) {
  std::vector<std::pair<std::string, std::string>> c;
  for (const auto& n : names) c.emplace_back(n, n);
  return c;
}

}  // namespace

const OptionTable<StereoPathFinderOptions>& StereoPathFinderOptions::Table() {
  using O = StereoPathFinderOptions;
  const Range level = Range::Between(0, 255), row = Range::Between(0, 480),
              col = Range::Between(0, 640);
  static const auto t =
      OptionTable<O>()
          .Number("max_disparity", &O::max_disparity, "px", {0, 1000, true},
                  "disparity of level 255")
          .Choice<std::string>("matcher", &O::matcher, NamedChoices(StereoMatcherNames()),
                               "disparity matcher (seed 003's own, or OpenCV's SGBM / BM)")
          .Integer("blocked_mode", &O::blocked_mode, "levels", level,
                   "blocked when the smallest mode exceeds this")
          .Integer("head_mode", &O::head_mode, "levels", level,
                   "head alert when the head window's mode exceeds this")
          .Integer("head_row_begin", &O::head_row_begin, "px", row,
                   "head window: first row (at 480 high)")
          .Integer("head_row_end", &O::head_row_end, "px", row, "head window: end row, exclusive")
          .Integer("head_col_begin", &O::head_col_begin, "px", col,
                   "head window: first column (at 640 wide)")
          .Integer("head_col_end", &O::head_col_end, "px", col,
                   "head window: end column, exclusive")
          .Integer("region_row_begin", &O::region_row_begin, "px", row,
                   "regions: first row (at 480 high)")
          .Integer("region_row_end", &O::region_row_end, "px", row, "regions: end row, exclusive")
          .Section<WarningOptions>("warning", &O::warning, WarningOptions::Table(),
                                   "quantisation of the warning")
          .Rule([](const O& o) {
            return Need(o.head_row_end > o.head_row_begin, "head_row_end", o.head_row_end,
                        "> head_row_begin = " + FormatValue(o.head_row_begin));
          })
          .Rule([](const O& o) {
            return Need(o.head_col_end > o.head_col_begin, "head_col_end", o.head_col_end,
                        "> head_col_begin = " + FormatValue(o.head_col_begin));
          })
          .Rule([](const O& o) {
            return Need(o.region_row_end > o.region_row_begin, "region_row_end", o.region_row_end,
                        "> region_row_begin = " + FormatValue(o.region_row_begin));
          });
  return t;
}

int ModeOf(const cv::Mat& img, const cv::Rect& r) {
  std::array<int, 256> h{};
  for (int v = r.y; v < r.y + r.height; ++v) {
    const uint8_t* p = img.ptr<uint8_t>(v);
    for (int u = r.x; u < r.x + r.width; ++u) ++h[p[u]];
  }
  return int(std::max_element(h.begin(), h.end()) -
             h.begin());  // the first maximum: the smaller value
}

PathDecision DecidePath(const cv::Mat& disp, const StereoPathFinderOptions& o) {
  if (disp.type() != CV_8UC1 || disp.empty())
    throw std::invalid_argument("stereo_path_finder: the disparity map must be 8-bit");
  PathDecision p;
  const cv::Size s = disp.size();
  // Table 2: the three regions, the mode of each, the smallest.
  for (int k = 0; k < 3; ++k) {
    p.regions[size_t(k)] =
        Scaled(s, o.region_row_begin, o.region_row_end, k * 640 / 3, (k + 1) * 640 / 3);
    p.modes[size_t(k)] = ModeOf(disp, p.regions[size_t(k)]);
  }
  const int lowest = *std::min_element(p.modes.begin(), p.modes.end());
  using A = PathDecision::Action;
  p.action = lowest > o.blocked_mode ? A::kBlocked
             : p.modes[1] == lowest  ? A::kStraight
             : p.modes[0] == lowest  ? A::kLeft
                                     : A::kRight;
  // Table 3: the head window.
  p.head_window = Scaled(s, o.head_row_begin, o.head_row_end, o.head_col_begin, o.head_col_end);
  p.head_mode = ModeOf(disp, p.head_window);
  p.head_alert = p.head_mode > o.head_mode;
  return p;
}

Detections PathDetections(const PathDecision& p, const cv::Mat& disp, double fb,
                          const StereoPathFinderOptions& o) {
  Detections d;
  using A = PathDecision::Action;
  using D = Warning::Direction;
  Warning& w = d.warning;
  // The warned region as an obstacle: its pixels near its mode (for the evaluator's match).
  auto obstacle = [&](const cv::Rect& r, int mode, D dir) {
    DetectedObstacle ob;
    ob.distance = DistanceOf(mode, fb, o);
    ob.bearing = dir == D::kLeft ? -0.5 : dir == D::kRight ? 0.5 : 0.0;  // rad: the region's side
    ob.rect = r;
    ob.mask = cv::Mat::zeros(disp.size(), CV_8U);
    cv::Mat roi = disp(r), near;
    cv::inRange(roi, cv::Scalar(std::max(0, mode - 10)), cv::Scalar(std::min(255, mode + 10)),
                near);
    near.copyTo(ob.mask(r));
    ob.points = cv::countNonZero(near);
    d.obstacles.push_back(ob);
    w.cls = Warning::Class::kStationary, w.direction = dir, w.distance = ob.distance;
  };
  if (p.action == A::kBlocked) {
    const int lowest = *std::min_element(p.modes.begin(), p.modes.end());
    d.blocked_at = DistanceOf(lowest, fb, o);
    w.cls = Warning::Class::kBlocked, w.direction = D::kFront, w.distance = *d.blocked_at;
  } else if (p.head_alert) {
    obstacle(p.head_window, p.head_mode, D::kFront);
    w.head_height = true;
    d.obstacles.back().bottom_height = o.warning.head_height_min;
  } else if (p.action == A::kLeft) {  // away from the nearer of the centre and the right
    const size_t k = p.modes[1] >= p.modes[2] ? 1 : 2;
    obstacle(p.regions[k], p.modes[k], D::kRight);
  } else if (p.action == A::kRight) {
    const size_t k = p.modes[1] >= p.modes[0] ? 1 : 0;
    obstacle(p.regions[k], p.modes[k], D::kLeft);
  }
  if (w.cls != Warning::Class::kNone) {
    if (!std::isfinite(w.distance)) w.distance = o.warning.far_max;
    w.level = o.warning.LevelOf(w.distance);
  }
  return d;
}

StereoPathFinder::StereoPathFinder(StereoPathFinderOptions options, Matcher matcher,
                                   std::shared_ptr<const StereoRectifier> rectifier)
    : options_(std::move(options)), matcher_(std::move(matcher)), rectifier_(std::move(rectifier)) {
  options_.Validate();
}

std::unique_ptr<Detector> StereoPathFinder::Make(YamlMap* m, const DeviceMounting& mount) {
  StereoPathFinderOptions o;
  if (m) StereoPathFinderOptions::Table().Read(*m, o);
  StereoMatcherOptions mo;
  mo.max_disparity = int(std::lround(o.max_disparity));
  std::shared_ptr<StereoMatcher> matcher = MakeStereoMatcher(o.matcher, mo);
  return std::make_unique<StereoPathFinder>(
      o,
      [matcher, mo](const cv::Mat& l, const cv::Mat& r) {
        return ScaleDisparity255(matcher->Match(l, r), mo.max_disparity);
      },
      mount.stereo_rectifier);
}

Detections StereoPathFinder::Detect(const SensorFrame& f) {
  if (f.left.empty() || f.right.empty() || f.left.type() != CV_8UC1 ||
      f.left.size() != f.right.size() || f.right.type() != CV_8UC1)
    throw std::invalid_argument("stereo_path_finder: needs an 8-bit grey stereo pair of one size");
  if (f.stereo_raw && !rectifier_)
    ThrowInputError(
        "stereo_path_finder", 0, "",
        "the stereo pair is raw (not rectified) and the device has no stereo "
        "calibration (allowed: a rectified pair, or a calibration: detect --calib FILE)");
  Detections d0;
  StageTimer timer(d0);
  const cv::Mat *left = &f.left, *right = &f.right;
  double focal_baseline = f.intrinsics.fx * f.stereo_baseline;
  cv::Mat left_rect, right_rect;
  if (f.stereo_raw) {
    // Seed 003 §IV: the calibration's rectification before matching; the rectified images have
    // the calibration's focal length and baseline.
    rectifier_->Rectify(f.left, f.right, &left_rect, &right_rect);
    left = &left_rect, right = &right_rect;
    focal_baseline = rectifier_->focal() * rectifier_->baseline();
    timer.Lap("rectify");
  }
  const cv::Mat disp = matcher_(*left, *right);
  timer.Lap("disparity");
  const PathDecision p = DecidePath(disp, options_);
  timer.Lap("decision");
  Detections d = PathDetections(p, disp, focal_baseline, options_);
  timer.Lap("warning");
  timer.Finish();
  d.timestamp = f.timestamp;
  d.timings_ms = std::move(d0.timings_ms), d.total_ms = d0.total_ms;
  d.up_C = Eigen::Vector3f(0, -1, 0);
  return d;
}

}  // namespace etasim
