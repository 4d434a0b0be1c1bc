#pragma once
// Semantic classes carried by every triangle, for ground truth and evaluation.

#include <array>
#include <cstdint>
#include <optional>
#include <string_view>

namespace etasim {

/// Class id of a surface. Values are stable: they are written into label PNGs and classes.json.
enum class SemanticClass : uint8_t {
  kNone = 0,  ///< No surface (ray escaped, or outside the sensor's view).
  kFloor,
  kWall,
  kCeiling,
  kWindow,  ///< Glass panes of windows.
  kStairs,
  kHandrail,
  kPerson,
  kFireExtinguisher,
  kTrashBin,
  kPlantPot,
  kColumn,
  kChair,
  kTable,
  kBox,
  kDoor,
  kSign,
  kObstacle,  ///< Imported mesh obstacle without a more specific class.
  kCount
};

inline constexpr int kSemanticClassCount = static_cast<int>(SemanticClass::kCount);

/// Lower-case name as used in scenario files, glTF extras and classes.json ("fire_extinguisher").
std::string_view ClassName(SemanticClass c);
std::optional<SemanticClass> ClassFromName(std::string_view name);
/// Comma-separated list of all names, for error messages.
std::string_view AllClassNames();

/// Structure of the building (floor, walls, ceiling, windows, stairs, handrails): not obstacles.
bool IsStructure(SemanticClass c);
/// Things a walker can bump into that are not structure: every obstacle kind and people.
inline bool IsObstacle(SemanticClass c) {
  return c != SemanticClass::kNone && !IsStructure(c);
}

/// Display colour (RGB) for label previews; fixed so images stay comparable across runs.
std::array<uint8_t, 3> ClassColor(SemanticClass c);

}  // namespace etasim
