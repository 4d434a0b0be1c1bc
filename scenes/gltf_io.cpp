#include "scenes/gltf_io.h"

#include <tiny_gltf.h>

#include <cstring>
#include <filesystem>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <glm/mat4x4.hpp>

#include "scenes/input_error.h"

namespace etasim {
namespace {

// glTF y-up to world z-up and back (a rotation of +90 deg about x).
Eigen::Vector3f GltfToWorld(const glm::vec3& p) { return {p.x, -p.z, p.y}; }
std::array<float, 3> WorldToGltf(const Eigen::Vector3f& p) { return {p.x(), p.z(), -p.y()}; }

glm::mat4 LocalMatrix(const tinygltf::Node& n) {
  if (n.matrix.size() == 16) {
    glm::mat4 m;
    for (int i = 0; i < 16; ++i) glm::value_ptr(m)[i] = static_cast<float>(n.matrix[i]);  // column-major
    return m;
  }
  glm::mat4 m(1.0f);
  if (n.translation.size() == 3)
    m = glm::translate(m, glm::vec3(float(n.translation[0]), float(n.translation[1]), float(n.translation[2])));
  if (n.rotation.size() == 4)  // glTF quaternions are (x, y, z, w); glm::quat takes (w, x, y, z).
    m *= glm::mat4_cast(glm::quat(float(n.rotation[3]), float(n.rotation[0]), float(n.rotation[1]), float(n.rotation[2])));
  if (n.scale.size() == 3) m = glm::scale(m, glm::vec3(float(n.scale[0]), float(n.scale[1]), float(n.scale[2])));
  return m;
}

class Reader {
 public:
  Reader(const std::string& path, SemanticClass cls, const std::string& material)
      : path_(path), default_class_(cls), default_material_(material) {}

  std::vector<ImportedMesh> Read() {
    tinygltf::TinyGLTF loader;
    std::string err, warn;
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path_, ec)) ThrowInputError(path_, 0, "", "no such file");
    const bool binary = std::filesystem::path(path_).extension() == ".glb";
    const bool ok = binary ? loader.LoadBinaryFromFile(&model_, &err, &warn, path_)
                           : loader.LoadASCIIFromFile(&model_, &err, &warn, path_);
    if (!ok) {
      std::string msg = err.empty() ? "not a readable glTF 2.0 file" : err;
      ThrowInputError(path_, 0, "", "broken glTF: " + msg);
    }
    std::vector<int> roots;
    if (model_.defaultScene >= 0 && model_.defaultScene < int(model_.scenes.size()))
      roots = model_.scenes[model_.defaultScene].nodes;
    else
      for (const auto& s : model_.scenes) roots.insert(roots.end(), s.nodes.begin(), s.nodes.end());
    if (roots.empty())  // no scene: every node without a parent is a root
      for (size_t i = 0; i < model_.nodes.size(); ++i) roots.push_back(int(i));
    for (int r : roots) Visit(r, glm::mat4(1.0f), default_class_, "", 0);
    if (out_.empty()) ThrowInputError(path_, 0, "", "broken glTF: no triangle meshes in the scene");
    return std::move(out_);
  }

 private:
  [[noreturn]] void Fail(int node, const std::string& msg) const {
    ThrowInputError(path_, 0, "nodes[" + std::to_string(node) + "]", msg);
  }

  void Visit(int index, const glm::mat4& parent, SemanticClass cls, std::string material, int depth) {
    if (index < 0 || index >= int(model_.nodes.size()) || depth > 64)
      ThrowInputError(path_, 0, "", "broken glTF: bad node reference " + std::to_string(index));
    const tinygltf::Node& node = model_.nodes[index];
    const glm::mat4 M = parent * LocalMatrix(node);
    if (node.extras.IsObject()) {
      if (node.extras.Has("class")) {
        const auto& v = node.extras.Get("class");
        const auto c = v.IsString() ? ClassFromName(v.Get<std::string>()) : std::nullopt;
        if (!c || *c == SemanticClass::kNone)
          Fail(index, "extras.class: '" + (v.IsString() ? v.Get<std::string>() : std::string("?")) +
                          "' is not a class (allowed: " + std::string(AllClassNames()) + ")");
        cls = *c;
      }
      if (node.extras.Has("material")) {
        const auto& v = node.extras.Get("material");
        if (!v.IsString()) Fail(index, "extras.material: is not a string");
        material = v.Get<std::string>();
      }
    }
    if (node.mesh >= 0) {
      if (node.mesh >= int(model_.meshes.size())) Fail(index, "broken glTF: bad mesh reference");
      for (const auto& prim : model_.meshes[node.mesh].primitives) ReadPrimitive(index, node, prim, M, cls, material);
    }
    for (int c : node.children) Visit(c, M, cls, material, depth + 1);
  }

  // Reads `count` elements of an accessor as uint32 indices or float vec3 positions.
  const unsigned char* AccessorData(int node, int accessor_index, size_t* stride, size_t elem_size) {
    if (accessor_index < 0 || accessor_index >= int(model_.accessors.size())) Fail(node, "broken glTF: bad accessor");
    const auto& acc = model_.accessors[accessor_index];
    if (acc.sparse.isSparse) Fail(node, "sparse accessors are not supported");
    if (acc.bufferView < 0 || acc.bufferView >= int(model_.bufferViews.size())) Fail(node, "broken glTF: bad buffer view");
    const auto& view = model_.bufferViews[acc.bufferView];
    if (view.buffer < 0 || view.buffer >= int(model_.buffers.size())) Fail(node, "broken glTF: bad buffer");
    const auto& buf = model_.buffers[view.buffer];
    *stride = view.byteStride ? view.byteStride : elem_size;
    const size_t begin = view.byteOffset + acc.byteOffset;
    if (acc.count > 0 && begin + (acc.count - 1) * *stride + elem_size > buf.data.size())
      Fail(node, "broken glTF: accessor reads past the end of its buffer");
    return buf.data.data() + begin;
  }

  void ReadPrimitive(int index, const tinygltf::Node& node, const tinygltf::Primitive& prim, const glm::mat4& M,
                     SemanticClass cls, const std::string& material) {
    if (prim.mode != TINYGLTF_MODE_TRIANGLES && prim.mode != -1) return;  // points/lines: nothing to hit
    const auto pos = prim.attributes.find("POSITION");
    if (pos == prim.attributes.end()) Fail(index, "primitive without POSITION");
    const auto& pacc = model_.accessors.at(pos->second);
    if (pacc.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT || pacc.type != TINYGLTF_TYPE_VEC3)
      Fail(index, "POSITION must be float VEC3");
    size_t stride = 0;
    const unsigned char* p = AccessorData(index, pos->second, &stride, 12);
    ImportedMesh im;
    im.name = node.name.empty() ? "node_" + std::to_string(index) : node.name;
    im.cls = cls;
    im.line_node = index;
    im.material = material;
    if (im.material.empty() && prim.material >= 0 && prim.material < int(model_.materials.size()))
      im.material = model_.materials[prim.material].name;
    if (im.material.empty()) im.material = default_material_;
    for (size_t i = 0; i < pacc.count; ++i) {
      float v[3];
      std::memcpy(v, p + i * stride, 12);
      if (!std::isfinite(v[0]) || !std::isfinite(v[1]) || !std::isfinite(v[2])) Fail(index, "non-finite vertex position");
      const glm::vec4 w = M * glm::vec4(v[0], v[1], v[2], 1.0f);
      im.mesh.vertices.push_back(GltfToWorld(glm::vec3(w)));
    }
    const int n = int(pacc.count);
    if (prim.indices >= 0) {
      const auto& iacc = model_.accessors.at(prim.indices);
      const int ct = iacc.componentType;
      const size_t es = ct == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ? 1 : ct == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT ? 2
                        : ct == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT ? 4 : 0;
      if (es == 0 || iacc.type != TINYGLTF_TYPE_SCALAR) Fail(index, "indices must be unsigned scalar integers");
      size_t istride = 0;
      const unsigned char* q = AccessorData(index, prim.indices, &istride, es);
      std::vector<int> idx(iacc.count);
      for (size_t i = 0; i < iacc.count; ++i) {
        uint32_t v = 0;
        std::memcpy(&v, q + i * istride, es);  // little-endian, as glTF requires
        if (int(v) >= n) Fail(index, "index " + std::to_string(v) + " out of range (" + std::to_string(n) + " vertices)");
        idx[i] = int(v);
      }
      for (size_t i = 0; i + 2 < idx.size(); i += 3) im.mesh.triangles.emplace_back(idx[i], idx[i + 1], idx[i + 2]);
    } else {
      for (int i = 0; i + 2 < n; i += 3) im.mesh.triangles.emplace_back(i, i + 1, i + 2);
    }
    // A mirroring transform flips winding; keep outward normals.
    if (glm::determinant(glm::mat3(M)) < 0)
      for (auto& t : im.mesh.triangles) std::swap(t[1], t[2]);
    if (!im.mesh.triangles.empty()) out_.push_back(std::move(im));
  }

  std::string path_;
  SemanticClass default_class_;
  std::string default_material_;
  tinygltf::Model model_;
  std::vector<ImportedMesh> out_;
};

}  // namespace

std::vector<ImportedMesh> LoadGltf(const std::string& path, SemanticClass default_class,
                                   const std::string& default_material) {
  return Reader(path, default_class, default_material).Read();
}

void ExportGltf(const Scene& scene, double t, const std::string& path) {
  tinygltf::Model model;
  model.asset.version = "2.0";
  model.asset.generator = "etasim";
  model.buffers.emplace_back();
  auto& data = model.buffers[0].data;

  for (const auto& mat : scene.materials.all()) {
    tinygltf::Material m;
    m.name = mat.name;
    m.pbrMetallicRoughness.baseColorFactor = {mat.albedo[0], mat.albedo[1], mat.albedo[2], 1.0 - 0.8 * mat.transparency};
    m.pbrMetallicRoughness.metallicFactor = 0.0;
    m.pbrMetallicRoughness.roughnessFactor = 1.0 - 0.8 * mat.glossiness;
    if (mat.transparency > 0) m.alphaMode = "BLEND";
    m.doubleSided = true;
    model.materials.push_back(m);
  }

  auto add_mesh = [&](const TriangleMesh& mesh, MaterialId material, InstanceId instance, SemanticClass cls) {
    if (mesh.Empty()) return;
    auto align = [&] { while (data.size() % 4) data.push_back(0); };
    align();
    const size_t pos_offset = data.size();
    std::array<float, 3> lo = {1e30f, 1e30f, 1e30f}, hi = {-1e30f, -1e30f, -1e30f};
    for (const auto& v : mesh.vertices) {
      const auto g = WorldToGltf(v);
      for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], g[k]), hi[k] = std::max(hi[k], g[k]);
      const auto* b = reinterpret_cast<const unsigned char*>(g.data());
      data.insert(data.end(), b, b + 12);
    }
    const size_t idx_offset = data.size();
    for (const auto& tri : mesh.triangles)
      for (int k = 0; k < 3; ++k) {
        const uint32_t i = uint32_t(tri[k]);
        const auto* b = reinterpret_cast<const unsigned char*>(&i);
        data.insert(data.end(), b, b + 4);
      }
    tinygltf::BufferView pv;
    pv.buffer = 0, pv.byteOffset = pos_offset, pv.byteLength = idx_offset - pos_offset;
    pv.target = TINYGLTF_TARGET_ARRAY_BUFFER;
    tinygltf::BufferView iv;
    iv.buffer = 0, iv.byteOffset = idx_offset, iv.byteLength = data.size() - idx_offset;
    iv.target = TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER;
    model.bufferViews.push_back(pv);
    model.bufferViews.push_back(iv);
    tinygltf::Accessor pa;
    pa.bufferView = int(model.bufferViews.size()) - 2;
    pa.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
    pa.type = TINYGLTF_TYPE_VEC3;
    pa.count = mesh.vertices.size();
    pa.minValues = {lo[0], lo[1], lo[2]};
    pa.maxValues = {hi[0], hi[1], hi[2]};
    tinygltf::Accessor ia;
    ia.bufferView = int(model.bufferViews.size()) - 1;
    ia.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
    ia.type = TINYGLTF_TYPE_SCALAR;
    ia.count = mesh.triangles.size() * 3;
    model.accessors.push_back(pa);
    model.accessors.push_back(ia);
    tinygltf::Primitive prim;
    prim.attributes["POSITION"] = int(model.accessors.size()) - 2;
    prim.indices = int(model.accessors.size()) - 1;
    prim.material = material;
    prim.mode = TINYGLTF_MODE_TRIANGLES;
    tinygltf::Mesh m;
    m.primitives.push_back(prim);
    const auto& info = scene.instances.at(instance);
    m.name = info.name;
    model.meshes.push_back(m);
    tinygltf::Node node;
    node.name = info.name;
    node.mesh = int(model.meshes.size()) - 1;
    tinygltf::Value::Object extras;
    extras["class"] = tinygltf::Value(std::string(ClassName(cls)));
    extras["material"] = tinygltf::Value(scene.materials.at(material).name);
    extras["instance"] = tinygltf::Value(int(instance));
    extras["moving"] = tinygltf::Value(info.moving);
    node.extras = tinygltf::Value(extras);
    model.nodes.push_back(node);
  };

  for (const auto& m : scene.static_meshes) add_mesh(m.mesh, m.material, m.instance, m.cls);
  std::vector<Eigen::Isometry3f> poses;
  for (const auto& actor : scene.actors) {
    actor->PartPoses(t, poses);
    for (size_t i = 0; i < actor->parts().size(); ++i) {
      TriangleMesh m = actor->parts()[i].mesh;
      m.Transform(poses[i]);
      add_mesh(m, actor->parts()[i].material, actor->instance(), actor->cls());
    }
  }
  tinygltf::Scene s;
  s.name = "etasim";
  for (size_t i = 0; i < model.nodes.size(); ++i) s.nodes.push_back(int(i));
  model.scenes.push_back(s);
  model.defaultScene = 0;

  const bool binary = std::filesystem::path(path).extension() != ".gltf";
  const std::string tmp = path + ".partial";
  tinygltf::TinyGLTF writer;
  if (!writer.WriteGltfSceneToFile(&model, tmp, true, true, !binary, binary)) {
    std::filesystem::remove(tmp);
    throw std::runtime_error("cannot write " + path);
  }
  std::filesystem::rename(tmp, path);
}

}  // namespace etasim
