#pragma once
// `etasim reproduce lighting`: the Kinect against the stereo camera over sun and texture
// (sim/study/lighting_comparison.h runs it).

#include <CLI/CLI.hpp>

namespace etasim {

/// Registers `reproduce lighting [--frames N] [--json FILE] [--out DIR] [-q]` under `reproduce`.
void AddLightingCommand(CLI::App* reproduce);

}  // namespace etasim
