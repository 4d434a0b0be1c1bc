#include "sim/cli/progress.h"

#include <unistd.h>

#include <cstdio>

namespace etasim {

Progress::Progress(std::string label, size_t total, bool quiet)
    : label_(std::move(label)), total_(total), quiet_(quiet), tty_(::isatty(2)),
      start_(std::chrono::steady_clock::now()), last_draw_(start_) {}

Progress::~Progress() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!quiet_ && tty_ && done_ > 0 && !finished_) std::fputc('\n', stderr);
}

void Progress::Advance(size_t n) {
  std::lock_guard<std::mutex> lock(mutex_);
  done_ += n;
  Draw(done_ >= total_);
}

ProgressCallback Progress::Callback() {
  return [this](size_t done, size_t total) {
    std::lock_guard<std::mutex> lock(mutex_);
    total_ = total;
    if (done > done_) done_ = done;
    Draw(done_ >= total_);
  };
}

void Progress::Draw(bool final) {
  if (quiet_ || total_ == 0 || finished_) return;
  const auto now = std::chrono::steady_clock::now();
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double frac = double(done_) / double(total_);
  if (tty_) {
    if (!final && now - last_draw_ < std::chrono::milliseconds(100)) return;
    last_draw_ = now;
    const int width = 30, filled = int(frac * width);
    const double eta = done_ > 0 ? elapsed / frac - elapsed : 0.0;
    std::fprintf(stderr, "\r%s [%.*s%*s] %zu/%zu %.1fs eta %.1fs ", label_.c_str(), filled,
                 "##############################", width - filled, "", done_, total_, elapsed, eta);
    // The finished bar keeps its line, so what the run prints next starts on its own.
    if (final) std::fputc('\n', stderr), finished_ = true;
  } else {
    const int decile = int(frac * 10);
    if (decile == last_decile_ && !final) return;
    last_decile_ = decile;
    std::fprintf(stderr, "%s: %zu/%zu (%.0f%%) %.1fs\n", label_.c_str(), done_, total_, frac * 100, elapsed);
  }
  std::fflush(stderr);
}

}  // namespace etasim
