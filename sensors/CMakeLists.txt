# etasim::sensors — Embree ray casting of scenes and the sensor models (Kinect v1 depth, IR,
# RGB, accelerometer, player mask), built by name through sensor_registry.h. Depends on etasim::scenes only.
file(GLOB ETASIM_SENSOR_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
find_package(ZLIB REQUIRED)  # png_check.cpp: CRCs and the IDAT stream of PNGs read in
add_library(etasim_sensors STATIC ${ETASIM_SENSOR_SOURCES})
add_library(etasim::sensors ALIAS etasim_sensors)
target_link_libraries(etasim_sensors
  PUBLIC etasim::scenes embree opencv_core TBB::tbb nlohmann_json::nlohmann_json
  PRIVATE etasim::warnings opencv_imgcodecs ZLIB::ZLIB)
