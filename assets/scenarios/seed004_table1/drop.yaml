# Seed 004 Table I: a drop ("+": a drop or close obstacle was identified): a 0.5 m drop-off
# (a loading dock or platform edge) 1.5 m ahead of the sensor.
name: seed004-drop
seed: 43
world:
  corridor: {length: 12, width: 2.0}
  stairs: [{at: 2.5, direction: down, steps: 1, rise: 0.5, nosing: 0.0, handrail: false}]
device:
  sensor: {mount: walker}
walker: {start: [0.0, 0.5], goal: [0.0, 11.0]}
