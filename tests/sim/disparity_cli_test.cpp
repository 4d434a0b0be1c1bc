// `etasim disparity` as a user runs it: on PNG pairs written here, with and without truth, and
// every bad input refused with one line and no output folder.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "detectors/stereo_calibration.h"
#include "test_support.h"

namespace etasim {
namespace {

namespace fs = std::filesystem;

constexpr int kShift = 30;

// A 320x240 textured pair with a constant disparity of kShift px, and its truth as a KITTI PNG
// (disparity * 256) with the left kShift columns (no match in the right view) left at 0.
std::string WritePair(const std::string& dir) {
  cv::Mat n(240, 320 + kShift, CV_32F), tex;
  cv::RNG(7).fill(n, cv::RNG::UNIFORM, 0.0, 1.0);
  cv::GaussianBlur(n, n, cv::Size(0, 0), 1.5);
  cv::normalize(n, n, 0, 255, cv::NORM_MINMAX);
  n.convertTo(tex, CV_8U);
  cv::Mat left_grey = tex(cv::Rect(0, 0, 320, 240)), right = tex(cv::Rect(kShift, 0, 320, 240));
  cv::Mat left;  // colour: the command converts to grey
  cv::cvtColor(left_grey, left, cv::COLOR_GRAY2BGR);
  cv::Mat truth(240, 320, CV_16U, cv::Scalar(kShift * 256));
  truth.colRange(0, kShift).setTo(0);
  EXPECT_TRUE(cv::imwrite(dir + "/left.png", left));
  EXPECT_TRUE(cv::imwrite(dir + "/right.png", right));
  EXPECT_TRUE(cv::imwrite(dir + "/truth.png", truth));
  return dir;
}

TEST(DisparityCli, WritesTheDisparityPngsAndMetrics) {
  const std::string dir = WritePair(test::TempDir("disparity_cli"));
  for (const char* m : {"seed003", "sgbm", "bm"}) {
    const std::string out = dir + "/out_" + m;
    std::string text;
    ASSERT_EQ(test::RunEtasim(std::string("disparity ") + dir + "/left.png " + dir +
                                  "/right.png --matcher " + m + " --max-disparity 63 --truth " +
                                  dir + "/truth.png --truth-scale 256 --out " + out,
                              &text),
              0)
        << text;
    EXPECT_TRUE(Contains(text, std::string(m) + ": coverage ")) << "the one-line summary";
    const cv::Mat d = cv::imread(out + "/disparity.png", cv::IMREAD_UNCHANGED);
    ASSERT_EQ(d.type(), CV_16UC1);
    ASSERT_EQ(d.size(), cv::Size(320, 240));
    EXPECT_NEAR(d.at<uint16_t>(120, 200) / 256.0, kShift, 0.25) << m;  // sgbm's is sub-pixel
    const cv::Mat s = cv::imread(out + "/disparity_255.png", cv::IMREAD_UNCHANGED);
    ASSERT_EQ(s.type(), CV_8UC1);
    EXPECT_NEAR(s.at<uint8_t>(120, 200), 121, 1) << "30 px * 255 / 63 = 121.4";
    EXPECT_EQ(cv::imread(out + "/disparity_preview.png", cv::IMREAD_UNCHANGED).type(), CV_8UC3);
    const auto j = nlohmann::json::parse(test::ReadFile(out + "/metrics.json"));
    EXPECT_EQ(j["matcher"], m);
    EXPECT_EQ(j["truth_pixels"], (320 - kShift) * 240);
    EXPECT_LT(j["bad1"].get<double>(), 0.1) << m;
    EXPECT_LT(j["mean_abs_error_px"].get<double>(), 0.5) << m;
    EXPECT_GT(j["coverage"].get<double>(), 0.6) << m;
  }
  // Without truth: the disparity images, no metrics.
  std::string text;
  ASSERT_EQ(
      test::RunEtasim(
          "disparity " + dir + "/left.png " + dir + "/right.png -q --out " + dir + "/plain", &text),
      0)
      << text;
  EXPECT_EQ(text, "");
  EXPECT_TRUE(fs::exists(dir + "/plain/disparity.png"));
  EXPECT_FALSE(fs::exists(dir + "/plain/metrics.json"));
}

TEST(DisparityCli, BadInputsExitTwoWithOneLine) {
  const std::string dir = WritePair(test::TempDir("disparity_cli_bad"));
  cv::imwrite(dir + "/small.png", cv::Mat(100, 100, CV_8U, cv::Scalar(9)));
  cv::imwrite(dir + "/deep.png", cv::Mat(240, 320, CV_16U, cv::Scalar(9)));
  cv::imwrite(dir + "/colour_truth.png", cv::Mat(240, 320, CV_8UC3, cv::Scalar(9, 9, 9)));
  test::RunShell("echo 'not a png' > " + dir + "/garbage.png", nullptr);
  const std::string pair = dir + "/left.png " + dir + "/right.png ";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {dir + "/none.png " + dir + "/right.png", dir + "/none.png: no such file (the LEFT image)"},
      {dir + "/left.png " + dir + "/garbage.png",
       dir + "/garbage.png: not a readable image (the RIGHT image)"},
      {dir + "/left.png " + dir + "/small.png",
       dir + "/small.png: 100x100 pixels (allowed: 320x240"},
      {dir + "/deep.png " + dir + "/right.png",
       dir + "/deep.png: 16-bit 1-channel image (allowed: 8-bit grey"},
      {pair + "--matcher census",
       "--matcher: 'census' is not a stereo matcher (allowed: seed003, sgbm, bm)"},
      {pair + "--max-disparity 0", "--max-disparity: '0' is out of range"},
      {pair + "--truth " + dir + "/truth.png --truth-scale 0",
       "--truth-scale: '0' is out of range"},
      {pair + "--truth " + dir + "/truth.png --truth-scale nan",
       "--truth-scale: 'nan' is not a finite number"},
      {pair + "--truth-scale 256", "--truth-scale requires --truth"},
      {pair + "--truth " + dir + "/small.png",
       dir + "/small.png: 100x100 pixels (allowed: 320x240"},
      {pair + "--truth " + dir + "/colour_truth.png",
       dir + "/colour_truth.png: 8-bit 3-channel image"},
  };
  for (const auto& [args, message] : cases) {
    std::string text;
    EXPECT_EQ(test::RunEtasim("disparity " + args + " --out " + dir + "/out", &text), 2)
        << args << ": " << text;
    EXPECT_TRUE(test::IsOneLine(text)) << text;
    EXPECT_TRUE(Contains(text, message)) << args;
    EXPECT_FALSE(fs::exists(dir + "/out")) << args;
  }
}

// A rig whose right camera has its principal point 4 px lower (cy 123.5 against 119.5): the rows
// of the raw pair do not correspond, and only the rectification of --calib (cv::stereoRectify of
// that calibration, detectors/stereo_calibration.h) lets the matcher find the shift.
TEST(DisparityCli, CalibRectifiesThePairBeforeMatching) {
  const std::string dir = test::TempDir("disparity_cli_calib");
  cv::Mat n(248, 320 + kShift, CV_32F), tex;
  cv::RNG(8).fill(n, cv::RNG::UNIFORM, 0.0, 1.0);
  cv::GaussianBlur(n, n, cv::Size(0, 0), 1.5);
  cv::normalize(n, n, 0, 255, cv::NORM_MINMAX);
  n.convertTo(tex, CV_8U);
  // right(u, v) = left(u + kShift, v - 4): a point on row v of the left view is on row v + 4.
  ASSERT_TRUE(cv::imwrite(dir + "/left.png", tex(cv::Rect(0, 4, 320, 240))));
  ASSERT_TRUE(cv::imwrite(dir + "/right.png", tex(cv::Rect(kShift, 0, 320, 240))));
  StereoCalibration c;
  c.image_size = cv::Size(320, 240);
  c.K1 = (cv::Mat_<double>(3, 3) << 300, 0, 159.5, 0, 300, 119.5, 0, 0, 1);
  c.K2 = (cv::Mat_<double>(3, 3) << 300, 0, 159.5, 0, 300, 123.5, 0, 0, 1);
  c.D1 = cv::Mat::zeros(1, 5, CV_64F);
  c.D2 = c.D1.clone();
  c.R = cv::Mat::eye(3, 3, CV_64F);
  c.T = (cv::Mat_<double>(3, 1) << -0.063, 0, 0);
  cv::stereoRectify(c.K1, c.D1, c.K2, c.D2, c.image_size, c.R, c.T, c.R1, c.R2, c.P1, c.P2, c.Q,
                    cv::CALIB_ZERO_DISPARITY, 0.0);
  SaveStereoCalibration(c, dir + "/calib.yaml");
  // The rectified views are zoomed by P1's focal length over the cameras': so is the disparity.
  const double d = kShift * c.P1.at<double>(0, 0) / 300.0;
  cv::Mat truth(240, 320, CV_16U, cv::Scalar(std::lround(d * 256)));
  truth.colRange(0, kShift + 8).setTo(0);
  ASSERT_TRUE(cv::imwrite(dir + "/truth.png", truth));
  const std::string run = "disparity " + dir + "/left.png " + dir +
                          "/right.png -m sgbm --max-disparity 63 --truth " + dir + "/truth.png -q ";
  std::string text;
  ASSERT_EQ(test::RunEtasim(run + "--out " + dir + "/raw", &text), 0) << text;
  const auto raw = nlohmann::json::parse(test::ReadFile(dir + "/raw/metrics.json"));
  ASSERT_EQ(test::RunEtasim(run + "--calib " + dir + "/calib.yaml --out " + dir + "/rect", &text),
            0)
      << text;
  const auto rect = nlohmann::json::parse(test::ReadFile(dir + "/rect/metrics.json"));
  const auto good = [](const nlohmann::json& j) {
    return j["coverage"].get<double>() * (1 - j["bad1"].get<double>());
  };
  EXPECT_LT(good(raw), 0.5) << raw.dump();
  EXPECT_GT(good(rect), 0.8) << rect.dump();
  EXPECT_EQ(rect["calib"], dir + "/calib.yaml");
  // A missing calibration, and one of another image size, are refused in one line.
  for (const auto& [calib, message] : std::vector<std::pair<std::string, std::string>>{
           {dir + "/none.yaml", dir + "/none.yaml"},
           {dir + "/big.yaml",
            dir + "/left.png: 320x240 pixels (allowed: 640x480, the image size of --calib"}}) {
    if (calib == dir + "/big.yaml") {
      StereoCalibration big = c;
      big.image_size = cv::Size(640, 480);
      SaveStereoCalibration(big, calib);
    }
    EXPECT_EQ(test::RunEtasim(run + "--calib " + calib + " --out " + dir + "/bad", &text), 2)
        << text;
    EXPECT_TRUE(test::IsOneLine(text)) << text;
    EXPECT_TRUE(Contains(text, message));
    EXPECT_FALSE(fs::exists(dir + "/bad"));
  }
}

// The Middlebury Aloe pair opencv-doc ships, full size, with its truth (PNG value = px).
TEST(DisparityCli, RunsOnTheRealAloePair) {
  const std::string data = "/usr/share/doc/opencv-doc/examples/data/";
  if (!fs::exists(data + "aloeL.jpg")) GTEST_SKIP() << "opencv-doc is not installed";
  const std::string out = test::TempDir("disparity_cli_aloe") + "/out";
  std::string text;
  ASSERT_EQ(test::RunEtasim("disparity " + data + "aloeL.jpg " + data +
                                "aloeR.jpg --matcher bm --max-disparity 255 --truth " + data +
                                "aloeGT.png --truth-scale 1 --out " + out,
                            &text),
            0)
      << text;
  const auto j = nlohmann::json::parse(test::ReadFile(out + "/metrics.json"));
  EXPECT_GT(j["coverage"].get<double>(), 0.5) << j.dump();
  EXPECT_LT(j["bad2"].get<double>(), 0.1) << j.dump();
}

// `bench disparity`: the three matchers timed on the same pair and range; seed 003's, matching
// edge pixels only, is faster than SGBM (README: 0.31 of its time). Stages run interleaved, so
// a busy machine slows all alike.
TEST(DisparityCli, BenchTimesTheThreeMatchers) {
  std::string out;
  ASSERT_EQ(test::RunEtasim("bench disparity --json --reps 3 2>/dev/null", &out), 0) << out;
  const auto j = nlohmann::json::parse(out);
  for (const char* k : {"seed003_ms", "sgbm_ms", "bm_ms", "seed003_edges_only_ms", "ratio"})
    EXPECT_GT(j[k].get<double>(), 0) << k;
  EXPECT_EQ(j["threads"], 1);
  EXPECT_EQ(j["max_disparity_px"], 110);
  EXPECT_EQ(j["resolution"], nlohmann::json::array({640, 480}));
  EXPECT_LT(j["fastest"]["ratio"].get<double>(), 1.0) << out;
}

}  // namespace
}  // namespace etasim
