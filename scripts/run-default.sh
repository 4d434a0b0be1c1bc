#!/usr/bin/env bash
# README command 1: set up (installs what is missing, builds) and run the main job on the
# built-in default scenario. Extra arguments go to the etasim command.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/setup.sh"
out="${ETASIM_OUT:-$root/out/default}"
exec "$root/build/sim/etasim" render --frames 10 --out "$out" "$@"
