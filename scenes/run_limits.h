#pragma once
// Limits on the size of a run, stated up front: a request over one is refused with one line
// (exit 2) before any work, instead of running for days, filling the disk or being killed for
// memory (issue 14, "Unbounded work"). Each is well above what the shipped scenarios and the
// seed papers' studies use; larger studies split into several runs.

#include <cstddef>

namespace etasim {

/// `render --frames`: each frame writes about 7 MB (RGB, depth, IR, four truth images, a PCD),
/// so 3 000 frames (5 min at 10 Hz) are about 20 GB.
inline constexpr int kMaxRenderFrames = 3000;
/// `detect --frames`: 20 000 frames are 33 min at 10 Hz, longer than any TUM RGB-D sequence.
inline constexpr int kMaxDetectFrames = 20000;
/// Walkers of one run (`trial --walkers`, walker.count, per condition or encoding): seconds
/// each, so 10 000 are hours on two cores.
inline constexpr int kMaxWalkers = 10000;
/// Entries of world.obstacles: each is an instance of its own (scenes/scene.h, at most 65 534)
/// and a scene of 10 000 boxes already renders slowly.
inline constexpr size_t kMaxObstacles = 10000;
/// Entries of world.people: each moves and is re-meshed every frame.
inline constexpr size_t kMaxPeople = 200;
/// Points of one `etasim sweep` grid (the product of its --param lists): each is a trial run
/// of its own, so 10 000 points are days of work even with one walker each.
inline constexpr size_t kMaxSweepPoints = 10000;
/// Trials of one sweep (points x walkers), as many as an unsharded suite runs
/// (sim/study/suite_runner.cpp kMaxUnshardedTrials).
inline constexpr size_t kMaxSweepTrials = 100000;

}  // namespace etasim
