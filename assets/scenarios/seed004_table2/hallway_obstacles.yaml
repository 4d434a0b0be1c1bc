# Seed 004 Table II: blindfolded sighted subjects walk a hallway with the smart walker (Kinect in
# the walker's basket, vibration in the handles) or with a walker and a cane. The seed gives
# neither the hallway's size nor the obstacles; ours: 30 m x 1.8 m, four items in the way.
name: seed004-hallway-obstacles
seed: 421
world:
  corridor: {length: 31, width: 1.8, height: 2.6, end: wall}
  materials: {floor: vinyl_grey, walls: paint_white}
  obstacles:
    - {kind: box, size: [0.5, 0.4, 0.6], at: [0.2, 7.0]}
    - {kind: chair, at: [-0.3, 13.0]}
    - {kind: trash_bin, at: [0.3, 19.0]}
    - {kind: plant_pot, at: [-0.3, 25.0]}
lighting:
  sun: {irradiance: 0}
device:
  sensor: {model: kinect_v1, mount: walker, rate: 10}
  detector: plane_segmentation
  encoding: walker_handles
walker:
  profile: blindfolded_walker_user
  count: 10
  start: [0.0, 0.5]
  goal: [0.0, 29.5]
  # The seed's subjects walked to the hallway's end (no limit is reported; its slowest mean,
  # 3:37, is 217 s). The default limit (3 x 29 m at 0.7 m/s + 30 s = 154 s) would end walks the
  # seed timed; 600 s only bounds the simulation.
  time_limit: 600
