# etasim::trials — walkers, encodings, perception, metrics. Depends on sensors and scenes.
add_library(etasim_trials STATIC
  walker_profile.cpp
)
add_library(etasim::trials ALIAS etasim_trials)
target_link_libraries(etasim_trials
  PUBLIC etasim::detectors etasim::sensors etasim::scenes
  PRIVATE etasim::warnings)
