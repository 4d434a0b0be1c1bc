# Occlusion stress (issue 14): stairs hidden behind a standing person and one walking towards
# the user, and seed 003's path with 0, 2 and 5 obstacles (clutter), each worn with its own
# scenario's device and paired with walking without one. A report of how detection degrades
# with clutter more than a gate: every bound is a statement of what the model does on these
# scenes, with a margin (measured figures in the comments: 5 walkers per case, suite seed 1).
name: stress-occlusion
description: people in front of stairs, and 0 / 2 / 5 obstacles on seed 003's path
seed: 1
walkers: 5
expect:
  - falls - baseline <= 0.5
groups:
  # The people and the bin hide half of each step edge: the Kinect stair device still tells the
  # flight on most frames (accuracy 0.68), and walkers bump into the people as often with it as
  # without it.
  - name: people
    scenarios: [assets/scenarios/stairs/occluded.yaml]
    devices: [scenario, none]
    baseline: none
    expect:
      - detection.confusion.accuracy >= 0.5
      - collisions - baseline <= 0.5
  # Seed 003's belt on its own path: the path finder's decisions degrade with clutter
  # (accuracy 1.00, 0.86, 0.65 with 0, 2, 5 obstacles) and collisions grow (0, 1.0, 2.0 per
  # walker; re-measured after issue 13's veering model). With 5 obstacles its walkers hit more
  # than with the cane alone (1.6), with 2 as many (1.0): the paired intervals of 5 walkers hold
  # 0 either way, so no paired bound here.
  - name: clutter-0
    scenarios: [assets/scenarios/seed003_path/obstacles_0.yaml]
    devices: [seed003_belt, none]
    baseline: none
    expect:
      - detection.confusion.accuracy >= 0.95
      - collisions.mean <= 0.2
  - name: clutter-2
    scenarios: [assets/scenarios/seed003_path/obstacles_2.yaml]
    devices: [seed003_belt, none]
    baseline: none
    expect:
      - detection.confusion.accuracy >= 0.8
      - collisions.mean <= 2.5
  - name: clutter-5
    scenarios: [assets/scenarios/seed003_path/obstacles_5.yaml]
    devices: [seed003_belt, none]
    baseline: none
    expect:
      - detection.confusion.accuracy >= 0.6
      - detection.confusion.accuracy <= 0.9
      - collisions.mean <= 4
