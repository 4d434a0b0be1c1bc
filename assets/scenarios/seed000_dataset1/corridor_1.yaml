# Seed 000 dataset 1 (ground large in view), scene 1: see README.md here.
name: seed000-dataset1-1
seed: 101
world:
  corridor: {length: 12, width: 2.6, height: 2.8}
  obstacles:
    - {kind: fire_extinguisher, at: [0.5, 3.0]}
    - {kind: trash_bin, at: [-0.6, 4.2]}
device:
  sensor: {mount: belt, height: 1.0, pitch_deg: -18}
walker: {start: [0.0, 0.5], goal: [0.0, 11.0]}
