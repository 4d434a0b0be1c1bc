# Seed 004 Table I: bottom of stairwell at 125 cm: the first riser of a flight going up 1.25 m
# ahead of the sensor.
name: seed004-stairwell-bottom
seed: 44
world:
  corridor: {length: 12, width: 2.0, height: 4.0}
  stairs: [{at: 2.25, direction: up, steps: 10, rise: 0.17, run: 0.28}]
device:
  sensor: {mount: walker}
walker: {start: [0.0, 0.5], goal: [0.0, 11.0]}
