# etasim::study — studies built from many trials or frames: encoding comparisons, seed
# replications, detection reproductions, benchmarks, suites. Depends on report and below.
file(GLOB ETASIM_STUDY_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
add_library(etasim_study STATIC ${ETASIM_STUDY_SOURCES})
add_library(etasim::study ALIAS etasim_study)
target_link_libraries(etasim_study
  PUBLIC etasim::report etasim::engine etasim::output
  PRIVATE etasim::warnings nlohmann_json::nlohmann_json opencv_imgproc opencv_imgcodecs TBB::tbb)
