#!/usr/bin/env bash
# The soak test (issue 14, label `soak`, not in the default run): 2 000 short trials in one
# `etasim suite` process (tests/soak/soak.yaml), its RSS (/proc/PID/status VmRSS) sampled twice a
# second beside the number of trials done (trials.jsonl gets one fsynced line per trial), then
# judged by tests/soak/rss_check.sh: after warm-up (trial 200) RSS may not grow by more than
# BOUND_MB.
#
# Why 16 MB: measured on a 2-core machine (2026-12-17, 38 min under a load of ~18 from other
# builds; about 340 CPU-seconds) RSS went from 144.5 MB at trial 200 to a peak of 144.8 MB
# (0.3 MB) by trial 1999, so the bound leaves 50 times the measured drift for other allocators,
# thread counts and page sizes, and it still catches a leak from about 9 KB per trial (one
# walker's trial record with its path and events); a leak of one 320x240 depth frame per trial
# (300 KB) would add 540 MB over the 1 800 trials.
#
#   tests/soak/soak_test.sh ETASIM SUITE [WARMUP TOTAL BOUND_MB]
set -euo pipefail
etasim=$1
suite=$2
warmup=${3:-200}
total=${4:-2000}
bound_mb=${5:-16}
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
work=$(mktemp -d /tmp/etasim-soak.XXXXXX)
pid=
cleanup() {
  [[ -n $pid ]] && kill "$pid" 2>/dev/null || true
  rm -rf "$work"
}
trap cleanup EXIT INT TERM

start=$(date +%s)
"$etasim" suite "$suite" --quiet --jobs 2 --out "$work/out" 2>"$work/stderr" &
pid=$!
series="$work/rss.tsv"
: >"$series"
while kill -0 "$pid" 2>/dev/null; do
  rss=$(awk '/^VmRSS:/ {print $2}' "/proc/$pid/status" 2>/dev/null || true)
  done_trials=0
  [[ -f $work/out/trials.jsonl ]] && done_trials=$(wc -l <"$work/out/trials.jsonl")
  [[ -n $rss ]] && echo "$done_trials $rss" >>"$series"
  sleep 0.5
done
set +e
wait "$pid"
rc=$?
set -e
pid=
elapsed=$(($(date +%s) - start))
# The series every 200 trials, for the log (the first sample at or after each mark).
awk '{ m = int($1 / 200) * 200; if (!(m in seen)) { seen[m] = 1; printf "  trial %5d: %7.1f MB\n", $1, $2 / 1024 } }' "$series"
echo "soak: $total trials in ${elapsed} s, etasim exit $rc"
# The suite's own exit: 0 (its expect holds) or 1 (a case failed); anything else is a crash.
if [[ $rc -ne 0 && $rc -ne 1 ]]; then
  cat "$work/stderr"
  exit 1
fi
got=$(wc -l <"$work/out/trials.jsonl")
[[ $got -eq $total ]] || { echo "soak: $got trials in trials.jsonl, expected $total"; exit 1; }
"$here/rss_check.sh" "$series" "$warmup" "$total" "$bound_mb"
