# Seed 000 dataset 1 (ground large in view), scene 4: see README.md here.
name: seed000-dataset1-4
seed: 104
world:
  corridor: {length: 12, width: 2.2, height: 2.8}
  obstacles:
    - {kind: trash_bin, at: [0.3, 3.4]}
    - {kind: box, size: [0.4, 0.4, 0.4], at: [-0.5, 4.6]}
device:
  sensor: {mount: belt, height: 1.0, pitch_deg: -16}
walker: {start: [0.0, 0.5], goal: [0.0, 11.0]}
