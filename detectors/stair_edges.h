#pragma once
// The colour half of stair_rgbd (seed 001 section 3.7.2): stair edges in the RGB image. Grey
// -> Gabor filter bank (quadrature pairs tuned to near-horizontal edges) -> threshold ->
// morphological thinning -> probabilistic Hough -> a group of near-parallel, roughly
// horizontal lines whose spacing grows towards the bottom of the image: the "chirp" a flight
// of equal steps makes in perspective (seed 001 Fig. 3.13, 3.23). Floor stripes, mats and
// striped posters make the same pattern; stair_rgbd confirms a group with depth.

#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "scenes/option_table.h"

namespace etasim {

struct StairEdgeOptions {
  /** The image is processed at this width, px (640x480 input: half resolution). Lines are
      reported at the input's resolution. */
  int work_width = 320;
  /** Gabor wavelength at the working resolution, px; sigma = 0.5 wavelength (about one
      octave of bandwidth). A riser 0.17 m high at 4 m is 11 px at 320x240: the band is
      tuned to edges, not to the stripe period. */
  double gabor_wavelength = 8.0;
  /** Orientations of the bank, spread symmetrically about horizontal edges: 3 at +-20 deg
      respond to edges tilted by up to ~30 deg (stairs seen at an angle, camera roll). */
  int gabor_orientations = 3;
  double gabor_spread = 0.349;  ///< rad between neighbouring orientations
  /** Edge pixels: Gabor energy of the log-linear intensity above this. The filter works on
      ln(linear intensity), so this is a contrast ratio: 0.2 is an edge of 1.22:1, the same
      in a dim stairwell as in sunlight (risers are lit ~0.55 of treads by ceiling light). */
  double edge_threshold = 0.2;
  /** ... and at least this share of the strongest energy within half a wavelength above or
      below: a strong edge's response is wider than the gap to the next step edge, and
      thinning would merge the two (a local-maximum test along the edge normal). */
  double local_max_ratio = 0.7;
  /** Probabilistic Hough (cv::HoughLinesP) at the working resolution: votes, shortest segment
      and largest gap, px. */
  int hough_votes = 20;
  int min_line_length = 24;
  int max_line_gap = 4;
  /** Stair-edge lines are within this angle of horizontal, rad. */
  double max_line_tilt = 0.436;
  /** Lines of one group are within this angle of each other, rad. */
  double parallel_tolerance = 0.105;
  /** Lines of one group overlap the group's longest line horizontally by this share of their
      own length. */
  double min_overlap = 0.5;
  /** A group has at least this many lines. */
  int min_group_lines = 3;
  /** Chirp: each gap between neighbouring lines is at most this times the gap below it (the
      spacing grows downward; slack for the alternating nosing and riser-foot edges). */
  double max_gap_ratio = 1.6;
  /** Neighbouring lines closer than this are one edge; farther than this share of the image
      height they are not one structure, px and fraction. */
  double min_gap = 3.0;
  double max_gap_fraction = 0.25;

  static const OptionTable<StairEdgeOptions>& Table();
  void Validate() const { Table().Validate(*this); }
};

/// A line segment at the input image's resolution, left end first.
struct EdgeLine {
  cv::Point2f a, b;
  double angle() const;          ///< rad, of the segment against the image x axis
  double RowAt(double x) const;  ///< image row of the (extended) line at column x
  double length() const;
};

/// Lines of one group, top of the image first.
struct ChirpGroup {
  std::vector<EdgeLine> lines;
  double x_min = 0, x_max = 0;  ///< columns the group's longest line spans
};

struct StairEdges {
  std::vector<EdgeLine> lines;  ///< every near-horizontal Hough line, merged
  std::optional<ChirpGroup> group;
  cv::Mat edges;  ///< CV_8U thinned edge map at the working resolution (255 = edge)
  std::vector<std::pair<std::string, double>> timings_ms;
};

/// The colour stage on a BGR (CV_8UC3) or grey (CV_8U) image.
StairEdges FindStairEdges(const cv::Mat& image, const StairEdgeOptions& options);

/// The best chirp group among `lines` (most lines, then longest): near-parallel, roughly
/// horizontal, overlapping, spacing non-decreasing downward within max_gap_ratio.
std::optional<ChirpGroup> FindChirpGroup(const std::vector<EdgeLine>& lines, int image_rows,
                                         const StairEdgeOptions& options);

}  // namespace etasim
