# A low box on the walking line, then a head-height sign on it (seed 003 section I: the cane
# finds what is on the floor, not what hangs at head height).
name: cane-sign-box
seed: 5
world:
  corridor: {length: 16, width: 2.2}
  obstacles:
    - {kind: box, size: [0.5, 0.4, 0.5], at: [0.0, 5.0]}
    - {kind: sign, at: [0.0, 10.0], bottom: 1.55}
device:
  encoding: vibration_belt
walker: {profile: vi_cane_only, count: 6, start: [0.0, 0.5], goal: [0.0, 15.0]}
