#!/usr/bin/env bash
# README command 2: set up (installs what is missing, builds) and run every test with ctest.
# ETASIM_TEST_ARGS passes extra ctest arguments (e.g. "-L slow" or "-LE slow"). Without it the
# labels `soak` (2 000 trials, minutes) and `stress` (the stress suites, .ci/run runs them) are
# left out: ETASIM_TEST_ARGS="-L soak" runs the soak test.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/setup.sh"
cd "$root/build"
# shellcheck disable=SC2086
ctest --output-on-failure -j "$(nproc)" ${ETASIM_TEST_ARGS--LE ^(soak|stress)$}
