# Seed 000 dataset 1 (ground large in view), scene 5: see README.md here.
name: seed000-dataset1-5
seed: 105
world:
  corridor: {length: 12, width: 2.8, height: 2.8}
  obstacles:
    - {kind: plant_pot, at: [0.2, 3.6]}
    - {kind: chair, at: [-0.8, 2.8], yaw_deg: 90}
device:
  sensor: {mount: belt, height: 1.0, pitch_deg: -18}
walker: {start: [0.0, 0.5], goal: [0.0, 11.0]}
