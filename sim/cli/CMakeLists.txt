# etasim::cli — the `etasim` commands (CLI11): parse, check, run a study or the engine, print.
# Depends on every other sim library.
file(GLOB ETASIM_CLI_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
add_library(etasim_cli STATIC ${ETASIM_CLI_SOURCES})
add_library(etasim::cli ALIAS etasim_cli)
target_link_libraries(etasim_cli
  PUBLIC etasim::study etasim::report etasim::engine etasim::output CLI11::CLI11
  PRIVATE etasim::warnings nlohmann_json::nlohmann_json opencv_imgproc opencv_imgcodecs TBB::tbb pcl_common pcl_io)
target_include_directories(etasim_cli SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
