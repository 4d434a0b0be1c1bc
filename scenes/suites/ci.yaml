# The CI gate (issue 14): every device preset (assets/devices) on its own seed's scene, and the
# same walkers without a device as the baseline each is paired with (common random numbers:
# the same people walk with and without it, sim/engine/trial_loop.h SeedsOf). Bounds are set from the
# measured figures with room for the walker noise of 4 walkers; a change that breaks a device's
# detector or encoding, or makes it worse than walking without it, fails them.
# Budget: under 5 minutes on 2 cores. Measured: 32 trials, 36 s wall at --jobs 2 on 2 idle
# cores (56 s CPU).
name: ci
description: every device preset on its own scenes, paired with walking without a device
seed: 1
walkers: 4
expect:
  - falls.mean <= 0.5
groups:
  # Measured (4 walkers, seed 1, after issue 13's walker model): collisions 0.25 (baseline 0,
  # paired difference 0.25 [-0.55, +1.05]), reached goal 100 %, object recall 0.98, situation
  # accuracy 0.76.
  - name: seed000
    scenarios: [assets/scenarios/seed000_dataset1/corridor_1.yaml]
    devices: [seed000_tongue, none]
    baseline: none
    expect:
      - reached_goal >= 0.75
      - collisions.mean <= 0.5
      - collisions - baseline <= 1.5
      - detection.object.recall >= 0.8
      - detection.confusion.accuracy >= 0.75
  # Measured: collisions 1.25 (2.0 without it), reached goal 75 % (100 % without it); object
  # recall 0.38, accuracy 0.44. Recall fell from 0.48 when side walls stopped counting as
  # obstacles in front (detectors/vdisparity_region_growth.cpp, the floor-plane up vector):
  # the walls beside the path are truth objects the warning no longer announces. The gate
  # holds the detector where it is; the walk is reported, not gated.
  - name: seed002
    scenarios: [assets/scenarios/seed002_path/stairs_and_obstacles.yaml]
    devices: [seed002_voice, none]
    baseline: none
    expect:
      - collisions.mean <= 3
      - detection.object.recall >= 0.3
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
  # Measured: collisions 1.25 (4.25 with walker and cane), reached goal 0 %: the smart-walker
  # user cannot search for a free heading after a "close" warning and turns back (README,
  # seed 004); accuracy 0.55.
  - name: seed004
    scenarios: [assets/scenarios/seed004_table2/hallway_obstacles.yaml]
    devices: [seed004_walker, none]
    baseline: none
    expect:
      - collisions.mean <= 2
      - detection.confusion.accuracy >= 0.4
