#include "sim/study/reproduce_seed003_decisions.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>

#include "detectors/path_decision_truth.h"
#include "scenes/scenario_loader.h"

namespace etasim {
namespace {

constexpr const char* kSet = "scenarios/seed003_decisions";
constexpr const char* kDetector = "stereo_path_finder";

/// What the belt makes the user feel (seed 003 Table 1, plus Table 3's alert): blocked outranks
/// the head alert, which outranks a turn (detectors/stereo_path_finder.h).
enum class Felt { kStraight, kLeft, kRight, kBlocked, kHead };
constexpr int kFeltCount = 5;
constexpr const char* kFeltNames[kFeltCount] = {"straight", "left", "right", "blocked", "head"};

/// The detector's decision, read back from its Warning (the mapping of stereo_path_finder.h).
Felt FeltOf(const Warning& w) {
  switch (w.cls) {
    case Warning::Class::kNone:
      return Felt::kStraight;
    case Warning::Class::kBlocked:
      return Felt::kBlocked;
    default:
      if (w.head_height) return Felt::kHead;
      // A turn is warned as an obstacle on the side the user turns away from.
      return w.direction == Warning::Direction::kRight  ? Felt::kLeft
             : w.direction == Warning::Direction::kLeft ? Felt::kRight
                                                        : Felt::kStraight;
  }
}

Felt FeltOf(const PathTruth& t) {
  using A = PathDecision::Action;
  if (t.action == A::kBlocked) return Felt::kBlocked;
  if (t.head_alert) return Felt::kHead;
  return t.action == A::kLeft    ? Felt::kLeft
         : t.action == A::kRight ? Felt::kRight
                                 : Felt::kStraight;
}

std::string Metres(double d) {
  char b[16];
  if (std::isfinite(d))
    std::snprintf(b, sizeof b, "%.2f", d);
  else
    std::snprintf(b, sizeof b, "free");
  return b;
}

/// Why the detector felt `said` where the scene called for `truth`: the likely cause, one line.
std::string Why(Felt truth, Felt said) {
  using enum Felt;
  if (truth == kBlocked)
    return "too few Canny edges on the near surface: its disparity stays 0 (unmatched), so a "
           "region's mode reads free";
  if (said == kBlocked)
    return "near disparities spread by the bicubic fill over all three regions (every mode > 130)";
  if (truth == kHead)
    return "the head window's mode is not the board's level: few edges on it, the fill takes the "
           "background";
  if (said == kHead)
    return "the head window's mode > 100 from a near floor or a fill artefact the truth does not "
           "count";
  if (said == kStraight)
    return "the obstacle's edges are too few: its region's mode stays at the background's, the "
           "centre looks free";
  if (truth == kStraight)
    return "a side region's mode fell below the centre's: floor and sky give every region low "
           "modes and the smallest wins";
  return "both free sides have low background modes close together: the smaller wins, not the "
         "freer";
}

}  // namespace

size_t Seed003DecisionFrames(const ReproduceDetectionOptions& o) {
  return ScenariosIn(kSet).size() * size_t(o.decision_frames);
}

nlohmann::json ReproduceSeed003Decisions(const ReproduceDetectionOptions& o,
                                         ProgressCounter& progress, std::string& text) {
  const auto files = ScenariosIn(kSet);
  const WornDetector& worn = WornDetectorOf(kDetector);
  Appendf(
      text,
      "\nSeed 003 Tables 2-3 (reproduced): stereo_path_finder's decision on %s (%s), standing %d "
      "frames in each\n"
      "scene of assets/%s, against the decision the scene's geometry calls for "
      "(detectors/path_decision_truth.h)\n",
      worn.preset.c_str(), worn.why.c_str(), o.decision_frames, kSet);
  Appendf(text, "%-22s %-26s %-9s %-30s %s\n", "scene", "true clearance L / C / R", "truth",
          "said (frames)", "head cover");
  std::array<std::array<int, kFeltCount>, kFeltCount> confusion{};
  int head_tp = 0, head_fp = 0, head_fn = 0, right = 0, total = 0;
  nlohmann::json j = {{"device", worn.preset}, {"frames_per_scene", o.decision_frames}};
  for (const auto& file : files) {
    const Scenario s = WornBy(LoadScenario(file), worn, 1.0);
    std::vector<std::pair<PathTruth, Warning>> frames(size_t(o.decision_frames));
    FrameSourceOptions fo;
    fo.frames = o.decision_frames, fo.walk = false;
    RunScenario(s, kDetector, fo, progress, [&](const RunFrame& f) {
      frames[f.index] = {TruePathDecision(*f.frame.truth, f.frame.observed.intrinsics,
                                          f.frame.observed.stereo_baseline),
                         f.detections.warning};
    });
    std::map<std::string, int> said;
    nlohmann::json jf = nlohmann::json::array();
    for (const auto& [t, w] : frames) {
      const Felt ft = FeltOf(t), fw = FeltOf(w);
      ++confusion[size_t(ft)][size_t(fw)];
      ++said[kFeltNames[int(fw)]];
      right += ft == fw, ++total;
      // Blocked outranks the head alert in the warning, so the alert is scored where neither is
      // blocked.
      if (ft != Felt::kBlocked && fw != Felt::kBlocked)
        head_tp += t.head_alert && w.head_height, head_fp += !t.head_alert && w.head_height,
            head_fn += t.head_alert && !w.head_height;
      jf.push_back({{"truth", kFeltNames[int(ft)]},
                    {"said", kFeltNames[int(fw)]},
                    {"clearance_m",
                     {Metres(t.clearance[0]), Metres(t.clearance[1]), Metres(t.clearance[2])}},
                    {"head_cover", t.head_cover}});
    }
    const PathTruth& t0 = frames.front().first;
    std::string said_text;
    for (const auto& [name, n] : said)
      said_text += (said_text.empty() ? "" : ", ") + name + " " + std::to_string(n);
    const std::string clear =
        Metres(t0.clearance[0]) + " / " + Metres(t0.clearance[1]) + " / " + Metres(t0.clearance[2]);
    const std::string name = std::filesystem::path(file).stem().string();
    Appendf(text, "%-22s %-26s %-9s %-30s %.2f\n", name.c_str(), clear.c_str(),
            kFeltNames[int(FeltOf(t0))], said_text.c_str(), t0.head_cover);
    j["scenes"][name] = jf;
    if (name == std::filesystem::path(files.front()).stem().string())
      j["thresholds_m"] = {{"blocked_nearer_than", t0.blocked_distance},
                           {"head_nearer_than", t0.head_distance}};
  }
  Appendf(
      text,
      "decision accuracy %d/%d = %.1f%%; head alert (frames not blocked): %d right, %d false, %d "
      "missed\n",
      right, total, total ? 100.0 * right / total : 0.0, head_tp, head_fp, head_fn);
  nlohmann::json why = nlohmann::json::array();
  for (int r = 0; r < kFeltCount; ++r)
    for (int c = 0; c < kFeltCount; ++c) {
      if (r == c || confusion[size_t(r)][size_t(c)] == 0) continue;
      const std::string reason = Why(Felt(r), Felt(c));
      Appendf(text, "  %d %s -> %s: %s\n", confusion[size_t(r)][size_t(c)], kFeltNames[r],
              kFeltNames[c], reason.c_str());
      why.push_back({{"truth", kFeltNames[r]},
                     {"said", kFeltNames[c]},
                     {"frames", confusion[size_t(r)][size_t(c)]},
                     {"why", reason}});
    }
  Appendf(
      text,
      "seed 003 (paper): no per-frame decision accuracy; users avoided obstacles with about 95 %% "
      "accuracy (Table 4:\n"
      "95.6 / 95.0 / 95.4 %% by age group), which also counts the user's own response to the "
      "belt\n");
  nlohmann::json labels = nlohmann::json::array();
  for (const char* n : kFeltNames) labels.push_back(n);
  j["confusion"] = {
      {"labels", labels}, {"rows", "truth"}, {"columns", "said"}, {"matrix", confusion}};
  j["accuracy"] = total ? double(right) / total : 0.0;
  j["head_alert"] = {{"right", head_tp}, {"false", head_fp}, {"missed", head_fn}};
  j["disagreements"] = why;
  j["seed003_user_avoidance_accuracy"] = 0.95;
  return j;
}

}  // namespace etasim
