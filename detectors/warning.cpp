#include "detectors/warning.h"

#include <cmath>
#include <stdexcept>

namespace etasim {

std::string_view ToString(Warning::Class c) {
  switch (c) {
    case Warning::Class::kNone:
      return "none";
    case Warning::Class::kStationary:
      return "stationary";
    case Warning::Class::kMoving:
      return "moving";
    case Warning::Class::kStairsUp:
      return "stairs_up";
    case Warning::Class::kStairsDown:
      return "stairs_down";
    case Warning::Class::kDrop:
      return "drop";
    case Warning::Class::kBlocked:
      return "blocked";
  }
  return "none";
}

std::string_view ToString(Warning::Direction d) {
  return d == Warning::Direction::kLeft    ? "left"
         : d == Warning::Direction::kRight ? "right"
                                           : "front";
}

std::string_view ToString(Warning::Level l) {
  return l == Warning::Level::kNear ? "near" : l == Warning::Level::kMedium ? "medium" : "far";
}

const OptionTable<WarningOptions>& WarningOptions::Table() {
  using W = WarningOptions;
  // Lengths go a little past the Kinect's 10 m at most.
  const Range distance = {0, 20, true};
  static const auto t =
      OptionTable<W>()
          .Number("near_max", &W::near_max, "m", distance, "upper bound of near")
          .Number("medium_max", &W::medium_max, "m", distance, "upper bound of medium")
          .Number("far_max", &W::far_max, "m", distance, "nothing farther is warned about")
          .Number("front_half_width", &W::front_half_width, "m", Range::Between(0.05, 5),
                  "half width of the front sector")
          .Number("blocked_distance", &W::blocked_distance, "m", distance,
                  "a wall across the path closer than this blocks it")
          .Number("head_height_min", &W::head_height_min, "m", Range::Between(0.3, 2.5),
                  "an obstacle whose lowest point is this high is at head height")
          .Rule([](const W& o) {
            return Need(o.medium_max > o.near_max, "medium_max", o.medium_max,
                        "> near_max = " + FormatValue(o.near_max));
          })
          .Rule([](const W& o) {
            return Need(o.far_max > o.medium_max, "far_max", o.far_max,
                        "> medium_max = " + FormatValue(o.medium_max));
          });
  return t;
}

Warning::Level WarningOptions::LevelOf(double d) const {
  return d <= near_max     ? Warning::Level::kNear
         : d <= medium_max ? Warning::Level::kMedium
                           : Warning::Level::kFar;
}

Warning::Direction WarningOptions::DirectionOf(double x_min, double x_max) const {
  if (x_max >= -front_half_width && x_min <= front_half_width) return Warning::Direction::kFront;
  return x_max < -front_half_width ? Warning::Direction::kLeft : Warning::Direction::kRight;
}

}  // namespace etasim
