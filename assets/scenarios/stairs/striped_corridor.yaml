# Hard negative for stair detectors (issue 12): no stairs, but dark mats laid across the floor
# every 0.3 m (5 mm thick: flat to the depth camera) and a striped poster on the end wall. In
# colour their edges make the same chirp of parallel lines as a flight of steps
# (detectors/stair_edges.h); only depth tells them apart.
name: stairs-striped-corridor
seed: 106
world:
  corridor: {length: 12, width: 2.2, height: 3.0, end: wall}
  materials: {floor: vinyl_grey, walls: paint_white}
  obstacles:
    - {kind: box, size: [1.6, 0.14, 0.005], at: [0, 5.0], material: black_paint}
    - {kind: box, size: [1.6, 0.14, 0.005], at: [0, 5.3], material: black_paint}
    - {kind: box, size: [1.6, 0.14, 0.005], at: [0, 5.6], material: black_paint}
    - {kind: box, size: [1.6, 0.14, 0.005], at: [0, 5.9], material: black_paint}
    - {kind: box, size: [1.6, 0.14, 0.005], at: [0, 6.2], material: black_paint}
    - {kind: box, size: [1.6, 0.14, 0.005], at: [0, 6.5], material: black_paint}
    - {kind: box, size: [1.6, 0.14, 0.005], at: [0, 6.8], material: black_paint}
    - {kind: box, size: [1.6, 0.14, 0.005], at: [0, 7.1], material: black_paint}
    - {kind: box, size: [1.2, 0.01, 0.08], at: [0, 11.98], bottom: 0.9, material: black_paint}
    - {kind: box, size: [1.2, 0.01, 0.08], at: [0, 11.98], bottom: 1.1, material: black_paint}
    - {kind: box, size: [1.2, 0.01, 0.08], at: [0, 11.98], bottom: 1.3, material: black_paint}
    - {kind: box, size: [1.2, 0.01, 0.08], at: [0, 11.98], bottom: 1.5, material: black_paint}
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
