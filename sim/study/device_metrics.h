#pragma once
// What the device did in one walker's trial, from the frames it processed (TrialOutcome):
//  - valid depth: sim/engine/valid_depth.h, pooled over the walker's frames;
//  - recall: of the frames whose truth is an obstacle ahead (detectors/evaluation.h: within
//    situation_distance in the front sector, a facing wall included), those whose warning
//    announces one, as `reproduce lighting` counts it (sim/study/lighting_comparison.h);
//  - warning latency: for each run of consecutive such frames (the obstacle coming into the
//    situation distance), the time from its first frame's capture to the warning of the first
//    frame that announces it, including that frame's compute time (TrialSetup::compute_time, or
//    its measured time). The frames come as fast as the pipeline is free, so this resolves to
//    one frame period. Runs that never get a warning count in recall, not here.
// Each is NaN when the walker's frames give it nothing to measure (no depth sensor, no obstacle
// ahead, no warned run), and summaries leave those walkers out.

#include <vector>

#include "sim/engine/trial_loop.h"
#include "trials/statistics.h"

namespace etasim {

struct DeviceMetrics {
  double valid_depth = 0, recall = 0, warning_latency = 0;  ///< fractions; s
};
DeviceMetrics DeviceMetricsOf(const TrialOutcome& outcome, const TrialSetup& setup);

/// Mean and interval over the walkers of the finite values of one DeviceMetrics field.
MeanInterval SummariseFinite(const std::vector<double>& values);

}  // namespace etasim
