// Generates the glTF models shipped in assets/models/ (run: build/etasim_make_models OUT_DIR).
// They are real glTF 2.0 files any viewer opens; node extras carry etasim's class and material.
// Kept as code so the models can be regenerated and reviewed like everything else.

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "scenes/gltf_io.h"
#include "scenes/material.h"
#include "scenes/mesh.h"
#include "scenes/scene.h"

namespace {

using Eigen::Vector3f;
using etasim::TriangleMesh;
constexpr float kPi = std::numbers::pi_v<float>;

// Surface of revolution about +z through the (radius, height) profile, capped at both ends.
TriangleMesh Lathe(const std::vector<std::pair<float, float>>& profile, int segments) {
  TriangleMesh m;
  const int rings = int(profile.size());
  for (const auto& [r, z] : profile)
    for (int k = 0; k < segments; ++k) {
      const float a = 2 * kPi * float(k) / float(segments);
      m.vertices.emplace_back(r * std::cos(a), r * std::sin(a), z);
    }
  for (int i = 0; i + 1 < rings; ++i)
    for (int k = 0; k < segments; ++k) {
      const int a = i * segments + k, b = i * segments + (k + 1) % segments;
      const int c = a + segments, d = b + segments;
      m.triangles.emplace_back(a, b, d);
      m.triangles.emplace_back(a, d, c);
    }
  const int bottom = int(m.vertices.size()), top = bottom + 1;
  m.vertices.emplace_back(0, 0, profile.front().second);
  m.vertices.emplace_back(0, 0, profile.back().second);
  for (int k = 0; k < segments; ++k) {
    m.triangles.emplace_back(bottom, (k + 1) % segments, k);
    m.triangles.emplace_back(top, (rings - 1) * segments + k,
                             (rings - 1) * segments + (k + 1) % segments);
  }
  return m;
}

Eigen::Isometry3f At(float x, float y, float z) {
  return Eigen::Isometry3f(Eigen::Translation3f(x, y, z));
}

void Save(etasim::Scene& scene, const std::string& path) {
  etasim::ExportGltf(scene, 0.0, path);
  std::printf("wrote %s (%zu triangles)\n", path.c_str(), scene.TriangleCount());
}

// A 0.42 m terracotta pot with a rim and a leafy plant, 1.05 m tall overall.
void PlantPot(const std::string& dir) {
  etasim::Scene s;
  s.materials = etasim::MaterialLibrary::Default();
  s.instances.push_back({etasim::SemanticClass::kNone, "none", false});
  const auto pot_id = s.AddInstance(etasim::SemanticClass::kPlantPot, "plant_pot");
  TriangleMesh pot = Lathe({{0.13f, 0.0f},
                            {0.15f, 0.02f},
                            {0.19f, 0.34f},
                            {0.21f, 0.35f},
                            {0.21f, 0.38f},
                            {0.19f, 0.38f}},
                           40);
  s.AddMesh(pot, pot_id, etasim::SemanticClass::kPlantPot, *s.materials.Find("terracotta"));
  TriangleMesh plant;
  plant.Append(etasim::MakeCylinder(0.015f, 0.35f, 8).Transform(At(0, 0, 0.36f)));
  // Leaf clusters on a spiral: a loose, irregular crown like a ficus or a dracaena.
  for (int i = 0; i < 11; ++i) {
    const float a = 2.4f * float(i), h = 0.55f + 0.045f * float(i), r = 0.16f - 0.008f * float(i);
    const Vector3f axes(0.12f + 0.02f * float(i % 3), 0.09f + 0.015f * float(i % 2), 0.07f);
    Eigen::Isometry3f X = At(r * std::cos(a), r * std::sin(a), h);
    X.rotate(Eigen::AngleAxisf(a, Vector3f::UnitZ()));
    X.rotate(Eigen::AngleAxisf(0.5f, Vector3f::UnitX()));
    plant.Append(etasim::MakeEllipsoid(axes, 6, 10).Transform(X));
  }
  plant.Append(etasim::MakeEllipsoid({0.16f, 0.16f, 0.12f}, 7, 12).Transform(At(0, 0, 0.93f)));
  s.AddMesh(plant, pot_id, etasim::SemanticClass::kPlantPot, *s.materials.Find("foliage"));
  Save(s, dir + "/plant_pot.glb");
}

// A bottled water cooler, 0.31 x 0.31 x 1.12 m: a head-to-hip-height obstacle of corridors.
void WaterCooler(const std::string& dir) {
  etasim::Scene s;
  s.materials = etasim::MaterialLibrary::Default();
  s.instances.push_back({etasim::SemanticClass::kNone, "none", false});
  const auto id = s.AddInstance(etasim::SemanticClass::kObstacle, "water_cooler");
  TriangleMesh body = etasim::MakeBox({-0.155f, -0.155f, 0.0f}, {0.155f, 0.155f, 0.78f});
  body.Append(etasim::MakeBox({-0.06f, 0.155f, 0.45f}, {0.06f, 0.20f, 0.55f}));  // tap block
  s.AddMesh(body, id, etasim::SemanticClass::kObstacle, *s.materials.Find("plastic_white"));
  TriangleMesh bottle = Lathe({{0.03f, 0.78f},
                               {0.03f, 0.82f},
                               {0.13f, 0.86f},
                               {0.135f, 1.08f},
                               {0.11f, 1.12f},
                               {0.0f, 1.12f}},
                              32);
  s.AddMesh(bottle, id, etasim::SemanticClass::kObstacle, *s.materials.Find("plastic_blue"));
  Save(s, dir + "/water_cooler.glb");
}

}  // namespace

int main(int argc, char** argv) {
  const std::string dir = argc > 1 ? argv[1] : ".";
  try {
    PlantPot(dir);
    WaterCooler(dir);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "make_models: %s\n", e.what());
    return 1;
  }
  return 0;
}
