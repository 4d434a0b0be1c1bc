# One INTERFACE target carries the warning flags (as pbrt's pbrt_warnings does), so every
# etasim target gets the same set and third-party headers are not affected.
# No -march=native: Debian's PCL is built without AVX and Eigen's alignment then mismatches.
add_library(etasim_warnings INTERFACE)
add_library(etasim::warnings ALIAS etasim_warnings)
target_compile_options(etasim_warnings INTERFACE -Wall -Wextra -Wpedantic)
# sqrt never sets errno here and no code traps on FP exceptions: without the errno path and
# with speculation allowed, the compiler keeps roots inline and vectorises branch-free pixel
# loops with selects. Values are unchanged (no reassociation, no contraction: IEEE-exact).
# -ffp-contract=off: GCC's default fuses a * b + c wherever the target has FMA, and AVX-512
# kernels (sensors/static_tile_avx512.cpp) do: fused, they would round unlike their scalar
# references.
target_compile_options(etasim_warnings INTERFACE -fno-math-errno -fno-trapping-math -ffp-contract=off)
