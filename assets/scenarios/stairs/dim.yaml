# Built-in stair scene (issue 12): the descending flight in a dim stairwell (indoor light 0.12
# of a bright office, no daylight): the colour edges sink towards the camera noise; the Kinect's
# own IR pattern does not need light.
name: stairs-dim
seed: 104
world:
  corridor: {length: 12, width: 2.2, height: 3.0, end: wall}
  materials: {floor: vinyl_grey, walls: paint_white}
  stairs:
    - {at: 5.0, direction: down, steps: 10, rise: 0.16, run: 0.30}
lighting:
  sun: {irradiance: 0}
  indoor: 0.12
device:
  sensor: {model: kinect_v1, mount: chest, height: 1.3, pitch_deg: -20, rate: 10}
  detector: stair_rgbd
  encoding: voice
walker:
  profile: trained_vi_user
  start: [0.0, 0.5]
  goal: [0.0, 4.4]
