#pragma once
// The one thing worth telling the user now (docs/ARCHITECTURE.md §5), and how a detection is
// quantised into it.

#include <string>
#include <string_view>

#include "scenes/option_table.h"

namespace etasim {

struct Warning {
  enum class Class { kNone, kStationary, kMoving, kStairsUp, kStairsDown, kDrop, kBlocked };
  enum class Direction { kLeft, kFront, kRight };
  enum class Level { kNear, kMedium, kFar };
  Class cls = Class::kNone;
  Direction direction = Direction::kFront;
  Level level = Level::kFar;
  double distance = 0.0;  ///< m, horizontal from the sensor; 0 when cls is kNone.
  /** The obstacle's lowest point is at or above head_height_min (WarningOptions) above the
      floor: nothing below it for a cane to find (a hanging sign). Seed 003 alerts these apart. */
  bool head_height = false;

  bool operator==(const Warning& o) const {
    return cls == o.cls && (cls == Class::kNone || (direction == o.direction && level == o.level));
  }
};

std::string_view ToString(Warning::Class c);
std::string_view ToString(Warning::Direction d);
std::string_view ToString(Warning::Level l);

/// Quantisation bounds. Seed 000 (section 3.2.5, Fig. 11) quantises the nearest obstacle into
/// near / medium / far and left / front / right without giving the bounds in its text; these
/// defaults follow from the walk: at ~0.8 m/s a trained user covers 1 m in 1.25 s, about one
/// tongue code (seed 000 OBP 1.2-1.4 s) plus a reaction, and the Kinect reads to 4 m.
struct WarningOptions {
  /** Upper bound of "near", m. @pre 0 < near_max < medium_max */
  double near_max = 1.0;
  /** Upper bound of "medium", m. */
  double medium_max = 2.0;
  /** Obstacles farther than this are not warned about, m (Kinect range). */
  double far_max = 4.0;
  /** Half width of the "front" sector, m: a 0.5 m wide walker body plus 0.1 m on each side. */
  double front_half_width = 0.35;
  /** A wall across the walking direction closer than this blocks the path, m. */
  double blocked_distance = 1.5;
  /** An obstacle whose lowest point is this high above the floor is a head-height obstacle, m
      (above the knee-to-waist zone a long cane sweeps). */
  double head_height_min = 1.0;

  /// The user-facing schema (`warning:` in detector_options), declared once.
  static const OptionTable<WarningOptions>& Table();
  void Validate() const { Table().Validate(*this); }  ///< std::invalid_argument naming the field
  Warning::Level LevelOf(double distance) const;
  /// Direction of something whose lateral extent (m, + right, gravity-aligned user frame)
  /// spans [x_min, x_max]: front when it overlaps the walking corridor.
  Warning::Direction DirectionOf(double x_min, double x_max) const;
};

}  // namespace etasim
