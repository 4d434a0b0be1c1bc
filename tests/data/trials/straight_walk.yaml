# An empty corridor: the walker's speed and PPWS follow from its gait alone.
name: straight-walk
seed: 3
world:
  corridor: {length: 22, width: 2.2}
device: {encoding: none}
walker: {profile: sighted, count: 3, start: [0.0, 0.5], goal: [0.0, 20.5]}
