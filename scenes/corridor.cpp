#include "scenes/corridor.h"

#include <algorithm>
#include <cmath>

#include "scenes/clutter.h"

namespace etasim {
namespace {

using Eigen::Vector3f;

struct Ids {
  MaterialId floor, walls, ceiling, windows, stairs, handrail;
};

// Vertical quad in the plane x = const, spanning y0..y1 and z0..z1.
TriangleMesh SideQuad(float x, float y0, float y1, float z0, float z1) {
  return MakeQuad({x, y0, z0}, {0, y1 - y0, 0}, {0, 0, z1 - z0});
}

// One side wall. Windowed walls are built as cells of window_spacing; a cell whose floor is not
// flat (it overlaps a flight) stays solid so windows never cut through stairs.
// Solid walls are open over the clutter's doorways (scenes/clutter.h) up to the door's top.
void BuildSide(const CorridorSpec& c, CorridorSpec::Side side, float x, const FloorProfile& floor,
               float z_lo, float z_hi, const Ids& ids, InstanceId wall_id, InstanceId glass_id,
               const std::vector<DoorOpening>& doors, Scene& scene) {
  if (side == CorridorSpec::Side::kOpen) return;
  const float len = static_cast<float>(c.length);
  TriangleMesh wall, glass;
  if (side == CorridorSpec::Side::kWall) {
    float y = 0;
    for (const DoorOpening& d : doors) {
      const float y0 = float(d.y0), y1 = float(d.y1);
      wall.Append(SideQuad(x, y, y0, z_lo, z_hi));
      wall.Append(SideQuad(x, y0, y1, float(d.top), z_hi));
      y = y1;
    }
    wall.Append(SideQuad(x, y, len, z_lo, z_hi));
  } else {
    const float cell = static_cast<float>(c.window_spacing);
    const float win = static_cast<float>(c.window_width);
    for (float y0 = 0; y0 < len - 1e-4f; y0 += cell) {
      const float y1 = std::min(y0 + cell, len);
      const float wy0 = y0 + (cell - win) / 2, wy1 = wy0 + win;
      const bool flat = std::abs(floor.HeightAt(y0) - floor.HeightAt(y1 - 1e-3)) < 1e-6 &&
                        std::abs(floor.HeightAt(y0) - floor.HeightAt((y0 + y1) / 2)) < 1e-6;
      if (!flat || wy1 > y1) {
        wall.Append(SideQuad(x, y0, y1, z_lo, z_hi));
        continue;
      }
      const float level = static_cast<float>(floor.HeightAt(y0));
      const float sill = level + static_cast<float>(c.window_sill);
      const float top = level + static_cast<float>(c.window_top);
      wall.Append(SideQuad(x, y0, wy0, z_lo, z_hi));
      wall.Append(SideQuad(x, wy1, y1, z_lo, z_hi));
      wall.Append(SideQuad(x, wy0, wy1, z_lo, sill));
      wall.Append(SideQuad(x, wy0, wy1, top, z_hi));
      glass.Append(SideQuad(x, wy0, wy1, sill, top));
    }
  }
  scene.AddMesh(std::move(wall), wall_id, SemanticClass::kWall, ids.walls);
  if (!glass.Empty())
    scene.AddMesh(std::move(glass), glass_id, SemanticClass::kWindow, ids.windows);
}

// Thin box between two points (a rail), square section `t`.
TriangleMesh Rail(const Vector3f& a, const Vector3f& b, float t) {
  const Vector3f d = b - a;
  const float len = d.norm();
  TriangleMesh m = MakeBox({-t / 2, 0, -t / 2}, {t / 2, len, t / 2});
  Eigen::Isometry3f X = Eigen::Isometry3f::Identity();
  X.translate(a);
  X.rotate(Eigen::Quaternionf::FromTwoVectors(Vector3f::UnitY(), d / len));
  return m.Transform(X);
}

void BuildStairs(const Scenario& s, const Scene& scene_in, const Ids& ids, Scene& scene) {
  const CorridorSpec& c = *s.corridor;
  const float hw = static_cast<float>(c.width / 2);
  const float bottom = static_cast<float>(scene_in.floor.min_level()) - 0.05f;
  constexpr float kNoseThickness = 0.04f;
  for (const auto& st : s.stairs) {
    const std::string index = std::to_string(&st - s.stairs.data());
    const InstanceId id = scene.AddInstance(SemanticClass::kStairs, "stairs_" + index);
    const bool up = st.direction == StairsSpec::Direction::kUp;
    const float sign = up ? 1.0f : -1.0f;
    const float rise = static_cast<float>(st.rise), run = static_cast<float>(st.run);
    const float nose = static_cast<float>(st.nosing);
    const float at = static_cast<float>(st.at);
    const float level0 = static_cast<float>(scene_in.floor.HeightAt(st.at - 1e-3));
    TriangleMesh m;
    // Treads k = 1..N-1 as solid blocks down to below the lowest level; nosings overhang the
    // riser the walker meets (towards -y going up, towards +y of the upper tread going down).
    for (int k = 0; k < st.steps; ++k) {
      const float z =
          level0 + sign * static_cast<float>(k) * rise;  // k = 0: the upper/lower floor edge
      const float y0 = at + static_cast<float>(k - 1) * run;
      const float y1 = y0 + run;
      if (k >= 1) m.Append(MakeBox({-hw, y0, bottom}, {hw, y1, z}));
      if (nose > 0) {
        if (up && k >= 1) m.Append(MakeBox({-hw, y0 - nose, z - kNoseThickness}, {hw, y0, z}));
        if (!up) m.Append(MakeBox({-hw, y1, z - kNoseThickness}, {hw, y1 + nose, z}));
      }
    }
    if (!up) m.Append(MakeBox({-hw, at - 0.001f, bottom}, {hw, at, level0}));  // first riser
    if (up) {
      const float z_top = level0 + static_cast<float>(st.steps) * rise;
      const float y_top = at + static_cast<float>(st.steps - 1) * run;
      if (nose > 0)
        m.Append(MakeBox({-hw, y_top - nose, z_top - kNoseThickness}, {hw, y_top, z_top}));
      // Riser face of the last step up to the upper floor.
      m.Append(MakeBox({-hw, y_top - 0.001f, bottom}, {hw, y_top, z_top}));
    }
    scene.AddMesh(std::move(m), id, SemanticClass::kStairs, ids.stairs);

    if (st.handrail) {
      // Rail 0.9 m above the pitch line (EN/ISO 21542 recommends 0.85-1.0 m), extended 0.3 m
      // level at both ends, 5 cm from each wall.
      const InstanceId rid = scene.AddInstance(SemanticClass::kHandrail, "handrail_" + index);
      TriangleMesh rail;
      const float extent = static_cast<float>(st.steps - 1) * run;
      const float z_start = level0 + 0.9f,
                  z_end = level0 + sign * static_cast<float>(st.steps) * rise + 0.9f;
      for (float x : {-hw + 0.05f, hw - 0.05f}) {
        const Vector3f a(x, at - 0.3f, z_start), b(x, at, z_start);
        const Vector3f cpt(x, at + extent, z_end), d(x, at + extent + 0.3f, z_end);
        rail.Append(Rail(a, b, 0.04f));
        rail.Append(Rail(b, cpt, 0.04f));
        rail.Append(Rail(cpt, d, 0.04f));
      }
      scene.AddMesh(std::move(rail), rid, SemanticClass::kHandrail, ids.handrail);
    }
  }
}

}  // namespace

void BuildCorridor(const Scenario& s, Scene& scene) {
  const CorridorSpec& c = *s.corridor;
  const MaterialLibrary& lib = scene.materials;
  auto mat = [&](const std::string& name, const char* key) {
    return lib.Require(name, s.file, 0, std::string("world.materials.") + key);
  };
  const Ids ids{mat(s.materials.floor, "floor"),     mat(s.materials.walls, "walls"),
                mat(s.materials.ceiling, "ceiling"), mat(s.materials.windows, "windows"),
                mat(s.materials.stairs, "stairs"),   mat(s.materials.handrail, "handrail")};
  const FloorProfile& floor = scene.floor;
  const float hw = static_cast<float>(c.width / 2), len = static_cast<float>(c.length);
  const float h = static_cast<float>(c.height);
  const float z_lo = static_cast<float>(floor.min_level()) - 0.05f;
  const float z_hi = static_cast<float>(floor.max_level()) + h;

  const InstanceId floor_id = scene.AddInstance(SemanticClass::kFloor, "floor");
  TriangleMesh f;
  for (const auto& strip : floor.strips())
    if (!strip.stair_tread && strip.y1 > strip.y0)
      f.Append(MakeQuad({-hw, float(strip.y0), float(strip.z)}, {2 * hw, 0, 0},
                        {0, float(strip.y1 - strip.y0), 0}));
  scene.AddMesh(std::move(f), floor_id, SemanticClass::kFloor, ids.floor);

  if (c.ceiling) {
    // The ceiling keeps `height` above the floor; over a flight it stays at the height of the
    // flight's higher floor, and vertical soffits close the steps where its level changes.
    const auto& strips = floor.strips();
    std::vector<double> zc(strips.size());
    for (size_t i = 0; i < strips.size(); ++i) {
      if (!strips[i].stair_tread) {
        zc[i] = strips[i].z + c.height;
        continue;
      }
      size_t a = i, b = i;
      while (a > 0 && strips[a].stair_tread) --a;
      while (b + 1 < strips.size() && strips[b].stair_tread) ++b;
      zc[i] = std::max(strips[a].z, strips[b].z) + c.height;
    }
    const InstanceId id = scene.AddInstance(SemanticClass::kCeiling, "ceiling");
    TriangleMesh m;
    size_t run_start = 0;
    for (size_t i = 1; i <= strips.size(); ++i) {
      if (i < strips.size() && std::abs(zc[i] - zc[run_start]) < 1e-6) continue;
      const float y0 = float(strips[run_start].y0), y1 = float(strips[i - 1].y1);
      m.Append(MakeQuad({-hw, y0, float(zc[run_start])}, {2 * hw, 0, 0}, {0, y1 - y0, 0}));
      if (i < strips.size()) {
        const float lo = float(std::min(zc[i], zc[run_start])),
                    hi = float(std::max(zc[i], zc[run_start]));
        m.Append(MakeQuad({-hw, y1, lo}, {2 * hw, 0, 0}, {0, 0, hi - lo}));
      }
      run_start = i;
    }
    scene.AddMesh(std::move(m), id, SemanticClass::kCeiling, ids.ceiling);
  }

  const InstanceId left = scene.AddInstance(SemanticClass::kWall, "wall_left");
  const InstanceId left_glass = c.left_side == CorridorSpec::Side::kWindows
                                    ? scene.AddInstance(SemanticClass::kWindow, "windows_left")
                                    : 0;
  const ClutterLayout clutter = PlanClutter(s, floor);
  BuildSide(c, c.left_side, -hw, floor, z_lo, z_hi, ids, left, left_glass, DoorsOnSide(clutter, -1),
            scene);
  const InstanceId right = scene.AddInstance(SemanticClass::kWall, "wall_right");
  const InstanceId right_glass = c.right_side == CorridorSpec::Side::kWindows
                                     ? scene.AddInstance(SemanticClass::kWindow, "windows_right")
                                     : 0;
  BuildSide(c, c.right_side, hw, floor, z_lo, z_hi, ids, right, right_glass,
            DoorsOnSide(clutter, 1), scene);

  if (c.start == CorridorSpec::End::kWall) {
    const InstanceId id = scene.AddInstance(SemanticClass::kWall, "wall_start");
    scene.AddMesh(MakeQuad({-hw, 0, z_lo}, {2 * hw, 0, 0}, {0, 0, z_hi - z_lo}), id,
                  SemanticClass::kWall, ids.walls);
  }
  if (c.end == CorridorSpec::End::kWall) {
    const InstanceId id = scene.AddInstance(SemanticClass::kWall, "wall_end");
    scene.AddMesh(MakeQuad({-hw, len, z_lo}, {2 * hw, 0, 0}, {0, 0, z_hi - z_lo}), id,
                  SemanticClass::kWall, ids.walls);
  }
  BuildStairs(s, scene, ids, scene);
  AddClutter(s, clutter, scene);
}

}  // namespace etasim
