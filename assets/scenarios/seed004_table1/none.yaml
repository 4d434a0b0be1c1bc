# Seed 004 Table I: free path ("*": the path is free of obstacles).
name: seed004-none
seed: 41
world:
  corridor: {length: 12, width: 2.0}
device:
  sensor: {mount: walker}
walker: {start: [0.0, 0.5], goal: [0.0, 11.0]}
