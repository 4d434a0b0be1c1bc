#include "scenes/obstacle_kinds.h"

#include <cmath>

namespace etasim {
namespace {

using Eigen::Vector3f;
using SC = SemanticClass;

const std::vector<ObstacleKind> kKinds = {
    {"fire_extinguisher",
     SC::kFireExtinguisher,
     {0.18, 0.18, 0.60},
     0.0,
     "red_paint",
     "6 kg powder extinguisher, EN 3: body 0.16 m diameter, 0.60 m with valve"},
    {"trash_bin",
     SC::kTrashBin,
     {0.40, 0.40, 0.65},
     0.0,
     "plastic_grey",
     "50 l office/corridor bin: 0.40 m diameter, 0.65 m high"},
    {"plant_pot",
     SC::kPlantPot,
     {0.60, 0.60, 1.00},
     0.0,
     "terracotta",
     "0.40 m pot, 0.35 m high, foliage to 1.0 m (seed 000's flower pots)"},
    {"column",
     SC::kColumn,
     {0.40, 0.40, 0.0},
     0.0,
     "concrete",
     "0.40 m square structural column, floor to ceiling (height 0 = ceiling)"},
    {"chair",
     SC::kChair,
     {0.45, 0.50, 0.90},
     0.0,
     "wood_light",
     "EN 1729 chair: seat 0.45 m high, backrest to 0.90 m"},
    {"table",
     SC::kTable,
     {1.20, 0.70, 0.75},
     0.0,
     "wood_light",
     "EN 527 desk: 1.20 x 0.70 m top at 0.75 m"},
    {"box", SC::kBox, {0.50, 0.40, 0.40}, 0.0, "cardboard", "moving carton 0.5 x 0.4 x 0.4 m"},
    {"door",
     SC::kDoor,
     {0.90, 0.04, 2.00},
     0.0,
     "wood_door",
     "DIN 18101 leaf 0.885 x 2.01 m; hinge at `at`, opens by `open_deg`"},
    {"sign",
     SC::kSign,
     {0.60, 0.02, 0.30},
     1.55,
     "sign_panel",
     "hanging exit/room sign 0.60 x 0.30 m, bottom at head height (1.55 m), rods to the ceiling"},
};

Eigen::Isometry3f Translate(float x, float y, float z) {
  return Eigen::Isometry3f(Eigen::Translation3f(x, y, z));
}

}  // namespace

const std::vector<ObstacleKind>& BuiltinObstacleKinds() {
  return kKinds;
}

const ObstacleKind* FindObstacleKind(std::string_view name) {
  for (const auto& k : kKinds)
    if (k.name == name) return &k;
  return nullptr;
}

std::string BuiltinObstacleKindNames() {
  std::string s;
  for (const auto& k : kKinds) s += (s.empty() ? "" : ", ") + std::string(k.name);
  return s;
}

std::vector<ObstaclePiece> BuildObstacleGeometry(const ObstacleKind& kind,
                                                 const std::array<double, 3>& size_d,
                                                 double bottom_d, double ceiling,
                                                 const std::string& material) {
  const float w = float(size_d[0]), d = float(size_d[1]);
  float h = float(size_d[2]);
  const float b = float(bottom_d);
  std::vector<ObstaclePiece> out;
  TriangleMesh m;
  switch (kind.cls) {
    case SC::kFireExtinguisher: {
      const float r = 0.45f * std::min(w, d);
      m = MakeCylinder(r, 0.82f * h);
      m.Append(MakeFrustum(r, 0.35f * r, 0.08f * h).Transform(Translate(0, 0, 0.82f * h)));
      m.Append(MakeBox({-0.3f * r, -0.2f * r, 0.9f * h}, {0.3f * r, 0.2f * r, h}));  // valve
      m.Append(
          MakeBox({-0.15f * r, r * 0.9f, 0.3f * h}, {0.15f * r, r * 1.1f, 0.88f * h}));  // hose
      m.Transform(Translate(0, 0, b));
      break;
    }
    case SC::kTrashBin:
      m = MakeFrustum(0.44f * std::min(w, d), 0.5f * std::min(w, d), h, 28)
              .Transform(Translate(0, 0, b));
      break;
    case SC::kPlantPot: {
      const float r = 0.5f * std::min(w, d);
      TriangleMesh pot = MakeFrustum(0.55f * r, 0.67f * r, 0.35f * h, 24);
      out.push_back({pot.Transform(Translate(0, 0, b)), material});
      // Crown from 0.30 h to the top (h), on a stem rising from the pot's rim.
      TriangleMesh leaves = MakeEllipsoid({r, r, 0.35f * h}, 8, 14);
      leaves.Transform(Translate(0, 0, b + 0.65f * h));
      leaves.Append(
          MakeCylinder(0.04f * r, 0.30f * h, 8).Transform(Translate(0, 0, b + 0.34f * h)));
      out.push_back({std::move(leaves), "foliage"});
      return out;
    }
    case SC::kColumn:
      if (h <= 0) h = float(ceiling) - b;
      m = MakeBox({-w / 2, -d / 2, b}, {w / 2, d / 2, b + h});
      break;
    case SC::kChair: {
      const float seat = 0.5f * h, leg = 0.04f;
      m = MakeBox({-w / 2, -d / 2, seat - 0.04f}, {w / 2, d / 2, seat});
      m.Append(MakeBox({-w / 2, d / 2 - 0.04f, seat}, {w / 2, d / 2, h}));  // backrest at +y
      for (float sx : {-1.0f, 1.0f})
        for (float sy : {-1.0f, 1.0f})
          m.Append(
              MakeBox({sx * (w / 2 - leg) - leg / 2, sy * (d / 2 - leg) - leg / 2, 0},
                      {sx * (w / 2 - leg) + leg / 2, sy * (d / 2 - leg) + leg / 2, seat - 0.04f}));
      m.Transform(Translate(0, 0, b));
      break;
    }
    case SC::kTable: {
      const float leg = 0.05f;
      m = MakeBox({-w / 2, -d / 2, h - 0.03f}, {w / 2, d / 2, h});
      for (float sx : {-1.0f, 1.0f})
        for (float sy : {-1.0f, 1.0f})
          m.Append(
              MakeBox({sx * (w / 2 - leg) - leg / 2, sy * (d / 2 - leg) - leg / 2, 0},
                      {sx * (w / 2 - leg) + leg / 2, sy * (d / 2 - leg) + leg / 2, h - 0.03f}));
      m.Transform(Translate(0, 0, b));
      break;
    }
    case SC::kDoor:
      // Leaf along +x from the hinge at the origin (closed position); the caller turns it open.
      m = MakeBox({0, -d / 2, b + 0.01f}, {w, d / 2, b + h});
      break;
    case SC::kSign: {
      m = MakeBox({-w / 2, -d / 2, b}, {w / 2, d / 2, b + h});
      const float top = float(ceiling);
      if (top > b + h + 0.01f)
        for (float sx : {-0.35f * w, 0.35f * w})
          m.Append(MakeBox({sx - 0.005f, -0.005f, b + h}, {sx + 0.005f, 0.005f, top}));
      break;
    }
    case SC::kBox:
    default:
      m = MakeBox({-w / 2, -d / 2, b}, {w / 2, d / 2, b + h});
      break;
  }
  out.push_back({std::move(m), material});
  return out;
}

}  // namespace etasim
