#pragma once
// Seed 002's V-disparity (section 2.3) on an 8-bit depth map: the map itself, the row-by-row
// histogram, its normalisation (eq. 1) and the least-squares quadratic ground curve (eq. 2).
//
// The seed builds its "V-disparity" from the Kinect's 8-bit DEPTH map, not from a disparity:
// far is bright ("the gray value varies from large to small (from far to near)", section 2.6;
// "the depth value of the ground plane (background) is greater than the depth value of the
// obstacle (foreground) for the same height", section 2.3; "if the object is closer to the
// right side ... the distance ... is greater"). So P = 255 z / max_depth: linear in depth,
// 0 = no reading (the "black broken areas" of section 2.2), 1..255 otherwise. The ground is
// then a hyperbola in (row, P) (z = -d f / (n_y (v - c_y) + n_z f) for a floor n.X + d = 0),
// which the seed approximates by a quadratic.

#include <opencv2/core.hpp>

namespace etasim {

/// CV_32F depth in m (NaN = none) -> CV_8U P: 0 = no depth, else clamp(round(255 z / max_depth), 1,
/// 255).
cv::Mat DepthTo255(const cv::Mat& depth, double max_depth);
/// Depth in m of level P (the inverse of DepthTo255, at the level's centre).
inline double DepthOf255(int p, double max_depth) {
  return p * max_depth / 255.0;
}

/// V-disparity of an 8-bit map: counts (CV_32S, rows x 256; column P counts the row's pixels of
/// value P, P = 0 included as in the seed's Figure 4) and the image of eq. (1):
/// 255 * count / image width, CV_8U.
struct VDisparity {
  cv::Mat counts;
  cv::Mat image;
};
VDisparity ComputeVDisparity(const cv::Mat& p8);

/// d = a v^2 + b v + c (eq. 2) with v the image row (0 = top) and d the 0..255 value.
struct GroundCurve {
  bool found = false;
  double a = 0, b = 0, c = 0;
  int row_min = 0, row_max = -1;  ///< the rows it was fitted on
  double At(double v) const { return (a * v + b) * v + c; }
};

struct GroundCurveOptions {
  /** A V-disparity cell is part of a row's strip with at least this share of the row's pixels. */
  double min_fraction = 0.02;
  /** Going up one row the ground's value may change by this many levels at most (it rises:
      it is farther). */
  int max_step = 8;
  /** Tracking stops after this many rows without the value rising: a wall, not the floor. */
  int max_flat_rows = 20;
  /** Fewer tracked rows than this: no ground curve. */
  int min_rows = 20;
};

/// The ground strip tracked from the bottom row up (at each row the farthest significant cell
/// within max_step of the row below: the ground is the background of every row it is seen in,
/// section 2.3), fitted by least squares with a quadratic (eq. 2). Points of the strip: one
/// per row, the value of that cell.
GroundCurve FitGroundCurve(const cv::Mat& counts, const GroundCurveOptions& options);

/// Least-squares quadratic through (v_i, d_i): the fit FitGroundCurve uses.
GroundCurve FitQuadratic(const double* v, const double* d, int n);

}  // namespace etasim
