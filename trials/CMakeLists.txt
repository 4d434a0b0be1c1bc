# etasim::trials — walkers, encodings, perception, metrics. Depends on sensors and scenes.
file(GLOB ETASIM_TRIAL_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
add_library(etasim_trials STATIC ${ETASIM_TRIAL_SOURCES})
add_library(etasim::trials ALIAS etasim_trials)
target_link_libraries(etasim_trials
  PUBLIC etasim::detectors etasim::sensors etasim::scenes
  PRIVATE etasim::warnings TBB::tbb Boost::headers)
