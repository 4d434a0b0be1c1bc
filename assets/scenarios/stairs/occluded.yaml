# Built-in stair scene (issue 12): the rising flight partly hidden — a person standing on the
# lower steps on the left, another walking down the corridor, a bin and a box in front of the
# first step on the right. Half of each step edge stays in view.
name: stairs-occluded
seed: 103
world:
  corridor: {length: 12, width: 2.4, height: 3.0, end: wall}
  materials: {floor: vinyl_grey, walls: paint_white}
  stairs:
    - {at: 5.0, direction: up, steps: 8, rise: 0.17, run: 0.28}
  obstacles:
    - {kind: trash_bin, at: [0.75, 4.6]}
    - {kind: box, size: [0.5, 0.4, 0.6], at: [0.85, 4.0]}
  people:
    - {path: [[-0.55, 5.4]], speed: 0}
    - {path: [[0.5, 4.8], [0.5, 1.0]], speed: 0.6, start: 0}
lighting:
  sun: {irradiance: 0}
  indoor: 0.6
device:
  sensor: {model: kinect_v1, mount: chest, height: 1.3, pitch_deg: -20, rate: 10}
  detector: stair_rgbd
  encoding: voice
walker:
  profile: trained_vi_user
  start: [0.0, 0.5]
  goal: [0.0, 4.4]
