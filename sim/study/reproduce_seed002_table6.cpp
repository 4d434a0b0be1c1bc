#include "sim/study/reproduce_seed002_table6.h"

#include <cstdio>

#include "scenes/scenario_loader.h"

namespace etasim {
namespace {

constexpr const char* kSet = "scenarios/seed002_table6";
/// Frames 0.1 s apart on every device (the Kinect's 10 Hz; the stereo camera's own 1 Hz would
/// see other poses of the same walk).
constexpr double kRate = 10.0;
constexpr const char* kNames[kSituationCount] = {"obstacle", "upstairs", "downstairs",
                                                 "barrier free"};

/// Seed 002 Table 6, rows expected (truth), columns actual output.
constexpr int64_t kSeed002[kSituationCount][kSituationCount] = {
    {1660, 0, 0, 24}, {30, 382, 0, 0}, {0, 0, 248, 13}, {8, 0, 0, 524}};

/// Why a detector said `said` where the scene holds `truth`: the likely cause, in one line.
std::string Why(const WornDetector& w, int truth, int said) {
  const auto T = static_cast<Situation>(truth), S = static_cast<Situation>(said);
  using enum Situation;
  if (!w.reports[size_t(truth)])
    return "its Warning has no " + std::string(kNames[truth]) +
           " class, so these frames can only read as something else";
  if (T == kUpstairs && S == kObstacle)
    return "the first risers stand in the way like a box (seed 002 section 3.7 has the same "
           "confusion: 30 of 412)";
  if (T == kDownstairs && S == kBarrierFree)
    return "the treads below the top nosing are out of sight or the edge is beyond what it "
           "measures (seed 002: 13 of 261)";
  if (w.detector == "stereo_path_finder" && T == kObstacle && S == kBarrierFree)
    return "its obstacles are turns, warned left/right (the way ahead then counts as free), or "
           "unmatched on plain paint";
  if (T == kObstacle && S == kBarrierFree)
    return "the obstacle missed, or warned left/right or beyond 3 m (seed 002: 24 of 1684, 'a "
           "large size break in the depth map')";
  if (T == kBarrierFree && S == kObstacle)
    return "a false alarm: floor, far wall or depth noise taken for an obstacle (seed 002: 8 of "
           "532)";
  if (T == kBarrierFree)
    return "a false flight: floor texture or depth noise read as steps (seed 002: none)";
  if (T == kObstacle) return "an obstacle's front and top read as two step levels (seed 002: none)";
  if (T == kDownstairs && S == kObstacle)
    return "the treads below the floor survive the ground removal and are warned as an obstacle "
           "first (seed 002: none)";
  if ((T == kUpstairs && S == kDownstairs) || (T == kDownstairs && S == kUpstairs))
    return "the flight seen, its direction wrong (seed 002: none)";
  if (S == kBarrierFree)
    return "the flight beyond its range or too few steps in view (seed 002: 0 of 412 rising)";
  return "the landing or the wall beyond the flight warned first (seed 002: none)";
}

}  // namespace

size_t Seed002Table6Frames(const ReproduceDetectionOptions& o) {
  return WornDetectors().size() * ScenariosIn(kSet).size() * size_t(o.table6_frames);
}

nlohmann::json ReproduceSeed002Table6(const ReproduceDetectionOptions& o, ProgressCounter& progress,
                                      std::string& text) {
  const auto files = ScenariosIn(kSet);
  std::vector<Scenario> scenes;
  for (const auto& f : files) scenes.push_back(LoadScenario(f));
  nlohmann::json j = {{"scenes", nlohmann::json::array()}, {"frames_per_scene", o.table6_frames}};
  for (const auto& s : scenes) j["scenes"].push_back(s.name);
  nlohmann::json paper = nlohmann::json::array();
  for (const auto& row : kSeed002) paper.push_back(row);
  j["seed002"] = {{"labels", {"obstacle", "upstairs", "downstairs", "barrier_free"}},
                  {"matrix", paper},
                  {"accuracy", 2814.0 / 2889.0}};

  Appendf(
      text,
      "\nSeed 002 Table 6 (reproduced): situations ahead, rows the truth (detectors/evaluation.h), "
      "columns what the\n"
      "warning says; %zu scenes (assets/%s) x %d frames walked, each detector on its seed's "
      "device\n",
      files.size(), kSet, o.table6_frames);
  Appendf(text, "%-26s %-13s %9s %9s %10s %9s %7s\n", "", "truth", "obstacle", "upstairs",
          "downstairs", "free", "rate");
  auto matrix = [&](const std::string& who, const auto& m,
                    const std::array<double, kSituationCount>& rate, int64_t trace, int64_t total) {
    for (int r = 0; r < kSituationCount; ++r)
      Appendf(text, "%-26s %-13s %9lld %9lld %10lld %9lld %6.1f%%\n", r == 0 ? who.c_str() : "",
              kNames[r], (long long)m[r][0], (long long)m[r][1], (long long)m[r][2],
              (long long)m[r][3], 100 * rate[size_t(r)]);
    Appendf(text, "%-26s %-13s %lld/%lld = %.1f%%\n", "", "accuracy", (long long)trace,
            (long long)total, total ? 100.0 * double(trace) / double(total) : 0.0);
  };
  {
    std::array<double, kSituationCount> rate{};
    int64_t trace = 0, total = 0;
    for (int r = 0; r < kSituationCount; ++r) {
      int64_t row = 0;
      for (int c = 0; c < kSituationCount; ++c) row += kSeed002[r][c];
      rate[size_t(r)] = double(kSeed002[r][r]) / double(row);
      trace += kSeed002[r][r], total += row;
    }
    matrix("seed 002 (paper, Kinect)", kSeed002, rate, trace, total);
  }

  for (const WornDetector& w : WornDetectors()) {
    std::vector<FrameEvaluation> all;
    for (const auto& s : scenes) {
      FrameSourceOptions fo;
      fo.frames = o.table6_frames, fo.walk = true;
      const auto e = RunScenario(WornBy(s, w, kRate), w.detector, fo, progress);
      all.insert(all.end(), e.begin(), e.end());
    }
    const EvaluationSummary sum = Summarise(all);
    int64_t trace = 0, total = 0;
    for (int r = 0; r < kSituationCount; ++r)
      for (int c = 0; c < kSituationCount; ++c)
        total += sum.confusion[r][c], trace += r == c ? sum.confusion[r][c] : 0;
    matrix(w.detector, sum.confusion, sum.recognition_rate, trace, total);
    Appendf(text, "%-26s on %s (%s)\n", "", w.preset.c_str(), w.why.c_str());
    nlohmann::json why = nlohmann::json::array();
    for (int r = 0; r < kSituationCount; ++r)
      for (int c = 0; c < kSituationCount; ++c) {
        if (r == c || sum.confusion[r][c] == 0) continue;
        const std::string reason = Why(w, r, c);
        Appendf(text, "%-26s %lld %s -> %s: %s\n", "", (long long)sum.confusion[r][c], kNames[r],
                kNames[c], reason.c_str());
        why.push_back({{"truth", ToString(Situation(r))},
                       {"said", ToString(Situation(c))},
                       {"frames", sum.confusion[r][c]},
                       {"why", reason}});
      }
    nlohmann::json reports = nlohmann::json::array();
    for (int r = 0; r < kSituationCount; ++r)
      if (w.reports[size_t(r)]) reports.push_back(ToString(Situation(r)));
    j["detectors"][w.detector] = {{"device", w.preset},
                                  {"reports", reports},
                                  {"confusion", sum.ToJson()["confusion"]},
                                  {"disagreements", why}};
  }
  return j;
}

}  // namespace etasim
