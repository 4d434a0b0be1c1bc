#pragma once
// How long runs say how far they are, without knowing who listens: the CLI draws a bar
// (sim/cli/progress.h), tests and studies pass nothing or count. The engine and the studies
// take a callback so that they depend on no terminal code.

#include <cstddef>
#include <functional>
#include <memory>

namespace etasim {

/// Called with the steps done so far and the run's total. Thread-safe callers may call it from
/// several threads; reports may arrive out of order (a listener keeps the largest `done`).
using ProgressCallback = std::function<void(size_t done, size_t total)>;

/// Counts the steps of a run made of several parts (e.g. several trial batches) towards one
/// total, and reports each step to `report`. Thread-safe.
class ProgressCounter {
 public:
  ProgressCounter(ProgressCallback report, size_t total);
  void Advance(size_t n = 1);
  /// A callback for one part: the part's own (done, total) reports advance this counter by
  /// what the part newly did.
  ProgressCallback Part();

 private:
  struct State;
  std::shared_ptr<State> state_;
};

}  // namespace etasim
