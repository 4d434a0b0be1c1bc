#pragma once
// A progress bar on stderr for long runs: redrawn in place on a terminal, a line per 10%
// otherwise (CI logs), silent with quiet.

#include <chrono>
#include <mutex>
#include <string>

#include "sim/engine/progress_callback.h"

namespace etasim {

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
