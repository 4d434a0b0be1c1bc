# Seed 000 dataset 2 (ground small in view), scene 4: see README.md here.
name: seed000-dataset2-4
seed: 204
world:
  corridor: {length: 8, width: 1.5, height: 2.6}
  obstacles:
    - {kind: plant_pot, at: [-0.4, 2.7]}
    - {kind: box, size: [0.35, 0.35, 0.8], at: [0.4, 3.6]}
  people:
    - {path: [[0.3, 3.8], [0.3, 1.0]], speed: 0.9, start: 0.0}
device:
  sensor: {mount: belt, height: 1.0, pitch_deg: 8}
walker: {start: [0.0, 0.3], goal: [0.0, 7.5]}
