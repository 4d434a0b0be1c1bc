#!/usr/bin/env bash
# The soak checker can fail (tests/soak/rss_check.sh): synthetic RSS series of a flat run with
# allocator noise (passes), a run leaking 20 KB per trial (fails), a run with one late step of
# 30 MB (fails), a run that grew only during warm-up or after the last trial (passes), and a
# series too short to judge (exit 2). Runs in the default test run: it takes milliseconds.
set -euo pipefail
check="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)/rss_check.sh"
work=$(mktemp -d /tmp/etasim-rss-check.XXXXXX)
trap 'rm -rf "$work"' EXIT
failures=0
expect() {  # expect CODE NAME: runs the checker on $work/NAME
  local want=$1 name=$2 got=0
  "$check" "$work/$name" 200 2000 16 >"$work/$name.out" || got=$?
  if [[ $got -ne $want ]]; then
    echo "FAIL $name: exit $got, expected $want: $(cat "$work/$name.out")"
    failures=$((failures + 1))
  else
    echo "ok   $name (exit $got): $(cat "$work/$name.out")"
  fi
}
# 150 MB, wandering +-4 MB with the trial number (a deterministic "noise").
awk 'BEGIN { for (t = 0; t <= 2000; t += 10) print t, 153600 + ((t * 7919) % 8192) - 4096 }' >"$work/flat"
expect 0 flat
# 20 KB per trial: 36 MB over trials 200..2000, bound 16 MB (tests/soak/soak_test.sh).
awk 'BEGIN { for (t = 0; t <= 2000; t += 10) print t, 153600 + 20 * t }' >"$work/leak"
expect 1 leak
# A flat run that jumps by 30 MB at trial 1500 and stays there.
awk 'BEGIN { for (t = 0; t <= 2000; t += 10) print t, 153600 + (t >= 1500 ? 30720 : 0) }' >"$work/step"
expect 1 step
# Growth of 80 MB before trial 200 (warm-up) and of 100 MB once all 2000 are done (reading
# trials.jsonl back): neither counts.
awk 'BEGIN { for (t = 0; t <= 2000; t += 10) print t, 71680 + (t >= 200 ? 81920 : t * 409) + (t == 2000 ? 102400 : 0) }' >"$work/warmup"
expect 0 warmup
# Five samples after warm-up: too few to judge, and not a pass.
printf '0 100000\n250 100000\n500 100000\n750 100000\n1000 100000\n1250 100000\n' >"$work/short"
expect 2 short
: >"$work/empty"
expect 2 empty
[[ $failures -eq 0 ]]
