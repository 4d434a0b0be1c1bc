#include "scenes/gltf_io.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <set>
#include <string>

#include "scenes/input_error.h"
#include "scenes/scenario_loader.h"
#include "test_support.h"

namespace etasim {
namespace {

namespace fs = std::filesystem;

std::string Model(const std::string& name) {
  return std::string(ETASIM_SOURCE_DIR) + "/assets/models/" + name;
}

// The message of the InputError LoadGltf raises for `path` ("" when none).
std::string LoadError(const std::string& path) {
  return InputErrorOf([&] { LoadGltf(path, SemanticClass::kObstacle, "plastic_grey"); });
}

Aabb BoundsOf(const std::vector<ImportedMesh>& meshes) {
  Aabb b;
  for (const auto& m : meshes) b.Extend(m.mesh.Bounds());
  return b;
}

size_t TrianglesOf(const std::vector<ImportedMesh>& meshes) {
  size_t n = 0;
  for (const auto& m : meshes) n += m.mesh.triangles.size();
  return n;
}

// Everything the scene holds at time t, as world-space triangles counted per class, and bounds.
struct SceneSummary {
  Aabb bounds;
  std::map<SemanticClass, size_t> triangles;
};

SceneSummary Summarise(const Scene& scene, double t) {
  SceneSummary s;
  for (const auto& m : scene.static_meshes) {
    s.bounds.Extend(m.mesh.Bounds());
    s.triangles[m.cls] += m.mesh.triangles.size();
  }
  std::vector<Eigen::Isometry3f> poses;
  for (const auto& a : scene.actors) {
    a->PartPoses(t, poses);
    for (size_t i = 0; i < a->parts().size(); ++i) {
      TriangleMesh m = a->parts()[i].mesh;
      s.bounds.Extend(m.Transform(poses[i]).Bounds());
      s.triangles[a->cls()] += m.triangles.size();
    }
  }
  return s;
}

void ExpectSameBounds(const Aabb& a, const Aabb& b, float tol = 1e-5f) {
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(a.min[k], b.min[k], tol) << "axis " << k;
    EXPECT_NEAR(a.max[k], b.max[k], tol) << "axis " << k;
  }
}

void ExpectRoundTrip(const std::string& file, double t) {
  const Scene scene = BuildScene(DefaultScenario());
  ExportGltf(scene, t, file);
  ASSERT_TRUE(fs::is_regular_file(file));
  EXPECT_FALSE(fs::exists(file + ".partial"));
  const auto meshes = LoadGltf(file, SemanticClass::kObstacle, "plastic_grey");
  const SceneSummary expected = Summarise(scene, t);
  EXPECT_EQ(TrianglesOf(meshes), scene.TriangleCount());
  ExpectSameBounds(BoundsOf(meshes), expected.bounds);
  std::map<SemanticClass, size_t> per_class;
  for (const auto& m : meshes) per_class[m.cls] += m.mesh.triangles.size();
  EXPECT_EQ(per_class, expected.triangles);
  // Node names are the instance names; materials travel in the extras.
  std::map<std::string, std::string> material_of;
  for (const auto& m : meshes) material_of[m.name] = m.material;
  EXPECT_EQ(material_of["windows_left"], "glass");
  EXPECT_EQ(material_of["floor"], "vinyl_grey");
  EXPECT_EQ(material_of["wall_left"], "paint_white");
  EXPECT_EQ(material_of["stairs_0"], "concrete");
  EXPECT_TRUE(material_of.count("person_0"));
  // The first static mesh comes back vertex for vertex (y-up and back is exact).
  ASSERT_FALSE(meshes.empty());
  const TriangleMesh& a = scene.static_meshes.front().mesh;
  const TriangleMesh& b = meshes.front().mesh;
  ASSERT_EQ(a.vertices.size(), b.vertices.size());
  for (size_t i = 0; i < a.vertices.size(); ++i) EXPECT_EQ(a.vertices[i], b.vertices[i]) << i;
  ASSERT_EQ(a.triangles.size(), b.triangles.size());
  for (size_t i = 0; i < a.triangles.size(); ++i) EXPECT_EQ(a.triangles[i], b.triangles[i]) << i;
}

TEST(GltfIo, BinaryRoundTripKeepsTrianglesBoundsAndClasses) {
  const std::string dir = test::TempDir("gltf_glb");
  ExpectRoundTrip(dir + "/scene.glb", 0.0);
  fs::remove_all(dir);
}

TEST(GltfIo, TextRoundTripWithMovedPeople) {
  const std::string dir = test::TempDir("gltf_text");
  ExpectRoundTrip(dir + "/scene.gltf", 8.0);  // the person has walked 6.5 m by then
  fs::remove_all(dir);
}

TEST(GltfIo, ExportPosesActorsAtTheGivenTime) {
  const std::string dir = test::TempDir("gltf_time");
  const Scene scene = BuildScene(DefaultScenario());
  ExportGltf(scene, 0.0, dir + "/t0.glb");
  ExportGltf(scene, 10.0, dir + "/t10.glb");
  // y of the centre of the person's first part (the torso).
  auto person_y = [](const std::string& file) {
    for (const auto& m : LoadGltf(file, SemanticClass::kObstacle, "x"))
      if (m.cls == SemanticClass::kPerson) {
        const Aabb b = m.mesh.Bounds();
        return 0.5f * (b.min.y() + b.max.y());
      }
    ADD_FAILURE() << "no person in " << file;
    return 0.0f;
  };
  // Walking from y = 20 towards y = 2 at 1.3 m/s from t = 3 s: at y = 10.9 at t = 10 s.
  EXPECT_NEAR(person_y(dir + "/t0.glb"), 20.0f, 0.05f);
  EXPECT_NEAR(person_y(dir + "/t10.glb"), 10.9f, 0.05f);
  fs::remove_all(dir);
}

TEST(GltfIo, ShippedPlantPotLoads) {
  const auto meshes = LoadGltf(Model("plant_pot.glb"), SemanticClass::kObstacle, "plastic_grey");
  ASSERT_FALSE(meshes.empty());
  std::set<std::string> materials;
  for (const auto& m : meshes) {
    EXPECT_EQ(m.cls, SemanticClass::kPlantPot) << m.name;
    materials.insert(m.material);
  }
  EXPECT_EQ(materials, (std::set<std::string>{"terracotta", "foliage"}));
  const Aabb b = BoundsOf(meshes);
  EXPECT_NEAR(b.min.z(), 0.0f, 1e-4f);  // stands on the floor
  EXPECT_NEAR(b.max.z(), 1.05f, 0.03f);
  EXPECT_LT(b.max.x() - b.min.x(), 0.7f);
  EXPECT_GT(b.max.x() - b.min.x(), 0.35f);
}

TEST(GltfIo, ShippedWaterCoolerLoads) {
  const auto meshes = LoadGltf(Model("water_cooler.glb"), SemanticClass::kWall, "plastic_grey");
  ASSERT_FALSE(meshes.empty());
  std::set<std::string> materials;
  for (const auto& m : meshes) {
    EXPECT_EQ(m.cls, SemanticClass::kObstacle) << m.name;
    materials.insert(m.material);
  }
  EXPECT_EQ(materials, (std::set<std::string>{"plastic_white", "plastic_blue"}));
  const Aabb b = BoundsOf(meshes);
  EXPECT_NEAR(b.min.z(), 0.0f, 1e-4f);
  EXPECT_NEAR(b.max.z(), 1.12f, 1e-3f);
  EXPECT_NEAR(b.min.x(), -0.155f, 1e-4f);
  EXPECT_NEAR(b.max.x(), 0.155f, 1e-4f);
  EXPECT_NEAR(b.min.y(), -0.155f, 1e-4f);
  EXPECT_NEAR(b.max.y(), 0.20f, 1e-4f);  // the tap block faces +y
}

// A one-triangle text glTF: vertices (0,0,0) (1,0,0) (0,1,0) in glTF axes, as little-endian
// float32 in a base64 data URI, under a node with `translation` and `extras`.
std::string OneTriangleGltf(const std::string& extras, const std::string& translation) {
  return R"({"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}],
  "nodes": [{"name": "tri", "mesh": 0, "translation": )" +
         translation + R"(, "extras": )" + extras + R"(}],
  "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}],
  "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
                 "min": [0, 0, 0], "max": [1, 1, 0]}],
  "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 36}],
  "buffers": [{"byteLength": 36, "uri":
    "data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAA"}]}
)";
}

TEST(GltfIo, NodeTransformsAndExtrasMapToTheWorld) {
  const std::string dir = test::TempDir("gltf_tri");
  const std::string file = dir + "/tri.gltf";
  std::ofstream(file) << OneTriangleGltf(R"({"class": "chair", "material": "wood_light"})",
                                         "[1, 2, 3]");
  const auto meshes = LoadGltf(file, SemanticClass::kObstacle, "plastic_grey");
  ASSERT_EQ(meshes.size(), 1u);
  EXPECT_EQ(meshes[0].name, "tri");
  EXPECT_EQ(meshes[0].cls, SemanticClass::kChair);
  EXPECT_EQ(meshes[0].material, "wood_light");
  ASSERT_EQ(meshes[0].mesh.triangles.size(), 1u);
  // glTF (x, y, z) -> world (x, -z, y), after the node's translation.
  ASSERT_EQ(meshes[0].mesh.vertices.size(), 3u);
  EXPECT_EQ(meshes[0].mesh.vertices[0], Eigen::Vector3f(1, -3, 2));
  EXPECT_EQ(meshes[0].mesh.vertices[1], Eigen::Vector3f(2, -3, 2));
  EXPECT_EQ(meshes[0].mesh.vertices[2], Eigen::Vector3f(1, -3, 3));
  // Without extras, the caller's defaults apply.
  std::ofstream(file) << OneTriangleGltf("{}", "[0, 0, 0]");
  const auto plain = LoadGltf(file, SemanticClass::kTable, "plastic_grey");
  ASSERT_EQ(plain.size(), 1u);
  EXPECT_EQ(plain[0].cls, SemanticClass::kTable);
  EXPECT_EQ(plain[0].material, "plastic_grey");
  fs::remove_all(dir);
}

TEST(GltfIo, UnknownExtrasClassIsAnInputErrorNamingTheFile) {
  const std::string dir = test::TempDir("gltf_class");
  const std::string file = dir + "/unicorn.gltf";
  std::ofstream(file) << OneTriangleGltf(R"({"class": "unicorn"})", "[0, 0, 0]");
  const std::string msg = LoadError(file);
  EXPECT_TRUE(Contains(msg, file + ": nodes[0]: extras.class: 'unicorn' is not a class"));
  EXPECT_TRUE(Contains(msg, std::string(AllClassNames())));
  // "none" is not a class an object can have.
  std::ofstream(file) << OneTriangleGltf(R"({"class": "none"})", "[0, 0, 0]");
  EXPECT_TRUE(Contains(LoadError(file), "extras.class: 'none' is not a class"));
  fs::remove_all(dir);
}

TEST(GltfIo, TruncatedAndGarbageFilesAreInputErrorsNamingTheFile) {
  const std::string dir = test::TempDir("gltf_broken");
  std::string bytes;
  {
    std::ifstream in(Model("plant_pot.glb"), std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  ASSERT_GT(bytes.size(), 1000u);
  const std::string truncated = dir + "/truncated.glb";
  std::ofstream(truncated, std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  EXPECT_TRUE(Contains(LoadError(truncated), truncated + ": broken glTF"));

  const std::string garbage = dir + "/garbage.glb";
  std::ofstream(garbage, std::ios::binary) << "this is not a binary glTF file, just some text\n";
  EXPECT_TRUE(Contains(LoadError(garbage), garbage + ": broken glTF"));

  const std::string bad_json = dir + "/bad.gltf";
  std::ofstream(bad_json) << "{\"asset\": {\"version\": \"2.0\"}, \"nodes\": [";
  EXPECT_TRUE(Contains(LoadError(bad_json), bad_json + ": broken glTF"));

  EXPECT_EQ(LoadError(dir + "/absent.glb"), dir + "/absent.glb: no such file");
  fs::remove_all(dir);
}

TEST(GltfIo, ScenarioWithBrokenMeshFailsAtBuildTime) {
  const std::string dir = test::TempDir("gltf_scenario");
  std::ofstream(dir + "/broken.glb", std::ios::binary) << "glTF\x02";
  const Scenario s = ParseScenario("world:\n  obstacles:\n    - {mesh: broken.glb, at: [0, 3]}\n",
                                   dir + "/s.yaml");
  EXPECT_TRUE(Contains(InputErrorOf([&] { BuildScene(s); }), dir + "/broken.glb: broken glTF"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace etasim
