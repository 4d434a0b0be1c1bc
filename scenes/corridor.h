#pragma once
// Procedural corridor: floor, ceiling, side walls (solid, windowed or open), end walls, and
// the stair flights with their handrails.

#include "scenes/scene.h"

namespace etasim {

/// Adds the corridor of `scenario` (which must have one) to `scene`. scene.floor must already
/// hold the floor profile built from the same stairs.
void BuildCorridor(const Scenario& scenario, Scene& scene);

}  // namespace etasim
