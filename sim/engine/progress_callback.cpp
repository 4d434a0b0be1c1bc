#include "sim/engine/progress_callback.h"

#include <algorithm>
#include <mutex>

namespace etasim {

struct ProgressCounter::State {
  ProgressCallback report;
  size_t total = 0;
  size_t done = 0;
  std::mutex mutex;
};

ProgressCounter::ProgressCounter(ProgressCallback report, size_t total)
    : state_(std::make_shared<State>()) {
  state_->report = std::move(report);
  state_->total = total;
}

void ProgressCounter::Advance(size_t n) {
  std::lock_guard<std::mutex> lock(state_->mutex);
  state_->done = std::min(state_->total, state_->done + n);
  if (state_->report) state_->report(state_->done, state_->total);
}

ProgressCallback ProgressCounter::Part() {
  // Each part remembers the largest `done` it reported, so out-of-order reports from its
  // threads never count a step twice.
  auto seen = std::make_shared<size_t>(0);
  auto mutex = std::make_shared<std::mutex>();
  return [this_state = state_, seen, mutex](size_t done, size_t) {
    size_t fresh = 0;
    {
      std::lock_guard<std::mutex> lock(*mutex);
      if (done > *seen) fresh = done - *seen, *seen = done;
    }
    if (fresh == 0) return;
    std::lock_guard<std::mutex> lock(this_state->mutex);
    this_state->done = std::min(this_state->total, this_state->done + fresh);
    if (this_state->report) this_state->report(this_state->done, this_state->total);
  };
}

}  // namespace etasim
