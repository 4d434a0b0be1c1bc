#pragma once
#include <CLI/CLI.hpp>

namespace etasim {
/// `etasim encodings list | show | compare`: the shipped encodings, one encoding's predicted
/// confusion, and encodings side by side (prediction and closed-loop trials).
void AddEncodingsCommand(CLI::App& app);
}  // namespace etasim
