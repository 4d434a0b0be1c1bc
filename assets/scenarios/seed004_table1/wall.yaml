# Seed 004 Table I: wall at 128 cm (the end wall 1.28 m ahead of the sensor at y = 0.5 + 0.5).
name: seed004-wall
seed: 42
world:
  corridor: {length: 2.28, width: 2.0}
device:
  sensor: {mount: walker}
walker: {start: [0.0, 0.5], goal: [0.0, 2.0]}
