// The detection evaluation against analytic ground truth: hand-built GroundTruth images (a
// little slab ray caster over axis-aligned boxes, no renderer) and hand-built Detections, and
// one frame rendered by the Kinect model.
#include "detectors/evaluation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "test_support.h"

namespace etasim {
namespace {

using Eigen::Vector3d;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kBeltPitch = -0.1745;  // -10 deg, the belt mount's default

struct Prim {
  Vector3d lo, hi;
  InstanceId id;
  SemanticClass cls;
};

/// Axis-aligned boxes with instances registered in a Scene.
struct World {
  Scene scene;
  std::vector<Prim> prims;
  InstanceId Add(const Vector3d& lo, const Vector3d& hi, SemanticClass cls) {
    const InstanceId id =
        scene.AddInstance(cls, std::string(ClassName(cls)) + "_" + std::to_string(prims.size()));
    prims.push_back({lo, hi, id, cls});
    return id;
  }
  /// Walking floor (top at z) from y = -2 to y_end.
  InstanceId Floor(double y_end = 10, double z = 0) {
    return Add({-5, -2, z - 0.1}, {5, y_end, z}, SemanticClass::kFloor);
  }
  /// A wall across the way, its face at y.
  InstanceId Wall(double y, double z = 0) {
    return Add({-5, y, z - 0.1}, {5, y + 0.2, z + 3}, SemanticClass::kWall);
  }
};

const PinholeIntrinsics kK{};

Eigen::Isometry3d Camera(double height = 1.0, double pitch = kBeltPitch) {
  return test::CameraLookingForward(height, pitch);
}

/// Exact first-hit ground truth of `world` seen from X_WC (a slab test per box and pixel).
GroundTruth Cast(const World& world, const Eigen::Isometry3d& X_WC,
                 const Eigen::Isometry3d& X_WB = Eigen::Isometry3d::Identity()) {
  GroundTruth gt;
  gt.depth.create(kK.height, kK.width, CV_32F);
  gt.instance.create(kK.height, kK.width, CV_16U);
  gt.cls.create(kK.height, kK.width, CV_8U);
  gt.normal.create(kK.height, kK.width, CV_32FC3);
  gt.X_WC = X_WC;
  gt.X_WB = X_WB;
  const Eigen::Matrix3d R = X_WC.linear();
  const Vector3d o = X_WC.translation();
  for (int v = 0; v < kK.height; ++v)
    for (int u = 0; u < kK.width; ++u) {
      const Vector3d d = R * kK.Ray(u, v);  // unit depth: the ray parameter is the depth
      double best = std::numeric_limits<double>::infinity();
      const Prim* hit = nullptr;
      Vector3d n_W = Vector3d::Zero();
      for (const Prim& p : world.prims) {
        double t0 = -std::numeric_limits<double>::infinity(), t1 = -t0;
        int axis = -1;
        bool miss = false;
        for (int a = 0; a < 3 && !miss; ++a) {
          if (std::abs(d[a]) < 1e-12) {
            miss = o[a] < p.lo[a] || o[a] > p.hi[a];
            continue;
          }
          double ta = (p.lo[a] - o[a]) / d[a], tb = (p.hi[a] - o[a]) / d[a];
          if (ta > tb) std::swap(ta, tb);
          if (ta > t0) t0 = ta, axis = a;
          t1 = std::min(t1, tb);
        }
        if (miss || axis < 0 || t0 > t1 || t0 <= 1e-6 || t0 >= best) continue;
        best = t0;
        hit = &p;
        n_W = Vector3d::Zero();
        n_W[axis] = d[axis] > 0 ? -1 : 1;
      }
      const Vector3d n_C = R.transpose() * n_W;
      gt.depth.at<float>(v, u) = hit ? float(best) : float(kNaN);
      gt.instance.at<uint16_t>(v, u) = hit ? hit->id : 0;
      gt.cls.at<uint8_t>(v, u) = hit ? static_cast<uint8_t>(hit->cls) : 0;
      gt.normal.at<cv::Vec3f>(v, u) =
          hit ? cv::Vec3f(float(n_C.x()), float(n_C.y()), float(n_C.z()))
              : cv::Vec3f(float(kNaN), float(kNaN), float(kNaN));
    }
  return gt;
}

/// CV_8U 255 on the pixels of `id` (all of them, in range or not).
cv::Mat MaskOf(const GroundTruth& gt, InstanceId id) {
  cv::Mat m(gt.instance.size(), CV_8U, cv::Scalar(0));
  m.setTo(255, gt.instance == id);
  return m;
}

/// What a perfect detector reports: the instance labelled obstacle, one obstacle with its
/// mask and rectangle, and a stationary warning at `distance`.
Detections Perfect(const GroundTruth& gt, InstanceId id, double distance) {
  Detections d;
  d.labels = cv::Mat(gt.instance.size(), CV_8U, cv::Scalar(kLabelGround));
  const cv::Mat mask = MaskOf(gt, id);
  d.labels.setTo(kLabelObstacle, mask);
  DetectedObstacle o;
  o.mask = mask;
  o.rect = cv::boundingRect(mask);
  o.distance = distance;
  d.obstacles.push_back(o);
  d.warning.cls = Warning::Class::kStationary;
  d.warning.distance = distance;
  return d;
}

Detections Warn(Warning::Class cls, double distance) {
  Detections d;
  d.warning.cls = cls;
  d.warning.distance = distance;
  return d;
}

// Floor and a wall across the way at wall_y.
World Room(double wall_y) {
  World w;
  w.Floor();
  w.Wall(wall_y);
  return w;
}

/// Floor, a wall at 3.5 m and a 0.5 x 0.4 x 0.6 m box whose front face is 1.82 m ahead.
struct BoxWorld {
  World world;
  InstanceId box;
  BoxWorld(double box_y = 1.82, double wall_y = 3.5) {
    world.Floor();
    world.Wall(wall_y);
    box = world.Add({-0.25, box_y, 0}, {0.25, box_y + 0.4, 0.6}, SemanticClass::kBox);
  }
};

EvaluationSummary SummaryOf(const std::vector<FrameEvaluation>& frames,
                            EvaluationOptions options = {}) {
  EvaluationAccumulator acc(options);
  for (const FrameEvaluation& f : frames) acc.Add(f);
  return acc.Summary();
}

TEST(Evaluation, PerfectDetectionScoresOneAndNoDistanceError) {
  BoxWorld bw;
  const GroundTruth gt = Cast(bw.world, Camera());
  const FrameEvaluation fe = Evaluate(Perfect(gt, bw.box, 1.82), gt, bw.world.scene, kK);
  ASSERT_EQ(fe.objects.size(), 1u);
  EXPECT_EQ(fe.objects[0].instance, bw.box);
  EXPECT_EQ(fe.objects[0].cls, SemanticClass::kBox);
  EXPECT_NEAR(fe.objects[0].distance, 1.82, 1e-4);
  EXPECT_GT(fe.pixel_tp, 20000);
  EXPECT_EQ(fe.pixel_fp, 0);
  EXPECT_EQ(fe.pixel_fn, 0);
  EXPECT_EQ(fe.object_tp, 1);
  EXPECT_EQ(fe.object_fp, 0);
  EXPECT_EQ(fe.object_fn, 0);
  ASSERT_TRUE(fe.distance.has_value());
  EXPECT_EQ(fe.distance->instance, bw.box);
  EXPECT_NEAR(fe.distance->error, 0.0, 1e-4);

  const EvaluationSummary s = SummaryOf({fe});
  EXPECT_DOUBLE_EQ(s.pixel.precision(), 1.0);
  EXPECT_DOUBLE_EQ(s.pixel.recall(), 1.0);
  EXPECT_DOUBLE_EQ(s.pixel.f(), 1.0);
  EXPECT_DOUBLE_EQ(s.object.precision(), 1.0);
  EXPECT_DOUBLE_EQ(s.object.recall(), 1.0);
  EXPECT_DOUBLE_EQ(s.object.f(), 1.0);
  EXPECT_EQ(s.distance_count, 1);
  EXPECT_NEAR(s.distance_max, 0.0, 1e-4);
  EXPECT_DOUBLE_EQ(s.distance_within, 1.0);
}

TEST(Evaluation, DetectionShiftedByHalfItsWidthIsAnObjectMissButAPartialPixelHit) {
  BoxWorld bw;
  const GroundTruth gt = Cast(bw.world, Camera());
  Detections d = Perfect(gt, bw.box, 1.82);
  const int dx = d.obstacles[0].rect.width / 2;
  cv::Mat shifted(gt.instance.size(), CV_8U, cv::Scalar(0));
  d.obstacles[0]
      .mask(cv::Rect(0, 0, kK.width - dx, kK.height))
      .copyTo(shifted(cv::Rect(dx, 0, kK.width - dx, kK.height)));
  d.obstacles[0].mask = shifted;
  d.obstacles[0].rect.x += dx;
  d.labels.setTo(kLabelGround);
  d.labels.setTo(kLabelObstacle, shifted);

  const FrameEvaluation fe = Evaluate(d, gt, bw.world.scene, kK);
  ASSERT_EQ(fe.objects.size(), 1u);
  EXPECT_EQ(fe.object_tp, 0);
  EXPECT_EQ(fe.object_fp, 1);
  EXPECT_EQ(fe.object_fn, 1);
  const double n = double(fe.pixel_tp + fe.pixel_fn);  // the box's pixels
  EXPECT_GT(fe.pixel_tp, 0.3 * n);
  EXPECT_LT(fe.pixel_tp, 0.7 * n);
  EXPECT_GT(fe.pixel_fp, 0.3 * n);
  EXPECT_GT(fe.pixel_fn, 0.3 * n);
  const EvaluationSummary s = SummaryOf({fe});
  EXPECT_GT(s.pixel.precision(), 0.3);
  EXPECT_LT(s.pixel.precision(), 0.7);
  EXPECT_DOUBLE_EQ(s.object.precision(), 0.0);
  EXPECT_DOUBLE_EQ(s.object.recall(), 0.0);

  // A lower IoU threshold accepts the same pair (IoU of half-shifted rectangles is 1/3).
  EvaluationOptions loose;
  loose.iou_threshold = 0.3;
  const FrameEvaluation fl = Evaluate(d, gt, bw.world.scene, kK, loose);
  EXPECT_EQ(fl.object_tp, 1);
  ASSERT_EQ(fl.matches.size(), 1u);
  EXPECT_NEAR(fl.matches[0].iou, 1.0 / 3.0, 0.01);
}

TEST(Evaluation, EmptyDetectionHasZeroRecall) {
  BoxWorld bw;
  const GroundTruth gt = Cast(bw.world, Camera());
  for (bool with_labels : {true, false}) {
    Detections d;
    if (with_labels) d.labels = cv::Mat(gt.instance.size(), CV_8U, cv::Scalar(kLabelGround));
    const FrameEvaluation fe = Evaluate(d, gt, bw.world.scene, kK);
    EXPECT_EQ(fe.pixel_tp, 0);
    EXPECT_EQ(fe.pixel_fp, 0);
    EXPECT_GT(fe.pixel_fn, 20000);
    EXPECT_EQ(fe.object_fn, 1);
    EXPECT_EQ(fe.object_fp, 0);
    EXPECT_FALSE(fe.distance.has_value());
    EXPECT_FALSE(fe.false_warning);
    const EvaluationSummary s = SummaryOf({fe});
    EXPECT_DOUBLE_EQ(s.pixel.recall(), 0.0);
    EXPECT_DOUBLE_EQ(s.pixel.precision(), 0.0);  // 0/0 is 0
    EXPECT_DOUBLE_EQ(s.pixel.f(), 0.0);
    EXPECT_DOUBLE_EQ(s.object.recall(), 0.0);
    EXPECT_EQ(s.object.fn, 1);
  }
}

TEST(Evaluation, LabelsAreTheDetectedPixelsWhenGivenElseTheObstacleMasks) {
  BoxWorld bw;
  const GroundTruth gt = Cast(bw.world, Camera());
  Detections d = Perfect(gt, bw.box, 1.82);
  d.labels = cv::Mat();  // masks only
  const FrameEvaluation masks = Evaluate(d, gt, bw.world.scene, kK);
  EXPECT_EQ(masks.pixel_fn, 0);
  EXPECT_EQ(masks.pixel_fp, 0);
  d.labels = cv::Mat(gt.instance.size(), CV_8U, cv::Scalar(kLabelMoving));  // everything "moving"
  const FrameEvaluation all = Evaluate(d, gt, bw.world.scene, kK);
  EXPECT_EQ(all.pixel_fn, 0);
  EXPECT_GT(all.pixel_fp, 50000);  // floor and wall in range
  d.labels = cv::Mat(10, 10, CV_8U, cv::Scalar(0));
  EXPECT_THROW(Evaluate(d, gt, bw.world.scene, kK), std::invalid_argument);
}

TEST(Evaluation, ObstaclesBeyondMaxRangeAreNotGroundTruth) {
  BoxWorld bw(/*box_y=*/4.5, /*wall_y=*/6.0);
  const GroundTruth gt = Cast(bw.world, Camera());
  const Detections d = Perfect(gt, bw.box, 4.5);
  ASSERT_GT(cv::countNonZero(d.obstacles[0].mask), 1000);  // the box is in the image
  const FrameEvaluation fe = Evaluate(d, gt, bw.world.scene, kK);
  EXPECT_TRUE(fe.objects.empty());
  EXPECT_EQ(fe.pixel_tp + fe.pixel_fp + fe.pixel_fn, 0);  // its pixels do not count at all
  EXPECT_EQ(fe.object_fn, 0);
  EXPECT_EQ(fe.truth, Situation::kBarrierFree);
  EXPECT_EQ(fe.predicted, Situation::kBarrierFree);  // warned farther than situation_distance

  EvaluationOptions far;
  far.max_range = 5.0;
  far.warning.far_max = 5.0;
  const FrameEvaluation ff = Evaluate(d, gt, bw.world.scene, kK, far);
  ASSERT_EQ(ff.objects.size(), 1u);
  EXPECT_EQ(ff.object_tp, 1);
  EXPECT_GT(ff.pixel_tp, 1000);
}

TEST(Evaluation, SmallVisiblePartsAreNotObjectsButTheirPixelsCount) {
  World w = Room(3.5);
  const InstanceId sign =
      w.Add({-0.03, 3.0, 0.40}, {0.03, 3.05, 0.46}, SemanticClass::kSign);  // ~6 cm square
  const GroundTruth gt = Cast(w, Camera());
  const int px = cv::countNonZero(MaskOf(gt, sign));
  ASSERT_GT(px, 50);
  ASSERT_LT(px, 300);
  const FrameEvaluation fe = Evaluate(Detections{}, gt, w.scene, kK);
  EXPECT_TRUE(fe.objects.empty());
  EXPECT_EQ(fe.pixel_fn, px);
  EvaluationOptions small;
  small.min_object_pixels = 20;
  EXPECT_EQ(Evaluate(Detections{}, gt, w.scene, kK, small).objects.size(), 1u);
}

// Steps 0.3 m deep and 0.17 m high starting 1.5 m ahead, from a floor at height z0.
World Stairs(bool up, double z0) {
  World w;
  w.Floor(up ? 10.0 : 1.5, z0);
  for (int k = 1; k <= 5; ++k) {
    const double y = 1.5 + 0.3 * (k - 1);
    if (up)
      w.Add({-1, y, z0 - 0.1}, {1, 10, z0 + 0.17 * k}, SemanticClass::kStairs);
    else
      w.Add({-1, y, z0 - 3}, {1, y + 0.3, z0 - 0.17 * k}, SemanticClass::kStairs);
  }
  if (!up) {
    w.Add({-1, 1.5, z0 - 0.04}, {1, 1.525, z0}, SemanticClass::kStairs);  // top nosing at the edge
    w.Add({-5, 3.0, z0 - 3}, {5, 10, z0 - 0.85}, SemanticClass::kFloor);  // landing below
  }
  return w;
}

TEST(Evaluation, ConfusionMatrixPutsHandMadeFramesInTheirCells) {
  std::vector<FrameEvaluation> frames;
  auto add = [&](const World& w, const Detections& d, double floor_z, Situation truth,
                 Situation predicted) {
    Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
    X_WB.translation().z() = floor_z;
    const GroundTruth gt = Cast(w, X_WB * Camera(), X_WB);
    frames.push_back(Evaluate(d, gt, w.scene, kK));
    EXPECT_EQ(frames.back().truth, truth) << "frame " << frames.size() - 1;
    EXPECT_EQ(frames.back().predicted, predicted) << "frame " << frames.size() - 1;
  };
  using S = Situation;
  using C = Warning::Class;
  // 0: stairs going down, the whole world 2 m up (the walker's floor is X_WB's z, not 0).
  add(Stairs(false, 2.0), Warn(C::kStairsDown, 1.5), 2.0, S::kDownstairs, S::kDownstairs);
  // 1: stairs going up.
  add(Stairs(true, 0.0), Warn(C::kStairsUp, 1.5), 0.0, S::kUpstairs, S::kUpstairs);
  // 2: a box 1.82 m ahead, warned.
  BoxWorld bw;
  add(bw.world, Warn(C::kStationary, 1.82), 0.0, S::kObstacle, S::kObstacle);
  // 3: the same box, missed.
  add(bw.world, Detections{}, 0.0, S::kObstacle, S::kBarrierFree);
  // 4: a wall across the way 2.5 m ahead, warned as blocked.
  const World wall = Room(2.5);
  add(wall, Warn(C::kBlocked, 2.5), 0.0, S::kObstacle, S::kObstacle);
  // 5: nothing within 3 m (the wall at 3.5 m is beyond situation_distance).
  const World empty = Room(3.5);
  add(empty, Detections{}, 0.0, S::kBarrierFree, S::kBarrierFree);
  // 6: the same, with a stationary warning beyond situation_distance.
  add(empty, Warn(C::kStationary, 3.4), 0.0, S::kBarrierFree, S::kBarrierFree);
  // 7: a side wall reaching into the front sector, parallel to the way: not facing the user.
  World side = Room(3.5);
  side.Add({0.3, 0, -0.1}, {0.5, 10, 3}, SemanticClass::kWall);
  add(side, Detections{}, 0.0, S::kBarrierFree, S::kBarrierFree);
  // 8: a drop announces downstairs but there are none.
  add(empty, Warn(C::kDrop, 2.0), 0.0, S::kBarrierFree, S::kDownstairs);

  const EvaluationSummary s = SummaryOf(frames);
  using Row = std::array<int64_t, kSituationCount>;
  EXPECT_EQ(s.confusion[0], (Row{2, 0, 0, 1}));  // obstacle
  EXPECT_EQ(s.confusion[1], (Row{0, 1, 0, 0}));  // upstairs
  EXPECT_EQ(s.confusion[2], (Row{0, 0, 1, 0}));  // downstairs
  EXPECT_EQ(s.confusion[3], (Row{0, 0, 1, 3}));  // barrier free
  EXPECT_NEAR(s.recognition_rate[0], 2.0 / 3.0, 1e-12);
  EXPECT_DOUBLE_EQ(s.recognition_rate[1], 1.0);
  EXPECT_DOUBLE_EQ(s.recognition_rate[2], 1.0);
  EXPECT_DOUBLE_EQ(s.recognition_rate[3], 0.75);
  EXPECT_NEAR(s.accuracy, 7.0 / 9.0, 1e-12);
  EXPECT_EQ(s.frames, 9);

  const std::string table = s.FormatTable();
  EXPECT_NE(table.find("Confusion matrix"), std::string::npos) << table;
  EXPECT_NE(table.find("Recognition rate"), std::string::npos) << table;
  EXPECT_NE(table.find("Barrier free"), std::string::npos) << table;
  EXPECT_NE(table.find("7/9"), std::string::npos) << table;
  EXPECT_NE(table.find("66.67%"), std::string::npos) << table;
  EXPECT_NE(table.find("77.78%"), std::string::npos) << table;
}

TEST(Evaluation, DistanceErrorOfAWarnedObstacleAtAKnownPlace) {
  std::vector<FrameEvaluation> frames;
  // A box whose nearest pixel is 1.82 m ahead, warned at 1.90; a second (false) obstacle on
  // the wall is not the warned one.
  BoxWorld bw;
  const GroundTruth gt = Cast(bw.world, Camera());
  Detections d = Perfect(gt, bw.box, 1.90);
  DetectedObstacle on_wall;
  on_wall.rect = cv::Rect(300, 100, 40, 20);
  on_wall.distance = 3.5;
  d.obstacles.insert(d.obstacles.begin(), on_wall);
  frames.push_back(Evaluate(d, gt, bw.world.scene, kK));
  ASSERT_TRUE(frames[0].distance.has_value());
  EXPECT_EQ(frames[0].distance->instance, bw.box);
  EXPECT_NEAR(frames[0].distance->truth, 1.82, 1e-4);
  EXPECT_NEAR(frames[0].distance->error, 0.08, 1e-4);
  EXPECT_EQ(frames[0].object_tp, 1);
  EXPECT_EQ(frames[0].object_fp, 1);
  {
    const EvaluationSummary s = SummaryOf(frames);
    EXPECT_EQ(s.distance_count, 1);
    EXPECT_NEAR(s.distance_mean, 0.08, 1e-4);
    EXPECT_DOUBLE_EQ(s.distance_within, 1.0);
  }

  // A wall 1.30 m ahead reported blocked at 1.28 (seed 004 Table I: 128 cm).
  const World wall = Room(1.3);
  frames.push_back(
      Evaluate(Warn(Warning::Class::kBlocked, 1.28), Cast(wall, Camera()), wall.scene, kK));
  ASSERT_TRUE(frames[1].distance.has_value());
  EXPECT_NEAR(frames[1].distance->error, -0.02, 1e-4);

  // Stairs down 1.5 m ahead reported at 1.70: 0.20 off. (Pitched down 20 deg: at 10 deg the
  // image starts 1.57 m ahead and the nearest stairs pixel in it is a tread 2.38 m ahead.)
  const World down = Stairs(false, 0.0);
  frames.push_back(Evaluate(Warn(Warning::Class::kStairsDown, 1.70), Cast(down, Camera(1.0, -0.35)),
                            down.scene, kK));
  ASSERT_TRUE(frames[2].distance.has_value());
  EXPECT_NEAR(frames[2].distance->truth, 1.5, 0.01);
  EXPECT_NEAR(frames[2].distance->error, 0.20, 0.01);

  // A warning about an "obstacle" lying on the floor: nothing to measure it against.
  Detections on_floor = Warn(Warning::Class::kStationary, 2.0);
  DetectedObstacle floor_blob;
  floor_blob.rect = cv::Rect(280, 430, 80, 40);
  floor_blob.distance = 2.0;
  on_floor.obstacles.push_back(floor_blob);
  frames.push_back(Evaluate(on_floor, Cast(wall, Camera(1.0, -0.5)), wall.scene, kK));
  EXPECT_FALSE(frames[3].distance.has_value());
  EXPECT_TRUE(frames[3].false_warning);

  const EvaluationSummary s = SummaryOf(frames);
  EXPECT_EQ(s.distance_count, 3);
  EXPECT_NEAR(s.distance_mean, (0.08 + 0.02 + 0.20) / 3, 0.005);
  EXPECT_NEAR(s.distance_max, 0.20, 0.01);
  EXPECT_NEAR(s.distance_p95, 0.20, 0.01);
  EXPECT_NEAR(s.distance_within, 2.0 / 3.0, 1e-12);
  EXPECT_EQ(s.false_warnings, 1);
}

TEST(Evaluation, MovingWarningPicksAMovingObstacle) {
  BoxWorld bw;
  const GroundTruth gt = Cast(bw.world, Camera());
  Detections d = Perfect(gt, bw.box, 1.82);
  d.obstacles[0].moving = true;
  DetectedObstacle still;  // nearer in distance to the warning, but not moving
  still.rect = cv::Rect(300, 100, 40, 20);
  still.distance = 2.0;
  d.obstacles.push_back(still);
  d.warning = {Warning::Class::kMoving, Warning::Direction::kFront, Warning::Level::kMedium, 2.0};
  const FrameEvaluation fe = Evaluate(d, gt, bw.world.scene, kK);
  ASSERT_TRUE(fe.distance.has_value());
  EXPECT_EQ(fe.distance->instance, bw.box);
  EXPECT_NEAR(fe.distance->error, 0.18, 1e-4);
}

TEST(Evaluation, LatencyMeanP95AndPerStage) {
  EvaluationAccumulator acc;
  for (int i = 1; i <= 20; ++i) {
    FrameEvaluation f;
    f.total_ms = i;
    f.timings_ms = {{"planes", 0.5 * i}, {"obstacles", 0.25 * i}};
    if (i % 2 == 0) f.timings_ms.emplace_back("stairs", 2.0);
    acc.Add(f);
  }
  const EvaluationSummary s = acc.Summary();
  EXPECT_DOUBLE_EQ(s.latency_mean, 10.5);
  EXPECT_DOUBLE_EQ(s.latency_p95, 19.0);  // nearest rank: the 19th of 20
  ASSERT_EQ(s.stage_mean_ms.size(), 3u);
  EXPECT_EQ(s.stage_mean_ms[0].first, "planes");
  EXPECT_DOUBLE_EQ(s.stage_mean_ms[0].second, 5.25);
  EXPECT_EQ(s.stage_mean_ms[2].first, "stairs");
  EXPECT_DOUBLE_EQ(s.stage_mean_ms[2].second, 2.0);
}

TEST(Evaluation, JsonHasTheDocumentedKeys) {
  BoxWorld bw;
  const GroundTruth gt = Cast(bw.world, Camera());
  EvaluationAccumulator acc;
  Detections d = Perfect(gt, bw.box, 1.90);
  d.total_ms = 12.0;
  d.timings_ms = {{"planes", 8.0}, {"obstacles", 4.0}};
  acc.Add(d, gt, bw.world.scene, kK);
  const nlohmann::json j = acc.Summary().ToJson();
  EXPECT_EQ(j.at("frames"), 1);
  for (const char* level : {"pixel", "object"})
    for (const char* key : {"precision", "recall", "f", "tp", "fp", "fn"})
      EXPECT_TRUE(j.at(level).contains(key)) << level << "." << key;
  for (const char* key : {"mean", "p95", "max", "count", "within_0_10"})
    EXPECT_TRUE(j.at("distance_error_m").contains(key)) << key;
  EXPECT_NEAR(j["distance_error_m"]["mean"].get<double>(), 0.08, 1e-4);
  EXPECT_EQ(j["distance_error_m"]["within_0_10"].get<double>(), 1.0);
  const auto& c = j.at("confusion");
  EXPECT_EQ(c.at("labels"), nlohmann::json({"obstacle", "upstairs", "downstairs", "barrier_free"}));
  ASSERT_EQ(c.at("matrix").size(), 4u);
  EXPECT_EQ(c["matrix"][0], nlohmann::json({1, 0, 0, 0}));
  EXPECT_EQ(c.at("recognition_rate").size(), 4u);
  EXPECT_EQ(c.at("accuracy").get<double>(), 1.0);
  EXPECT_EQ(j.at("latency_ms").at("mean").get<double>(), 12.0);
  EXPECT_TRUE(j["latency_ms"].contains("p95"));
  EXPECT_EQ(j["latency_ms"].at("per_stage").at("planes").get<double>(), 8.0);
  EXPECT_EQ(j["pixel"]["precision"].get<double>(), 1.0);
  EXPECT_EQ(j["object"]["tp"].get<int>(), 1);
}

TEST(Evaluation, ValidateNamesTheBadField) {
  auto message = [](const EvaluationOptions& o) {
    try {
      o.Validate();
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  EXPECT_NO_THROW(EvaluationOptions{}.Validate());
  EvaluationOptions o;
  o.min_range = -1;
  EXPECT_NE(message(o).find("min_range"), std::string::npos) << message(o);
  o = {};
  o.max_range = 0.5;
  EXPECT_NE(message(o).find("max_range"), std::string::npos) << message(o);
  o = {};
  o.min_object_pixels = 0;
  EXPECT_NE(message(o).find("min_object_pixels"), std::string::npos) << message(o);
  o = {};
  o.iou_threshold = 1.5;
  EXPECT_NE(message(o).find("iou_threshold"), std::string::npos) << message(o);
  o = {};
  o.situation_distance = std::nan("");
  EXPECT_NE(message(o).find("situation_distance"), std::string::npos) << message(o);
  o = {};
  o.warning.front_half_width = 0;
  EXPECT_NE(message(o).find("warning.front_half_width"), std::string::npos) << message(o);
  EXPECT_THROW(EvaluationAccumulator{o}, std::invalid_argument);
}

// A real frame of the Kinect model: a box 1.82 m ahead of a belt camera 1 m high. The detections
// come from the sensor's own depth (what a perfect detector could know: points inside the box),
// so this checks that the evaluation's truth lines up with the rendered frame pixel for pixel.
TEST(Evaluation, PerfectDetectorOnARenderedKinectFrame) {
  auto scene = test::WallScene(3.5);
  test::AddBox(*scene, {-5, -2, -0.1f}, {5, 10, 0}, SemanticClass::kFloor, "vinyl_grey");
  const Eigen::Vector3f lo(-0.25f, 1.82f, 0), hi(0.25f, 2.22f, 0.6f);
  const InstanceId box = test::AddBox(*scene, lo, hi, SemanticClass::kBox, "cardboard");
  const Frame f = test::Capture(scene, Camera(1.0, kBeltPitch));
  const PinholeIntrinsics& K = f.observed.intrinsics;

  Detections d;
  d.labels = cv::Mat(K.height, K.width, CV_8U, cv::Scalar(kLabelNone));
  DetectedObstacle o;
  o.mask = cv::Mat(K.height, K.width, CV_8U, cv::Scalar(0));
  o.distance = std::numeric_limits<double>::infinity();
  const Eigen::Vector3d c = f.truth.X_WC.translation();
  const double m = 0.03;  // ~5 sigma of the depth noise at 2 m
  for (int v = 0; v < K.height; ++v)
    for (int u = 0; u < K.width; ++u) {
      const float z = f.observed.depth.at<float>(v, u);
      if (!std::isfinite(z)) continue;
      const Eigen::Vector3d p = f.truth.X_WC * K.Unproject(u, v, z);
      const bool in = p.x() > lo.x() - m && p.x() < hi.x() + m && p.y() > lo.y() - m &&
                      p.y() < hi.y() + m && p.z() > lo.z() + m && p.z() < hi.z() + m;
      d.labels.at<uint8_t>(v, u) = in ? kLabelObstacle : kLabelGround;
      if (!in) continue;
      o.mask.at<uint8_t>(v, u) = 255;
      o.distance = std::min(o.distance, (p - c).head<2>().norm());
    }
  o.rect = cv::boundingRect(o.mask);
  d.obstacles.push_back(o);
  d.warning = {Warning::Class::kStationary, Warning::Direction::kFront, Warning::Level::kMedium,
               o.distance};

  const FrameEvaluation fe = Evaluate(d, f.truth, *scene, K);
  const EvaluationSummary s = SummaryOf({fe});
  EXPECT_GT(s.pixel.precision(), 0.9) << s.ToJson().dump();
  EXPECT_GT(s.pixel.recall(), 0.9) << s.ToJson().dump();
  EXPECT_GT(s.pixel.tp, 20000);
  EXPECT_EQ(s.object.tp, 1);
  ASSERT_EQ(fe.objects.size(), 1u);
  EXPECT_EQ(fe.objects[0].instance, box);
  EXPECT_NEAR(fe.objects[0].distance, 1.82, 0.005);
  ASSERT_TRUE(fe.distance.has_value());
  EXPECT_EQ(fe.distance->instance, box);
  EXPECT_LT(std::abs(fe.distance->error), 0.10);
  EXPECT_EQ(fe.truth, Situation::kObstacle);
  EXPECT_EQ(fe.predicted, Situation::kObstacle);
}

// False alarms (EvaluationSummary::false_alarm_rate): warnings of something ahead in frames
// whose truth is barrier free. A free corridor (floor, side walls, a far end wall beyond
// situation_distance) seen from five points along it.
std::vector<GroundTruth> FreeCorridorFrames() {
  World w;
  w.Floor(12);
  w.Add({-1.2, -2, -0.1}, {-1.0, 12, 3}, SemanticClass::kWall);
  w.Add({1.0, -2, -0.1}, {1.2, 12, 3}, SemanticClass::kWall);
  w.Wall(12);
  std::vector<GroundTruth> out;
  for (int k = 0; k < 5; ++k) {
    Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
    X_WB.translation().y() = 1.0 * k;
    out.push_back(Cast(w, X_WB * Camera(), X_WB));
  }
  return out;  // evaluated against an empty Scene: classes come from the truth's pixels
}

TEST(Evaluation, FalseAlarmRateIsZeroForADetectorThatNeverWarns) {
  std::vector<FrameEvaluation> frames;
  for (const GroundTruth& gt : FreeCorridorFrames())
    frames.push_back(Evaluate(Detections{}, gt, Scene{}, kK));
  const EvaluationSummary s = SummaryOf(frames);
  EXPECT_EQ(s.free_frames, 5);
  EXPECT_EQ(s.false_alarms, 0);
  EXPECT_DOUBLE_EQ(s.false_alarm_rate, 0.0);
  EXPECT_EQ(s.ToJson()["false_alarm"]["rate"], 0.0);
}

TEST(Evaluation, FalseAlarmRateIsOneForADetectorThatAlwaysWarnsOnAFreeCorridor) {
  using C = Warning::Class;
  const C kinds[] = {C::kStationary, C::kMoving, C::kBlocked, C::kStairsDown, C::kDrop};
  std::vector<FrameEvaluation> frames;
  int k = 0;
  for (const GroundTruth& gt : FreeCorridorFrames())
    frames.push_back(Evaluate(Warn(kinds[k++], 1.5), gt, Scene{}, kK));
  const EvaluationSummary s = SummaryOf(frames);
  EXPECT_EQ(s.free_frames, 5);
  EXPECT_EQ(s.false_alarms, 5);
  EXPECT_DOUBLE_EQ(s.false_alarm_rate, 1.0);
  const nlohmann::json j = s.ToJson()["false_alarm"];
  EXPECT_EQ(j["rate"], 1.0);
  EXPECT_EQ(j["alarms"], 5);
  EXPECT_EQ(j["free_frames"], 5);
}

TEST(Evaluation, FalseAlarmsCountOnlyFramesWhoseTruthIsBarrierFree) {
  using C = Warning::Class;
  BoxWorld bw;  // a box 1.82 m ahead: warning of it is no false alarm
  const GroundTruth box = Cast(bw.world, Camera());
  const World empty = Room(3.5);
  const GroundTruth free = Cast(empty, Camera());
  const std::vector<FrameEvaluation> frames = {
      Evaluate(Warn(C::kStationary, 1.82), box, bw.world.scene, kK),
      Evaluate(Warn(C::kStationary, 1.5), free, empty.scene, kK),  // a false alarm
      Evaluate(Detections{}, free, empty.scene, kK),
      Evaluate(Warn(C::kStationary, 3.4), free, empty.scene, kK),  // beyond situation_distance
  };
  const EvaluationSummary s = SummaryOf(frames);
  EXPECT_EQ(s.free_frames, 3);
  EXPECT_EQ(s.false_alarms, 1);
  EXPECT_NEAR(s.false_alarm_rate, 1.0 / 3.0, 1e-12);
}

}  // namespace
}  // namespace etasim
