#pragma once
#include <CLI/CLI.hpp>

namespace etasim {
/// `etasim render`: frames and ground truth of a scenario as a TUM RGB-D folder.
void AddRenderCommand(CLI::App& app);
}  // namespace etasim
