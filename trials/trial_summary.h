#pragma once
// Statistics over walkers: means with 95 % confidence intervals (Student t), completion
// proportions with Wilson intervals (trials/statistics.h), the form the results.json contract
// reports every metric in (docs/ARCHITECTURE.md §7), and the completion rows and warnings every
// comparison table shows.

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "trials/statistics.h"
#include "trials/trial_record.h"

namespace etasim {

/// Mean, sd and Student-t 95 % interval, clipped at 0 when `non_negative` (trial metrics are;
/// differences between two devices are not).
MeanInterval Summarise(const std::vector<double>& values, bool non_negative = true);
nlohmann::json ToJson(const MeanInterval& m);  ///< {mean, ci95: [lo, hi], sd, n}
/// {fraction, ci95: [lo, hi] (Wilson), count, n}
nlohmann::json ToJson(const ProportionInterval& p);
/// {mean, ci95: [lo, hi], t, p, dof, n}; t and p are null where the test is undefined.
nlohmann::json ToJson(const DifferenceTest& d);
/// The difference as ToJson() states it: every figure rounded as it rounds it (t and p stay NaN
/// where they are null), so that tables printed from it show the file's digits.
DifferenceTest Rounded(const DifferenceTest& d);

/// How a trial ended: exactly one of these is true for every trial.
enum class TrialOutcomeKind { kReachedGoal, kTurnedBack, kFell, kTimedOut };
TrialOutcomeKind OutcomeOf(const TrialRecord& r);

/// The summary of a set of trials, typed: each metric's mean, sd, n and 95 % interval, the
/// completion proportions with their Wilson intervals and why walkers did not reach the goal.
/// ToJson() is the results.json "summary" block; suite thresholds (scenes/suite_spec.h) name
/// its fields through Figure().
struct TrialSummary {
  /// The per-trial metrics in results.json order, each with a member of TrialSummary and the
  /// trial's value (one place lists them: Of, ToJson, Figure and paired comparisons use it).
  struct Metric {
    const char* name;
    MeanInterval TrialSummary::*summary;
    double (*value)(const TrialMetrics&);
  };
  static const std::vector<Metric>& Metrics();

  MeanInterval collisions, head_collisions, falls, near_misses, stops, warnings_sent,
      warnings_perceived, warnings_misread, walking_speed, ppws, time, path_efficiency;
  /// Indexed by TrialOutcomeKind (CompletionRows() order).
  ProportionInterval completion[4];
  struct NotReached {
    std::string outcome, reason;
    int walkers = 0;
  };
  std::vector<NotReached> not_reached;  ///< most walkers first

  static TrialSummary Of(const std::vector<TrialRecord>& records);
  /// {"collisions", "head_collisions", "falls", "near_misses", "stops", "warnings_sent",
  ///  "warnings_perceived", "warnings_misread", "walking_speed", "ppws", "time",
  ///  "path_efficiency": {mean, ci95: [lo, hi], sd, n}, "reached_goal": fraction,
  ///  "turned_back": fraction, "completion": CompletionJson}
  nlohmann::json ToJson() const;
  /// The inverse of ToJson(): a results.json "summary" block read back strictly. Every key
  /// ToJson() writes must be there with its type and no other key may be; else an InputError
  /// of one line naming `where` (the file), the key path and the bad value.
  /// ToJson(FromJson(ToJson(s))) == ToJson(s).
  static TrialSummary FromJson(const nlohmann::json& j, const std::string& where);
  /// {"reached_goal", "turned_back", "fell", "timed_out": {...}, "not_reached": [...]}
  nlohmann::json CompletionToJson() const;

  /// A figure by name: "METRIC.mean|sd|n|ci95_lo|ci95_hi", "OUTCOME.fraction|count|n|ci95_lo|
  /// ci95_hi" (OUTCOME one of CompletionRows()), and "OUTCOME" alone for its fraction.
  /// nullopt for an unknown name.
  std::optional<double> Figure(const std::string& name) const;
  /// Every name Figure() knows, for messages.
  static std::vector<std::string> FigureNames();

  /// The summary as results.json states it: every mean, sd, bound and fraction rounded as
  /// ToJson() rounds it, so that tables printed from it show the file's digits.
  TrialSummary Rounded() const;
  /// The completion proportion of `outcome`.
  const ProportionInterval& Completion(TrialOutcomeKind outcome) const {
    return completion[int(outcome)];
  }
};

/// TrialSummary::Of(records).ToJson().
nlohmann::json SummaryJson(const std::vector<TrialRecord>& records);

/// {"reached_goal", "turned_back", "fell", "timed_out": {fraction, ci95, count, n},
///  "not_reached": [{"outcome", "reason", "walkers"}] (most walkers first): why the others
///  did not reach the goal; for turning back the walker's own words (trials/walker_agent.h
///  turn_back_reason()), for falls and time-outs where and what they last perceived}
nlohmann::json CompletionJson(const std::vector<TrialRecord>& records);

/// The completion outcomes in the order the tables show them: {key, label}.
const std::vector<std::pair<const char*, const char*>>& CompletionRows();

/// "40% [17, 69]": a completion proportion with its Wilson interval, in percent (of the
/// fraction and bounds rounded as results.json has them).
std::string ProportionText(const ProportionInterval& p);

/// "p = 0.012", "p < 0.001", or "" when `p` (a DifferenceTest's p) is undefined (NaN, null in
/// the JSON).
std::string PValueText(double p);

/// Arms of a comparison: a label and its summary.
using ArmSummaries = std::vector<std::pair<std::string, TrialSummary>>;

/// The warning a comparison table prints when its arms did not complete alike, or "" when
/// they did. Criterion: any completion outcome (reached goal, turned back, fell, timed out)
/// differs by more than kCompletionTolerance between two arms. Chosen over "Wilson intervals
/// do not overlap" because the warning is about comparability, not significance: with 10
/// walkers per arm the intervals are ~60 points wide, so arms of 100 % and 60 % reached goal
/// overlap, yet their collision and speed rows then describe different walks.
std::string CompletionWarning(const ArmSummaries& arms);
constexpr double kCompletionTolerance = 0.10;

/// "9 turned back: 8 blind side-steps without getting forward, last on ... (at stairs down)",
/// one line per not_reached entry of a summary; none when every walker reached the goal.
std::vector<std::string> NotReachedLines(const TrialSummary& summary);

/// One walker's line of trials.jsonl: walker, seed, profile, preferred speed, metrics, events
/// and the path (one sample per 0.5 s), numbers rounded so that the file is byte-stable.
nlohmann::json TrialJson(const TrialRecord& r);
/// One walker's metrics as JSON, the one list of their fields: rounded for people (TrialJson),
/// or in full precision (`rounded` false: suite trial lines, read back exactly).
nlohmann::json MetricsJson(const TrialMetrics& m, bool rounded = true);

}  // namespace etasim
