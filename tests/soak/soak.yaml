# The soak suite (issue 14, "2 000 trials, memory flat, no leak"): one case of 2 000 trials of
# tests/soak/soak_corridor.yaml in one process; tests/soak/soak_test.sh samples its RSS.
name: soak
description: 2000 short trials in one process (tests/soak/soak_test.sh)
seed: 7
walkers: 2000
groups:
  - name: corridor
    scenarios: [soak_corridor.yaml]
    devices: [scenario]
    expect:
      - reached_goal >= 0
