#include "sim/cli/disparity_command.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <string>

#include "detectors/disparity_metrics.h"
#include "detectors/seed003_matcher.h"
#include "detectors/stereo_calibration.h"
#include "detectors/stereo_matcher.h"
#include "detectors/stereo_rectifier.h"
#include "scenes/input_error.h"
#include "sensors/image_file.h"
#include "sim/cli/cli_checks.h"
#include "sim/output/output_dir.h"
#include "sim/report/image_previews.h"
#include "sim/version.h"

namespace etasim {
namespace {

namespace fs = std::filesystem;

struct DisparityArgs {
  std::string left, right, matcher = "seed003", calib, truth, out;
  int max_disparity = StereoMatcherOptions{}.max_disparity;
  double truth_scale = 256.0;
  bool quiet = false;
};

// An image the user named, as OpenCV reads it; one line naming the file when it cannot be read
// (sensors/image_file.h).
cv::Mat ReadImage(const std::string& path, const char* what) {
  return ReadImageFile(path, cv::IMREAD_UNCHANGED, std::string("the ") + what);
}

// The 8-bit grey image of a grey, BGR or BGRA 8-bit file; others are refused (a 16-bit image
// has no agreed mapping to the 8-bit grey the matchers see).
cv::Mat ReadGrey(const std::string& path, const char* what) {
  const cv::Mat img = ReadImage(path, what);
  if (img.depth() != CV_8U || (img.channels() != 1 && img.channels() != 3 && img.channels() != 4))
    ThrowInputError(path, 0, "",
                    std::to_string(img.elemSize1() * 8) + "-bit " + std::to_string(img.channels()) +
                        "-channel image (allowed: 8-bit grey, colour or colour + alpha, the " +
                        what + ")");
  if (img.channels() == 1) return img;
  cv::Mat grey;
  cv::cvtColor(img, grey, img.channels() == 3 ? cv::COLOR_BGR2GRAY : cv::COLOR_BGRA2GRAY);
  return grey;
}

std::string SizeText(const cv::Size& s) {
  return std::to_string(s.width) + "x" + std::to_string(s.height);
}

// Truth PNG value / scale = disparity in px; 0 = no truth (NaN).
cv::Mat ReadTruth(const std::string& path, double scale, const cv::Size& size) {
  const cv::Mat img = ReadImage(path, "--truth disparity");
  if (img.channels() != 1 || (img.depth() != CV_8U && img.depth() != CV_16U))
    ThrowInputError(
        path, 0, "",
        std::to_string(img.elemSize1() * 8) + "-bit " + std::to_string(img.channels()) +
            "-channel image (allowed: an 8- or 16-bit 1-channel disparity PNG, --truth)");
  if (img.size() != size)
    ThrowInputError(path, 0, "",
                    SizeText(img.size()) + " pixels (allowed: " + SizeText(size) +
                        ", the left image's size, --truth)");
  cv::Mat v, truth;
  img.convertTo(v, CV_32F);
  truth = v / scale;
  truth.setTo(std::numeric_limits<float>::quiet_NaN(), v == 0);
  return truth;
}

// KITTI's disparity PNG: 16-bit, disparity * 256, 0 = none. A valid disparity under 1/256 px is
// written as 1 so that it is not read back as "none".
cv::Mat ToKittiPng(const cv::Mat& d) {
  cv::Mat out(d.size(), CV_16U);
  for (int y = 0; y < d.rows; ++y)
    for (int x = 0; x < d.cols; ++x) {
      const float v = d.at<float>(y, x);
      out.at<uint16_t>(y, x) =
          std::isnan(v) ? 0 : uint16_t(std::clamp(std::lround(double(v) * 256.0), 1L, 65535L));
    }
  return out;
}

void RunDisparity(const DisparityArgs& a) {
  StereoMatcherOptions opt;
  opt.max_disparity = a.max_disparity;
  auto matcher = MakeStereoMatcher(a.matcher, opt);  // a bad name is refused before any reading
  cv::Mat left = ReadGrey(a.left, "LEFT image");
  cv::Mat right = ReadGrey(a.right, "RIGHT image");
  if (right.size() != left.size())
    ThrowInputError(a.right, 0, "",
                    SizeText(right.size()) + " pixels (allowed: " + SizeText(left.size()) +
                        ", the LEFT image's size)");
  if (!a.calib.empty()) {  // rectified as seed 003 §IV does before matching
    const StereoCalibration calib = LoadStereoCalibration(a.calib);
    if (left.size() != calib.image_size)
      ThrowInputError(a.left, 0, "",
                      SizeText(left.size()) + " pixels (allowed: " + SizeText(calib.image_size) +
                          ", the image size of --calib " + a.calib + ")");
    cv::Mat l, r;
    RectifyStereoPair(calib, left, right, &l, &r);
    left = l, right = r;
  }
  if (left.cols <= opt.block_size || left.rows <= opt.block_size)
    ThrowInputError(a.left, 0, "",
                    SizeText(left.size()) + " pixels (allowed: larger than the " +
                        std::to_string(opt.block_size) + " px matching window)");
  cv::Mat truth;
  if (!a.truth.empty()) truth = ReadTruth(a.truth, a.truth_scale, left.size());
  OutputDir out(a.out);

  const auto t0 = std::chrono::steady_clock::now();
  const cv::Mat d = matcher->Match(left, right);
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  cv::imwrite(out.Path("disparity.png"), ToKittiPng(d));
  cv::imwrite(out.Path("disparity_255.png"), ScaleDisparity255(d, opt.max_disparity));
  cv::imwrite(out.Path("disparity_preview.png"), ColorizeDepth(d, 0.0, opt.max_disparity));
  if (!truth.empty()) {
    const DisparityMetrics m = CompareDisparity(d, truth);
    nlohmann::json j = m;
    j["matcher"] = a.matcher;
    j["left"] = a.left;
    j["right"] = a.right;
    j["calib"] = a.calib;
    j["truth"] = a.truth;
    j["truth_scale"] = a.truth_scale;
    j["max_disparity_px"] = opt.max_disparity;
    j["resolution"] = {left.cols, left.rows};
    j["match_ms"] = ms;
    j["etasim_version"] = kEtasimVersion;
    WriteFileAtomic(out.Path("metrics.json"), j.dump(2) + "\n");
    if (!a.quiet)
      std::printf(
          "%s: coverage %.1f %%, bad 1 px %.1f %%, bad 2 px %.1f %%, mean error %.2f px over %lld "
          "pixels\n",
          a.matcher.c_str(), 100 * m.coverage, 100 * m.bad1, 100 * m.bad2, m.mean_abs_error_px,
          static_cast<long long>(m.both_pixels));
  }
  out.Commit();
  if (!a.quiet)
    std::fprintf(stderr, "disparity: %s, %s, %.0f ms -> %s\n", a.matcher.c_str(),
                 SizeText(left.size()).c_str(), ms, out.final_path().c_str());
}

}  // namespace

void AddDisparityCommand(CLI::App& app) {
  auto args = std::make_shared<DisparityArgs>();
  CLI::App* cmd = app.add_subcommand(
      "disparity",
      "Run a stereo matcher on a rectified image pair (or one --calib rectifies): "
      "disparity.png (16-bit, disparity * 256, 0 = none, as KITTI), "
      "disparity_255.png (seed 003's 0..255 map: max disparity = "
      "255), disparity_preview.png, and metrics.json "
      "with --truth");
  cmd->add_option("left", args->left, "Left image (grey or colour; converted to grey)")->required();
  cmd->add_option("right", args->right, "Right image, the same size")->required();
  std::string names;
  for (const auto& n : StereoMatcherNames()) names += (names.empty() ? "" : "|") + n;
  cmd->add_option("--matcher,-m", args->matcher,
                  "Stereo matcher: " + names + " (default seed003, seed 003 §IV)");
  cmd->add_option("--max-disparity", args->max_disparity,
                  "Largest disparity searched, px (default 110, seed 003 §IV)")
      ->check(FiniteRange(1, 255));
  cmd->add_option(
      "--calib", args->calib,
      "Stereo calibration YAML (detectors/stereo_calibration.h's): rectify the pair first");
  auto* truth =
      cmd->add_option("--truth", args->truth,
                      "Ground-truth disparity PNG of the (rectified) left image (0 = no truth)");
  cmd->add_option(
         "--truth-scale", args->truth_scale,
         "Truth PNG value per px of disparity (default 256, KITTI's; Middlebury full size: 1)")
      ->check(FiniteRange(1e-6, 1e6))
      ->needs(truth);
  cmd->add_option("--out,-o", args->out, "Output folder (replaced atomically)")->required();
  cmd->add_flag("--quiet,-q", args->quiet, "No summary or progress output");
  cmd->callback([args] { RunDisparity(*args); });
}

}  // namespace etasim
