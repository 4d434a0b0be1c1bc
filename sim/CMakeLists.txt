# etasim::sim — everything above the trials: one library per folder, each depending only on
# the ones before it (docs/ARCHITECTURE.md §1):
#   output   atomic output folders and files
#   engine   device rig, frame source, trial loop and runner (records data, draws nothing)
#   report   overlays, previews, plots, HTML/PCD of a trial (draws what the engine recorded)
#   study    encoding comparisons, seed replications, detection reproductions, benchmarks, suites
#   cli      the `etasim` commands
configure_file(version.h.in "${CMAKE_CURRENT_BINARY_DIR}/generated/sim/version.h" @ONLY)
add_library(etasim_version INTERFACE)
target_include_directories(etasim_version INTERFACE "${CMAKE_CURRENT_BINARY_DIR}/generated")

add_subdirectory(output)
add_subdirectory(engine)
add_subdirectory(report)
add_subdirectory(study)
add_subdirectory(cli)

# The whole stack, for the tests and the executable.
add_library(etasim_sim INTERFACE)
add_library(etasim::sim ALIAS etasim_sim)
target_link_libraries(etasim_sim INTERFACE etasim::cli)

add_executable(etasim main.cpp)
target_link_libraries(etasim PRIVATE etasim::sim etasim::warnings CLI11::CLI11)
