#include "trials/walker_profile.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "scenes/asset_paths.h"
#include "scenes/input_error.h"
#include "scenes/yaml_reader.h"

namespace etasim {

const OptionTable<RollatorOptions>& RollatorOptions::Table() {
  using O = RollatorOptions;
  static const auto t =
      OptionTable<O>()
          .Angle("search_step_deg", &O::search_step, Range::Between(0, 90),
                 "turn of the frame per step of a heading search; 0: no search (assumed)")
          .Angle("search_max_deg", &O::search_max, Range::Between(0, 180),
                 "widest turn either way before the way is taken as blocked (assumed)")
          .Number("search_confirm", &O::search_confirm, "s", Range::Between(0, 10),
                  "handles still this long after the device's latency: the heading is free "
                  "(assumed: two of walker_handles' 0.5 s code periods)")
          .Number("search_shuffle_step", &O::search_shuffle_step, "m", Range::Between(0, 0.5),
                  "sideways shuffle of the frame per step once no heading is free; 0: no "
                  "shuffle (assumed)")
          .Number("search_shuffle_span", &O::search_shuffle_span, "m", Range::Between(0, 3),
                  "farthest shuffle either way from where the search began (assumed)")
          .Number("cane_probe_time", &O::cane_probe_time, "s", Range::Between(0, 30),
                  "standing to sweep the cane at each stop (seed 004 section I: stop "
                  "periodically and observe with the cane); 0: swept while walking (assumed)")
          .Number("cane_probe_reach", &O::cane_probe_reach, "m", Range::Between(0.1, 3),
                  "the cane's reach ahead of the body axis when probing from a stop (assumed)")
          .Number("cane_arc_margin", &O::cane_arc_margin, "m", Range::Between(0, 1),
                  "the probe's arc beyond each side of the frame (assumed)")
          .Integer("cane_probe_arcs", &O::cane_probe_arcs, "", Range::Between(1, 10),
                   "cane arcs swept at each probe stop, each felt as the walking cane's centre "
                   "detection (assumed: two arcs in cane_probe_time)");
  return t;
}

void RollatorOptions::Validate() const {
  Table().Validate(*this);
}

void WalkerProfile::Validate() const {
  std::ostringstream bad;
  auto need = [&](bool ok, const char* n, double v, const char* allowed) {
    if (!ok)
      bad << (bad.tellp() > 0 ? "; " : "") << n << " = " << v << " (allowed " << allowed << ")";
  };
  need(preferred_speed >= 0.1 && preferred_speed <= 2.5, "preferred_speed", preferred_speed,
       "0.1..2.5 m/s");
  need(speed_sd >= 0 && speed_sd < preferred_speed, "speed_sd", speed_sd, "0..preferred_speed");
  need(body_radius >= 0.1 && body_radius <= 0.5, "body_radius", body_radius, "0.1..0.5 m");
  need(height >= 1.0 && height <= 2.2, "height", height, "1.0..2.2 m");
  need(sight_range > 0, "sight_range", sight_range, "> 0 m");
  need(cane_reach > 0 && cane_reach <= 2, "cane_reach", cane_reach, "0..2 m");
  need(cane_height > 0 && cane_height <= 1.2, "cane_height", cane_height, "0..1.2 m");
  need(reaction_time >= 0 && reaction_time <= 5, "reaction_time", reaction_time, "0..5 s");
  need(reaction_sd >= 0 && reaction_sd <= 2, "reaction_sd", reaction_sd, "0..2 s");
  need(error_scale > 0 && error_scale <= 10, "error_scale", error_scale, "0..10, above 0");
  for (auto [n, v] : {std::pair{"cane_detect_center", cane_detect_center},
                      {"cane_detect_side", cane_detect_side},
                      {"cane_detect_large", cane_detect_large}})
    need(v >= 0 && v <= 1, n, v, "0..1");
  need(frame_width >= 0 && frame_width <= 1.2, "frame_width", frame_width, "0..1.2 m");
  need(frame_depth >= 0 && frame_depth <= 1.2, "frame_depth", frame_depth, "0..1.2 m");
  need((frame_width > 0) == (frame_depth > 0), "frame_depth", frame_depth,
       "> 0 exactly when frame_width > 0");
  need(comfortable_decel >= 0.05 && comfortable_decel <= 5, "comfortable_decel", comfortable_decel,
       "0.05..5 m/s^2");
  need(unaided_clear >= 0 && unaided_clear <= 2, "unaided_clear", unaided_clear, "0..2 m");
  need(scan_time >= 0 && scan_time <= 30, "scan_time", scan_time, "0..30 s");
  need(sidestep >= 0 && sidestep <= 3, "sidestep", sidestep, "0..3 m");
  need(stairs_speed > 0 && stairs_speed <= preferred_speed, "stairs_speed", stairs_speed,
       "0..preferred_speed");
  need(memory > 0 && memory <= 30, "memory", memory, "0..30 s");
  need(veer >= 0 && veer <= 1, "veer", veer, "0..1 m/sqrt(s)");
  need(veer_time > 0 && veer_time <= 120, "veer_time", veer_time, "0..120 s");
  try {
    rollator.Validate();
  } catch (const std::invalid_argument& e) {
    bad << (bad.tellp() > 0 ? "; " : "") << "rollator: " << e.what();
  }
  if (bad.tellp() > 0) throw std::invalid_argument(bad.str());
}

std::vector<std::string> WalkerProfileNames() {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(AssetPath("walkers"), ec))
    if (e.path().extension() == ".yaml") names.push_back(e.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

namespace {

// The keys of one profile file, read strictly (unknown keys and out-of-range values are
// InputErrors naming `path` and the line).
WalkerProfile ReadProfile(YamlMap m, const std::string& path, const std::string& name) {
  WalkerProfile p;
  p.name = m.String("name", name);
  p.source = m.String("source", "");
  p.preferred_speed = m.RequiredNumber("preferred_speed", Range::Between(0.1, 2.5));
  p.speed_sd = m.Number("speed_sd", p.speed_sd, Range::Between(0, 1));
  p.body_radius = m.Number("body_radius", p.body_radius, Range::Between(0.1, 0.5));
  p.height = m.Number("height", p.height, Range::Between(1.0, 2.2));
  p.sighted = m.Bool("sighted", p.sighted);
  p.sight_range = m.Number("sight_range", p.sight_range, {0, 100, true});
  p.cane = m.Bool("cane", p.cane);
  p.cane_reach = m.Number("cane_reach", p.cane_reach, Range::Between(0.1, 2));
  p.cane_height = m.Number("cane_height", p.cane_height, Range::Between(0.05, 1.2));
  p.reaction_time = m.Number("reaction_time", p.reaction_time, Range::Between(0, 5));
  p.reaction_sd = m.Number("reaction_sd", p.reaction_sd, Range::Between(0, 2));
  // Above 0: it is the exponent of the perception model's accuracy (trials/perception.h), whose
  // options refuse 0; a profile with 0 once passed here and ended the trial in exit 1.
  p.error_scale = m.Number("error_scale", p.error_scale, {0, 10, true});
  p.cane_detect_center = m.Number("cane_detect_center", p.cane_detect_center, Range::Between(0, 1));
  p.cane_detect_side = m.Number("cane_detect_side", p.cane_detect_side, Range::Between(0, 1));
  p.cane_detect_large = m.Number("cane_detect_large", p.cane_detect_large, Range::Between(0, 1));
  p.frame_width = m.Number("frame_width", p.frame_width, Range::Between(0, 1.2));
  p.frame_depth = m.Number("frame_depth", p.frame_depth, Range::Between(0, 1.2));
  p.comfortable_decel = m.Number("comfortable_decel", p.comfortable_decel, Range::Between(0.05, 5));
  p.unaided_clear = m.Number("unaided_clear", p.unaided_clear, Range::Between(0, 2));
  p.scan_time = m.Number("scan_time", p.scan_time, Range::Between(0, 30));
  p.sidestep = m.Number("sidestep", p.sidestep, Range::Between(0, 3));
  p.stairs_speed = m.Number("stairs_speed", p.stairs_speed, {0, 2.5, true});
  p.memory = m.Number("memory", p.memory, {0, 600, true});
  p.veer = m.Number("veer", p.veer, Range::Between(0, 1));
  p.veer_time = m.Number("veer_time", p.veer_time, Range::Between(0.1, 120));
  YamlMap load = m.Map("perception_load"), trust = m.Map("trust");  // empty when absent
  YamlMap rollator = m.Map("rollator");
  PerceptionLoadOptions::Table().Read(load, p.perception_load);
  TrustOptions::Table().Read(trust, p.trust);
  RollatorOptions::Table().Read(rollator, p.rollator);
  m.Finish();
  try {
    p.Validate();
  } catch (const std::invalid_argument& e) {
    ThrowInputError(path, 0, "", e.what());
  }
  return p;
}

}  // namespace

WalkerProfile ParseWalkerProfile(const std::string& text, const std::string& file) {
  return ReadProfile(YamlMap::LoadString(text, file), file,
                     std::filesystem::path(file).stem().string());
}

double VeerHeadingSd(const WalkerProfile& p) {
  return p.veer / (std::max(p.preferred_speed, 0.1) * std::sqrt(2 * p.veer_time));
}

WalkerProfile LoadWalkerProfile(const std::string& name, const std::string& referring_file,
                                int line) {
  const auto names = WalkerProfileNames();
  std::string list;
  for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
  if (std::find(names.begin(), names.end(), name) != names.end()) {
    const std::string path = AssetPath("walkers/" + name + ".yaml");
    return ReadProfile(YamlMap::LoadFile(path), path, name);
  }
  // A user's own profile file, named as encodings are (trials/encoding.h, LoadByName).
  const std::string ext = std::filesystem::path(name).extension().string();
  if (name.find('/') != std::string::npos || ext == ".yaml" || ext == ".yml") {
    const std::string path = ResolveUserPath(name, referring_file);
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec))
      ThrowInputError(referring_file, line, "walker.profile",
                      "no such profile file '" + name + "' (built-ins: " + list + ")");
    return ReadProfile(YamlMap::LoadFile(path), path, std::filesystem::path(path).stem().string());
  }
  ThrowInputError(
      referring_file, line, "walker.profile",
      "unknown profile '" + name + "' (allowed: " + list + ", or a path to a .yaml file)");
}

}  // namespace etasim
