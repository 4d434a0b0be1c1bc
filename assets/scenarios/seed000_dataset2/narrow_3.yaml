# Seed 000 dataset 2 (ground small in view), scene 3: see README.md here.
name: seed000-dataset2-3
seed: 203
world:
  corridor: {length: 8, width: 1.6, height: 2.6}
  obstacles:
    - {kind: chair, at: [0.4, 2.6], yaw_deg: 180}
    - {kind: box, size: [0.35, 0.35, 0.8], at: [-0.45, 3.6]}
  people:
    - {path: [[0.0, 5.0], [0.0, 1.2]], speed: 0.9, start: 0.0}
device:
  sensor: {mount: belt, height: 1.0, pitch_deg: 0}
walker: {start: [0.0, 0.3], goal: [0.0, 7.5]}
