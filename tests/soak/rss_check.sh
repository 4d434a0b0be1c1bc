#!/usr/bin/env bash
# Checks a soak run's RSS series for growth after warm-up (tests/soak/soak_test.sh writes it).
# SERIES has one sample a line: "TRIALS_DONE RSS_KB". The reference is the first sample with at
# least WARMUP trials done (allocator arenas, TBB's thread pool, the scene and detector caches
# are all built by then); the run fails when any later sample taken while trials still ran
# (TRIALS_DONE < TOTAL; after the last trial the suite reads its whole trials.jsonl back, which
# is output, not a leak) exceeds it by more than BOUND_MB.
#
#   tests/soak/rss_check.sh SERIES WARMUP TOTAL BOUND_MB
# Exit 0: flat; 1: grew beyond the bound; 2: the series cannot judge it (fewer than 10 samples
# after warm-up, or none at all): a soak that did not run must not pass.
set -euo pipefail
[[ $# -eq 4 ]] || { echo "usage: $0 SERIES WARMUP TOTAL BOUND_MB" >&2; exit 2; }
awk -v warmup="$2" -v total="$3" -v bound_mb="$4" '
  NF == 2 && $1 >= warmup && $1 < total {
    if (n == 0) { ref_trials = $1; ref = $2 }
    if ($2 > peak) { peak = $2; peak_trials = $1 }
    last = $2; last_trials = $1; ++n
  }
  END {
    if (n < 10) {
      printf "rss_check: %d samples between trial %d and %d, need 10: cannot judge\n", n, warmup, total
      exit 2
    }
    growth = (peak - ref) / 1024
    printf "rss_check: %.1f MB at trial %d, peak %.1f MB at trial %d, %.1f MB at trial %d (%d samples): growth %.1f MB, bound %s MB\n",
           ref / 1024, ref_trials, peak / 1024, peak_trials, last / 1024, last_trials, n, growth, bound_mb
    exit growth > bound_mb ? 1 : 0
  }' "$1"
