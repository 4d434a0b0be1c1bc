# Seed 004: a Kinect v1 on a rollator's basket angled towards the floor, the point-cloud
# approach (pass-through, 1 cm voxels, RANSAC floor, nearest point above it), told by vibration
# motors on the walker's handles.
name: seed004_walker
source: "seed 004 §III (walker, Kinect on the basket), §IV-C (point cloud), handle vibration"
device:
  sensor: {model: kinect_v1, mount: walker, rate: 10}
  detector: walker_pointcloud
  encoding: walker_handles
