#include "detectors/warning.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace etasim {

std::string_view ToString(Warning::Class c) {
  switch (c) {
    case Warning::Class::kNone: return "none";
    case Warning::Class::kStationary: return "stationary";
    case Warning::Class::kMoving: return "moving";
    case Warning::Class::kStairsUp: return "stairs_up";
    case Warning::Class::kStairsDown: return "stairs_down";
    case Warning::Class::kDrop: return "drop";
    case Warning::Class::kBlocked: return "blocked";
  }
  return "none";
}

std::string_view ToString(Warning::Direction d) {
  return d == Warning::Direction::kLeft ? "left" : d == Warning::Direction::kRight ? "right" : "front";
}

std::string_view ToString(Warning::Level l) {
  return l == Warning::Level::kNear ? "near" : l == Warning::Level::kMedium ? "medium" : "far";
}

void WarningOptions::Validate() const {
  std::ostringstream bad;
  auto need = [&](bool ok, const char* name, double v, const char* allowed) {
    if (!ok) bad << (bad.tellp() > 0 ? "; " : "") << name << " = " << v << " (allowed " << allowed << ")";
  };
  need(std::isfinite(near_max) && near_max > 0, "near_max", near_max, "> 0");
  need(std::isfinite(medium_max) && medium_max > near_max, "medium_max", medium_max, "> near_max");
  need(std::isfinite(far_max) && far_max > medium_max, "far_max", far_max, "> medium_max");
  need(std::isfinite(front_half_width) && front_half_width > 0 && front_half_width < 5, "front_half_width",
       front_half_width, "0..5 m");
  need(std::isfinite(blocked_distance) && blocked_distance > 0, "blocked_distance", blocked_distance, "> 0");
  if (bad.tellp() > 0) throw std::invalid_argument(bad.str());
}

Warning::Level WarningOptions::LevelOf(double d) const {
  return d <= near_max ? Warning::Level::kNear : d <= medium_max ? Warning::Level::kMedium : Warning::Level::kFar;
}

Warning::Direction WarningOptions::DirectionOf(double x_min, double x_max) const {
  if (x_max >= -front_half_width && x_min <= front_half_width) return Warning::Direction::kFront;
  return x_max < -front_half_width ? Warning::Direction::kLeft : Warning::Direction::kRight;
}

}  // namespace etasim
