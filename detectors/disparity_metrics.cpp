#include "detectors/disparity_metrics.h"

#include <cmath>
#include <nlohmann/json.hpp>
#include <stdexcept>

namespace etasim {

DisparityMetrics CompareDisparity(const cv::Mat& estimate, const cv::Mat& truth) {
  if (estimate.type() != CV_32FC1 || truth.type() != CV_32FC1 || estimate.size() != truth.size())
    throw std::invalid_argument(
        "CompareDisparity needs two 32-bit float disparities of the same size");
  DisparityMetrics m;
  int64_t bad1 = 0, bad2 = 0;
  double abs_sum = 0;
  for (int y = 0; y < truth.rows; ++y) {
    const float* e = estimate.ptr<float>(y);
    const float* t = truth.ptr<float>(y);
    for (int x = 0; x < truth.cols; ++x) {
      if (std::isnan(t[x])) continue;
      ++m.truth_pixels;
      if (std::isnan(e[x])) continue;
      ++m.both_pixels;
      const double err = std::abs(double(e[x]) - double(t[x]));
      abs_sum += err;
      bad1 += err > 1.0;
      bad2 += err > 2.0;
    }
  }
  if (m.truth_pixels > 0) m.coverage = double(m.both_pixels) / double(m.truth_pixels);
  if (m.both_pixels > 0) {
    m.bad1 = double(bad1) / double(m.both_pixels);
    m.bad2 = double(bad2) / double(m.both_pixels);
    m.mean_abs_error_px = abs_sum / double(m.both_pixels);
  }
  return m;
}

void to_json(nlohmann::json& j, const DisparityMetrics& m) {
  j = {{"truth_pixels", m.truth_pixels},
       {"both_pixels", m.both_pixels},
       {"coverage", m.coverage},
       {"bad1", m.bad1},
       {"bad2", m.bad2},
       {"mean_abs_error_px", m.mean_abs_error_px}};
}

}  // namespace etasim
