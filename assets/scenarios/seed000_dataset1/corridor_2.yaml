# Seed 000 dataset 1 (ground large in view), scene 2: see README.md here.
name: seed000-dataset1-2
seed: 102
world:
  corridor: {length: 12, width: 2.4, height: 2.8}
  obstacles:
    - {kind: box, size: [0.5, 0.4, 0.6], at: [0.1, 3.2], yaw_deg: 20}
    - {kind: plant_pot, at: [-0.7, 4.5]}
device:
  sensor: {mount: belt, height: 1.0, pitch_deg: -15}
walker: {start: [0.0, 0.5], goal: [0.0, 11.0]}
