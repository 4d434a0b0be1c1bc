#include "trials/body_probe.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace etasim {
namespace {

Eigen::Vector2d Dir(double heading) {
  return {-std::sin(heading), std::cos(heading)};
}

}  // namespace

BodyProbe::BodyProbe(const RayCaster& caster, const WalkerProfile& profile)
    : caster_(caster), w_(profile) {}

bool BodyProbe::Ignored(InstanceId id) const {
  const SemanticClass c = caster_.scene().instances.at(id).cls;
  return c == SemanticClass::kFloor || c == SemanticClass::kCeiling ||
         c == SemanticClass::kStairs || c == SemanticClass::kHandrail || c == SemanticClass::kNone;
}

std::map<InstanceId, Contact> BodyProbe::Surroundings(const Eigen::Vector2d& p, double heading,
                                                      double floor_z, double margin) const {
  // Rays out of the body axis at knee, hip, chest, shoulder and head height; the body is a
  // vertical cylinder of body_radius, the head one of 0.10 m.
  std::map<InstanceId, Contact> out;
  std::map<InstanceId, double> body;  // clearance below the head, per instance
  const double heights[] = {0.15, 0.5, 0.9, 1.3, w_.height - 0.12};
  constexpr int kDirections = 16;
  for (double h : heights) {
    const bool head = h > w_.height - 0.3;
    const double radius = head ? 0.10 : w_.body_radius;
    for (int k = 0; k < kDirections; ++k) {
      const double a = heading + 2 * std::numbers::pi * k / kDirections;
      const Eigen::Vector2d d = Dir(a);
      const Eigen::Vector3f o(float(p.x()), float(p.y()), float(floor_z + h));
      const HitRecord hit = caster_.Cast(o, Eigen::Vector3f(float(d.x()), float(d.y()), 0), 0,
                                         float(radius + margin));
      if (!hit.hit || Ignored(hit.instance)) continue;
      const double clearance = hit.t - radius;
      auto [it, fresh] = out.try_emplace(hit.instance, Contact{hit.instance, clearance, head});
      if (!fresh && clearance < it->second.clearance) it->second.clearance = clearance;
      if (!head) {
        auto [b, first] = body.try_emplace(hit.instance, clearance);
        if (!first) b->second = std::min(b->second, clearance);
      }
    }
  }
  if (w_.frame_depth > 0) FrameContacts(p, heading, floor_z, margin, out, body);
  // A head contact is one the body below does not share (a sign, a shelf): what a cane misses.
  for (auto& [id, c] : out) {
    const auto b = body.find(id);
    c.head = b == body.end() || b->second >= 0;
  }
  return out;
}

void BodyProbe::FrameContacts(const Eigen::Vector2d& p, double heading, double floor_z,
                              double margin, std::map<InstanceId, Contact>& out,
                              std::map<InstanceId, double>& body) const {
  // The rollator's frame: a rectangle frame_width wide from the body axis to frame_depth ahead,
  // at wheel, basket and handle height. Its front edge is probed by rays straight ahead from the
  // body axis line (a thing between the handles and the front bar is inside the frame), its
  // sides by rays outwards from the frame's centre line.
  const Eigen::Vector2d ahead = Dir(heading), right(ahead.y(), -ahead.x());
  const double half = w_.frame_width / 2;
  auto record = [&](InstanceId id, double clearance) {
    auto [it, fresh] = out.try_emplace(id, Contact{id, clearance, false});
    if (!fresh && clearance < it->second.clearance) it->second.clearance = clearance;
    auto [b, first] = body.try_emplace(id, clearance);
    if (!first) b->second = std::min(b->second, clearance);
  };
  auto cast = [&](const Eigen::Vector2d& from, const Eigen::Vector2d& d, double h, double length,
                  double edge) {
    const Eigen::Vector3f o(float(from.x()), float(from.y()), float(floor_z + h));
    const HitRecord hit =
        caster_.Cast(o, Eigen::Vector3f(float(d.x()), float(d.y()), 0), 0, float(length + margin));
    if (hit.hit && !Ignored(hit.instance)) record(hit.instance, hit.t - edge);
  };
  for (double h : {0.1, 0.5, 0.85}) {
    for (double x : {-half, -half / 2, 0.0, half / 2, half})
      cast(p + x * right, ahead, h, w_.frame_depth, w_.frame_depth);
    for (double y : {0.5 * w_.frame_depth, w_.frame_depth})
      for (int s : {-1, 1}) cast(p + y * ahead, s * right, h, half, half);
  }
}

InstanceId BodyProbe::Overlap(const Eigen::Vector2d& p, double floor_z) const {
  for (const auto& [id, c] : Surroundings(p, 0, floor_z, 0.0))
    if (c.clearance < 0) return id;
  const double r = w_.body_radius;
  for (const Eigen::Vector2d& d :
       {Eigen::Vector2d(0, 0), Eigen::Vector2d(r, 0), Eigen::Vector2d(-r, 0), Eigen::Vector2d(0, r),
        Eigen::Vector2d(0, -r)}) {
    const Eigen::Vector3f o(float(p.x() + d.x()), float(p.y() + d.y()), float(floor_z + w_.height));
    const HitRecord hit = caster_.Cast(o, Eigen::Vector3f(0, 0, -1), 0, float(w_.height - 0.02));
    if (hit.hit && !Ignored(hit.instance)) return hit.instance;
  }
  return 0;
}

double BodyProbe::Penetration(const std::map<InstanceId, Contact>& around) const {
  return StaticClearance(around, 0.0);
}

double BodyProbe::StaticClearance(const std::map<InstanceId, Contact>& around, double cap) const {
  double nearest = cap;
  for (const auto& [id, c] : around)
    if (!caster_.scene().instances.at(id).moving) nearest = std::min(nearest, c.clearance);
  return nearest;
}

Eigen::Vector2d BodyProbe::Reachable(const Eigen::Vector2d& from, const Eigen::Vector2d& to,
                                     double heading,
                                     const std::map<InstanceId, Contact>& at_to) const {
  if (Penetration(at_to) >= 0) return to;
  // m a head-on bump sets the body back: people recoil from what they walk into, and the ways
  // round are felt from there. FindOpening's sideways sweep keeps a hand's width (0.05 m) ahead
  // of the body: from nearer, every lane would start inside the thing (a chair's seat). 0.08 m:
  // that and a margin; less than kReleaseClearance (contact_episodes.h), so the recoil is not
  // the end of the contact. A modelling choice, not fitted.
  constexpr double kRecoil = 0.08;
  const FloorProfile& floor = caster_.scene().floor;
  auto clearance = [&](const Eigen::Vector2d& p) {
    return StaticClearance(Surroundings(p, heading, floor.HeightAt(p.y()), kRecoil), kRecoil);
  };
  const double here = clearance(from);
  // 0.1 mm: the rays' float precision; a body already touching may move along the thing.
  const double allowed = std::min(0.0, here) - 1e-4;
  // Sliding along it: the part of the step along y or along x, if it is most of the step.
  const double step = (to - from).norm();
  Eigen::Vector2d best = from;
  for (const Eigen::Vector2d& slide :
       {Eigen::Vector2d(to.x(), from.y()), Eigen::Vector2d(from.x(), to.y())})
    if ((slide - from).norm() >= std::max(0.5 * step, (best - from).norm() + 1e-9) &&
        clearance(slide) >= allowed)
      best = slide;
  if (best != from || step < 1e-9) return best;
  // Head-on: set back along the step, if nothing is nearer there.
  const Eigen::Vector2d back = from - kRecoil * (to - from) / step;
  return clearance(back) >= std::min(kRecoil, here) - 1e-4 ? back : from;
}

std::optional<Percept> BodyProbe::Cane(const Eigen::Vector2d& p, double heading, double floor_z,
                                       double t) const {
  // The tip sweeps an arc of about +-40 degrees, 1 m ahead, low: what reaches below the knee.
  double best = 1e9;
  InstanceId what = 0;
  int side = 0;
  for (double h : {0.05, 0.2, w_.cane_height - 0.05})
    for (int k = -2; k <= 2; ++k) {
      const double a = heading + k * 0.35;
      const Eigen::Vector2d d = Dir(a);
      const Eigen::Vector3f o(float(p.x()), float(p.y()), float(floor_z + h));
      const HitRecord hit = caster_.Cast(o, Eigen::Vector3f(float(d.x()), float(d.y()), 0), 0.05f,
                                         float(w_.cane_reach));
      if (!hit.hit || Ignored(hit.instance)) continue;
      // Sliding along a wall (shorelining) is how cane users keep their line, not an obstacle.
      if (caster_.scene().instances.at(hit.instance).cls == SemanticClass::kWall && k != 0)
        continue;
      if (hit.t < best) best = hit.t, what = hit.instance, side = k;
    }
  Percept pc;
  pc.t = t;
  pc.source = Percept::Source::kCane;
  pc.knows_distance = true;
  // The floor dropping within reach (the cane tip falls off the edge).
  const Eigen::Vector2d tip = p + w_.cane_reach * Dir(heading);
  const double drop = caster_.scene().floor.HeightAt(tip.y()) - floor_z;
  if (drop < -0.05 || drop > 0.05) {
    pc.meaning.cls = drop < 0 ? Warning::Class::kStairsDown : Warning::Class::kStairsUp;
    pc.meaning.distance = w_.cane_reach;
    pc.meaning.level = Warning::Level::kNear;
    return pc;
  }
  if (!what) return std::nullopt;
  pc.instance = what;
  const SemanticClass met = caster_.scene().instances.at(what).cls;
  pc.meaning.cls = met == SemanticClass::kPerson ? Warning::Class::kMoving
                   : met == SemanticClass::kWall ? Warning::Class::kBlocked
                                                 : Warning::Class::kStationary;
  pc.meaning.direction = side < 0   ? Warning::Direction::kRight
                         : side > 0 ? Warning::Direction::kLeft
                                    : Warning::Direction::kFront;
  pc.meaning.level = Warning::Level::kNear;
  pc.meaning.distance = best;
  return pc;
}

std::optional<Percept> BodyProbe::Sight(const Eigen::Vector2d& p, double heading, double floor_z,
                                        double t) const {
  // Nearest thing in the walking lane (body width plus a margin) ahead, at every height.
  double best = 1e9;
  InstanceId what = 0;
  double lateral = 0;
  for (double h : {0.1, 0.5, 1.0, 1.5, w_.height - 0.1})
    for (int k = -6; k <= 6; ++k) {
      const double a = heading + k * 0.07;
      const Eigen::Vector2d d = Dir(a);
      const Eigen::Vector3f o(float(p.x()), float(p.y()), float(floor_z + h));
      const HitRecord hit = caster_.Cast(o, Eigen::Vector3f(float(d.x()), float(d.y()), 0), 0.05f,
                                         float(w_.sight_range));
      if (!hit.hit || Ignored(hit.instance)) continue;
      const double lat = hit.t * std::sin(k * 0.07);
      if (std::abs(lat) > w_.body_radius + 0.25) continue;
      if (hit.t < best) best = hit.t, what = hit.instance, lateral = lat;
    }
  Percept pc;
  pc.t = t;
  pc.source = Percept::Source::kSight;
  pc.knows_distance = true;
  for (double s = 0.3; s <= std::min(3.0, w_.sight_range); s += 0.1) {
    const double dz = caster_.scene().floor.HeightAt((p + s * Dir(heading)).y()) - floor_z;
    if (std::abs(dz) > 0.05) {
      pc.meaning.cls = dz < 0 ? Warning::Class::kStairsDown : Warning::Class::kStairsUp;
      pc.meaning.distance = s;
      pc.meaning.level = s < 1.0   ? Warning::Level::kNear
                         : s < 2.0 ? Warning::Level::kMedium
                                   : Warning::Level::kFar;
      if (s < best) return pc;
      break;
    }
  }
  if (!what) return std::nullopt;
  pc.instance = what;
  const SemanticClass c = caster_.scene().instances.at(what).cls;
  pc.meaning.cls = c == SemanticClass::kPerson ? Warning::Class::kMoving
                   : c == SemanticClass::kWall ? Warning::Class::kBlocked
                                               : Warning::Class::kStationary;
  pc.meaning.direction = lateral > 0.1    ? Warning::Direction::kLeft
                         : lateral < -0.1 ? Warning::Direction::kRight
                                          : Warning::Direction::kFront;
  pc.meaning.distance = best;
  pc.meaning.level = best < 1.0   ? Warning::Level::kNear
                     : best < 2.0 ? Warning::Level::kMedium
                                  : Warning::Level::kFar;
  return pc;
}

std::optional<double> BodyProbe::FindOpening(const Eigen::Vector2d& p, double floor_z,
                                             const Scan& scan) const {
  std::vector<double> heights;
  for (double h : {0.05, 0.2, 0.45, 0.9, 1.3, w_.height - 0.1})
    if (h <= scan.max_height + 1e-9) heights.push_back(h);
  // The lane is the body (or the rollator's frame) plus a hand's width.
  const float r = float(std::max(w_.body_radius, w_.frame_width / 2) + 0.05);
  auto blocked = [&](const Eigen::Vector3f& o, const Eigen::Vector3f& d, float length) {
    const HitRecord hit = caster_.Cast(o, d, 0, length);
    return hit.hit && !Ignored(hit.instance);
  };
  // m: how far ahead of the body's centre line (and of its sides) nothing stands, per height,
  // less 1 cm: what the sideways sweep may reach forward.
  std::vector<float> ahead_free;
  const float reach = r + float(w_.frame_depth) + 0.01f;
  for (double h : heights) {
    float free = reach;
    // Every 2 cm across the body (the frame): a chair's legs are 3 cm thick.
    const double half = std::max(w_.body_radius, w_.frame_width / 2);
    const int n = int(std::ceil(2 * half / 0.02));
    for (int i = 0; i <= n; ++i) {
      const double dx = -half + 2 * half * i / n;
      const HitRecord hit =
          caster_.Cast({float(p.x() + dx), float(p.y()), float(floor_z + h)}, {0, 1, 0}, 0, reach);
      if (hit.hit && !Ignored(hit.instance)) free = std::min(free, hit.t);
    }
    ahead_free.push_back(std::max(0.f, free - 0.01f));
  }
  auto lane_free = [&](double x) {
    const double slide = x - p.x();
    const Eigen::Vector3f side(slide >= 0 ? 1.f : -1.f, 0, 0), ahead(0, 1, 0);
    for (size_t k = 0; k < heights.size(); ++k) {
      const float z = float(floor_z + heights[k]);
      // Sliding sideways: the leading shoulder sweeps the back, middle and front of the body
      // (of the frame: its front), none of it past what the body stands against. The sweep's
      // lane is a hand's width wider than the body, but not ahead of it: a chair's front legs
      // 3 cm before the chest do not stop a shuffle sideways, and held at the chair a sweep a
      // hand's width ahead started inside its seat, so every lane read "blocked".
      if (std::abs(slide) > 1e-3)
        for (float dy : {-0.5f * r, 0.f, float(w_.body_radius), float(w_.frame_depth)})
          if (blocked({float(p.x()), float(p.y()) + std::min(dy, ahead_free[k]), z}, side,
                      float(std::abs(slide)) + r))
            return false;
      // Then straight ahead across the lane's width.
      for (float dx : {-r, -0.5f * r, 0.f, 0.5f * r, r})
        if (blocked({float(x) + dx, float(p.y()) - 0.1f, z}, ahead, float(scan.range) + 0.1f))
          return false;
    }
    return true;
  };
  const int side = scan.prefer_side >= 0 ? 1 : -1;
  const double step = scan.step > 0 ? scan.step : 0.1;
  for (double o = 0; o <= scan.max_offset + 1e-9; o += step)
    for (int s : {side, -side}) {
      if (lane_free(p.x() + s * o)) return p.x() + s * o;
      if (o == 0) break;
    }
  return std::nullopt;
}

}  // namespace etasim
