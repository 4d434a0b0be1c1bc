# Seed 003 section V: a 30 m road, 15 ft (4.57 m) wide, with 0 stationary obstacles between
# knee and head height in the walker's way (the seed's Fig. 9 layout is not in its text: ours
# stands them staggered across the walking line). Outdoors in the seed, under a stereo camera;
# here the Kinect v1 model under an overcast sky (no sun: the Kinect is blind in full sun).
name: seed003-obstacles-0
seed: 310
world:
  corridor: {length: 32, width: 4.57, height: 3.0, left_side: open, right_side: open, end: open}
  materials: {floor: concrete}
lighting:
  sun: {irradiance: 0}
device:
  sensor: {model: kinect_v1, mount: belt, height: 1.0, pitch_deg: -10, rate: 10}
  detector: plane_segmentation
  encoding: vibration_belt
walker:
  profile: trained_vi_user
  count: 10
  start: [0.0, 0.5]
  goal: [0.0, 30.5]
