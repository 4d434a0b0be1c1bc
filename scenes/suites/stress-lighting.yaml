# Lighting stress (issue 14): the stair scenes in strong low sun through windows (900 W/m^2),
# in a dim stairwell and in a corridor with striped mats (no stairs), each worn with the
# scenarios' own Kinect stair device (chest, stair_rgbd) and with seed 003's passive stereo belt
# (stereo_path_finder, 1 frame/s), and paired with walking without a device. A report of how each
# degrades more than a gate: every bound is a statement of what the model does on these scenes,
# with a margin (measured figures in the comments: 5 walkers per case, suite seed 1).
# The walkers stop at 4.4 m, before the flight at 5 m: falls stay 0, the figures that move are
# the detection's.
name: stress-lighting
description: sunlit, dim and striped stair corridors, Kinect and stereo against no device
seed: 1
walkers: 5
expect:
  # The device never makes walkers fall more than walking without it.
  - falls - baseline <= 0.5
groups:
  # Full sun: the model's Kinect stair device still tells the rising flight (accuracy 0.90,
  # distance error 0.03 m): on this scene 900 W/m^2 costs it little; the stereo belt tells no
  # stairs (its accuracy is its barrier-free frames, 0.52).
  - name: sun-kinect
    scenarios: [assets/scenarios/stairs/bright.yaml]
    devices: [scenario, none]
    baseline: none
    expect:
      - detection.confusion.accuracy >= 0.75
      - detection.distance_error_m.mean <= 0.08
  - name: sun-stereo
    scenarios: [assets/scenarios/stairs/bright.yaml]
    devices: [seed003_belt, none]
    baseline: none
    expect:
      - detection.confusion.accuracy <= 0.7
  # Dim (indoor 0.12, no daylight): the Kinect's own IR still finds the descending flight on
  # part of the frames (accuracy 0.67, distance error 0.08 m over 21 warnings); passive stereo
  # loses its edges: no warning with a distance at all (7 in full sun, off by 0.99 m), its
  # accuracy is its barrier-free frames (0.58). Re-measured after issue 13's veering model
  # (the walks, and so the frames, changed).
  - name: dim-kinect
    scenarios: [assets/scenarios/stairs/dim.yaml]
    devices: [scenario, none]
    baseline: none
    expect:
      - detection.confusion.accuracy >= 0.5
      - detection.distance_error_m.mean <= 0.25
  - name: dim-stereo
    scenarios: [assets/scenarios/stairs/dim.yaml]
    devices: [seed003_belt, none]
    baseline: none
    expect:
      - detection.confusion.accuracy <= 0.7
  # Striped mats: no stairs, and the stair detector raises no stair on them (its false-alarm
  # rate 0); the mats are 5 mm "obstacles" to the truth that neither device reports.
  - name: stripes-kinect
    scenarios: [assets/scenarios/stairs/striped_corridor.yaml]
    devices: [scenario, none]
    baseline: none
    expect:
      - detection.false_alarm.rate <= 0.05
  - name: stripes-stereo
    scenarios: [assets/scenarios/stairs/striped_corridor.yaml]
    devices: [seed003_belt, none]
    baseline: none
    expect:
      - detection.false_alarm.rate <= 0.1
