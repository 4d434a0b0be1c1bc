#pragma once
// A progress bar on stderr for long runs: redrawn in place on a terminal, a line per 10%
// otherwise (CI logs), silent with quiet. Both forms give the estimated time left from the rate
// of the units completed so far (issue 14: "a progress bar with ETA on a terminal, plain lines
// otherwise").

#include <chrono>
#include <mutex>
#include <string>

#include "sim/engine/progress_callback.h"

namespace etasim {

/// A duration for people: "42s", "3m05s", "2h07m"; "--" when not finite or negative.
std::string FormatDuration(double seconds);

/// Seconds left at the rate so far (elapsed / done per unit); NaN before the first unit.
double EtaSeconds(size_t done, size_t total, double elapsed_s);

/// The text of one progress report: the bar form ("label [####      ] 3/10 12s eta 28s") or
/// the plain line ("label: 3/10 (30%) 12s, eta 28s"); "eta --" before the first unit, "done"
/// once all are.
std::string ProgressText(const std::string& label, size_t done, size_t total, double elapsed_s,
                         bool bar);

class Progress {
 public:
  Progress(std::string label, size_t total, bool quiet);
  ~Progress();
  void Advance(size_t n = 1);  ///< thread-safe
  /// What the engine and the studies report to: each (done, total) redraws the bar (the
  /// largest `done` wins, so out-of-order reports from threads never move it back).
  ProgressCallback Callback();

 private:
  void Draw(bool final);
  std::string label_;
  size_t total_, done_ = 0;
  int last_decile_ = -1;
  bool quiet_, tty_;
  bool finished_ = false;  ///< the final bar is drawn and its line ended
  std::chrono::steady_clock::time_point start_, last_draw_;
  std::mutex mutex_;
};

}  // namespace etasim
