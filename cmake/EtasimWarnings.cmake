# One INTERFACE target carries the warning flags (as pbrt's pbrt_warnings does), so every
# etasim target gets the same set and third-party headers are not affected.
# No -march=native: Debian's PCL is built without AVX and Eigen's alignment then mismatches.
add_library(etasim_warnings INTERFACE)
add_library(etasim::warnings ALIAS etasim_warnings)
target_compile_options(etasim_warnings INTERFACE -Wall -Wextra -Wpedantic)
