# etasim::report — what people look at: overlays, previews, plots, HTML and PCD files of a trial. Depends
# on engine and output.
file(GLOB ETASIM_REPORT_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
add_library(etasim_report STATIC ${ETASIM_REPORT_SOURCES})
add_library(etasim::report ALIAS etasim_report)
target_link_libraries(etasim_report
  PUBLIC etasim::engine etasim::output
  PRIVATE etasim::warnings nlohmann_json::nlohmann_json opencv_imgproc opencv_imgcodecs pcl_common pcl_io)
target_include_directories(etasim_report SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
