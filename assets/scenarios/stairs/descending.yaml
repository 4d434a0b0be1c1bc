# Built-in stair scene (issue 12; seed 001 section 3.7): a flight of ten steps down, walked
# towards by a chest-worn Kinect. A camera 1.3 m up sees past the top nosing onto the treads
# below only within about rise/run x height = 2.4 m of the edge (rise 0.16, run 0.30).
name: stairs-descending
seed: 102
world:
  corridor: {length: 12, width: 2.2, height: 3.0, end: wall}
  materials: {floor: vinyl_grey, walls: paint_white}
  stairs:
    - {at: 5.0, direction: down, steps: 10, rise: 0.16, run: 0.30}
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
