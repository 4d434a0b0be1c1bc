#include "scenes/scene.h"

#include <cmath>

#include "scenes/corridor.h"
#include "scenes/gltf_io.h"
#include "scenes/input_error.h"
#include "scenes/obstacle_kinds.h"
#include "scenes/person.h"
#include "scenes/swinging_door.h"

namespace etasim {

InstanceId Scene::AddInstance(SemanticClass cls, std::string name, bool moving) {
  if (instances.empty()) instances.push_back({SemanticClass::kNone, "none", false});
  if (instances.size() >= 65535) throw std::runtime_error("more than 65534 instances in one scene");
  instances.push_back({cls, std::move(name), moving});
  return static_cast<InstanceId>(instances.size() - 1);
}

void Scene::AddMesh(TriangleMesh mesh, InstanceId id, SemanticClass cls, MaterialId material) {
  if (mesh.Empty()) return;
  static_meshes.push_back({std::move(mesh), id, cls, material});
}

Aabb Scene::Bounds() const {
  Aabb b;
  for (const auto& m : static_meshes) b.Extend(m.mesh.Bounds());
  return b;
}

size_t Scene::TriangleCount() const {
  size_t n = 0;
  for (const auto& m : static_meshes) n += m.mesh.triangles.size();
  for (const auto& a : actors)
    for (const auto& p : a->parts()) n += p.mesh.triangles.size();
  return n;
}

namespace {

void AddObstacle(const Scenario& s, size_t index, Scene& scene) {
  const ObstacleSpec& o = s.obstacles[index];
  const double floor_z = scene.floor.HeightAt(o.at[1]);
  const std::string where = "world.obstacles[" + std::to_string(index) + "]";
  if (!o.mesh.empty()) {
    if (!o.material.empty())
      scene.materials.Require(o.material, s.file, o.line, where + ".material");
    const std::string material = o.material.empty() ? "plastic_grey" : o.material;
    std::vector<ImportedMesh> meshes;
    try {
      meshes = LoadGltf(o.mesh, SemanticClass::kObstacle, material);
    } catch (const InputError& e) {
      // Name the scenario line that asked for the model, then what is wrong inside it.
      ThrowInputError(s.file, o.line, where + ".mesh", e.what());
    }
    const SemanticClass cls = meshes.front().cls;
    const InstanceId id =
        scene.AddInstance(cls, std::string(ClassName(cls)) + "_" + std::to_string(index));
    const Eigen::Isometry3f X = PlanarPose(float(o.at[0]), float(o.at[1]),
                                           float(floor_z + o.bottom.value_or(0.0)), float(o.yaw));
    for (auto& im : meshes) {
      im.mesh.Scale(Eigen::Vector3f::Constant(float(o.scale))).Transform(X);
      const MaterialId mat =
          scene.materials.Require(o.material.empty() ? im.material : o.material, o.mesh, 0,
                                  "nodes[" + std::to_string(im.line_node) + "].extras.material");
      scene.AddMesh(std::move(im.mesh), id, im.cls == SemanticClass::kObstacle ? cls : im.cls, mat);
    }
    return;
  }
  const ObstacleKind& kind = *FindObstacleKind(o.kind);
  const std::array<double, 3> size = o.size.value_or(kind.size);
  const double bottom = o.bottom.value_or(kind.bottom);
  const double ceiling = s.corridor ? s.corridor->height : 2.8;
  const std::string material = o.material.empty() ? std::string(kind.material) : o.material;
  auto pieces = BuildObstacleGeometry(kind, size, bottom, ceiling, material);
  const bool swinging = kind.cls == SemanticClass::kDoor && o.swing_period > 0;
  const InstanceId id =
      scene.AddInstance(kind.cls, std::string(kind.name) + "_" + std::to_string(index), swinging);
  const Eigen::Isometry3f X =
      PlanarPose(float(o.at[0]), float(o.at[1]), float(floor_z), float(o.yaw));
  for (auto& piece : pieces) {
    const MaterialId mat =
        scene.materials.Require(piece.material, s.file, o.line, where + ".material");
    if (swinging) {
      scene.actors.push_back(std::make_unique<SwingingDoor>(id, std::move(piece.mesh), mat, X,
                                                            o.open, o.swing_period, size[0]));
      continue;
    }
    if (kind.cls == SemanticClass::kDoor)
      piece.mesh.Transform(
          Eigen::Isometry3f(Eigen::AngleAxisf(float(o.open), Eigen::Vector3f::UnitZ())));
    piece.mesh.Transform(X);
    scene.AddMesh(std::move(piece.mesh), id, kind.cls, mat);
  }
}

}  // namespace

Scene BuildScene(const Scenario& s) {
  Scene scene;
  scene.materials = MaterialLibrary::Default();
  scene.instances.push_back({SemanticClass::kNone, "none", false});  // id 0: no surface
  const double length = s.corridor ? s.corridor->length : 1e6;
  scene.floor = FloorProfile::Build(length, s.stairs, s.file);
  if (s.corridor) {
    scene.corridor_width = s.corridor->width;
    scene.corridor_length = s.corridor->length;
    BuildCorridor(s, scene);
  }
  if (!s.world_gltf.empty()) {
    std::vector<ImportedMesh> meshes;
    try {
      meshes = LoadGltf(s.world_gltf, SemanticClass::kWall, "paint_white");
    } catch (const InputError& e) {
      ThrowInputError(s.file, 0, "world.gltf", e.what());
    }
    // One instance per mesh, and instance ids are 16 bits (scenes/scene.h).
    constexpr size_t kMaxWorldMeshes = 60000;
    if (meshes.size() > kMaxWorldMeshes)
      ThrowInputError(s.file, 0, "world.gltf",
                      s.world_gltf + ": " + std::to_string(meshes.size()) +
                          " meshes in the scene (allowed: at most " +
                          std::to_string(kMaxWorldMeshes) + ")");
    for (auto& im : meshes) {
      const InstanceId id = scene.AddInstance(im.cls, im.name);
      const MaterialId mat =
          scene.materials.Require(im.material, s.world_gltf, 0,
                                  "nodes[" + std::to_string(im.line_node) + "].extras.material");
      scene.AddMesh(std::move(im.mesh), id, im.cls, mat);
    }
  }
  for (size_t i = 0; i < s.obstacles.size(); ++i) AddObstacle(s, i, scene);

  static const char* kShirts[] = {"cotton_blue", "cotton_dark", "wool_red", "cotton_white"};
  const MaterialId skin = scene.materials.Require("skin", s.file, 0, "people");
  const MaterialId trousers = scene.materials.Require("denim", s.file, 0, "people");
  for (size_t i = 0; i < s.people.size(); ++i) {
    const InstanceId id =
        scene.AddInstance(SemanticClass::kPerson, "person_" + std::to_string(i), true);
    const MaterialId shirt = scene.materials.Require(kShirts[i % 4], s.file, 0, "people");
    scene.actors.push_back(
        std::make_unique<Person>(id, s.people[i], scene.floor, skin, shirt, trousers));
  }

  const auto& sun = s.lighting.sun;
  scene.sun.irradiance = sun.irradiance;
  scene.sun.to_sun =
      Eigen::Vector3d(std::sin(sun.azimuth) * std::cos(sun.elevation),
                      std::cos(sun.azimuth) * std::cos(sun.elevation), std::sin(sun.elevation));
  scene.indoor_light = s.lighting.indoor;
  if (scene.static_meshes.empty() && scene.actors.empty())
    ThrowInputError(s.file, 0, "world",
                    "the scene is empty (give a corridor, a gltf world or obstacles)");
  return scene;
}

}  // namespace etasim
