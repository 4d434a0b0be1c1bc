# Seed 003: a stereo webcam pair on the belt (63 mm baseline), the seed's SAD-on-edges disparity
# and its path finder (three regions' disparity mode -> left / right / straight / blocked, a head
# window), told by two vibration motors on the belt, left and right.
name: seed003_belt
source: "seed 003 §II-IV (stereo pair on a belt, disparity §IV, Tables 2-3, vibration belt)"
device:
  sensor: {model: stereo_camera, mount: belt, height: 1.0, pitch_deg: -10, rate: 1}  # §IV: 1 frame/s
  detector: stereo_path_finder
  encoding: vibration_belt
