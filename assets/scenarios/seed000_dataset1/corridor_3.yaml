# Seed 000 dataset 1 (ground large in view), scene 3: see README.md here.
name: seed000-dataset1-3
seed: 103
world:
  corridor: {length: 12, width: 3.0, height: 2.8}
  obstacles:
    - {kind: chair, at: [0.4, 3.0], yaw_deg: 160}
    - {kind: fire_extinguisher, at: [-1.0, 4.0]}
device:
  sensor: {mount: belt, height: 1.0, pitch_deg: -20}
walker: {start: [0.0, 0.5], goal: [0.0, 11.0]}
