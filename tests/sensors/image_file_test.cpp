// sensors/image_file.h: every unreadable image a user names gives etasim's one line and nothing
// else on stderr (issue 14, "More than one line"), whatever decoder OpenCV would have used.

#include "sensors/image_file.h"

#include <gtest/gtest.h>

#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <vector>

#include "test_support.h"

namespace etasim {
namespace {

std::string Write(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
  return path;
}

std::string Encoded(const char* ext) {
  cv::Mat img(24, 32, CV_8UC1);
  cv::randu(img, 0, 255);
  std::vector<uchar> buf;
  cv::imencode(ext, img, buf);
  return std::string(buf.begin(), buf.end());
}

// The message, and that stderr stayed empty while the file was read.
std::string ErrorAndSilence(const std::string& path) {
  ::testing::internal::CaptureStderr();
  const std::string msg = InputErrorOf([&] { ReadImageFile(path, cv::IMREAD_GRAYSCALE, "the X"); });
  EXPECT_EQ(::testing::internal::GetCapturedStderr(), "") << path;
  return msg;
}

TEST(ImageFile, ReadsAGoodPngAndJpeg) {
  const std::string dir = test::TempDir("image_file_good");
  for (const char* ext : {".png", ".jpg"}) {
    const cv::Mat img =
        ReadImageFile(Write(dir + "/a" + ext, Encoded(ext)), cv::IMREAD_GRAYSCALE, "the X");
    EXPECT_EQ(img.size(), cv::Size(32, 24)) << ext;
    EXPECT_EQ(img.type(), CV_8UC1) << ext;
  }
}

TEST(ImageFile, MissingFileOrFolderIsOneLine) {
  const std::string dir = test::TempDir("image_file_missing");
  EXPECT_EQ(ErrorAndSilence(dir + "/none.png"), dir + "/none.png: no such file (the X)");
  EXPECT_EQ(ErrorAndSilence(dir), dir + ": no such file (the X)");
}

TEST(ImageFile, GarbageEmptyAndTruncatedFilesAreOneLineWithNothingOnStderr) {
  const std::string dir = test::TempDir("image_file_bad");
  const std::string png = Encoded(".png"), jpg = Encoded(".jpg");
  EXPECT_EQ(ErrorAndSilence(Write(dir + "/g.png", "not an image at all")),
            dir + "/g.png: not a readable image (the X)");
  EXPECT_EQ(ErrorAndSilence(Write(dir + "/e.jpg", "")),
            dir + "/e.jpg: not a readable image (the X)");
  // A truncated PNG: libpng would print "libpng error: ..." itself; the check names the chunk.
  const std::string truncated =
      ErrorAndSilence(Write(dir + "/t.png", png.substr(0, png.size() / 2)));
  EXPECT_TRUE(Contains(truncated, dir + "/t.png: not a readable image (the X): truncated"));
  // A JPEG cut inside its header cannot be decoded at all; OpenCV's imread would warn first.
  EXPECT_EQ(ErrorAndSilence(Write(dir + "/t.jpg", jpg.substr(0, 40))),
            dir + "/t.jpg: not a readable image (the X)");
}

}  // namespace
}  // namespace etasim
