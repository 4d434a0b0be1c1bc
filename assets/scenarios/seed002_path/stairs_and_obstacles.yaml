# Seed 002 section 3.9: blind and blindfolded students walk a path with rising and descending
# stairs, static obstacles and a person walking, with the cane alone and with the cane plus the
# system (Kinect on the chest, spoken warnings). The seed's Fig. 28 layout is not in its text;
# ours: a 30 m corridor, a box and a bin, five steps up to a landing and five down, a person
# coming the other way.
name: seed002-stairs-and-obstacles
seed: 23
world:
  corridor: {length: 31, width: 2.4, height: 3.2, end: wall}
  materials: {floor: vinyl_grey, walls: paint_white}
  stairs:
    - {at: 12.0, direction: up, steps: 5, rise: 0.15, run: 0.30}
    - {at: 19.0, direction: down, steps: 5, rise: 0.15, run: 0.30}
  obstacles:
    - {kind: box, size: [0.5, 0.4, 0.8], at: [0.2, 5.0]}
    - {kind: trash_bin, at: [-0.3, 9.0]}
    - {kind: chair, at: [0.3, 24.0]}
  people:
    - {path: [[-0.4, 29.0], [-0.4, 1.0]], speed: 1.0, start: 10.0}
lighting:
  sun: {irradiance: 0}
device:
  sensor: {model: kinect_v1, mount: chest, height: 1.3, pitch_deg: -20, rate: 10}
  detector: plane_segmentation
  encoding: voice
walker:
  profile: blindfolded_sighted
  count: 10
  start: [0.0, 0.5]
  goal: [0.0, 29.5]
