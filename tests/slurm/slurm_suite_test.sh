#!/usr/bin/env bash
# The Slurm scale-out test (issue 14, label `slurm`): starts a real one-node cluster
# (scripts/slurm-cluster.sh), submits SUITE as a 4-task job array (`sbatch --wait --array=0-3`,
# each task a shard from SLURM_ARRAY_TASK_ID/COUNT), merges the shards and compares the result
# with the same suite run unsharded: results.json (timing aside) and junit.xml byte for byte.
# Every daemon it started is stopped on any exit (trap). Exit 77 (ctest: skipped) when no
# cluster can be started here.
#
#   tests/slurm/slurm_suite_test.sh ETASIM SOURCE_DIR SUITE
set -euo pipefail
etasim=$1
src=$2
suite=$3
work=$(mktemp -d /tmp/etasim-slurm.XXXXXX)
chmod 0755 "$work"  # munged runs as the munge user and must reach its folder below
cleanup() {
  "$src/scripts/slurm-cluster.sh" stop "$work/cluster" >/dev/null 2>&1 || true
  rm -rf "$work"
}
trap cleanup EXIT INT TERM

# One `slurm-status:` line either way, with the start script's own reason: scripts/test.sh
# reads it back from ctest's JUnit output for the line .ci/run prints.
set +e
env_line=$("$src/scripts/slurm-cluster.sh" start "$work/cluster" 2>"$work/start.err")
rc=$?
set -e
reason=$({ grep -v '^[[:space:]]*$' "$work/start.err" || true; } | tail -n 1 | sed 's/^slurm-cluster: //')
if [[ $rc -eq 3 ]]; then
  echo "slurm-status: not-started: ${reason:-scripts/slurm-cluster.sh exit 3}"
  echo "slurm: no cluster could be started here (scripts/slurm-cluster.sh exit 3): skipped"
  exit 77
fi
if [[ $rc -ne 0 ]]; then
  echo "slurm-status: start-failed: ${reason:-scripts/slurm-cluster.sh exit $rc}"
  echo "slurm: scripts/slurm-cluster.sh start failed ($rc)"
  cat "$work/start.err"
  exit 1
fi
echo "slurm-status: started"
eval "$env_line"

cat >"$work/array.sh" <<SCRIPT
#!/bin/sh
# One shard per array task: etasim reads SLURM_ARRAY_TASK_ID and SLURM_ARRAY_TASK_COUNT.
exec "$etasim" suite "$suite" --quiet --jobs 1 --out "$work/shard-\$SLURM_ARRAY_TASK_ID"
SCRIPT
chmod +x "$work/array.sh"
start=$(date +%s)
sbatch --wait --array=0-3 --cpus-per-task=1 -o "$work/task-%a.log" "$work/array.sh" ||
  { echo "slurm: the array failed"; cat "$work"/task-*.log; exit 1; }
echo "slurm: 4 array tasks done in $(($(date +%s) - start)) s"
for i in 0 1 2 3; do
  [[ -s "$work/shard-$i/trials.jsonl" ]] || { echo "slurm: shard $i wrote no trials"; cat "$work/task-$i.log"; exit 1; }
done

set +e
"$etasim" merge "$work"/shard-0 "$work"/shard-1 "$work"/shard-2 "$work"/shard-3 --quiet --out "$work/merged"
merged_rc=$?
"$etasim" suite "$suite" --quiet --out "$work/single"
single_rc=$?
set -e
[[ $merged_rc -le 1 && $merged_rc -eq $single_rc ]] ||
  { echo "slurm: merge exit $merged_rc, unsharded exit $single_rc"; exit 1; }
strip='import json,sys; j=json.load(open(sys.argv[1])); j.pop("timing"); print(json.dumps(j, indent=1))'
if ! diff <(python3 -c "$strip" "$work/merged/results.json") <(python3 -c "$strip" "$work/single/results.json") >/dev/null; then
  echo "slurm: merged results.json differs from the unsharded run"
  exit 1
fi
cmp "$work/merged/junit.xml" "$work/single/junit.xml" || { echo "slurm: junit.xml differs"; exit 1; }
echo "slurm: 4 shards merged == unsharded ($(wc -l <"$work/merged/trials.jsonl") trials)"
