# The soak test's scenario (tests/soak/soak_test.sh): a 2.5 m corridor with one box beside the
# path, walked 1.3 m with the Kinect belt device: about 40 frames a trial, each rendered,
# segmented and encoded, and usually a collision or warning, so every per-frame and per-event
# allocation path runs thousands of times in a few minutes.
name: soak-corridor
seed: 5
world:
  corridor: {length: 2.5, width: 2.2}
  obstacles:
    - {kind: box, size: [0.5, 0.4, 0.9], at: [0.6, 1.7]}
device:
  sensor: {model: kinect_v1, mount: belt, height: 1.0, pitch_deg: -10, rate: 10}
  detector: plane_segmentation
  encoding: tongue_matrix
walker: {profile: trained_vi_user, count: 2, start: [0.0, 0.5], goal: [0.0, 1.8]}
