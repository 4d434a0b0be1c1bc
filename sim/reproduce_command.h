#pragma once
#include <CLI/CLI.hpp>

namespace etasim {
/// `etasim reproduce detection`: seed 000 Table 3 and seed 004 Table I, from built-in scene sets.
void AddReproduceCommand(CLI::App& app);
}  // namespace etasim
