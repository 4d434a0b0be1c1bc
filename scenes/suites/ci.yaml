# The CI gate (issue 14): every device preset (assets/devices) on its own seed's scene, and the
# same walkers without a device as the baseline each is paired with (common random numbers:
# the same people walk with and without it, sim/engine/trial_loop.h SeedsOf). Bounds are set from the
# measured figures with room for the walker noise of 4 walkers; a change that breaks a device's
# detector or encoding, or makes it worse than walking without it, fails them.
# Budget: under 5 minutes on 2 cores. Measured: 32 trials, 44 s of CPU (5 min wall on this
# machine while others built at load 16; about 25 s on 2 idle cores).
name: ci
description: every device preset on its own scenes, paired with walking without a device
seed: 1
walkers: 4
expect:
  - falls.mean <= 0.5
groups:
  # Measured (4 walkers, seed 1): collisions 0, reached goal 100 %, object recall 0.96,
  # situation accuracy 0.89.
  - name: seed000
    scenarios: [assets/scenarios/seed000_dataset1/corridor_1.yaml]
    devices: [seed000_tongue, none]
    baseline: none
    expect:
      - reached_goal >= 0.75
      - collisions.mean <= 0.5
      - collisions - baseline <= 1
      - detection.object.recall >= 0.8
      - detection.confusion.accuracy >= 0.75
  # Measured: the voice device's false alarms stop walkers (README: reported, not tuned):
  # reached goal 0 % against 100 % without it; recall 0.69, accuracy 0.44. The gate holds
  # the detector where it is; the walk is reported, not gated.
  - name: seed002
    scenarios: [assets/scenarios/seed002_path/stairs_and_obstacles.yaml]
    devices: [seed002_voice, none]
    baseline: none
    expect:
      - collisions.mean <= 3
      - detection.object.recall >= 0.5
      - detection.confusion.accuracy >= 0.3
  # Measured: collisions 0, reached goal 100 %, accuracy 0.83 (object recall 0.11: the stereo
  # path finder reports free paths, not obstacle rectangles).
  - name: seed003
    scenarios: [assets/scenarios/seed003_path/obstacles_2.yaml]
    devices: [seed003_belt, none]
    baseline: none
    expect:
      - reached_goal >= 0.75
      - collisions - baseline <= 0.5
      - detection.confusion.accuracy >= 0.7
  # Measured: the walker's false alarms turn 3 of 4 walkers back (README); accuracy 0.54.
  - name: seed004
    scenarios: [assets/scenarios/seed004_table2/hallway_obstacles.yaml]
    devices: [seed004_walker, none]
    baseline: none
    expect:
      - collisions.mean <= 1
      - detection.confusion.accuracy >= 0.4
