# Seed 002 Table 6 set (sim/study/reproduce_seed002_table6.cpp): obstacle. A carton 2 m ahead in a
# plain corridor. Every scene of this set is walked for a few frames by each detector's own
# device (the device below is replaced by it); the truth per frame is detectors/evaluation.h's.
name: table6-obstacle-box
seed: 601
world:
  corridor: {length: 12, width: 2.2, height: 3.0, end: wall}
  materials: {floor: vinyl_grey, walls: paint_beige}
  obstacles:
    - {kind: box, size: [0.5, 0.4, 0.8], at: [0.05, 2.6]}
lighting:
  sun: {irradiance: 0}
  indoor: 0.6
device:
  sensor: {model: kinect_v1, mount: chest, height: 1.3, pitch_deg: -20, rate: 10}
  detector: vdisparity_region_growth
  encoding: voice
walker:
  start: [0.0, 0.5]
  goal: [0.0, 2.0]
