# Seed 002: a chest-worn Kinect v1, V-disparity ground removal with region growth (obstacles,
# stairs up and down within 3 m), told by spoken messages.
name: seed002_voice
source: "seed 002 §2.2-2.8 (Kinect depth, V-disparity, region growth) and §2.9 (voice)"
device:
  sensor: {model: kinect_v1, mount: chest, height: 1.3, pitch_deg: -20, rate: 10}
  detector: vdisparity_region_growth
  encoding: voice
