# etasim::engine — the trial engine: device rig, frame source, trial loop and runner; records data, draws
# nothing, reports progress through a callback. Depends on trials and below.
file(GLOB ETASIM_ENGINE_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
add_library(etasim_engine STATIC ${ETASIM_ENGINE_SOURCES})
add_library(etasim::engine ALIAS etasim_engine)
target_link_libraries(etasim_engine
  PUBLIC etasim::trials etasim::detectors etasim::sensors etasim::scenes etasim_version
  PRIVATE etasim::warnings nlohmann_json::nlohmann_json TBB::tbb)
