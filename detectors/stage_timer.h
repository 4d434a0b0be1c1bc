#pragma once
// Per-stage timings of one Detect call into Detections::timings_ms and total_ms (what
// `etasim bench` and detections.jsonl report per stage).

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
  /// Records the time since the last lap (or the start) as stage `name`.
  void Lap(const char* name) {
    const auto now = Clock::now();
    d_.timings_ms.emplace_back(name,
                               std::chrono::duration<double, std::milli>(now - last_).count());
    last_ = now;
  }
  /// Appends stages timed elsewhere (a sub-step's own timings).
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
