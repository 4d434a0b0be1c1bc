#include "scenes/person.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace etasim {
namespace {

using Eigen::Vector3f;
constexpr float kPi = std::numbers::pi_v<float>;

// Part order; PartPoses fills poses in the same order.
enum Part {
  kPelvisTorso,
  kHead,
  kUpperArmL,
  kForearmL,
  kUpperArmR,
  kForearmR,
  kThighL,
  kShinL,
  kThighR,
  kShinR,
  kPartCount
};

Eigen::Isometry3f T(float x, float y, float z) {
  return Eigen::Isometry3f(Eigen::Translation3f(x, y, z));
}
Eigen::Isometry3f Rx(float a) {
  return Eigen::Isometry3f(Eigen::AngleAxisf(a, Vector3f::UnitX()));
}

}  // namespace

double StrideLength(double speed, double height) {
  return height / 1.75 * std::clamp(0.75 * speed + 0.45, 0.6, 1.8);
}

Person::Person(InstanceId id, const PersonSpec& spec, const FloorProfile& floor, MaterialId skin,
               MaterialId shirt, MaterialId trousers)
    : Actor(id, SemanticClass::kPerson), spec_(spec), floor_(floor) {
  cumulative_.push_back(0.0);
  for (size_t i = 1; i < spec_.path.size(); ++i) {
    const double dx = spec_.path[i][0] - spec_.path[i - 1][0],
                 dy = spec_.path[i][1] - spec_.path[i - 1][1];
    cumulative_.push_back(cumulative_.back() + std::hypot(dx, dy));
  }
  total_length_ = cumulative_.back();
  const double k = spec_.height / 1.75;
  stride_ = StrideLength(spec_.speed, spec_.height);

  const float s = static_cast<float>(k);
  auto add = [&](const char* name, TriangleMesh m, MaterialId mat) {
    parts_.push_back({name, std::move(m), mat});
  };
  // Torso: elliptic section from the hips (0.93 H/1.75) to the shoulders, frame at the hip centre.
  TriangleMesh torso = MakeCylinder(1.0f, 1.0f, 16).Scale({0.17f * s, 0.11f * s, 0.54f * s});
  torso.Transform(T(0, 0, -0.02f * s));
  torso.Append(MakeCylinder(0.05f * s, 0.08f * s, 10).Transform(T(0, 0, 0.52f * s)));  // neck
  add("torso", std::move(torso), shirt);
  add("head", MakeEllipsoid({0.078f * s, 0.095f * s, 0.115f * s}, 10, 14), skin);
  for (int side = 0; side < 2; ++side) {
    add(side ? "upper_arm_r" : "upper_arm_l", MakeLimb(0.045f * s, 0.30f * s), shirt);
    TriangleMesh fore = MakeLimb(0.038f * s, 0.26f * s);
    fore.Append(MakeEllipsoid({0.035f * s, 0.02f * s, 0.06f * s}, 5, 8)
                    .Transform(T(0, 0, -0.31f * s)));  // hand
    add(side ? "forearm_r" : "forearm_l", std::move(fore), skin);
  }
  for (int side = 0; side < 2; ++side) {
    add(side ? "thigh_r" : "thigh_l", MakeLimb(0.075f * s, 0.43f * s), trousers);
    TriangleMesh shin = MakeLimb(0.055f * s, 0.43f * s);
    shin.Append(MakeBox({-0.045f * s, -0.06f * s, -0.50f * s},
                        {0.045f * s, 0.20f * s, -0.44f * s}));  // foot
    add(side ? "shin_r" : "shin_l", std::move(shin), trousers);
  }
}

double Person::DistanceAt(double t) const {
  const double walked = spec_.speed * std::max(0.0, t - spec_.start);
  if (total_length_ <= 0) return 0.0;
  if (!spec_.loop) return std::min(walked, total_length_);
  // Back and forth: distance along the path folds over its length.
  const double period = 2 * total_length_;
  const double m = std::fmod(walked, period);
  return m <= total_length_ ? m : period - m;
}

Eigen::Vector3d Person::PlanarStateAt(double t) const {
  const double s = DistanceAt(t);
  size_t i = 1;
  while (i + 1 < cumulative_.size() && cumulative_[i] < s) ++i;
  const auto& a = spec_.path[i - 1];
  const auto& b = spec_.path[std::min(i, spec_.path.size() - 1)];
  const double seg = cumulative_[std::min(i, cumulative_.size() - 1)] - cumulative_[i - 1];
  const double u = seg > 0 ? (s - cumulative_[i - 1]) / seg : 0.0;
  double dx = b[0] - a[0], dy = b[1] - a[1];
  // Walking back on a looped path faces the other way.
  if (spec_.loop) {
    const double walked = spec_.speed * std::max(0.0, t - spec_.start);
    if (std::fmod(walked, 2 * total_length_) > total_length_) dx = -dx, dy = -dy;
  }
  const double yaw = std::atan2(-dx, dy);
  return {a[0] + u * (b[0] - a[0]), a[1] + u * (b[1] - a[1]), yaw};
}

Footprint Person::FootprintAt(double t) const {
  const Eigen::Vector3d p = PlanarStateAt(t);
  Footprint f;
  f.center = p.head<2>();
  f.radius = 0.25 * spec_.height / 1.75;  // shoulder half-width 0.23 m plus swing
  f.bottom = floor_.HeightAt(p.y());
  f.top = f.bottom + spec_.height;
  return f;
}

void Person::PartPoses(double t, std::vector<Eigen::Isometry3f>& X_WP) const {
  const Eigen::Vector3d p = PlanarStateAt(t);
  const bool walking =
      t > spec_.start && spec_.speed > 0 && (spec_.loop || DistanceAt(t) < total_length_);
  const float s = static_cast<float>(spec_.height / 1.75);
  const float phase =
      walking ? float(2 * std::numbers::pi * std::fmod(DistanceAt(t), stride_) / stride_) : 0.0f;
  const float amp = walking ? 1.0f : 0.0f;
  // Sagittal joint angles of a normal gait cycle (Winter 2009): hip +/-25 deg, knee flexion up to
  // ~60 deg in swing, arms swing opposite the legs by +/-20 deg, pelvis rises twice a cycle.
  const float hip_l = amp * 0.44f * std::sin(phase), hip_r = -hip_l;
  auto knee = [&](float ph) { return amp * (0.10f + 0.45f * std::max(0.0f, std::sin(ph - 0.6f))); };
  const float knee_l = knee(phase), knee_r = knee(phase + kPi);
  const float arm_l = -0.35f * amp * std::sin(phase), arm_r = -arm_l;
  const float bounce = amp * 0.02f * s * std::cos(2 * phase);

  const float hip_z = 0.93f * s + bounce;
  const Eigen::Isometry3f X_WB =
      PlanarPose(float(p.x()), float(p.y()), float(floor_.HeightAt(p.y())), float(p.z()));
  X_WP.resize(kPartCount);
  const Eigen::Isometry3f X_WH = X_WB * T(0, 0, hip_z);  // hip centre
  X_WP[kPelvisTorso] = X_WH;
  X_WP[kHead] = X_WH * T(0, 0.01f * s, 0.71f * s);
  const float shoulder_z = 0.49f * s, shoulder_x = 0.21f * s;
  X_WP[kUpperArmL] = X_WH * T(-shoulder_x, 0, shoulder_z) * Rx(arm_l);
  X_WP[kForearmL] = X_WP[kUpperArmL] * T(0, 0, -0.30f * s) * Rx(0.25f + std::max(0.0f, arm_l));
  X_WP[kUpperArmR] = X_WH * T(shoulder_x, 0, shoulder_z) * Rx(arm_r);
  X_WP[kForearmR] = X_WP[kUpperArmR] * T(0, 0, -0.30f * s) * Rx(0.25f + std::max(0.0f, arm_r));
  const float hip_x = 0.09f * s;
  X_WP[kThighL] = X_WH * T(-hip_x, 0, 0) * Rx(hip_l);
  X_WP[kShinL] = X_WP[kThighL] * T(0, 0, -0.43f * s) * Rx(-knee_l);
  X_WP[kThighR] = X_WH * T(hip_x, 0, 0) * Rx(hip_r);
  X_WP[kShinR] = X_WP[kThighR] * T(0, 0, -0.43f * s) * Rx(-knee_r);
}

}  // namespace etasim
