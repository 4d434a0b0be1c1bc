#!/usr/bin/env bash
# AddressSanitizer + UndefinedBehaviorSanitizer run of the tests of the loaders that read
# untrusted files: glTF models (crafted .glb files included), scenarios and YAML, TUM RGB-D
# folders (issue 15). A separate build folder; only the two test binaries (and the etasim binary
# the CLI cases run) are built, and only those tests run; the first error stops the run.
# Usage: scripts/asan-tests.sh [build-dir]     (default: build-asan)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-$root/build-asan}"

sanitize="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
if [[ ! -f "$build/CMakeCache.txt" ]]; then
  launcher=()
  command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
  # -O1 -g1: sanitized code at a fraction of -O2's compile time, with file:line stack traces.
  cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" -DCMAKE_CXX_FLAGS="$sanitize" \
    -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
    -DETASIM_BUILD_BENCHMARKS=OFF "${launcher[@]}" >/dev/null
fi
cmake --build "$build" -j "$(nproc)" --target scenes_tests sensors_tests

# Leak checking is off: the libraries (TBB, Embree, OpenCV) keep process-lifetime allocations.
export ASAN_OPTIONS="halt_on_error=1:abort_on_error=0:detect_leaks=0:strict_string_checks=1"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
"$build/tests/scenes_tests" --gtest_brief=1 \
  --gtest_filter='GltfIo.*:GltfHardening.*:ScenarioLoader.*:YamlMap.*:Obstacles.*'
"$build/tests/sensors_tests" --gtest_brief=1 --gtest_filter='TumFolder.*:TumMetadata.*:RayCaster.*'
echo "asan-tests: glTF, scenario and TUM loader tests clean under AddressSanitizer + UBSan" >&2
