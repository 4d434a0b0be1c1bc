# etasim::sensors — Embree ray casting of scenes and the sensor models (Kinect v1 depth, IR,
# RGB, accelerometer, player mask). Depends on etasim::scenes only.
add_library(etasim_sensors STATIC
  body_mount.cpp
  camera_rays.cpp
  counter_rng.cpp
  embree_device.cpp
  geometry_buffer.cpp
  isa_report.cpp
  static_tile_avx2.cpp
  static_tile_avx512.cpp
  kinect_depth_model.cpp
  kinect_options.cpp
  kinect_v1.cpp
  player_mask.cpp
  ray_caster.cpp
  ray_packet.cpp
  rgb_shader.cpp
  tum_dataset.cpp
)
add_library(etasim::sensors ALIAS etasim_sensors)
target_link_libraries(etasim_sensors
  PUBLIC etasim::scenes embree opencv_core TBB::tbb
  PRIVATE etasim::warnings opencv_imgcodecs nlohmann_json::nlohmann_json)
