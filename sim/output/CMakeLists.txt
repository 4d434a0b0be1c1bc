# etasim::output — output folders and files that appear complete or not at all. Depends on scenes.
file(GLOB ETASIM_OUTPUT_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
add_library(etasim_output STATIC ${ETASIM_OUTPUT_SOURCES})
add_library(etasim::output ALIAS etasim_output)
target_link_libraries(etasim_output
  PUBLIC etasim::scenes
  PRIVATE etasim::warnings)
# Outputs are refused inside the source tree (sim/output/output_path.cpp).
set_source_files_properties(output_path.cpp PROPERTIES
  COMPILE_DEFINITIONS "ETASIM_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\"")
