#pragma once
// A PNG dot plot of one figure over labelled rows (a suite's cases, sim/study/suite_report.h): each
// row's value with its 95 % interval as a bar, its threshold as a red tick and a published
// figure as a blue diamond. Rows are horizontal so that long case names stay readable in a
// paper; the value axis is scaled to everything drawn.

#include <cmath>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace etasim {

struct IntervalRow {
  std::string label;
  double value = NAN;         ///< NaN: no point (drawn as "none")
  double lo = NAN, hi = NAN;  ///< the interval; NaN: none
  double bound = NAN;         ///< a threshold; NaN: none
  double reference = NAN;     ///< a published figure; NaN: none
  bool pass = true;           ///< false: the point is drawn red
};

struct IntervalPlot {
  std::string title;
  std::string x_label;
  std::vector<IntervalRow> rows;
};

/// The plot as a BGR image; std::invalid_argument when it has no rows.
cv::Mat DrawIntervalPlot(const IntervalPlot& plot);

}  // namespace etasim
