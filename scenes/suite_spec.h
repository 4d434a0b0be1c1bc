#pragma once
// Suites (issue 14): named sets of trial cases with thresholds, for CI gates and stress sweeps.
// A suite file lists groups; each group's cases are its scenarios x devices x walker profiles x
// replicates, each case `walkers` trials, and every case is checked against the group's
// `expect:` lines. Read strictly (scenes/yaml_reader.h): unknown keys, wrong types and malformed
// thresholds are one-line InputErrors naming file:line and key. Which figures exist is known
// only above this layer (trials/trial_summary.h, detectors/evaluation.h):
// sim/study/suite_runner.cpp checks the names before any trial runs.
//
//   name: ci                       # default: the file's stem
//   description: ...
//   seed: 1                        # the suite seed: every trial's seed derives from it
//   walkers: 4                     # trials per case (default for the groups)
//   expect: ["falls.mean <= 0.5"]  # checked on every case of every group
//   groups:
//     - name: belt                 # default g1, g2, ...
//       scenarios: [assets/scenarios/seed003_path/obstacles_2.yaml]   # or `default`
//       devices: [seed003_belt, none]   # preset names, `scenario` (its own) or `none`
//       profiles: [trained_vi_user]     # default: the scenario's own (`scenario`)
//       replicates: 1                   # cases per combination, each with its own seed
//       walkers: 4
//       baseline: none                  # the device of the cases the others are paired with
//       expect:
//         - collisions.mean <= 0.2      # FIGURE OP NUMBER, OP one of <= >= < >
//         - collisions - baseline <= 0  # paired with the baseline case: the interval's bound
//       cane_with_device: false         # the device cases walk without the profile's cane
//                                       # (the seed's device replaced it, seed 004); default true
//       paper:                          # the published figure beside ours (reports only: never
//         - figure: walking_speed.mean  # a pass or fail), one map or a list of them
//           value: 0.61
//           source: seed 003 section V
//           device: seed003_belt        # optional: only the cases of that device

#include <cstdint>
#include <string>
#include <vector>

namespace etasim {

struct SuiteExpect {
  std::string text;     ///< as written, for reports
  std::string figure;   ///< "collisions.mean", "detection.object.recall", or a metric when paired
  bool paired = false;  ///< "METRIC - baseline OP X": the paired difference to the baseline case
  std::string op;       ///< "<=", ">=", "<" or ">"
  double bound = 0;
  std::string file;
  int line = 0;
  /// Whether `value` satisfies the threshold.
  bool Holds(double value) const;
};

/// "FIGURE OP NUMBER" or "METRIC - baseline OP NUMBER"; InputError at (file, line, key) when
/// malformed.
SuiteExpect ParseSuiteExpect(const std::string& text, const std::string& file, int line,
                             const std::string& key);

/// A published figure to show beside the case's own (the `replication` suite): the report says
/// whether it lies inside the case's 95 % interval. Not a threshold.
struct SuitePaper {
  std::string figure;  ///< a summary figure, as in `expect:` ("walking_speed.mean")
  double value = 0;
  std::string source;  ///< "seed 003 section V"
  std::string file;
  int line = 0;
};

struct SuiteCase {
  std::string id;  ///< "group/scenario/device/profile[/rN]", unique in the suite
  std::string group;
  std::string scenario;  ///< "default" or the resolved path of a scenario file
  std::string device;    ///< a device preset, "scenario" or "none"
  std::string profile;   ///< a walker profile, or "scenario"
  int replicate = 0;
  int walkers = 1;
  uint64_t seed = 0;  ///< the trial seed of this case: a function of the suite seed and replicate
  std::string baseline;      ///< id of the case this one is paired with ("" for none)
  bool is_baseline = false;  ///< a reference for the others: not checked itself
  std::vector<SuiteExpect> expects;
  bool no_cane = false;  ///< a device case of a group with cane_with_device: false
  std::vector<SuitePaper> paper;
};

struct SuiteSpec {
  std::string name, description, file;
  std::string sha256;  ///< of the suite file's text
  uint64_t seed = 1;
  std::vector<SuiteCase> cases;
  size_t trials() const;  ///< sum of the cases' walkers
};

/// The built-in suites (scenes/suites/*.yaml), sorted.
std::vector<std::string> SuiteNames();
/// A built-in suite by name, or a suite file (a path, or a name ending in .yaml).
SuiteSpec LoadSuite(const std::string& name_or_path);
/// Parses suite text; `file` names it in messages and resolves relative scenario paths.
SuiteSpec ParseSuite(const std::string& text, const std::string& file);

/// The trial seed of replicate `r` of a suite seeded `seed` (splitmix64 of both): shards and
/// job counts never enter it.
uint64_t SuiteCaseSeed(uint64_t seed, int replicate);

}  // namespace etasim
