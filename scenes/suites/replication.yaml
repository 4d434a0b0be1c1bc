# The seeds' walking experiments (issue 14), as `etasim reproduce trials` runs them
# (sim/study/trial_replication.cpp): every seed table etasim reproduces, each arm a case, the paper's
# figure beside ours (`paper:`: shown inside or outside our 95 % interval, never a pass or a
# fail). The bounds are only the directions the current model meets (README, "The seeds'
# walking experiments, replicated"); where it disagrees with a seed the paper figure falls
# outside our interval and the report says so. Not part of the default CI: run it by hand,
#   etasim suite replication --jobs 2 --out out/replication
# (104 trials; the README gives its wall time and table).
name: replication
description: the seeds' walking experiments (seeds 003, 004, 002, 000), the papers' figures beside ours
seed: 1
walkers: 8
expect:
  - falls.mean <= 0.5
groups:
  # Seed 003 section V (its Table 4): a 30 m path with 0, 2 and 5 obstacles. Belt users walked
  # 0.60-0.63 m/s and were "63 % faster" than with the white cane alone (so ~0.37 m/s). The
  # cane users and the belt users are different people (profiles), so two groups, not a pair.
  - name: seed003_cane
    scenarios: &seed003
      - assets/scenarios/seed003_path/obstacles_0.yaml
      - assets/scenarios/seed003_path/obstacles_2.yaml
      - assets/scenarios/seed003_path/obstacles_5.yaml
    devices: [none]
    profiles: [vi_cane_only]
    expect:
      - reached_goal >= 0.75
    paper:
      figure: walking_speed.mean
      value: 0.37
      source: seed 003 section V (belt 63 % faster than the cane)
  - name: seed003_belt
    scenarios: *seed003
    devices: [seed003_belt]
    profiles: [trained_vi_user]
    expect:
      - reached_goal >= 0.75
      # The belt users are faster than the cane users (0.36-0.43 m/s above) in every cell:
      # measured 2026-12-17 (8 walkers) 0.78 / 0.59 / 0.48 m/s at 0 / 2 / 5 obstacles (the
      # slowest since walls and boxes stop the body: walkers step round the chair instead of
      # through it).
      - walking_speed.mean >= 0.45
    paper:
      figure: walking_speed.mean
      value: 0.615
      source: seed 003 section V (0.60-0.63 m/s)
  # Seed 004 Table II: blindfolded walkers pushing a rollator, the smart walker (which replaced
  # the cane) against walker and cane, in an empty hallway and one with obstacles. Same walkers
  # in both arms: paired.
  - name: seed004_empty
    scenarios: [assets/scenarios/seed004_table2/hallway_empty.yaml]
    devices: [seed004_walker, none]
    baseline: none
    cane_with_device: false
    expect:
      # The smart walker hits more in the empty hallway (the seed: 5 against 3), and is faster
      # (the seed: 2:47 against 3:02). Measured 2026-12-17 (8 walkers): hits +1.0 [+0.23, +1.77],
      # time 88 s against 143 s.
      - collisions - baseline >= 0
      - time - baseline <= 0
    paper:
      - {figure: time.mean, value: 167, source: seed 004 Table II (2:47), device: seed004_walker}
      - {figure: collisions.mean, value: 5, source: seed 004 Table II, device: seed004_walker}
      - {figure: time.mean, value: 182, source: seed 004 Table II (3:02), device: none}
      - {figure: collisions.mean, value: 3, source: seed 004 Table II, device: none}
  - name: seed004_obstacles
    scenarios: [assets/scenarios/seed004_table2/hallway_obstacles.yaml]
    devices: [seed004_walker, none]
    baseline: none
    cane_with_device: false
    expect:
      # The seed: the smart walker slower than walker and cane (3:37 against 1:53). Ours is
      # too (measured 2026-12-17, 8 walkers: 427 s [295, 559] against 176 s, hits 11.25 against
      # 1.62), but only half of ours reach the goal (the heading scans and the sideways shuffle
      # fail in this 1.8 m hallway, README "Seed 004"), so the time is not claimed. The detector
      # is held where it is.
      - detection.confusion.accuracy >= 0.4
    paper:
      - {figure: time.mean, value: 217, source: seed 004 Table II (3:37), device: seed004_walker}
      - {figure: collisions.mean, value: 2, source: seed 004 Table II, device: seed004_walker}
      - {figure: time.mean, value: 113, source: seed 004 Table II (1:53), device: none}
      - {figure: collisions.mean, value: 0, source: seed 004 Table II, device: none}
  # Seed 002 section 3.9 (held out): the same blindfolded walkers with the cane and with the
  # cane plus the spoken warnings; the seed: 176.5 s against 164.4 s (7 % faster with it). Ours
  # is faster with the system too since the chair stopped reading as rising stairs (measured
  # 2026-12-17, 8 walkers: 87.3 s against 93.4 s; -2.8 s [-5.3, -0.3] at 32 walkers), but the
  # interval of 8 walkers spans 0: no direction is claimed, the paper's times are shown.
  - name: seed002
    scenarios: [assets/scenarios/seed002_path/stairs_and_obstacles.yaml]
    devices: [seed002_voice, none]
    profiles: [blindfolded_sighted]
    baseline: none
    expect:
      - detection.confusion.accuracy >= 0.3
    paper:
      - {figure: time.mean, value: 164.4, source: seed 002 section 3.9, device: seed002_voice}
      - {figure: time.mean, value: 176.5, source: seed 002 section 3.9, device: none}
  # Seed 000 section 4.6 (held out): avoidance by the obstacle's side with the tongue display,
  # no cane. The seed's figures (front "really high", sides 45-62 % avoided) are per side, not a
  # suite figure: `etasim reproduce trials --only seed000` prints them against ours. Here the
  # walk is gated only on the detector.
  - name: seed000
    scenarios: [assets/scenarios/seed000_avoidance/corridor.yaml]
    devices: [seed000_tongue]
    profiles: [blindfolded_sighted]
    cane_with_device: false
    expect:
      - detection.object.recall >= 0.5
