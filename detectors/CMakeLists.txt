# etasim::detectors — obstacle, plane, stair and drop detection on device frames, and their
# evaluation against ground truth. Depends on sensors and scenes; built on PCL and OpenCV.
file(GLOB ETASIM_DETECTOR_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
add_library(etasim_detectors STATIC ${ETASIM_DETECTOR_SOURCES})
add_library(etasim::detectors ALIAS etasim_detectors)
target_include_directories(etasim_detectors SYSTEM PUBLIC ${PCL_INCLUDE_DIRS})
target_link_libraries(etasim_detectors
  PUBLIC etasim::sensors etasim::scenes opencv_core nlohmann_json::nlohmann_json ${PCL_LIBRARIES}
  PRIVATE etasim::warnings opencv_imgproc opencv_calib3d opencv_imgcodecs opencv_ximgproc TBB::tbb)
