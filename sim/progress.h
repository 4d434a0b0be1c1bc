#pragma once
// A progress bar on stderr for long runs: redrawn in place on a terminal, a line per 10%
// otherwise (CI logs), silent with quiet.

#include <chrono>
#include <mutex>
#include <string>

namespace etasim {

class Progress {
 public:
  Progress(std::string label, size_t total, bool quiet);
  ~Progress();
  void Advance(size_t n = 1);  ///< thread-safe

 private:
  void Draw(bool final);
  std::string label_;
  size_t total_, done_ = 0;
  int last_decile_ = -1;
  bool quiet_, tty_;
  std::chrono::steady_clock::time_point start_, last_draw_;
  std::mutex mutex_;
};

}  // namespace etasim
