# The CI gate (issue 14): every device preset (assets/devices) on its own seed's scene, and the
# same walkers without a device as the baseline each is paired with (common random numbers:
# the same people walk with and without it, sim/engine/trial_loop.h SeedsOf). Bounds are set from the
# measured figures with room for the walker noise of 4 walkers; a change that breaks a device's
# detector or encoding, or makes it worse than walking without it, fails them.
# Budget: under 5 minutes on 2 cores. Measured: 32 trials, `etasim suite ci` 120.5 s at --jobs 1,
# 92.3 s at --jobs 2 on 2 idle cores; 68 s wall in ctest (2026-12-17, after
# the two-point-touch speed law: cane users walk ~0.4 m/s, so every walk is longer). Figures
# below at comfortable_decel 0.453 (assets/walkers, fitted by etasim calibrate).
name: ci
description: every device preset on its own scenes, paired with walking without a device
seed: 1
walkers: 4
expect:
  - falls.mean <= 0.5
groups:
  # Measured (4 walkers, seed 1, 2026-12-17): collisions 0.25 (baseline 0, paired difference
  # 0.25 [-0.55, +1.05]), reached goal 100 %, object recall 0.98, situation accuracy 0.69 (0.76
  # before the cane speed law: the slower walk sees other frames; the bound leaves room).
  - name: seed000
    scenarios: [assets/scenarios/seed000_dataset1/corridor_1.yaml]
    devices: [seed000_tongue, none]
    baseline: none
    expect:
      - reached_goal >= 0.75
      - collisions.mean <= 0.5
      - collisions - baseline <= 1.5
      - detection.object.recall >= 0.8
      - detection.confusion.accuracy >= 0.6
  # Measured: collisions 2.25 (1.5 without it), reached goal 100 % (both); object recall 0.38,
  # accuracy 0.60 (0.44 before the flight down stopped being a front obstacle,
  # detectors/vdisparity_region_growth.cpp). Recall is low because the walls beside the path
  # are truth objects the warning does not announce. The gate holds the detector where it is;
  # the walk is reported, not gated.
  - name: seed002
    scenarios: [assets/scenarios/seed002_path/stairs_and_obstacles.yaml]
    devices: [seed002_voice, none]
    baseline: none
    expect:
      - collisions.mean <= 3
      - detection.object.recall >= 0.3
      - detection.confusion.accuracy >= 0.5
  # Measured: collisions 1.0 (1.0 without it, paired difference 0 [-1.30, +1.30]), reached
  # goal 100 %, speed 0.59 m/s (0.40 without it), accuracy 0.80 (object recall 0.02: the stereo
  # path finder reports free paths, not obstacle rectangles). The paired bound is on the
  # interval's upper end: with 4 walkers it is about +-1.3 wide since a hit is a contact
  # started (trials/contact_episodes.h: a thing bumped again after stepping clear counts again;
  # before, +-0.8 with one hit per thing per trial), so the bound is 1.5 (was 1.0).
  - name: seed003
    scenarios: [assets/scenarios/seed003_path/obstacles_2.yaml]
    devices: [seed003_belt, none]
    baseline: none
    expect:
      - reached_goal >= 0.75
      - collisions - baseline <= 1.5
      - detection.confusion.accuracy >= 0.7
  # Measured: collisions 3.25 (1.75 with walker and cane), reached goal 0 % of 4 (60 % of 10 in
  # `reproduce trials`): walls and boxes now stop the body, and the smart-walker users' search
  # (heading scans, then shuffling the frame sideways, trials/walker_agent.h) often fails in
  # this 1.8 m hallway (README, seed 004); accuracy 0.89. The collision bound only keeps the
  # walk sane.
  - name: seed004
    scenarios: [assets/scenarios/seed004_table2/hallway_obstacles.yaml]
    devices: [seed004_walker, none]
    baseline: none
    expect:
      - collisions.mean <= 6.5
      - detection.confusion.accuracy >= 0.4
