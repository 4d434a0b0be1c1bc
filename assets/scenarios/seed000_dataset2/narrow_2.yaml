# Seed 000 dataset 2 (ground small in view), scene 2: see README.md here.
name: seed000-dataset2-2
seed: 202
world:
  corridor: {length: 8, width: 1.4, height: 2.6}
  obstacles:
    - {kind: trash_bin, at: [-0.4, 2.5]}
    - {kind: box, size: [0.35, 0.35, 0.8], at: [0.4, 3.6]}
  people:
    - {path: [[-0.2, 4.0], [-0.2, 0.8]], speed: 0.9, start: 0.0}
device:
  sensor: {mount: belt, height: 1.0, pitch_deg: 10}
walker: {start: [0.0, 0.3], goal: [0.0, 7.5]}
