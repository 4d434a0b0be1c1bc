#include "scenes/floor_profile.h"

#include <algorithm>

#include "scenes/input_error.h"

namespace etasim {

FloorProfile FloorProfile::Build(double length, const std::vector<StairsSpec>& stairs_in,
                                 const std::string& file) {
  std::vector<StairsSpec> stairs = stairs_in;
  std::sort(stairs.begin(), stairs.end(), [](const auto& a, const auto& b) { return a.at < b.at; });
  FloorProfile p;
  double y = 0.0, level = 0.0;
  for (const auto& s : stairs) {
    // A flight of N risers has N-1 treads between its two floors (the last riser lands on floor).
    const double extent = (s.steps - 1) * s.run;
    if (s.at < y + 0.3)
      ThrowInputError(file, s.line, s.key + ".at",
                      "flight at y = " + FormatValue(s.at) +
                          " overlaps the previous flight or the "
                          "corridor start (allowed >= " +
                          FormatValue(y + 0.3) + ")");
    if (s.at + extent > length - 0.3)
      ThrowInputError(file, s.line, s.key + ".at",
                      "flight from y = " + FormatValue(s.at) + " to " + FormatValue(s.at + extent) +
                          " does not fit in the corridor (length " + FormatValue(length) + ")");
    p.strips_.push_back({y, s.at, level, false});
    const double sign = s.direction == StairsSpec::Direction::kUp ? 1.0 : -1.0;
    for (int k = 1; k < s.steps; ++k) {
      const double y0 = s.at + (k - 1) * s.run;
      p.strips_.push_back({y0, y0 + s.run, level + sign * k * s.rise, true});
    }
    level += sign * s.steps * s.rise;
    y = s.at + extent;
  }
  p.strips_.push_back({y, length, level, false});
  p.min_level_ = p.max_level_ = 0.0;
  for (const auto& st : p.strips_) {
    p.min_level_ = std::min(p.min_level_, st.z);
    p.max_level_ = std::max(p.max_level_, st.z);
  }
  return p;
}

double FloorProfile::HeightAt(double y) const {
  if (strips_.empty()) return 0.0;
  for (const auto& s : strips_)
    if (y < s.y1) return s.z;
  return strips_.back().z;
}

}  // namespace etasim
