# Built-in stair scene (issue 12): the rising flight under strong sun through windows on the
# left (900 W/m^2, low sun from the side): sunlit patches wash out the Kinect's IR pattern and
# saturate the colour camera.
name: stairs-bright
seed: 105
world:
  corridor: {length: 12, width: 2.2, height: 3.0, left_side: windows, end: wall}
  materials: {floor: vinyl_grey, walls: paint_white}
  stairs:
    - {at: 5.0, direction: up, steps: 8, rise: 0.17, run: 0.28}
lighting:
  sun: {irradiance: 900, elevation_deg: 30, azimuth_deg: 270}
  indoor: 0.8
device:
  sensor: {model: kinect_v1, mount: chest, height: 1.3, pitch_deg: -20, rate: 10}
  detector: stair_rgbd
  encoding: voice
walker:
  profile: trained_vi_user
  start: [0.0, 0.5]
  goal: [0.0, 4.4]
