#pragma once
#include <CLI/CLI.hpp>

namespace etasim {
/// `etasim disparity LEFT RIGHT --out DIR`: a stereo matcher on a real image pair, with the
/// bad-pixel rates against a ground-truth disparity when one is given.
void AddDisparityCommand(CLI::App& app);
}  // namespace etasim
