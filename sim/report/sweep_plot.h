#pragma once
// A PNG line plot over one swept condition: what `etasim reproduce lighting` draws per sweep
// (sim/study/lighting_comparison.h, fractions 0..1) and `etasim sweep` per metric and parameter
// (sim/study/sweep_outputs.h, with each mean's 95 % interval as a band). The x axis is categorical
// (one tick per condition, labelled), placed at the given positions so a numeric sweep keeps its
// spacing.

#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace etasim {

struct PlotSeries {
  std::string name;
  cv::Scalar color;  ///< BGR
  bool dashed = false;
  std::vector<double> values;  ///< one per x position, in y_min..y_max (NaN: no point)
  /// A band around the line (a confidence interval), drawn translucent: empty, or one bound per
  /// x position each (NaN: no band there).
  std::vector<double> band_lo, band_hi;
};

struct SweepPlot {
  std::string title;
  std::string x_label;
  std::vector<double> x;             ///< positions of the conditions (any increasing scale)
  std::vector<std::string> x_ticks;  ///< one label per position
  std::string y_label;
  double y_min = 0, y_max = 1;  ///< the y axis, five grid steps
  std::vector<PlotSeries> series;
};

/// The plot as a BGR image; std::invalid_argument when a series' length (or its band's) differs
/// from x's, or y_max <= y_min.
cv::Mat DrawSweepPlot(const SweepPlot& plot);

}  // namespace etasim
