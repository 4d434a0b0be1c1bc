// The PNG check run before OpenCV decodes a user's image (sensors/png_check.h): PNGs OpenCV
// writes pass, and every way of breaking one that libpng would complain about is named.
#include "sensors/png_check.h"

#include <gtest/gtest.h>
#include <zlib.h>

#include <opencv2/imgcodecs.hpp>

#include "test_support.h"

namespace etasim {
namespace {

std::string Encode(const cv::Mat& img, int level = 3) {
  std::vector<uchar> buf;
  EXPECT_TRUE(cv::imencode(".png", img, buf, {cv::IMWRITE_PNG_COMPRESSION, level}));
  return std::string(buf.begin(), buf.end());
}

cv::Mat Noise(int rows, int cols, int type) {
  cv::Mat m(rows, cols, type);
  cv::randu(m, 0, CV_MAT_DEPTH(type) == CV_16U ? 65535 : 255);
  return m;
}

// The byte offset of the first chunk of `type`.
size_t ChunkAt(const std::string& png, const std::string& type) {
  const size_t at = png.find(type);
  EXPECT_NE(at, std::string::npos);
  return at - 4;
}

// Rewrites the CRC of the chunk at `at` after an edit, so only the edit itself is wrong.
void FixCrc(std::string& png, size_t at) {
  const uint32_t len = uint32_t(uint8_t(png[at])) << 24 | uint32_t(uint8_t(png[at + 1])) << 16 |
                       uint32_t(uint8_t(png[at + 2])) << 8 | uint8_t(png[at + 3]);
  const uint32_t crc =
      uint32_t(crc32(0, reinterpret_cast<const Bytef*>(png.data() + at + 4), len + 4));
  for (int k = 0; k < 4; ++k) png[at + 8 + len + size_t(k)] = char(crc >> (24 - 8 * k));
}

TEST(PngCheck, WhatOpenCvWritesPasses) {
  for (const cv::Mat& m :
       {Noise(480, 640, CV_16UC1), Noise(480, 640, CV_8UC3), Noise(1, 1, CV_8UC1),
        Noise(100000, 1, CV_16UC1), cv::Mat(240, 320, CV_8UC1, cv::Scalar(7))})
    for (int level : {0, 9})
      EXPECT_EQ(PngProblem(Encode(m, level)), "") << m.size() << " level " << level;
}

TEST(PngCheck, EveryTruncationIsNamed) {
  const std::string png = Encode(Noise(48, 64, CV_16UC1));
  for (size_t n = 0; n < png.size(); n += 97) {
    const std::string problem = PngProblem(png.substr(0, n));
    EXPECT_NE(problem, "") << "cut at " << n << " of " << png.size();
    if (n > 8) {
      EXPECT_TRUE(Contains(problem, "truncated")) << problem;
    }
  }
  EXPECT_NE(PngProblem(png.substr(0, png.size() - 1)), "");
}

TEST(PngCheck, CorruptBytesAreNamed) {
  const std::string png = Encode(Noise(48, 64, CV_8UC1));
  EXPECT_EQ(PngProblem("\x89PNG\r\n\x1a\n garbage, not chunks"),
            "the first chunk is bage, not a 13-byte IHDR");
  EXPECT_EQ(PngProblem("GIF89a"), "no PNG signature");
  std::string flipped = png;
  flipped[ChunkAt(png, "IDAT") + 20] ^= 0x10;
  EXPECT_TRUE(Contains(PngProblem(flipped), "IDAT at byte")) << PngProblem(flipped);
  EXPECT_TRUE(Contains(PngProblem(flipped), "wrong CRC"));
  // The same flip with its CRC made right: now the zlib stream or the rows are wrong.
  FixCrc(flipped, ChunkAt(png, "IDAT"));
  EXPECT_TRUE(Contains(PngProblem(flipped), "IDAT data") ||
              Contains(PngProblem(flipped), "filter type"))
      << PngProblem(flipped);
  // IHDR claiming more rows than the data holds.
  std::string taller = png;
  taller[ChunkAt(png, "IHDR") + 8 + 7] = char(49);
  FixCrc(taller, ChunkAt(png, "IHDR"));
  EXPECT_EQ(PngProblem(taller), "IDAT data ends before the image's last row");
  std::string depth = png;
  depth[ChunkAt(png, "IHDR") + 8 + 8] = char(3);
  FixCrc(depth, ChunkAt(png, "IHDR"));
  EXPECT_EQ(PngProblem(depth), "IHDR gives colour type 0 with bit depth 3");
}

}  // namespace
}  // namespace etasim
