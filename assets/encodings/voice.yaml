# The voice of seed 002 (sections 2.9 and 3.9): a short text-to-speech sentence with the class,
# the direction and the distance of the closest obstacle. Format: README.md here.
name: voice
source: "seed 002 sections 2.9, 3.9 and 4"
description: >
  "obstacle ahead, 1.5 meters". Seed 002 says the distance and the category of the obstacle,
  and the direction and distance of stairs; the alarm is short and concise.
modality: speech

actuators:
  - {name: earphone, at: [0, 0], sensitivity: 1.0, site: ears}

speech:
  words_per_second: 2.5       # 150 words/min, a usual TTS rate
  start_latency: 0.3          # s for the TTS engine to start speaking
  sentence: "{class} {direction}, {distance} meters"
  distance_step: 0.5          # m
  words:
    class:
      stationary: obstacle
      moving: moving
      stairs_up: stairs up
      stairs_down: stairs down
      drop: drop
      blocked: path blocked
    direction: {left: left, front: ahead, right: right}

codes:
  - name: stationary
    directions: [left, front, right]
    levels: [near, medium, far]
    means: {class: stationary}
  - name: moving
    directions: [left, front, right]
    levels: [near, medium, far]
    means: {class: moving}
  - name: stairs_up
    directions: [left, front, right]
    levels: [near, medium, far]
    means: {class: stairs_up}
  - name: stairs_down
    directions: [left, front, right]
    levels: [near, medium, far]
    means: {class: stairs_down}
  - name: drop
    directions: [left, front, right]
    levels: [near, medium, far]
    means: {class: drop}
  - name: blocked
    levels: [near, medium, far]
    means: {class: blocked}
  # Seed 003's audio alert for what a cane cannot find.
  - name: head
    directions: [left, front, right]
    levels: [near, medium, far]
    say: "head height {class} {direction}, {distance} meters"
    means: {class: obstacle, head_height: true}

map:
  - {head_height: true, class: [stationary, moving], code: head}
  - {class: stationary, code: stationary}
  - {class: moving, code: moving}
  - {class: stairs_up, code: stairs_up}
  - {class: stairs_down, code: stairs_down}
  - {class: drop, code: drop}
  - {class: blocked, code: blocked}

# A sentence is not cut for a mere change, only for something more urgent; half a second of
# quiet between sentences so the user still hears the corridor (seed 004 section III).
policy:
  interrupt: on_more_urgent
  repeat: true
  gap: 0.5
