#pragma once
#include <CLI/CLI.hpp>

namespace etasim {
/// `etasim reproduce detection`: seed 000 Table 3, seed 004 Table I, seed 002 Table 6, seed 001
/// section 4.2.2 and seed 003's decisions, from built-in scene sets; `reproduce trials`.
void AddReproduceCommand(CLI::App& app);
}  // namespace etasim
