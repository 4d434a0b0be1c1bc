#!/usr/bin/env bash
# README command 2: set up (installs what is missing, builds) and run every test with ctest.
# ETASIM_TEST_ARGS passes extra ctest arguments (e.g. "-L slow" or "-LE slow"). Without it the
# labels `soak` (2 000 trials, minutes) and `stress` (the stress suites, .ci/run runs them) are
# left out: ETASIM_TEST_ARGS="-L soak" runs the soak test.
# Then one line on the Slurm test (label `slurm`, issue 14), read back from ctest's JUnit
# output: whether its one-node cluster started and the array test's result, or why not.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/setup.sh"
cd "$root/build"
junit="$root/build/ctest-junit.xml"
rm -f "$junit"
rc=0
# shellcheck disable=SC2086
ctest --output-on-failure --output-junit "$junit" -j "$(nproc)" ${ETASIM_TEST_ARGS--LE ^(soak|stress)$} || rc=$?
START_TIMEOUT=${START_TIMEOUT:-60} python3 - "$junit" <<'PY' || true
import os, sys, xml.etree.ElementTree as ET
# tests/slurm/slurm_suite_test.sh prints "slurm-status: started | not-started: WHY |
# start-failed: WHY"; ctest gives the test's status (run, fail, notrun = skipped with 77).
try:
    case = next((c for c in ET.parse(sys.argv[1]).getroot().iter("testcase")
                 if c.get("name") == "slurm_suite_array"), None)
except (OSError, ET.ParseError) as e:
    print(f"Slurm: no ctest JUnit output to read ({e})")
    sys.exit(0)
if case is None:
    print("Slurm: array test not run (not selected by ETASIM_TEST_ARGS)")
    sys.exit(0)
out = case.findtext("system-out") or ""
status = next((l.split(":", 1)[1].strip() for l in out.splitlines() if l.startswith("slurm-status:")), "")
result = {"run": "PASS", "fail": "FAIL", "notrun": "skipped"}.get(case.get("status"), case.get("status"))
timeout = os.environ["START_TIMEOUT"]
if status == "started":
    print(f"Slurm one-node cluster: started, array test ran ({result})")
elif status.startswith("not-started:") and result == "skipped":
    print(f"Slurm: could not start within {timeout} s: {status.split(':', 1)[1].strip()}; array test skipped")
elif status.startswith("start-failed:"):
    print(f"Slurm: could not start: {status.split(':', 1)[1].strip()}; array test {result}")
else:
    print(f"Slurm: array test {result} before it said whether the cluster started "
          "(build/Testing/Temporary/LastTest.log)")
PY
exit "$rc"
