# etasim::sim — orchestration (device rig, clock, outputs) and the `etasim` CLI.
configure_file(version.h.in "${CMAKE_CURRENT_BINARY_DIR}/generated/sim/version.h" @ONLY)

add_library(etasim_sim STATIC
  bench_command.cpp
  calibrate_command.cpp
  calibrate_figures.cpp
  calibrate_file.cpp
  calibrate_fit.cpp
  detect_command.cpp
  detector_bench.cpp
  detection_overlay.cpp
  disparity_command.cpp
  encoding_comparison.cpp
  encodings_command.cpp
  device_rig.cpp
  frame_source.cpp
  html_text.cpp
  image_previews.cpp
  lighting_comparison.cpp
  nelder_mead.cpp
  output_dir.cpp
  output_path.cpp
  pcd_export.cpp
  progress.cpp
  render_command.cpp
  reproduce_command.cpp
  reproduce_runs.cpp
  reproduce_seed001_stairs.cpp
  reproduce_seed002_table6.cpp
  reproduce_seed003_decisions.cpp
  scene_command.cpp
  suite_command.cpp
  suite_results.cpp
  suite_runner.cpp
  suite_trial_line.cpp
  sweep_plot.cpp
  temporary_paths.cpp
  trial_command.cpp
  trial_replication.cpp
  trial_loop.cpp
  trial_outputs.cpp
  trial_runner.cpp
  trial_report.cpp
)
add_library(etasim::sim ALIAS etasim_sim)
target_include_directories(etasim_sim PUBLIC "${CMAKE_CURRENT_BINARY_DIR}/generated")
# Outputs are refused inside the source tree (sim/output_path.cpp).
set_source_files_properties(output_path.cpp PROPERTIES
  COMPILE_DEFINITIONS "ETASIM_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\"")
target_include_directories(etasim_sim SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_link_libraries(etasim_sim
  PUBLIC etasim::trials etasim::detectors etasim::sensors etasim::scenes CLI11::CLI11
  PRIVATE etasim::warnings nlohmann_json::nlohmann_json opencv_imgproc opencv_imgcodecs TBB::tbb
          pcl_common pcl_io)

add_executable(etasim main.cpp)
target_link_libraries(etasim PRIVATE etasim::sim etasim::warnings)
