#include "detectors/stereo_calibration.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "scenes/input_error.h"
#include "sensors/image_file.h"

namespace etasim {
namespace {

constexpr int kMinPairs = 3;
// cv::stereoRectify's free scaling: 0 keeps only valid pixels (no black wedges for the matcher
// to match), 1 keeps every source pixel. With webcam distortion the crop costs a few per cent of
// the field of view; black borders would cost far more disparity fill.
constexpr double kRectifyAlpha = 0.0;

/// 8-bit grey, what the corner finder and cornerSubPix want.
cv::Mat Grey(const cv::Mat& image) {
  cv::Mat grey;
  if (image.channels() == 3)
    cv::cvtColor(image, grey, cv::COLOR_BGR2GRAY);
  else if (image.channels() == 4)
    cv::cvtColor(image, grey, cv::COLOR_BGRA2GRAY);
  else
    grey = image;
  if (grey.depth() != CV_8U) cv::normalize(grey, grey, 0, 255, cv::NORM_MINMAX, CV_8U);
  return grey;
}

/// Names the images of pair i for messages: file names when known, else "left image i".
struct PairNames {
  const std::vector<std::string>* left = nullptr;
  const std::vector<std::string>* right = nullptr;
  std::string origin = "calibration images";  ///< the folder, for the summary line

  std::string Left(size_t i) const { return left ? (*left)[i] : "left image " + std::to_string(i); }
  std::string Right(size_t i) const {
    return right ? (*right)[i] : "right image " + std::to_string(i);
  }
};

void CheckPairCount(size_t left, size_t right, const std::string& origin) {
  if (left != right)
    ThrowInputError(origin, 0, "",
                    std::to_string(left) + " left images but " + std::to_string(right) +
                        " right images (need pairs)");
}

std::string SizeText(const cv::Size& s) {
  return std::to_string(s.width) + "x" + std::to_string(s.height);
}

StereoCalibration Calibrate(const std::vector<cv::Mat>& left, const std::vector<cv::Mat>& right,
                            const ChessboardSpec& spec, const PairNames& names,
                            CalibrationReport* report) {
  if (spec.cols < 2 || spec.rows < 2 || !(spec.square > 0))
    throw std::invalid_argument("ChessboardSpec: cols and rows >= 2, square > 0");
  CheckPairCount(left.size(), right.size(), names.origin);
  CalibrationReport local;
  CalibrationReport& rep = report ? *report : local;
  rep = {};
  rep.pairs_given = int(left.size());

  cv::Size size;
  std::vector<std::vector<cv::Point2f>> points[2];
  std::string not_found;
  for (size_t i = 0; i < left.size(); ++i) {
    for (int k = 0; k < 2; ++k) {
      const cv::Mat& img = k == 0 ? left[i] : right[i];
      const std::string name = k == 0 ? names.Left(i) : names.Right(i);
      if (img.empty()) ThrowInputError(name, 0, "", "empty image");
      if (size.empty()) size = img.size();
      if (img.size() != size)
        ThrowInputError(name, 0, "",
                        "image is " + SizeText(img.size()) + ", the first one " + SizeText(size) +
                            " (all calibration images must have one size)");
    }
    std::vector<cv::Point2f> c[2];
    const bool found_l = FindChessboard(left[i], spec, &c[0]);
    const bool found_r = FindChessboard(right[i], spec, &c[1]);
    if (found_l && found_r) {
      points[0].push_back(std::move(c[0]));
      points[1].push_back(std::move(c[1]));
    } else {
      rep.rejected.push_back(int(i));
      if (!found_l) not_found += (not_found.empty() ? "" : ", ") + names.Left(i);
      if (!found_r) not_found += (not_found.empty() ? "" : ", ") + names.Right(i);
    }
  }
  rep.pairs_used = int(points[0].size());
  if (rep.pairs_used < kMinPairs)
    ThrowInputError(
        names.origin, 0, "",
        std::to_string(rep.pairs_used) + " of " + std::to_string(left.size()) + " pairs show the " +
            std::to_string(spec.cols) + "x" + std::to_string(spec.rows) +
            " inner-corner chessboard in both images (need at least " + std::to_string(kMinPairs) +
            ")" + (not_found.empty() ? "" : "; not found in " + not_found));

  std::vector<cv::Point3f> board;
  for (int r = 0; r < spec.rows; ++r)
    for (int c = 0; c < spec.cols; ++c)
      board.emplace_back(float(c * spec.square), float(r * spec.square), 0.0f);
  const std::vector<std::vector<cv::Point3f>> object(points[0].size(), board);

  StereoCalibration out;
  out.image_size = size;
  // Each camera alone first (Zhang's method), then the rig: with the intrinsics as the starting
  // guess, cv::stereoCalibrate refines them jointly with R and T, as OpenCV's stereo_calib sample
  // does (CALIB_USE_INTRINSIC_GUESS). Distortion k1, k2 only: like the sample, tangential terms
  // are held at zero and k3 is fixed, since with a dozen views they trade against the focal
  // length. Fixing the intrinsics instead (CALIB_FIX_INTRINSIC) raised the rotation error on
  // the synthetic rig from 0.6 to 2.9 mrad and moved its rectified focal length by 5.6 %.
  const int intrinsic_flags = cv::CALIB_ZERO_TANGENT_DIST | cv::CALIB_FIX_K3;
  std::vector<cv::Mat> rvecs, tvecs;
  rep.rms_left =
      cv::calibrateCamera(object, points[0], size, out.K1, out.D1, rvecs, tvecs, intrinsic_flags);
  rep.rms_right =
      cv::calibrateCamera(object, points[1], size, out.K2, out.D2, rvecs, tvecs, intrinsic_flags);
  cv::Mat E, F;
  out.rms = cv::stereoCalibrate(
      object, points[0], points[1], out.K1, out.D1, out.K2, out.D2, size, out.R, out.T, E, F,
      cv::CALIB_USE_INTRINSIC_GUESS | intrinsic_flags,
      cv::TermCriteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 100, 1e-5));
  cv::stereoRectify(out.K1, out.D1, out.K2, out.D2, size, out.R, out.T, out.R1, out.R2, out.P1,
                    out.P2, out.Q, cv::CALIB_ZERO_DISPARITY, kRectifyAlpha, size);
  return out;
}

// ---- file format -------------------------------------------------------------------------

/// Reads key as a matrix of doubles, checking its shape and that it is finite. rows < 0: a
/// distortion vector (1xN or Nx1). A 3x1 vector may also be written 1x3.
cv::Mat ReadMatrix(const cv::FileStorage& fs, const std::string& path, const std::string& key,
                   int rows, int cols) {
  const cv::FileNode node = fs[key];
  const std::string expected =
      "a " + (rows < 0 ? std::string("1xN") : std::to_string(rows) + "x" + std::to_string(cols)) +
      " matrix";
  if (node.empty() || node.isNone())
    ThrowInputError(path, 0, key, "missing (expected " + expected + ")");
  cv::Mat m;
  if (node.isMap()) {
    try {
      node >> m;
    } catch (const cv::Exception&) {
      m.release();
    }
  }
  if (m.empty() || m.channels() != 1)
    ThrowInputError(path, 0, key, "not a matrix (expected " + expected + ")");
  m.convertTo(m, CV_64F);
  if (rows < 0) {
    // Distortion vectors: OpenCV writes 1xN, some tools Nx1.
    if (m.cols == 1) m = m.t();
    const int n = m.cols;
    if (m.rows != 1 || (n != 4 && n != 5 && n != 8 && n != 12 && n != 14))
      ThrowInputError(path, 0, key,
                      "is " + std::to_string(m.rows) + "x" + std::to_string(m.cols) +
                          " (expected 1xN distortion coefficients, N = 4, 5, 8, 12 or 14)");
  } else {
    if (cols == 1 && m.rows == 1 && m.cols == rows) m = m.t();
    if (m.rows != rows || m.cols != cols)
      ThrowInputError(path, 0, key,
                      "is " + std::to_string(m.rows) + "x" + std::to_string(m.cols) +
                          " (expected " + expected + ")");
  }
  cv::Point bad;
  if (!cv::checkRange(m, true, &bad))
    ThrowInputError(
        path, 0, key,
        "element (" + std::to_string(bad.y) + ", " + std::to_string(bad.x) + ") is not finite");
  return m.clone();
}

double ReadNumber(const cv::FileStorage& fs, const std::string& path, const std::string& key) {
  const cv::FileNode node = fs[key];
  if (node.empty() || node.isNone()) ThrowInputError(path, 0, key, "missing (expected a number)");
  if (!node.isReal() && !node.isInt()) ThrowInputError(path, 0, key, "not a number");
  const double v = double(node);
  if (!std::isfinite(v)) ThrowInputError(path, 0, key, "is not finite");
  return v;
}

int ReadImageDimension(const cv::FileStorage& fs, const std::string& path, const std::string& key) {
  const double v = ReadNumber(fs, path, key);
  if (v != std::floor(v) || v < 1 || v > 32768)
    ThrowInputError(path, 0, key, FormatValue(v) + " is not an image size (allowed 1..32768 px)");
  return int(v);
}

void CheckCamera(const cv::Mat& K, const std::string& path, const std::string& key) {
  if (!(K.at<double>(0, 0) > 0) || !(K.at<double>(1, 1) > 0))
    ThrowInputError(path, 0, key,
                    "focal lengths " + FormatValue(K.at<double>(0, 0)) + ", " +
                        FormatValue(K.at<double>(1, 1)) + " px (must be > 0)");
}

}  // namespace

// As OpenCV's stereo_calib sample (samples/cpp/stereo_calib.cpp): normalisation and adaptive
// threshold, again on the image scaled by 2 (small boards far away), then sub-pixel refinement.
// A global threshold is tried first at both scales: it finds evenly lit boards in milliseconds,
// whereas the adaptive threshold turns the noise of a flat background into thousands of
// candidate quads and can take 10 s to fail on one image.
bool FindChessboard(const cv::Mat& image, const ChessboardSpec& spec,
                    std::vector<cv::Point2f>* corners) {
  const cv::Mat grey = Grey(image);
  cv::Mat big;
  cv::resize(grey, big, cv::Size(), 2.0, 2.0, cv::INTER_LINEAR_EXACT);
  const cv::Size pattern(spec.cols, spec.rows);
  const int global = cv::CALIB_CB_NORMALIZE_IMAGE;
  const int adaptive = cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE;
  const struct {
    const cv::Mat* image;
    int flags;
  } attempts[] = {{&grey, global}, {&big, global}, {&grey, adaptive}, {&big, adaptive}};
  bool found = false;
  for (const auto& a : attempts) {
    found = cv::findChessboardCorners(*a.image, pattern, *corners, a.flags);
    if (found && a.image == &big)
      // Pixel centres at integer coordinates: x_small = (x_big + 0.5) / 2 - 0.5.
      for (cv::Point2f& p : *corners)
        p = (p + cv::Point2f(0.5f, 0.5f)) * 0.5f - cv::Point2f(0.5f, 0.5f);
    if (found) break;
  }
  if (!found) return false;
  // The refinement window (half size) is 0.3 of the corner spacing, at most the sample's 11 px:
  // a window reaching the next corners or the board's edge pulls the corner off. On the
  // opencv-doc pairs the sample's fixed 11 px gives 0.39 px rms, this 0.21 px.
  double spacing = 1e9;
  for (int r = 0; r < spec.rows; ++r)
    for (int c = 0; c < spec.cols; ++c) {
      const cv::Point2f& p = (*corners)[r * spec.cols + c];
      if (c + 1 < spec.cols)
        spacing = std::min(spacing, cv::norm(p - (*corners)[r * spec.cols + c + 1]));
      if (r + 1 < spec.rows)
        spacing = std::min(spacing, cv::norm(p - (*corners)[(r + 1) * spec.cols + c]));
    }
  const int half = std::clamp(int(spacing * 0.3), 2, 11);
  cv::cornerSubPix(grey, *corners, cv::Size(half, half), cv::Size(-1, -1),
                   cv::TermCriteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 30, 0.01));
  return true;
}

double StereoCalibration::Baseline() const {
  return T.empty() ? 0.0 : cv::norm(T);
}

double StereoCalibration::RectifiedFocal() const {
  return P1.empty() ? 0.0 : P1.at<double>(0, 0);
}

StereoCalibration CalibrateStereo(const std::vector<cv::Mat>& left,
                                  const std::vector<cv::Mat>& right, const ChessboardSpec& spec,
                                  CalibrationReport* report) {
  return Calibrate(left, right, spec, PairNames{}, report);
}

StereoCalibration CalibrateStereoFiles(const std::vector<std::string>& left,
                                       const std::vector<std::string>& right,
                                       const ChessboardSpec& spec, CalibrationReport* report) {
  PairNames names{&left, &right, "calibration images"};
  if (!left.empty()) {
    const std::filesystem::path folder = std::filesystem::path(left.front()).parent_path();
    names.origin = folder.empty() ? "." : folder.string();
  }
  CheckPairCount(left.size(), right.size(), names.origin);
  std::vector<cv::Mat> images[2];
  for (int k = 0; k < 2; ++k)
    for (const std::string& file : k == 0 ? left : right) {
      images[k].push_back(
          ReadImageFile(file, cv::IMREAD_GRAYSCALE,
                        k == 0 ? "a left calibration view" : "a right calibration view"));
    }
  return Calibrate(images[0], images[1], spec, names, report);
}

void SaveStereoCalibration(const StereoCalibration& calib, const std::string& path) {
  cv::FileStorage fs(
      ".yml", cv::FileStorage::WRITE | cv::FileStorage::MEMORY | cv::FileStorage::FORMAT_YAML);
  fs.writeComment(
      "etasim stereo calibration (detectors/stereo_calibration.h): OpenCV conventions, "
      "x_right = R x_left + T, K in px, T in the board's unit (m)");
  fs << "image_width" << calib.image_size.width << "image_height" << calib.image_size.height;
  fs << "K1" << calib.K1 << "D1" << calib.D1 << "K2" << calib.K2 << "D2" << calib.D2;
  fs << "R" << calib.R << "T" << calib.T << "rms" << calib.rms;
  fs << "R1" << calib.R1 << "R2" << calib.R2 << "P1" << calib.P1 << "P2" << calib.P2 << "Q"
     << calib.Q;
  const std::string text = fs.releaseAndGetString();

  // Never a half-written calibration: write beside it, then rename onto it.
  const std::string tmp = path + ".partial";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << text;
    out.close();
    if (!out) {
      std::error_code ec;
      std::filesystem::remove(tmp, ec);
      throw std::runtime_error("cannot write " + path);
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    throw std::runtime_error("cannot write " + path + ": " + ec.message());
  }
}

StereoCalibration LoadStereoCalibration(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    ThrowInputError(path, 0, "", "no such file (expected a stereo calibration YAML)");
  cv::FileStorage fs;
  bool opened = false;
  try {
    opened = fs.open(path, cv::FileStorage::READ);
  } catch (const cv::Exception&) {
    opened = false;
  }
  if (!opened || !fs.root().isMap())
    ThrowInputError(path, 0, "",
                    "not a stereo calibration (expected an OpenCV FileStorage YAML, XML or JSON "
                    "map as SaveStereoCalibration writes)");
  if (fs["K1"].empty() && !fs["M1"].empty())
    ThrowInputError(path, 0, "K1",
                    "missing; this looks like OpenCV's stereo_calib intrinsics.yml (M1, D1, M2, "
                    "D2), which has neither the image size nor the rig geometry");

  StereoCalibration c;
  c.source = path;
  c.image_size.width = ReadImageDimension(fs, path, "image_width");
  c.image_size.height = ReadImageDimension(fs, path, "image_height");
  c.K1 = ReadMatrix(fs, path, "K1", 3, 3);
  CheckCamera(c.K1, path, "K1");
  c.D1 = ReadMatrix(fs, path, "D1", -1, -1);
  c.K2 = ReadMatrix(fs, path, "K2", 3, 3);
  CheckCamera(c.K2, path, "K2");
  c.D2 = ReadMatrix(fs, path, "D2", -1, -1);
  c.R = ReadMatrix(fs, path, "R", 3, 3);
  const double orthogonality = cv::norm(c.R.t() * c.R - cv::Mat::eye(3, 3, CV_64F), cv::NORM_INF);
  if (orthogonality > 1e-6 || cv::determinant(c.R) < 0)
    ThrowInputError(path, 0, "R", "not a rotation (R^T R must be I, det R = 1)");
  c.T = ReadMatrix(fs, path, "T", 3, 1);
  if (!(cv::norm(c.T) > 0)) ThrowInputError(path, 0, "T", "zero baseline (the cameras coincide)");
  c.rms = ReadNumber(fs, path, "rms");
  if (c.rms < 0) ThrowInputError(path, 0, "rms", FormatValue(c.rms) + " px (must be >= 0)");
  c.R1 = ReadMatrix(fs, path, "R1", 3, 3);
  c.R2 = ReadMatrix(fs, path, "R2", 3, 3);
  c.P1 = ReadMatrix(fs, path, "P1", 3, 4);
  c.P2 = ReadMatrix(fs, path, "P2", 3, 4);
  c.Q = ReadMatrix(fs, path, "Q", 4, 4);
  if (!(c.P1.at<double>(0, 0) > 0))
    ThrowInputError(path, 0, "P1",
                    "rectified focal " + FormatValue(c.P1.at<double>(0, 0)) + " px (must be > 0)");
  return c;
}

}  // namespace etasim
