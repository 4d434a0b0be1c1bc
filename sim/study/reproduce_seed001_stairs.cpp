#include "sim/study/reproduce_seed001_stairs.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "detectors/stair_walk_score.h"
#include "scenes/scenario_loader.h"
#include "trials/walker_profile.h"

namespace etasim {
namespace {

constexpr const char* kSet = "scenarios/stairs";
constexpr double kSeedRate = 0.829;  // seed 001 abstract: "the detection rate is about 82.9%"

/// The detectors whose Warning names flights (stairs up / down; a drop is not a flight).
std::vector<WornDetector> StairDetectors() {
  std::vector<WornDetector> d;
  for (const auto& w : WornDetectors())
    if (w.reports[size_t(Situation::kUpstairs)] && w.reports[size_t(Situation::kDownstairs)])
      d.push_back(w);
  return d;
}

/// Why a detector's distance to the first step is off by more than 10 cm (its own method).
std::string DistanceWhy(const std::string& detector) {
  if (detector == "vdisparity_region_growth")
    return "a rising flight starts at the lowest region left after ground removal (TH1 = 35, "
           "detectors/vdisparity_region_growth.cpp): "
           "the low first steps go with the ground, so it measures to a later riser";
  return "it measures to the nearest step level it segments, not to the first nosing";
}

struct Scored {
  StairWalkScore all, visible;
  std::vector<double> errors;  ///< |distance error| of the detected positives in sight, m
  double Median() const {
    if (errors.empty()) return 0;
    std::vector<double> e = errors;
    std::nth_element(e.begin(), e.begin() + e.size() / 2, e.end());
    return e[e.size() / 2];
  }
  nlohmann::json ToJson() const {
    return {{"window", all.ToJson()},
            {"in_sight", visible.ToJson()},
            {"distance_error_m",
             {{"median", Median()}, {"max", visible.max_abs_error}, {"count", errors.size()}}}};
  }
};

void Add(Scored& s, const Detections& d, const StairTruth& t) {
  s.all.Add(d, t);
  const int before = s.visible.detected;
  s.visible.Add(d, t);
  if (s.visible.detected > before) s.errors.push_back(std::abs(d.warning.distance - t.distance));
}

}  // namespace

size_t Seed001StairFrames(const ReproduceDetectionOptions& o) {
  return StairDetectors().size() * ScenariosIn(kSet).size() * size_t(o.stair_frames);
}

nlohmann::json ReproduceSeed001Stairs(const ReproduceDetectionOptions& o, ProgressCounter& progress,
                                      std::string& text) {
  const auto files = ScenariosIn(kSet);
  Appendf(
      text,
      "\nSeed 001 section 4.2.2 (reproduced): stair detection walking up to the built-in stair "
      "scenes (assets/%s),\n"
      "%d frames spread over each walk; positives: the first step edge 0.8-3.0 m ahead; in sight: "
      "its treads and edge\n"
      "visible (detectors/stair_walk_score.h); distance error of the detected positives in sight\n",
      kSet, o.stair_frames);
  Appendf(text, "%-26s %-17s %14s %14s %22s %8s\n", "", "scene", "rate 0.8-3 m", "in sight",
          "|error| median / max", "false");
  nlohmann::json j = {{"frames_per_scene", o.stair_frames}, {"seed001_detection_rate", kSeedRate}};
  auto row = [&](const std::string& who, const std::string& scene, const Scored& s) {
    char rate[32], sight[32];
    std::snprintf(rate, sizeof rate, "%d/%d %3.0f%%", s.all.detected, s.all.positives,
                  100 * s.all.Rate());
    std::snprintf(sight, sizeof sight, "%d/%d %3.0f%%", s.visible.detected, s.visible.positives,
                  100 * s.visible.Rate());
    Appendf(text, "%-26s %-17s %14s %14s %12.3f / %.3f m %4d/%-3d\n", who.c_str(), scene.c_str(),
            rate, sight, s.Median(), s.visible.max_abs_error, s.all.false_alarms, s.all.negatives);
  };
  for (const WornDetector& w : StairDetectors()) {
    Scored total;
    total.all = StairWalkScore::Pair().first, total.visible = StairWalkScore::Pair().second;
    bool first = true;
    for (const auto& file : files) {
      const Scenario base = LoadScenario(file);
      // Frames spread over the whole walk (start to goal at the walker's speed), so that a few
      // frames still sample every distance to the flight.
      const double speed = LoadWalkerProfile(base.walker.profile, base.file).preferred_speed;
      const double length = std::hypot(base.walker.goal[0] - base.walker.start[0],
                                       base.walker.goal[1] - base.walker.start[1]);
      const Scenario s = WornBy(base, w, o.stair_frames * speed / length);
      std::vector<std::pair<Detections, StairTruth>> frames(size_t(o.stair_frames));
      FrameSourceOptions fo;
      fo.frames = o.stair_frames, fo.walk = true;
      RunScenario(s, w.detector, fo, progress, [&](const RunFrame& f) {
        Detections d;
        d.warning = f.detections.warning;
        frames[f.index] = {d, TrueStairsAhead(s, f.frame.truth->X_WC, f.frame.observed.intrinsics)};
      });
      Scored sc;
      sc.all = StairWalkScore::Pair().first, sc.visible = StairWalkScore::Pair().second;
      for (const auto& [d, t] : frames) Add(sc, d, t), Add(total, d, t);
      const std::string name = std::filesystem::path(file).stem().string();
      row(first ? w.detector : "", name, sc);
      first = false;
      j["detectors"][w.detector]["scenes"][name] = sc.ToJson();
    }
    row("", "all", total);
    j["detectors"][w.detector]["device"] = w.preset;
    j["detectors"][w.detector]["all"] = total.ToJson();
    // The one-line reading of the difference from the seed's 82.9 %.
    const double r = total.all.Rate(), v = total.visible.Rate();
    std::string why;
    if (total.all.positives == 0)
      why = "no positive frames at this --stair-frames: nothing to compare";
    else if (std::abs(r - kSeedRate) <= 0.10)
      why = "within 10 points of seed 001's 82.9 %";
    else if (r < kSeedRate && v >= kSeedRate - 0.10)
      why =
          "below seed 001's 82.9 % only for frames whose treads or first edge are out of view "
          "(going down, a camera "
          "H up sees none beyond H run / rise); in sight it finds them";
    else if (r < kSeedRate)
      why =
          "below seed 001's 82.9 % even in sight: this detector's stair step is not the seed's "
          "colour + depth fusion";
    else
      why =
          "above seed 001's 82.9 %: clean rendered corridors, against the seed's photographs "
          "(MICA, MONASH)";
    Appendf(text, "%-26s %s\n", "", why.c_str());
    j["detectors"][w.detector]["why"] = why;
    if (total.Median() > 0.10) {
      const std::string off = DistanceWhy(w.detector);
      Appendf(text, "%-26s distance %.2f m off: %s\n", "", total.Median(), off.c_str());
      j["detectors"][w.detector]["distance_why"] = off;
    }
  }
  Appendf(
      text,
      "seed 001 (paper): detection rate about 82.9 %% (abstract; its stair datasets, Tables "
      "4.4-4.6); its distance\n"
      "figures are not in our copy of section 4.2.2 (detectors/README.md), so ours stand alone\n");
  return j;
}

}  // namespace etasim
