#pragma once
// A PNG line plot of fractions (0..1) over one swept condition: what `etasim reproduce
// lighting` draws per sweep (sim/study/lighting_comparison.h). The x axis is categorical (one tick per
// condition, labelled), placed at the given positions so a numeric sweep keeps its spacing.

#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace etasim {

struct PlotSeries {
  std::string name;
  cv::Scalar color;  ///< BGR
  bool dashed = false;
  std::vector<double> values;  ///< one per x position, 0..1 (NaN: no point)
};

struct SweepPlot {
  std::string title;
  std::string x_label;
  std::vector<double> x;             ///< positions of the conditions (any increasing scale)
  std::vector<std::string> x_ticks;  ///< one label per position
  std::string y_label;
  std::vector<PlotSeries> series;
};

/// The plot as a BGR image; std::invalid_argument when a series' length differs from x's.
cv::Mat DrawSweepPlot(const SweepPlot& plot);

}  // namespace etasim
