#pragma once
// Running a suite (scenes/suite_spec.h) in a folder that survives being killed, on one machine
// or as one shard of many, and merging shards (issue 14):
//  - The work unit is one trial: (case, walker). Its seeds derive from the suite seed, the case
//    and the walker index only (sim/engine/trial_loop.h SeedsOf), never from --jobs or the shard.
//  - Shard I of N runs the units whose position in suite order is I modulo N.
//  - DIR/trials.jsonl is append-only: one line per finished trial, written whole and fsynced
//    (sim/study/suite_trial_line.h). --resume skips the trials it holds and drops a torn last line.
//  - DIR/suite.json says what was run; a resume or a merge of another suite is refused.
//  - results.json, junit.xml and report.html (sim/study/suite_results.h) are computed from the
//  lines
//    alone and written atomically: by an unsharded run at its end, or by `etasim merge`.

#include <string>
#include <vector>

#include "scenes/suite_spec.h"
#include "sim/engine/progress_callback.h"

namespace etasim {

struct SuiteShard {
  int index = 0, count = 1;
};

/// --shard "I/N" (0 <= I < N) when given, else SLURM_ARRAY_TASK_ID with SLURM_ARRAY_TASK_COUNT,
/// else JOB_COMPLETION_INDEX (Kubernetes Indexed Jobs) with ETASIM_SHARD_COUNT or
/// JOB_COMPLETION_COUNT; else the whole suite. InputError naming the flag or variable.
SuiteShard ResolveSuiteShard(const std::string& flag);

struct SuiteRunOptions {
  int jobs = 0;  ///< threads; 0 = all
  SuiteShard shard;
  bool resume = false;
  bool quiet = false;  ///< the table only when a case fails
  std::string out;
  ProgressCallback progress;  ///< each finished trial (may be empty)
};

/// Runs the suite's trials of the shard; returns the exit code (1 when a case fails).
int RunSuite(const SuiteSpec& spec, const SuiteRunOptions& options);

/// `etasim merge`: the shards' folders into `out`; returns the exit code as RunSuite's.
int MergeSuiteShards(const std::vector<std::string>& dirs, const std::string& out, bool quiet);

}  // namespace etasim
