#include "trials/speed_law.h"

#include <algorithm>
#include <cmath>

#include "scenes/person.h"
#include "trials/long_cane.h"

namespace etasim {

double StoppingSpeed(double clear, double latency, double decel) {
  if (clear <= 0) return 0;
  const double tr = std::max(0.0, latency);
  return decel * (std::sqrt(tr * tr + 2 * clear / decel) - tr);
}

double StoppingDistance(double v, double latency, double decel) {
  return v * std::max(0.0, latency) + v * v / (2 * decel);
}

double CaneStoppingSpeed(double reach, double latency, double decel, double height) {
  // Both terms grow with v (StrideLength is non-decreasing), so the root is bracketed by 0 and
  // the speed that ignores the step; bisection, because the stride is clamped piecewise.
  auto excess = [&](double v) {
    return StoppingDistance(v, latency, decel) + StrideLength(v, height) / 2 - reach;
  };
  if (excess(0) >= 0) return 0;
  double lo = 0, hi = StoppingSpeed(reach, latency, decel);
  for (int i = 0; i < 60; ++i) {
    const double mid = (lo + hi) / 2;
    (excess(mid) > 0 ? hi : lo) = mid;
  }
  return lo;
}

double CaneLatencyWhileWalking(const WalkerProfile& w) {
  return kCaneFeelTime + w.perception_load.walking_rt;
}

double CaneLawSpeed(const WalkerProfile& w, double front) {
  return CaneStoppingSpeed(w.cane_reach - front, CaneLatencyWhileWalking(w), w.comfortable_decel,
                           w.height);
}

}  // namespace etasim
