#include "sim/cli/progress.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace etasim {

std::string FormatDuration(double s) {
  if (!std::isfinite(s) || s < 0) return "--";
  const long t = std::lround(s);
  char buf[32];
  if (t < 60)
    std::snprintf(buf, sizeof buf, "%lds", t);
  else if (t < 3600)
    std::snprintf(buf, sizeof buf, "%ldm%02lds", t / 60, t % 60);
  else
    std::snprintf(buf, sizeof buf, "%ldh%02ldm", t / 3600, (t % 3600) / 60);
  return buf;
}

double EtaSeconds(size_t done, size_t total, double elapsed_s) {
  if (done == 0) return NAN;
  if (done >= total) return 0;
  return elapsed_s / double(done) * double(total - done);
}

std::string ProgressText(const std::string& label, size_t done, size_t total, double elapsed_s,
                         bool bar) {
  const double frac = total > 0 ? double(done) / double(total) : 1.0;
  const std::string eta =
      done >= total ? "done" : "eta " + FormatDuration(EtaSeconds(done, total, elapsed_s));
  char buf[256];
  if (bar) {
    constexpr int kWidth = 30;
    const int filled = int(std::min(1.0, frac) * kWidth);
    std::snprintf(buf, sizeof buf, "%s [%.*s%*s] %zu/%zu %s %s", label.c_str(), filled,
                  "##############################", kWidth - filled, "", done, total,
                  FormatDuration(elapsed_s).c_str(), eta.c_str());
  } else {
    std::snprintf(buf, sizeof buf, "%s: %zu/%zu (%.0f%%) %s, %s", label.c_str(), done, total,
                  frac * 100, FormatDuration(elapsed_s).c_str(), eta.c_str());
  }
  return buf;
}

Progress::Progress(std::string label, size_t total, bool quiet)
    : label_(std::move(label)),
      total_(total),
      quiet_(quiet),
      tty_(::isatty(2)),
      start_(std::chrono::steady_clock::now()),
      last_draw_(start_) {}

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
  if (tty_) {
    if (!final && now - last_draw_ < std::chrono::milliseconds(100)) return;
    last_draw_ = now;
    // Trailing blanks wipe what a longer earlier line left behind.
    std::fprintf(stderr, "\r%s   ", ProgressText(label_, done_, total_, elapsed, true).c_str());
    // The finished bar keeps its line, so what the run prints next starts on its own.
    if (final) std::fputc('\n', stderr), finished_ = true;
  } else {
    const int decile = int(double(done_) / double(total_) * 10);
    if (decile == last_decile_ && !final) return;
    last_decile_ = decile;
    std::fprintf(stderr, "%s\n", ProgressText(label_, done_, total_, elapsed, false).c_str());
  }
  std::fflush(stderr);
}

}  // namespace etasim
