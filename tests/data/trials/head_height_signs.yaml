# Three head-height signs and a low box on the walking line, no sun: what a cane misses and a
# head-height alert (seed 003's belt) tells.
name: head-height-signs
seed: 9
world:
  corridor: {length: 26, width: 2.2}
  obstacles:
    - {kind: sign, at: [0.0, 6.0], bottom: 1.55}
    - {kind: box, size: [0.5, 0.4, 0.5], at: [0.3, 10.0]}
    - {kind: sign, at: [0.0, 14.0], bottom: 1.55}
    - {kind: sign, at: [0.0, 20.0], bottom: 1.55}
device:
  sensor: {mount: belt, height: 1.0, pitch_deg: -10}
  encoding: vibration_belt
walker: {profile: trained_vi_user, count: 6, start: [0.0, 0.5], goal: [0.0, 25.0]}
