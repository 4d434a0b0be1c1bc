#pragma once
// Organized point clouds of frames as PCL binary .pcd files (camera frame, NaN = no reading),
// the form PCL's organized algorithms and viewers expect.

#include <string>

#include "sensors/sensor_frame.h"

namespace etasim {

void WriteFramePcd(const SensorFrame& frame, const std::string& path);

}  // namespace etasim
