# The lighting comparison (`etasim reproduce lighting`, sim/study/lighting_comparison.h): a walker
# approaches a wall across an open yard (no ceiling, no side walls), from 7 m to 1 m before it,
# with the sun behind them so the wall and the floor ahead are lit. No obstacle but the wall:
# whether each device warns of it, and how much of the view each sensor measures, depends only
# on the light and the surfaces' texture, which the comparison sweeps.
name: lighting-wall-ahead
seed: 1201
world:
  corridor: {length: 8.0, width: 4.0, height: 2.8, ceiling: false, left_side: open, right_side: open, start: open, end: wall}
  materials: {floor: concrete, walls: paint_white}
lighting:
  sun: {irradiance: 0, elevation_deg: 45, azimuth_deg: 180}
  indoor: 0.6
device:
  sensor: {model: kinect_v1, mount: belt, height: 1.0, pitch_deg: -10, rate: 10}
  detector: plane_segmentation
  encoding: tongue_matrix
walker:
  profile: trained_vi_user
  count: 1
  start: [0.0, 1.0]
  goal: [0.0, 7.0]
