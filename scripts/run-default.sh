#!/usr/bin/env bash
# README command 1: set up (installs what is missing, builds) and run the main job: closed-loop
# trials of 20 simulated walkers wearing the device on the built-in default scenario. Prints
# the summary table; writes results.json, trials.jsonl and report.html to out/default.
# Extra arguments go to `etasim trial` (e.g. --walkers 5, --encoding vibration_belt).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/setup.sh"
out="${ETASIM_OUT:-$root/out/default}"
exec "$root/build/sim/etasim" trial default --out "$out" "$@"
