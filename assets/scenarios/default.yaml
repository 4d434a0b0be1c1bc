# The built-in default scenario (docs/ARCHITECTURE.md §3): a 30 m corridor with windows on the left,
# stationary obstacles on the floor, a head-height sign, a person walking towards the user and
# a descending flight of stairs near the end. `etasim render` with no scenario renders this.
name: corridor-mixed
seed: 7
world:
  corridor: {length: 30, width: 2.2, height: 2.8, left_side: windows, end: wall}
  materials: {floor: vinyl_grey, walls: paint_white}
  stairs:
    - {at: 24.0, direction: down, steps: 10, rise: 0.16, run: 0.30}
  obstacles:
    - {kind: fire_extinguisher, at: [0.8, 6.0]}
    - {kind: box, size: [0.5, 0.4, 0.9], at: [0.3, 15.0], yaw_deg: 10}
    - {kind: sign, at: [0.0, 19.0], bottom: 1.55}
    - {mesh: assets/models/plant_pot.glb, at: [-0.7, 17.0]}
    - {kind: trash_bin, at: [-0.8, 9.5]}
  people:
    - {path: [[0.5, 20.0], [0.5, 2.0]], speed: 1.3, start: 3.0}
lighting:
  sun: {irradiance: 400, elevation_deg: 35, azimuth_deg: 270}
device:
  sensor: {model: kinect_v1, mount: belt, height: 1.0, pitch_deg: -10, rate: 10}
  detector: plane_segmentation
  encoding: tongue_matrix
walker:
  profile: trained_vi_user
  count: 20
  start: [0.0, 0.5]
  goal: [0.0, 29.0]
