// TUM RGB-D folders read back: every image of a frame must have the intrinsics' size and its
// own type before a pixel is read (this binary also runs under AddressSanitizer, see
// scripts/asan-tests.sh). The folders are written here by code, small.
#include "sensors/tum_dataset.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <limits>
#include <opencv2/imgcodecs.hpp>

#include "test_support.h"

namespace etasim {
namespace {

namespace fs = std::filesystem;

// An 8x6 camera: small images, the same checks.
PinholeIntrinsics Small() {
  PinholeIntrinsics K;
  K.width = 8, K.height = 6, K.fx = K.fy = 7.0, K.cx = 3.5, K.cy = 2.5;
  return K;
}

class TumFolder : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::TempDir("tum_reader");
    std::ofstream(dir_ + "/depth.txt") << "# depth\n1.000000 depth/1.000000.png\n";
    std::ofstream(dir_ + "/rgb.txt") << "1.000000 rgb/1.000000.png\n";
    for (const char* d : {"depth", "rgb", "player", "truth/depth", "truth/class", "truth/instance"})
      fs::create_directories(dir_ + "/" + d);
    Put("depth", cv::Mat(6, 8, CV_16UC1, cv::Scalar(10000)));  // 2 m
    Put("rgb", cv::Mat(6, 8, CV_8UC3, cv::Scalar(1, 2, 3)));
    Put("player", cv::Mat(6, 8, CV_8UC1, cv::Scalar(1)));
    Put("truth/depth", cv::Mat(6, 8, CV_16UC1, cv::Scalar(5000)));
    Put("truth/class", cv::Mat(6, 8, CV_8UC1, cv::Scalar(2)));
    Put("truth/instance", cv::Mat(6, 8, CV_16UC1, cv::Scalar(3)));
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string File(const std::string& sub) const { return dir_ + "/" + sub + "/1.000000.png"; }
  void Put(const std::string& sub, const cv::Mat& img) const {
    ASSERT_TRUE(cv::imwrite(File(sub), img));
  }
  std::string ErrorOf(const PinholeIntrinsics& K = Small()) const {
    return InputErrorOf([&] { TumReader(dir_).Read(0, K); });
  }

  std::string dir_;
};

TEST_F(TumFolder, ASoundFrameReadsEveryImage) {
  const TumFrame f = TumReader(dir_).Read(0, Small());
  EXPECT_EQ(f.observed.depth.size(), cv::Size(8, 6));
  EXPECT_FLOAT_EQ(f.observed.depth.at<float>(5, 7), 2.0f);
  EXPECT_EQ(f.observed.rgb.size(), cv::Size(8, 6));
  EXPECT_EQ(f.observed.player.at<uint8_t>(5, 7), 1);
  ASSERT_TRUE(f.has_truth);
  EXPECT_FLOAT_EQ(f.truth.depth.at<float>(0, 0), 1.0f);
  EXPECT_EQ(f.truth.cls.at<uint8_t>(5, 7), 2);
  EXPECT_EQ(f.truth.instance.at<uint16_t>(5, 7), 3);
}

TEST_F(TumFolder, APlayerMaskSmallerThanTheDepthImage) {
  Put("player", cv::Mat(3, 4, CV_8UC1, cv::Scalar(1)));
  EXPECT_EQ(ErrorOf(), File("player") +
                           ": 4x3 pixels (allowed: 8x6, the intrinsics' size: metadata.json's, "
                           "else the Kinect's)");
}

TEST_F(TumFolder, ADepthImageOfAnotherSize) {
  Put("depth", cv::Mat(7, 9, CV_16UC1, cv::Scalar(10000)));
  EXPECT_TRUE(Contains(ErrorOf(), File("depth") + ": 9x7 pixels (allowed: 8x6"));
  // Without metadata the intrinsics are the Kinect's: a 641x481 image is refused against 640x480.
  Put("depth", cv::Mat(481, 641, CV_16UC1, cv::Scalar(10000)));
  EXPECT_TRUE(
      Contains(ErrorOf(PinholeIntrinsics{}), File("depth") + ": 641x481 pixels (allowed: 640x480"));
}

TEST_F(TumFolder, EightBitDepthIsNotReadAsSixteen) {
  Put("truth/depth", cv::Mat(6, 8, CV_8UC1, cv::Scalar(9)));
  EXPECT_EQ(ErrorOf(), File("truth/depth") +
                           ": 8-bit 1-channel image (allowed: 16-bit 1-channel true depth PNG)");
  Put("truth/depth", cv::Mat(6, 8, CV_16UC1, cv::Scalar(9)));
  Put("depth", cv::Mat(6, 8, CV_8UC1, cv::Scalar(9)));
  EXPECT_EQ(ErrorOf(),
            File("depth") + ": 8-bit 1-channel image (allowed: 16-bit 1-channel depth PNG)");
}

TEST_F(TumFolder, WrongChannelsAndMissingTruthImages) {
  Put("player", cv::Mat(6, 8, CV_8UC3, cv::Scalar(1, 1, 1)));
  EXPECT_EQ(ErrorOf(),
            File("player") + ": 8-bit 3-channel image (allowed: 8-bit 1-channel player index PNG)");
  fs::remove(File("player"));  // a missing player mask is allowed: recorded sequences have none
  Put("truth/instance", cv::Mat(6, 8, CV_8UC1, cv::Scalar(3)));
  EXPECT_EQ(ErrorOf(), File("truth/instance") +
                           ": 8-bit 1-channel image (allowed: 16-bit 1-channel instance PNG)");
  fs::remove(File("truth/instance"));
  EXPECT_EQ(ErrorOf(), File("truth/instance") + ": no such file (the frame's instance image)");
  std::ofstream(File("truth/instance")) << "not a png";
  EXPECT_EQ(ErrorOf(),
            File("truth/instance") + ": not a readable image (the frame's instance image)");
}

TEST_F(TumFolder, AnRgbImageOfAnotherSize) {
  Put("rgb", cv::Mat(12, 16, CV_8UC3, cv::Scalar(1, 2, 3)));
  EXPECT_TRUE(Contains(ErrorOf(), File("rgb") + ": 16x12 pixels (allowed: 8x6"));
}

TEST_F(TumFolder, TablesNameTheirFileAndRefuseAZeroQuaternion) {
  std::ofstream(dir_ + "/accelerometer.txt") << "1.0 0 nan 0\n";
  EXPECT_EQ(InputErrorOf([&] { TumReader r(dir_); }),
            dir_ + "/accelerometer.txt: 'nan' is not a finite number");
  std::ofstream(dir_ + "/accelerometer.txt") << "1.0 0 9.81 0\n";
  std::ofstream(dir_ + "/groundtruth.txt") << "1.0 0 0 0 0 0 0 0\n";
  EXPECT_EQ(InputErrorOf([&] { TumReader r(dir_); }),
            dir_ + "/groundtruth.txt: '1.0': quaternion of length 0 (allowed: a rotation)");
}

TEST(TumMetadata, IntrinsicsOutOfRangeAreErrorsNamingTheKey) {
  const std::string file = "rec/metadata.json";
  auto error = [&](auto edit, double height = 1.0) {
    PinholeIntrinsics K;
    edit(K);
    return InputErrorOf([&] { CheckTumMetadata(K, height, file); });
  };
  EXPECT_EQ(error([](PinholeIntrinsics& K) { K.fx = 0; }),
            file + ": sensor.intrinsics.fx: '0' is out of range (allowed > 0 px, finite)");
  EXPECT_EQ(error([](PinholeIntrinsics& K) { K.width = -1; }),
            file + ": sensor.intrinsics.width: '-1' is out of range (allowed 1..16384 px)");
  EXPECT_TRUE(
      Contains(error([](PinholeIntrinsics& K) { K.cy = std::numeric_limits<double>::infinity(); }),
               "sensor.intrinsics.cy: 'inf'"));
  EXPECT_TRUE(Contains(error([](PinholeIntrinsics& K) { K.fy = std::nan(""); }),
                       "sensor.intrinsics.fy: 'nan'"));
  EXPECT_TRUE(Contains(error([](PinholeIntrinsics&) {}, -2.0), "sensor.height_m: '-2'"));
  EXPECT_NO_THROW(CheckTumMetadata(PinholeIntrinsics{}, 1.0, file));
}

}  // namespace
}  // namespace etasim
