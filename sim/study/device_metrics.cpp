#include "sim/study/device_metrics.h"

#include <cmath>
#include <limits>

#include "trials/trial_summary.h"

namespace etasim {

DeviceMetrics DeviceMetricsOf(const TrialOutcome& o, const TrialSetup& setup) {
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  DeviceMetrics m{o.depth.fraction(), kNaN, kNaN};
  int obstacle_frames = 0, warned_frames = 0, warned_runs = 0;
  double latency_sum = 0;
  double run_start = kNaN;  // capture time of the current run's first frame; NaN: no run open
  bool run_warned = false;
  for (const FrameEvaluation& e : o.detection) {
    if (e.truth != Situation::kObstacle) {
      run_start = kNaN;
      continue;
    }
    ++obstacle_frames;
    if (std::isnan(run_start)) run_start = e.timestamp, run_warned = false;
    if (e.predicted != Situation::kObstacle) continue;
    ++warned_frames;
    if (run_warned) continue;
    run_warned = true;
    const double compute = setup.measured_compute_time ? e.total_ms / 1000 : setup.compute_time;
    latency_sum += e.timestamp - run_start + compute;
    ++warned_runs;
  }
  if (obstacle_frames > 0) m.recall = double(warned_frames) / obstacle_frames;
  if (warned_runs > 0) m.warning_latency = latency_sum / warned_runs;
  return m;
}

MeanInterval SummariseFinite(const std::vector<double>& values) {
  std::vector<double> finite;
  for (const double v : values)
    if (std::isfinite(v)) finite.push_back(v);
  return Summarise(finite);
}

}  // namespace etasim
