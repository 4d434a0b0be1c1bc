# Seed 003 decision set (sim/study/reproduce_seed003_decisions.cpp): straight. An open concrete road
# (seed 003 section V tested outdoors), nothing ahead: every region is free, no vibration.
# The belt camera stands at the start facing the goal; the truth is
# detectors/path_decision_truth.h's. Surfaces are textured: passive stereo needs texture.
name: decision-straight-free
seed: 701
world:
  corridor: {length: 30, width: 4.57, height: 3.0, left_side: open, right_side: open, end: open, ceiling: false}
  materials: {floor: concrete}
lighting:
  sun: {irradiance: 0}
  indoor: 0.6
device:
  sensor: {model: stereo_camera, mount: belt, height: 1.0, pitch_deg: -10, rate: 1}
  detector: stereo_path_finder
  encoding: vibration_belt
walker:
  start: [0.0, 0.5]
  goal: [0.0, 10.0]
