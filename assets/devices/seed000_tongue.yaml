# Seed 000 (Pham et al.; seed 001 is its thesis): a Kinect v1 on the belt, multi-plane
# segmentation of the depth cloud, warnings on a tongue electrode matrix (TDU).
name: seed000_tongue
source: "seed 000 §3 (Kinect on the belt, plane segmentation §3.2, tongue display unit §3.3)"
device:
  sensor: {model: kinect_v1, mount: belt, height: 1.0, pitch_deg: -10, rate: 10}
  detector: plane_segmentation
  encoding: tongue_matrix
