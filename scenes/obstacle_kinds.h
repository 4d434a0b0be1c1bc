#pragma once
// The built-in obstacle kinds of the scenario format, with realistic default sizes.

#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "scenes/mesh.h"
#include "scenes/semantic_class.h"

namespace etasim {

struct ObstacleKind {
  std::string_view name;
  SemanticClass cls;
  /** Default bounding size [width x, depth y, height z], m. */
  std::array<double, 3> size;
  /** Default height of the lowest point above the floor, m. */
  double bottom;
  std::string_view material;
  /** Where the size comes from. */
  std::string_view source;
};

/// All built-in kinds, in the order documented in the README.
const std::vector<ObstacleKind>& BuiltinObstacleKinds();
const ObstacleKind* FindObstacleKind(std::string_view name);
std::string BuiltinObstacleKindNames();

/// One piece of an obstacle with its own material (a pot and its foliage).
struct ObstaclePiece {
  TriangleMesh mesh;
  std::string material;  ///< material name; the obstacle's own unless a second one is needed.
};

/// Geometry of a kind sized to `size` (bounding box), in the obstacle frame: origin on the
/// floor under the centre of the footprint, +z up, +y the obstacle's front. `ceiling` is the
/// height available above the floor (columns reach it, signs hang from it).
std::vector<ObstaclePiece> BuildObstacleGeometry(const ObstacleKind& kind,
                                                 const std::array<double, 3>& size, double bottom,
                                                 double ceiling, const std::string& material);

}  // namespace etasim
