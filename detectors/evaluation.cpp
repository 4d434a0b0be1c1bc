#include "detectors/evaluation.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <numeric>
#include <opencv2/imgproc.hpp>
#include <sstream>
#include <stdexcept>
#include <unordered_map>

namespace etasim {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// What one frame's ground truth says about one instance.
struct InstanceStats {
  int obstacle_pixels = 0;  ///< in-range pixels of an obstacle class
  int min_u = std::numeric_limits<int>::max(), min_v = std::numeric_limits<int>::max();
  int max_u = -1, max_v = -1;
  double min_distance2 =
      kInf;  ///< squared, over in-range pixels (one root per instance, not per pixel)
  double min_distance() const { return std::sqrt(min_distance2); }
  std::array<int, kSemanticClassCount> class_pixels{};
};

/// Nearest-rank percentile of unsorted values (0 when empty).
double Percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const auto rank = static_cast<size_t>(std::ceil(q * double(v.size())));
  return v[std::clamp<size_t>(rank, 1, v.size()) - 1];
}

double Mean(const std::vector<double>& v) {
  return v.empty() ? 0.0 : std::accumulate(v.begin(), v.end(), 0.0) / double(v.size());
}

double IoU(const cv::Rect& a, const cv::Rect& b) {
  const double inter = (a & b).area();
  const double uni = double(a.area()) + double(b.area()) - inter;
  return uni > 0 ? inter / uni : 0.0;
}

/// Where the evaluation looks from: camera centre, horizontal forward and right (world xy).
struct ViewFrame {
  Eigen::Vector3d c_W;
  Eigen::Vector2d forward, right;
  Eigen::Vector3d forward3;

  explicit ViewFrame(const GroundTruth& gt) {
    c_W = gt.X_WC.translation();
    Eigen::Vector2d f = gt.X_WC.linear().col(2).head<2>();  // optical axis made horizontal
    if (f.norm() < 1e-3)
      f = gt.X_WB.linear().col(1).head<2>();  // looking straight down: body forward
    if (f.norm() < 1e-9) f = Eigen::Vector2d(0, 1);
    forward = f.normalized();
    right = Eigen::Vector2d(forward.y(), -forward.x());  // forward x up
    forward3 = Eigen::Vector3d(forward.x(), forward.y(), 0);
  }
};

}  // namespace

std::string_view ToString(Situation s) {
  switch (s) {
    case Situation::kObstacle:
      return "obstacle";
    case Situation::kUpstairs:
      return "upstairs";
    case Situation::kDownstairs:
      return "downstairs";
    case Situation::kBarrierFree:
      return "barrier_free";
  }
  return "barrier_free";
}

Situation SituationOf(Warning::Class c) {
  switch (c) {
    case Warning::Class::kStationary:
    case Warning::Class::kMoving:
    case Warning::Class::kBlocked:
      return Situation::kObstacle;
    case Warning::Class::kStairsUp:
      return Situation::kUpstairs;
    case Warning::Class::kStairsDown:
    case Warning::Class::kDrop:
      return Situation::kDownstairs;
    case Warning::Class::kNone:
      return Situation::kBarrierFree;
  }
  return Situation::kBarrierFree;
}

void EvaluationOptions::Validate() const {
  std::ostringstream bad;
  auto need = [&](bool ok, const char* name, double v, const char* allowed) {
    if (!ok)
      bad << (bad.tellp() > 0 ? "; " : "") << name << " = " << v << " (allowed " << allowed << ")";
  };
  need(std::isfinite(min_range) && min_range > 0, "min_range", min_range, "> 0");
  need(std::isfinite(max_range) && max_range > min_range, "max_range", max_range, "> min_range");
  need(min_object_pixels >= 1, "min_object_pixels", min_object_pixels, ">= 1");
  need(std::isfinite(iou_threshold) && iou_threshold >= 0 && iou_threshold < 1, "iou_threshold",
       iou_threshold, "0 <= x < 1");
  need(std::isfinite(situation_distance) && situation_distance > 0, "situation_distance",
       situation_distance, "> 0");
  need(std::isfinite(stairs_tolerance) && stairs_tolerance > 0, "stairs_tolerance",
       stairs_tolerance, "> 0");
  need(std::isfinite(wall_facing_angle) && wall_facing_angle > 0 &&
           wall_facing_angle < std::numbers::pi / 2,
       "wall_facing_angle", wall_facing_angle, "0 < x < pi/2 rad");
  need(min_situation_pixels >= 1, "min_situation_pixels", min_situation_pixels, ">= 1");
  need(std::isfinite(distance_tolerance) && distance_tolerance > 0, "distance_tolerance",
       distance_tolerance, "> 0");
  try {
    warning.Validate();
  } catch (const std::invalid_argument& e) {
    bad << (bad.tellp() > 0 ? "; " : "") << "warning." << e.what();
  }
  if (bad.tellp() > 0) throw std::invalid_argument(bad.str());
}

FrameEvaluation Evaluate(const Detections& det, const GroundTruth& gt, const Scene& scene,
                         const PinholeIntrinsics& K, const EvaluationOptions& opt) {
  opt.Validate();
  const int w = gt.depth.cols, h = gt.depth.rows;
  if (gt.depth.type() != CV_32F || gt.instance.type() != CV_16U || gt.cls.type() != CV_8U ||
      gt.instance.size() != gt.depth.size() || gt.cls.size() != gt.depth.size())
    throw std::invalid_argument(
        "ground truth: depth (CV_32F), instance (CV_16U) and cls (CV_8U) must be of one size");
  const bool have_normals = !gt.normal.empty();
  if (have_normals && (gt.normal.type() != CV_32FC3 || gt.normal.size() != gt.depth.size()))
    throw std::invalid_argument("ground truth: normal must be CV_32FC3 of the depth's size");
  if (K.width != w || K.height != h)
    throw std::invalid_argument("intrinsics " + std::to_string(K.width) + "x" +
                                std::to_string(K.height) + " do not match the ground truth " +
                                std::to_string(w) + "x" + std::to_string(h));
  for (size_t i = 0; i < det.obstacles.size(); ++i) {
    const cv::Mat& m = det.obstacles[i].mask;
    if (!m.empty() && (m.type() != CV_8U || m.cols != w || m.rows != h))
      throw std::invalid_argument("detections: obstacles[" + std::to_string(i) +
                                  "].mask must be CV_8U " + std::to_string(w) + "x" +
                                  std::to_string(h));
  }

  // Detected obstacle pixels.
  cv::Mat detected(h, w, CV_8U, cv::Scalar(0));
  if (!det.labels.empty()) {
    if (det.labels.type() != CV_8U || det.labels.cols != w || det.labels.rows != h)
      throw std::invalid_argument("detections: labels must be CV_8U " + std::to_string(w) + "x" +
                                  std::to_string(h));
    for (int v = 0; v < h; ++v) {
      const uint8_t* l = det.labels.ptr<uint8_t>(v);
      uint8_t* d = detected.ptr<uint8_t>(v);
      for (int u = 0; u < w; ++u) d[u] = (l[u] == kLabelObstacle || l[u] == kLabelMoving) ? 1 : 0;
    }
  } else {
    for (const DetectedObstacle& o : det.obstacles)
      if (!o.mask.empty()) detected.setTo(1, o.mask);
  }

  FrameEvaluation fe;
  fe.timestamp = det.timestamp;
  fe.total_ms = det.total_ms;
  fe.timings_ms = det.timings_ms;

  const ViewFrame view(gt);
  const Eigen::Matrix3d R_WC = gt.X_WC.linear();
  const double floor_z = gt.X_WB.translation().z();
  const double half_width = opt.warning.front_half_width;
  const double facing_cos = std::cos(opt.wall_facing_angle);

  std::unordered_map<InstanceId, InstanceStats> stats;
  int stairs_below = 0, stairs_above = 0, blocking = 0;
  double nearest_wall = kInf, nearest_stairs = kInf;
  InstanceId last_id = 0;
  InstanceStats* last = nullptr;

  // p_W = c_W + z (R_WC ray(u, v)), and ray(u, v) = (a_u, b_v, 1): the world offset of a pixel
  // per metre of depth splits into a column part and a row part, computed once each.
  std::vector<Eigen::Vector3d> col_part(w), row_part(h);
  for (int u = 0; u < w; ++u) col_part[u] = R_WC.col(0) * K.Ray(u, 0).x();
  for (int v = 0; v < h; ++v) row_part[v] = R_WC.col(1) * K.Ray(0, v).y() + R_WC.col(2);
  const double cam_dz = gt.X_WC.translation().z() - floor_z;
  for (int v = 0; v < h; ++v) {
    const float* zr = gt.depth.ptr<float>(v);
    const Eigen::Vector3d& rp = row_part[v];
    const uint16_t* ir = gt.instance.ptr<uint16_t>(v);
    const uint8_t* cr = gt.cls.ptr<uint8_t>(v);
    const uint8_t* dr = detected.ptr<uint8_t>(v);
    const cv::Vec3f* nr = have_normals ? gt.normal.ptr<cv::Vec3f>(v) : nullptr;
    for (int u = 0; u < w; ++u) {
      const double z = zr[u];
      if (!(z >= opt.min_range && z <= opt.max_range)) continue;  // NaN fails too
      const auto cls =
          cr[u] < kSemanticClassCount ? static_cast<SemanticClass>(cr[u]) : SemanticClass::kNone;
      const bool obstacle = IsObstacle(cls);
      const bool hit = dr[u] != 0;
      fe.pixel_tp += hit && obstacle;
      fe.pixel_fp += hit && !obstacle;
      fe.pixel_fn += !hit && obstacle;

      const Eigen::Vector3d off = z * (col_part[u] + rp);  // p_W - c_W
      const Eigen::Vector2d rel = off.head<2>();
      const double dist2 = rel.squaredNorm();
      const double fwd = rel.dot(view.forward), lat = rel.dot(view.right);
      const bool ahead = fwd > 0 && std::abs(lat) <= half_width;

      const InstanceId id = ir[u];
      if (id != 0) {
        if (!last || id != last_id) {
          last = &stats[id];
          last_id = id;
        }
        InstanceStats& s = *last;
        s.min_distance2 = std::min(s.min_distance2, dist2);
        ++s.class_pixels[static_cast<size_t>(cls)];
        if (obstacle) {
          ++s.obstacle_pixels;
          s.min_u = std::min(s.min_u, u);
          s.max_u = std::max(s.max_u, u);
          s.min_v = std::min(s.min_v, v);
          s.max_v = std::max(s.max_v, v);
        }
      }
      if (!ahead) continue;
      const double dist = std::sqrt(dist2);  // rel.norm(), the same double
      const bool near_ahead = dist <= opt.situation_distance;
      if (cls == SemanticClass::kStairs) {
        nearest_stairs = std::min(nearest_stairs, dist);
        if (near_ahead) {
          const double dz = cam_dz + off.z();
          stairs_below += dz < -opt.stairs_tolerance;
          stairs_above += dz > opt.stairs_tolerance;
        }
      } else if (cls == SemanticClass::kWall) {
        nearest_wall = std::min(nearest_wall, dist);
        if (near_ahead && nr) {
          const cv::Vec3f& n = nr[u];
          const Eigen::Vector3d n_W = R_WC * Eigen::Vector3d(n[0], n[1], n[2]);
          blocking += std::isfinite(n_W.x()) && -n_W.dot(view.forward3) >= facing_cos;
        }
      } else if (obstacle && near_ahead) {
        ++blocking;
      }
    }
  }

  auto instance_class = [&](InstanceId id, const InstanceStats& s) {
    if (id < scene.instances.size() && scene.instances[id].cls != SemanticClass::kNone)
      return scene.instances[id].cls;
    const auto it = std::max_element(s.class_pixels.begin(), s.class_pixels.end());
    return static_cast<SemanticClass>(it - s.class_pixels.begin());
  };

  // Ground-truth objects, in instance order (deterministic).
  std::vector<InstanceId> ids;
  for (const auto& [id, s] : stats)
    if (s.obstacle_pixels >= opt.min_object_pixels) ids.push_back(id);
  std::sort(ids.begin(), ids.end());
  for (InstanceId id : ids) {
    const InstanceStats& s = stats.at(id);
    TruthObject o;
    o.instance = id;
    o.cls = instance_class(id, s);
    if (id < scene.instances.size()) {
      o.name = scene.instances[id].name;
      o.moving = scene.instances[id].moving;
    }
    o.rect = cv::Rect(s.min_u, s.min_v, s.max_u - s.min_u + 1, s.max_v - s.min_v + 1);
    o.pixels = s.obstacle_pixels;
    o.distance = s.min_distance();
    fe.objects.push_back(std::move(o));
  }

  // Greedy one-to-one matching of detected and true rectangles by decreasing IoU.
  std::vector<cv::Rect> rects;
  for (const DetectedObstacle& o : det.obstacles)
    rects.push_back(o.rect.area() > 0 ? o.rect
                    : o.mask.empty()  ? cv::Rect()
                                      : cv::boundingRect(o.mask));
  std::vector<ObjectMatch> pairs;
  for (int i = 0; i < int(rects.size()); ++i)
    for (int j = 0; j < int(fe.objects.size()); ++j) {
      const double iou = IoU(rects[i], fe.objects[j].rect);
      if (iou > opt.iou_threshold) pairs.push_back({i, j, iou});
    }
  std::stable_sort(pairs.begin(), pairs.end(),
                   [](const ObjectMatch& a, const ObjectMatch& b) { return a.iou > b.iou; });
  std::vector<bool> det_used(rects.size(), false), truth_used(fe.objects.size(), false);
  for (const ObjectMatch& m : pairs) {
    if (det_used[m.detected] || truth_used[m.truth]) continue;
    det_used[m.detected] = truth_used[m.truth] = true;
    fe.matches.push_back(m);
  }
  fe.object_tp = int(fe.matches.size());
  fe.object_fp = int(rects.size()) - fe.object_tp;
  fe.object_fn = int(fe.objects.size()) - fe.object_tp;

  // Distance of the warning.
  const Warning& warn = det.warning;
  if (warn.cls != Warning::Class::kNone) {
    DistanceCheck dc;
    dc.cls = warn.cls;
    dc.reported = warn.distance;
    double truth = kInf;
    if (warn.cls == Warning::Class::kStationary || warn.cls == Warning::Class::kMoving) {
      const bool want_moving = warn.cls == Warning::Class::kMoving;
      const bool any_flag =
          std::any_of(det.obstacles.begin(), det.obstacles.end(),
                      [&](const DetectedObstacle& o) { return o.moving == want_moving; });
      int best = -1;
      for (int i = 0; i < int(det.obstacles.size()); ++i) {
        if (any_flag && det.obstacles[i].moving != want_moving) continue;
        if (best < 0 || std::abs(det.obstacles[i].distance - warn.distance) <
                            std::abs(det.obstacles[best].distance - warn.distance))
          best = i;
      }
      if (best >= 0) {
        const DetectedObstacle& o = det.obstacles[best];
        cv::Mat mask = o.mask;
        if (mask.empty()) {
          mask = cv::Mat(h, w, CV_8U, cv::Scalar(0));
          const cv::Rect r = o.rect & cv::Rect(0, 0, w, h);
          if (r.area() > 0) mask(r).setTo(255);
        }
        std::unordered_map<InstanceId, int> cover;
        for (int v = 0; v < h; ++v) {
          const uint8_t* mr = mask.ptr<uint8_t>(v);
          const uint16_t* ir = gt.instance.ptr<uint16_t>(v);
          for (int u = 0; u < w; ++u)
            if (mr[u] && ir[u]) ++cover[ir[u]];
        }
        InstanceId winner = 0;
        int most = 0;
        for (const auto& [id, n] : cover)
          if (n > most || (n == most && id < winner)) winner = id, most = n;
        const auto it = stats.find(winner);
        if (winner != 0 && it != stats.end()) {
          const SemanticClass c = instance_class(winner, it->second);
          if (c != SemanticClass::kFloor && c != SemanticClass::kCeiling &&
              c != SemanticClass::kNone) {
            truth = it->second.min_distance();
            dc.instance = winner;
            dc.truth_class = c;
          }
        }
      }
    } else if (warn.cls == Warning::Class::kBlocked) {
      truth = nearest_wall;
      dc.truth_class = SemanticClass::kWall;
    } else {  // stairs up / down, drop
      truth = nearest_stairs;
      dc.truth_class = SemanticClass::kStairs;
    }
    if (std::isfinite(truth)) {
      dc.truth = truth;
      dc.error = dc.reported - truth;
      fe.distance = dc;
    } else {
      fe.false_warning = true;
    }
  }

  // Situation. The scene's floor profile knows stairs and drops ahead even where the sensor
  // cannot see them (a dark or out-of-range stairwell): that is the truth a user walks into.
  if (!scene.floor.strips().empty()) {
    const Eigen::Vector2d body = gt.X_WB.translation().head<2>();
    for (double s = 0.05; s <= opt.situation_distance; s += 0.05) {
      const Eigen::Vector2d p = body + s * view.forward;
      const double dz = scene.floor.HeightAt(p.y()) - floor_z;
      if (dz < -opt.stairs_tolerance) {
        stairs_below = std::max(stairs_below, opt.min_situation_pixels);
        break;
      }
      if (dz > opt.stairs_tolerance) {
        stairs_above = std::max(stairs_above, opt.min_situation_pixels);
        break;
      }
    }
  }
  const int need = opt.min_situation_pixels;
  fe.truth = stairs_below >= need   ? Situation::kDownstairs
             : stairs_above >= need ? Situation::kUpstairs
             : blocking >= need     ? Situation::kObstacle
                                    : Situation::kBarrierFree;
  // The truth looks only at the front sector, so does the prediction: an obstacle warned on
  // the left or right leaves the way ahead barrier free.
  fe.predicted = warn.cls == Warning::Class::kNone || warn.distance > opt.situation_distance ||
                         warn.direction != Warning::Direction::kFront
                     ? Situation::kBarrierFree
                     : SituationOf(warn.cls);
  return fe;
}

EvaluationAccumulator::EvaluationAccumulator(EvaluationOptions options)
    : options_(std::move(options)) {
  options_.Validate();
}

FrameEvaluation EvaluationAccumulator::Add(const Detections& detections, const GroundTruth& truth,
                                           const Scene& scene,
                                           const PinholeIntrinsics& intrinsics) {
  FrameEvaluation fe = Evaluate(detections, truth, scene, intrinsics, options_);
  frames_.push_back(fe);
  return fe;
}

void EvaluationAccumulator::Add(const FrameEvaluation& frame) {
  frames_.push_back(frame);
}

EvaluationSummary EvaluationAccumulator::Summary() const {
  EvaluationSummary s;
  s.frames = int(frames_.size());
  s.distance_tolerance = options_.distance_tolerance;
  std::vector<double> errors, latency;
  std::vector<std::pair<std::string, std::pair<double, int>>> stages;  // name -> (sum, frames)
  for (const FrameEvaluation& f : frames_) {
    s.pixel.tp += f.pixel_tp;
    s.pixel.fp += f.pixel_fp;
    s.pixel.fn += f.pixel_fn;
    s.object.tp += f.object_tp;
    s.object.fp += f.object_fp;
    s.object.fn += f.object_fn;
    if (f.distance) errors.push_back(std::abs(f.distance->error));
    s.false_warnings += f.false_warning;
    ++s.confusion[static_cast<size_t>(f.truth)][static_cast<size_t>(f.predicted)];
    latency.push_back(f.total_ms);
    for (const auto& [name, ms] : f.timings_ms) {
      auto it = std::find_if(stages.begin(), stages.end(),
                             [&](const auto& e) { return e.first == name; });
      if (it == stages.end()) it = stages.insert(stages.end(), {name, {0.0, 0}});
      it->second.first += ms;
      ++it->second.second;
    }
  }
  s.distance_count = int(errors.size());
  s.distance_mean = Mean(errors);
  s.distance_p95 = Percentile(errors, 0.95);
  s.distance_max = errors.empty() ? 0.0 : *std::max_element(errors.begin(), errors.end());
  // A hair of slack so that an error of exactly the tolerance (1.92 - 1.82) counts as within.
  const auto within = std::count_if(errors.begin(), errors.end(), [&](double e) {
    return e <= options_.distance_tolerance + 1e-9;
  });
  s.distance_within = errors.empty() ? 0.0 : double(within) / double(errors.size());
  int64_t trace = 0, total = 0;
  for (int r = 0; r < kSituationCount; ++r) {
    int64_t row = 0;
    for (int c = 0; c < kSituationCount; ++c) row += s.confusion[r][c];
    s.recognition_rate[r] = row > 0 ? double(s.confusion[r][r]) / double(row) : 0.0;
    trace += s.confusion[r][r];
    total += row;
  }
  s.accuracy = total > 0 ? double(trace) / double(total) : 0.0;
  const auto& free_row = s.confusion[static_cast<size_t>(Situation::kBarrierFree)];
  for (int64_t n : free_row) s.free_frames += n;
  s.false_alarms = s.free_frames - free_row[static_cast<size_t>(Situation::kBarrierFree)];
  s.false_alarm_rate = s.free_frames > 0 ? double(s.false_alarms) / double(s.free_frames) : 0.0;
  s.latency_mean = Mean(latency);
  s.latency_p95 = Percentile(latency, 0.95);
  for (const auto& [name, acc] : stages) s.stage_mean_ms.emplace_back(name, acc.first / acc.second);
  return s;
}

nlohmann::json EvaluationSummary::ToJson() const {
  auto pr = [](const PrecisionRecall& p) {
    return nlohmann::json{{"precision", p.precision()},
                          {"recall", p.recall()},
                          {"f", p.f()},
                          {"tp", p.tp},
                          {"fp", p.fp},
                          {"fn", p.fn}};
  };
  nlohmann::json labels = nlohmann::json::array(), matrix = nlohmann::json::array(),
                 rates = nlohmann::json::array();
  for (int r = 0; r < kSituationCount; ++r) {
    labels.push_back(ToString(static_cast<Situation>(r)));
    matrix.push_back(confusion[r]);
    rates.push_back(recognition_rate[r]);
  }
  nlohmann::json stages = nlohmann::json::object();
  for (const auto& [name, ms] : stage_mean_ms) stages[name] = ms;
  return {
      {"frames", frames},
      {"pixel", pr(pixel)},
      {"object", pr(object)},
      {"distance_error_m",
       {{"mean", distance_mean},
        {"p95", distance_p95},
        {"max", distance_max},
        {"count", distance_count},
        {"within_0_10", distance_within},
        {"tolerance", distance_tolerance},
        {"false_warnings", false_warnings}}},
      {"confusion",
       {{"labels", labels},
        {"rows", "truth"},
        {"columns", "predicted"},
        {"matrix", matrix},
        {"recognition_rate", rates},
        {"accuracy", accuracy}}},
      {"false_alarm",
       {{"rate", false_alarm_rate}, {"alarms", false_alarms}, {"free_frames", free_frames}}},
      {"latency_ms", {{"mean", latency_mean}, {"p95", latency_p95}, {"per_stage", stages}}},
  };
}

std::string EvaluationSummary::FormatTable() const {
  static constexpr const char* kNames[kSituationCount] = {"Obstacle", "Upstairs", "Downstairs",
                                                          "Barrier free"};
  std::string out;
  char buf[256];
  std::snprintf(buf, sizeof buf, "%-30s%s\n", "Confusion matrix", "Actual output");
  out += buf;
  std::snprintf(buf, sizeof buf, "%-16s%-14s", "", "");
  out += buf;
  for (const char* n : kNames) {
    std::snprintf(buf, sizeof buf, "%13s", n);
    out += buf;
  }
  out += "  Recognition rate\n";
  int64_t trace = 0, total = 0;
  for (int r = 0; r < kSituationCount; ++r) {
    std::snprintf(buf, sizeof buf, "%-16s%-14s", r == 0 ? "Expected output" : "", kNames[r]);
    out += buf;
    for (int c = 0; c < kSituationCount; ++c) {
      std::snprintf(buf, sizeof buf, "%13lld", static_cast<long long>(confusion[r][c]));
      out += buf;
      total += confusion[r][c];
    }
    trace += confusion[r][r];
    std::snprintf(buf, sizeof buf, "  %15.2f%%\n", 100.0 * recognition_rate[r]);
    out += buf;
  }
  const std::string ratio = std::to_string(trace) + "/" + std::to_string(total);
  std::snprintf(buf, sizeof buf, "%-30s%-52s  %15.2f%%\n", "Accuracy rate", ratio.c_str(),
                100.0 * accuracy);
  out += buf;
  return out;
}

}  // namespace etasim
