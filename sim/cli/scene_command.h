#pragma once
#include <CLI/CLI.hpp>

namespace etasim {
/// `etasim scene export|info`: the built scene as glTF, or a summary of it.
void AddSceneCommand(CLI::App& app);
}  // namespace etasim
