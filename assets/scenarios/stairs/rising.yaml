# Built-in stair scene (issue 12; seed 001 section 3.7): a flight of eight steps up at the end of
# a plain corridor, walked towards by a chest-worn Kinect. Rise 0.17 m and run 0.28 m sit inside
# building-code ranges (risers 0.10-0.22 m); the tread overhangs the riser by the default nosing.
name: stairs-rising
seed: 101
world:
  corridor: {length: 12, width: 2.2, height: 3.0, end: wall}
  materials: {floor: vinyl_grey, walls: paint_white}
  stairs:
    - {at: 5.0, direction: up, steps: 8, rise: 0.17, run: 0.28}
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
