#pragma once
// A suite's results from its manifest (suite.json) and its trial lines (trials.jsonl): per case
// the summary (trials/trial_summary.h), detection figures and every `expect:` check, then
// results.json, junit.xml and report.html. One function for a one-machine run and for a merge of
// shards (sim/study/suite_runner.h), so that both write the same bytes.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "scenes/suite_spec.h"
#include "sim/study/suite_trial_line.h"

namespace etasim {

/// suite.json: what was run (cases, their seeds and thresholds) and the shard. Runs and merges
/// compare it without "shard" to refuse mixing different suites.
nlohmann::json SuiteManifest(const SuiteSpec& spec, int shard_index, int shard_count);

/// InputError at the expect's file:line for a figure no summary has (before any trial runs).
void ValidateSuiteFigures(const SuiteSpec& spec);

struct SuiteResults {
  nlohmann::json results;  ///< results.json without "timing"
  std::string junit;       ///< junit.xml
  std::string html;        ///< report.html
  std::vector<std::string>
      failures;  ///< table lines of what failed and by how much (none: all passed)
  bool pass = true;
  std::vector<std::pair<std::string, std::string>> plots;  ///< "plots/NAME.png", its bytes
  std::vector<std::vector<TrialRecord>> case_records;      ///< per case, the manifest's order
};

/// `trials` in any order; each case must have all its walkers (the caller checks).
SuiteResults ComputeSuiteResults(const nlohmann::json& manifest, std::vector<SuiteTrial> trials);

}  // namespace etasim
