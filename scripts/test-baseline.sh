#!/usr/bin/env bash
# The sensor, trial and CLI tests again on the ISA path of a CPU without AVX-512
# (ETASIM_ISA=avx2, scenes/isa_path.h), with every Embree packet checked lane by lane
# (ETASIM_CHECK_PACKETS=1, sensors/ray_packet.h). On an AVX-512 machine this runs the code an
# AVX2 machine runs; on an AVX2 machine it is the same path as the first pass.
# Usage: scripts/test-baseline.sh [build-dir]   (after scripts/test.sh has built it)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-$root/build}"
if ! grep -qw avx2 /proc/cpuinfo; then
  echo "etasim test-baseline: this CPU has no AVX2; the sse2 path is the first pass" >&2
  exit 0
fi
cd "$build"
ETASIM_ISA=avx2 ETASIM_CHECK_PACKETS=1 ctest --output-on-failure -j "$(nproc)" \
  -L "^(sensors_tests|trials_tests|sim_tests)$"
