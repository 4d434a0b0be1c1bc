#include "detectors/detections_json.h"

#include <cmath>

namespace etasim {
namespace {

// Rounded for reading; dividing by the inverse step keeps the shortest decimal form (0.0009,
// not 0.0009000000000000001).
double Round(double v, double step = 1e-4) {
  const double inv = std::round(1.0 / step);
  return std::round(v * inv) / inv;
}
nlohmann::json Vec(const Eigen::Vector3f& v) {
  return {Round(v.x()), Round(v.y()), Round(v.z())};
}

}  // namespace

std::string_view ToString(DetectedPlane::Kind k) {
  switch (k) {
    case DetectedPlane::Kind::kGround:
      return "ground";
    case DetectedPlane::Kind::kWall:
      return "wall";
    case DetectedPlane::Kind::kCeiling:
      return "ceiling";
    case DetectedPlane::Kind::kHorizontal:
      return "horizontal";
    case DetectedPlane::Kind::kOther:
      return "other";
  }
  return "other";
}

nlohmann::json WarningToJson(const Warning& w) {
  nlohmann::json j = {{"class", ToString(w.cls)}};
  if (w.cls != Warning::Class::kNone) {
    j["direction"] = ToString(w.direction);
    j["level"] = ToString(w.level);
    j["distance_m"] = Round(w.distance);
    if (w.head_height) j["head_height"] = true;
  }
  return j;
}

nlohmann::json DetectionsToJson(const Detections& d) {
  nlohmann::json j;
  j["t"] = Round(d.timestamp, 1e-6);
  j["warning"] = WarningToJson(d.warning);
  j["ground_found"] = d.ground_found;
  j["obstacles"] = nlohmann::json::array();
  for (const auto& o : d.obstacles)
    j["obstacles"].push_back({{"moving", o.moving},
                              {"distance_m", Round(o.distance)},
                              {"bearing_deg", Round(o.bearing * 180 / 3.14159265358979, 0.01)},
                              {"box_min_G", Vec(o.box_min)},
                              {"box_max_G", Vec(o.box_max)},
                              {"rect", {o.rect.x, o.rect.y, o.rect.width, o.rect.height}},
                              {"points", o.points},
                              {"bottom_height_m", Round(o.bottom_height)}});
  j["planes"] = nlohmann::json::array();
  for (const auto& p : d.planes)
    j["planes"].push_back({{"kind", ToString(p.kind)},
                           {"normal_G", Vec(p.normal_G)},
                           {"height_m", Round(p.height)},
                           {"inliers", p.inliers}});
  if (d.stairs)
    j["stairs"] = {{"up", d.stairs->up},
                   {"distance_m", Round(d.stairs->distance)},
                   {"steps", d.stairs->steps},
                   {"rise_m", Round(d.stairs->rise)}};
  if (d.drop)
    j["drop"] = {{"distance_m", Round(d.drop->distance)}, {"depth_m", Round(d.drop->depth)}};
  if (d.blocked_at) j["blocked_at_m"] = Round(*d.blocked_at);
  nlohmann::json t = nlohmann::json::object();
  for (const auto& [name, ms] : d.timings_ms) t[name] = Round(ms, 1e-3);
  j["timings_ms"] = t;
  j["total_ms"] = Round(d.total_ms, 1e-3);
  return j;
}

}  // namespace etasim
