#pragma once
// Per-stage timings of a detector's Detect (Detections::timings_ms, total_ms): each Lap closes
// the stage that began at the previous one.

#include <chrono>
#include <string>
#include <utility>
#include <vector>

#include "detectors/detections.h"

namespace etasim {

class StageTimer {
 public:
  using Clock = std::chrono::steady_clock;
  explicit StageTimer(Detections& d) : d_(d), start_(Clock::now()), last_(start_) {}
  void Lap(const char* name) {
    const auto now = Clock::now();
    d_.timings_ms.emplace_back(name,
                               std::chrono::duration<double, std::milli>(now - last_).count());
    last_ = now;
  }
  /// Stages timed elsewhere (a plane extractor's own timings), appended in order.
  void Add(const std::vector<std::pair<std::string, double>>& t) {
    for (const auto& x : t) d_.timings_ms.push_back(x);
    last_ = Clock::now();
  }
  void Finish() {
    d_.total_ms = std::chrono::duration<double, std::milli>(Clock::now() - start_).count();
  }

 private:
  Detections& d_;
  Clock::time_point start_, last_;
};

}  // namespace etasim
