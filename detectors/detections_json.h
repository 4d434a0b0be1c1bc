#pragma once
// Detections as JSON, one object per frame (the lines of detections.jsonl).

#include <nlohmann/json.hpp>

#include "detectors/detections.h"

namespace etasim {

nlohmann::json WarningToJson(const Warning& w);
nlohmann::json DetectionsToJson(const Detections& d);
std::string_view ToString(DetectedPlane::Kind k);

}  // namespace etasim
