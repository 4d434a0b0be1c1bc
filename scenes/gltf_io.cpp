#include "scenes/gltf_io.h"

#include <tiny_gltf.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <glm/mat4x4.hpp>
#include <optional>
#include <string_view>

#include "scenes/input_error.h"

namespace etasim {
namespace {

// glTF y-up to world z-up and back (a rotation of +90 deg about x).
Eigen::Vector3f GltfToWorld(const glm::vec3& p) {
  return {p.x, -p.z, p.y};
}
std::array<float, 3> WorldToGltf(const Eigen::Vector3f& p) {
  return {p.x(), p.z(), -p.y()};
}

glm::mat4 LocalMatrix(const tinygltf::Node& n) {
  if (n.matrix.size() == 16) {
    glm::mat4 m;
    for (int i = 0; i < 16; ++i)
      glm::value_ptr(m)[i] = static_cast<float>(n.matrix[i]);  // column-major
    return m;
  }
  glm::mat4 m(1.0f);
  if (n.translation.size() == 3)
    m = glm::translate(
        m, glm::vec3(float(n.translation[0]), float(n.translation[1]), float(n.translation[2])));
  if (n.rotation.size() == 4)  // glTF quaternions are (x, y, z, w); glm::quat takes (w, x, y, z).
    m *= glm::mat4_cast(glm::quat(float(n.rotation[3]), float(n.rotation[0]), float(n.rotation[1]),
                                  float(n.rotation[2])));
  if (n.scale.size() == 3)
    m = glm::scale(m, glm::vec3(float(n.scale[0]), float(n.scale[1]), float(n.scale[2])));
  return m;
}

// Limits stated up front, so a crafted file is refused before the work it asks for.
// JSON nesting: a real glTF nests about six deep (nodes[0].extras.x...). tinygltf parses
// `extras` recursively, so 20 000 levels overflow the stack inside tinygltf: the text is
// scanned before it is handed over.
constexpr int kMaxJsonDepth = 64;
// Node hierarchy depth (Visit recurses once per level).
constexpr int kMaxNodeDepth = 64;
// Nodes may be shared (a DAG: 30 nodes expand to 2^30 instances), so the expansion is counted
// before anything is read. A whole building is thousands of instances and a few million
// triangles; 20 million triangles of an unindexed mesh are about 1 GB of vertices.
constexpr uint64_t kMaxInstances = 1'000'000;
constexpr uint64_t kMaxTriangles = 20'000'000;
constexpr uint64_t kMaxVertices = 3 * kMaxTriangles;  // an unindexed mesh has three per triangle
// tinygltf takes the file's size as 32 bits.
constexpr uint64_t kMaxFileBytes = uint64_t(1) << 31;

// Counts that saturate: sums of expansions stay comparable with the limits.
constexpr uint64_t kSaturated = uint64_t(1) << 62;
uint64_t SatAdd(uint64_t a, uint64_t b) {
  return std::min(a + b, kSaturated);
}
std::string CountText(uint64_t n) {
  return n >= kSaturated ? "more than 4e18" : std::to_string(n);
}

std::string Range(size_t n) {
  return n == 0 ? "none exist" : "allowed 0.." + std::to_string(n - 1);
}

// The glTF path where `json` first nests deeper than kMaxJsonDepth, from a scan of the
// brackets outside strings (no parse, no recursion); nullopt when it does not.
std::optional<std::string> TooDeeplyNested(std::string_view json) {
  struct Level {
    bool object;
    bool expect_key;
    size_t index;
    std::string key;
  };
  std::vector<Level> stack;
  bool in_string = false, escape = false;
  std::string text;
  for (const char c : json) {
    if (in_string) {
      if (escape)
        escape = false;
      else if (c == '\\')
        escape = true;
      else if (c == '"') {
        in_string = false;
        if (!stack.empty() && stack.back().object && stack.back().expect_key)
          stack.back().key = text;
      }
      if (in_string && text.size() < 40) text += c;
      continue;
    }
    switch (c) {
      case '"':
        in_string = true;
        text.clear();
        break;
      case '{':
      case '[':
        if (int(stack.size()) >= kMaxJsonDepth) {
          std::string where;
          for (size_t i = 0; i < stack.size() && i < 6; ++i)
            where += stack[i].object ? (where.empty() ? "" : ".") + stack[i].key
                                     : "[" + std::to_string(stack[i].index) + "]";
          return where + "...";
        }
        stack.push_back({c == '{', c == '{', 0, ""});
        break;
      case '}':
      case ']':
        if (!stack.empty()) stack.pop_back();
        break;
      case ':':
        if (!stack.empty()) stack.back().expect_key = false;
        break;
      case ',':
        if (!stack.empty()) ++stack.back().index, stack.back().expect_key = stack.back().object;
        break;
      default:
        break;
    }
  }
  return std::nullopt;
}

// Textures are not used: images are not decoded (no work, and no decoder fed untrusted bytes).
bool SkipImage(tinygltf::Image*, const int, std::string*, std::string*, int, int,
               const unsigned char*, int, void*) {
  return true;
}

std::string TypeName(int type) {
  switch (type) {
    case TINYGLTF_TYPE_SCALAR:
      return "SCALAR";
    case TINYGLTF_TYPE_VEC2:
      return "VEC2";
    case TINYGLTF_TYPE_VEC3:
      return "VEC3";
    case TINYGLTF_TYPE_VEC4:
      return "VEC4";
    case TINYGLTF_TYPE_MAT2:
      return "MAT2";
    case TINYGLTF_TYPE_MAT3:
      return "MAT3";
    case TINYGLTF_TYPE_MAT4:
      return "MAT4";
    default:
      return std::to_string(type);
  }
}

// Bytes per component of the component types read here (0: not one of them).
size_t ComponentBytes(int component_type) {
  switch (component_type) {
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
      return 1;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
      return 2;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT:
      return 4;
    default:
      return 0;
  }
}

// The elements of one accessor, checked to lie inside its buffer.
struct Elements {
  const unsigned char* data = nullptr;
  size_t stride = 0;
  size_t count = 0;
  size_t bytes = 0;  ///< of one element
};

// A triangle primitive, checked: positions and (when indexed) indices below their count.
struct CheckedPrimitive {
  const tinygltf::Primitive* prim = nullptr;
  std::string key;  ///< meshes[m].primitives[p]
  Elements positions;
  Elements indices;  ///< count 0: unindexed
  uint64_t triangles = 0;
};

struct MeshTotals {
  std::vector<CheckedPrimitive> primitives;
  uint64_t triangles = 0, vertices = 0;
};

// What a node expands to with everything below it.
struct Expansion {
  uint64_t instances = 0, triangles = 0, vertices = 0;
  int height = 0;  ///< levels, the node's own included
};

class Reader {
 public:
  Reader(const std::string& path, SemanticClass cls, const std::string& material)
      : path_(path), default_class_(cls), default_material_(material) {}

  std::vector<ImportedMesh> Read() {
    Parse();
    return Import();
  }

  // Reads the file, refuses deep nesting before tinygltf recurses into it, then parses.
  void Parse() {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path_, ec)) Fail("", "no such file");
    const uint64_t size = std::filesystem::file_size(path_, ec);
    if (ec || size > kMaxFileBytes)
      Fail("", "file of " + std::to_string(size) + " bytes (allowed: at most 2 GiB)");
    std::string bytes(size, '\0');
    std::ifstream in(path_, std::ios::binary);
    if (!in.read(bytes.data(), std::streamsize(size))) Fail("", "cannot read the file");
    ParseBytes(bytes);
  }

  // `bytes` as the content of path_ (binary glTF when path_ ends in .glb).
  void ParseBytes(const std::string& bytes) {
    const uint64_t size = bytes.size();
    if (size > kMaxFileBytes)
      Fail("", "file of " + std::to_string(size) + " bytes (allowed: at most 2 GiB)");
    const bool binary = std::filesystem::path(path_).extension() == ".glb";
    std::string_view json = bytes;
    if (binary) {
      // The JSON chunk, when the header is sound; else tinygltf refuses the header itself.
      uint32_t chunk = 0;
      if (size >= 20) std::memcpy(&chunk, bytes.data() + 12, 4);
      json = size >= 20 && bytes.compare(0, 4, "glTF") == 0 && chunk <= size - 20
                 ? json.substr(20, chunk)
                 : std::string_view();
    }
    if (const auto where = TooDeeplyNested(json))
      Fail(*where, "JSON nested deeper than " + std::to_string(kMaxJsonDepth) +
                       " levels (allowed: at most " + std::to_string(kMaxJsonDepth) + ")");

    tinygltf::TinyGLTF loader;
    loader.SetImageLoader(&SkipImage, nullptr);
    std::string err, warn;
    const std::string base_dir = std::filesystem::path(path_).parent_path().string();
    const auto* data = reinterpret_cast<const unsigned char*>(bytes.data());
    const bool ok =
        binary ? loader.LoadBinaryFromMemory(&model_, &err, &warn, data, unsigned(size), base_dir)
               : loader.LoadASCIIFromString(&model_, &err, &warn, bytes.data(), unsigned(size),
                                            base_dir);
    if (!ok) Fail("", "broken glTF: " + (err.empty() ? "not a readable glTF 2.0 file" : err));
  }

  // After the parse: the checked meshes of the scene.
  std::vector<ImportedMesh> Import() {
    for (size_t m = 0; m < model_.meshes.size(); ++m) meshes_.push_back(CheckMesh(int(m)));
    const std::vector<int> roots = CheckNodesAndRoots();
    for (int r : roots) Visit(r, glm::mat4(1.0f), default_class_, "", 1);
    if (out_.empty()) ThrowInputError(path_, 0, "", "broken glTF: no triangle meshes in the scene");
    return std::move(out_);
  }

 private:
  [[noreturn]] void Fail(const std::string& key, const std::string& msg) const {
    ThrowInputError(path_, 0, key, msg);
  }
  [[noreturn]] void FailNode(int node, const std::string& msg) const {
    Fail("nodes[" + std::to_string(node) + "]", msg);
  }

  // Accessor `a` as used at `key`: of `type`, one of `components`, not normalized, and every
  // element inside its buffer view and buffer. Checked before any byte is read.
  Elements CheckAccessor(int a, const std::string& key, int type,
                         std::initializer_list<int> components, const std::string& allowed) {
    if (a < 0 || a >= int(model_.accessors.size()))
      Fail(key, "accessor " + std::to_string(a) + " does not exist (" +
                    Range(model_.accessors.size()) + ")");
    const auto& acc = model_.accessors[size_t(a)];
    const std::string name = "accessors[" + std::to_string(a) + "]";
    if (acc.sparse.isSparse) Fail(key, name + ": sparse accessors are not supported");
    if (acc.type != type)
      Fail(key, name + ": type " + TypeName(acc.type) + " (allowed: " + TypeName(type) + ")");
    if (std::find(components.begin(), components.end(), acc.componentType) == components.end())
      Fail(key, name + ": componentType " + std::to_string(acc.componentType) +
                    " (allowed: " + allowed + ")");
    if (acc.normalized) Fail(key, name + ": normalized (allowed: false)");
    if (acc.count < 1) Fail(key, name + ": count 0 (allowed: at least 1)");
    if (acc.bufferView < 0 || acc.bufferView >= int(model_.bufferViews.size()))
      Fail(key, name + ".bufferView: " + std::to_string(acc.bufferView) + " does not exist (" +
                    Range(model_.bufferViews.size()) + ")");
    const auto& view = model_.bufferViews[size_t(acc.bufferView)];
    const std::string vname = "bufferViews[" + std::to_string(acc.bufferView) + "]";
    if (view.buffer < 0 || view.buffer >= int(model_.buffers.size()))
      Fail(key, vname + ".buffer: " + std::to_string(view.buffer) + " does not exist (" +
                    Range(model_.buffers.size()) + ")");
    const size_t have = model_.buffers[size_t(view.buffer)].data.size();
    if (view.byteOffset > have || view.byteLength > have - view.byteOffset)
      Fail(key, vname + ": byteOffset " + std::to_string(view.byteOffset) + " + byteLength " +
                    std::to_string(view.byteLength) + " runs past buffers[" +
                    std::to_string(view.buffer) + "] (" + std::to_string(have) + " bytes)");
    Elements e;
    e.bytes = ComponentBytes(acc.componentType) *
              size_t(tinygltf::GetNumComponentsInType(uint32_t(acc.type)));
    e.stride = view.byteStride ? view.byteStride : e.bytes;
    if (e.stride < e.bytes || e.stride > 252)
      Fail(key, vname + ".byteStride: " + std::to_string(view.byteStride) +
                    " (allowed: " + std::to_string(e.bytes) + "..252 for " + name + ", or none)");
    if (acc.byteOffset > view.byteLength || e.bytes > view.byteLength - acc.byteOffset)
      Fail(key, name + ".byteOffset: " + std::to_string(acc.byteOffset) + " runs past " + vname +
                    " (" + std::to_string(view.byteLength) + " bytes)");
    const size_t fits = (view.byteLength - acc.byteOffset - e.bytes) / e.stride + 1;
    if (acc.count > fits)
      Fail(key, name + ": count " + std::to_string(acc.count) + " at stride " +
                    std::to_string(e.stride) + " runs past " + vname + " (allowed: at most " +
                    std::to_string(fits) + ")");
    e.count = acc.count;
    e.data = model_.buffers[size_t(view.buffer)].data.data() + view.byteOffset + acc.byteOffset;
    return e;
  }

  MeshTotals CheckMesh(int m) {
    MeshTotals t;
    const auto& prims = model_.meshes[size_t(m)].primitives;
    for (size_t p = 0; p < prims.size(); ++p) {
      const tinygltf::Primitive& prim = prims[p];
      const std::string key =
          "meshes[" + std::to_string(m) + "].primitives[" + std::to_string(p) + "]";
      if (prim.mode >= TINYGLTF_MODE_POINTS && prim.mode <= TINYGLTF_MODE_LINE_STRIP)
        continue;  // nothing to hit
      if (prim.mode != TINYGLTF_MODE_TRIANGLES && prim.mode != -1)
        Fail(key + ".mode",
             std::to_string(prim.mode) +
                 " is not supported (allowed: 4 triangles; points and lines are skipped)");
      if (prim.material < -1 || prim.material >= int(model_.materials.size()))
        Fail(key + ".material", std::to_string(prim.material) + " does not exist (" +
                                    Range(model_.materials.size()) + ")");
      const auto pos = prim.attributes.find("POSITION");
      if (pos == prim.attributes.end())
        Fail(key + ".attributes", "no POSITION (a triangle primitive needs one)");
      CheckedPrimitive c;
      c.prim = &prim;
      c.key = key;
      c.positions = CheckAccessor(pos->second, key + ".attributes.POSITION", TINYGLTF_TYPE_VEC3,
                                  {TINYGLTF_COMPONENT_TYPE_FLOAT}, "5126, float");
      if (c.positions.count > kMaxVertices)
        Fail(key + ".attributes.POSITION", std::to_string(c.positions.count) +
                                               " vertices (allowed: at most " +
                                               std::to_string(kMaxVertices) + ")");
      for (size_t i = 0; i < c.positions.count; ++i) {
        float v[3];
        std::memcpy(v, c.positions.data + i * c.positions.stride, sizeof v);
        if (!std::isfinite(v[0]) || !std::isfinite(v[1]) || !std::isfinite(v[2]))
          Fail(key + ".attributes.POSITION",
               "vertex " + std::to_string(i) + " is not finite (allowed: finite numbers)");
      }
      const uint64_t n = c.positions.count;
      if (prim.indices >= 0) {
        c.indices = CheckAccessor(
            prim.indices, key + ".indices", TINYGLTF_TYPE_SCALAR,
            {TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT,
             TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT},
            "5121, 5123, 5125, unsigned integers");
        // Every index below the vertex count, so no triangle ever names a vertex that is not there.
        for (size_t i = 0; i < c.indices.count; ++i)
          if (const uint32_t v = Index(c.indices, i); v >= n)
            Fail(key + ".indices", "element " + std::to_string(i) + " is " + std::to_string(v) +
                                       " (allowed: 0.." + std::to_string(n - 1) +
                                       ", below the POSITION count)");
      }
      const uint64_t corners = prim.indices >= 0 ? c.indices.count : n;
      if (corners % 3)
        Fail(key + (prim.indices >= 0 ? ".indices" : ".attributes.POSITION"),
             "count " + std::to_string(corners) +
                 " is not a multiple of 3 (allowed: whole triangles)");
      c.triangles = corners / 3;
      t.triangles = SatAdd(t.triangles, c.triangles);
      t.vertices = SatAdd(t.vertices, n);
      t.primitives.push_back(c);
    }
    return t;
  }

  static uint32_t Index(const Elements& e, size_t i) {
    uint32_t v = 0;
    std::memcpy(&v, e.data + i * e.stride, e.bytes);  // little-endian, as glTF requires
    return v;
  }

  // Checks every node's mesh and children, the node graph (no cycles, at most kMaxNodeDepth
  // levels) and what the scene expands to; returns the root nodes.
  std::vector<int> CheckNodesAndRoots() {
    const size_t n = model_.nodes.size();
    std::vector<bool> is_child(n, false);
    for (size_t i = 0; i < n; ++i) {
      const auto& node = model_.nodes[i];
      if (node.mesh < -1 || node.mesh >= int(model_.meshes.size()))
        Fail("nodes[" + std::to_string(i) + "].mesh",
             std::to_string(node.mesh) + " does not exist (" + Range(model_.meshes.size()) + ")");
      for (size_t k = 0; k < node.children.size(); ++k) {
        const int c = node.children[k];
        if (c < 0 || c >= int(n))
          Fail("nodes[" + std::to_string(i) + "].children[" + std::to_string(k) + "]",
               std::to_string(c) + " does not exist (" + Range(n) + ")");
        is_child[size_t(c)] = true;
      }
    }
    std::vector<int> roots;
    std::string roots_key = "scenes";
    const int scenes = int(model_.scenes.size());
    if (model_.defaultScene >= scenes)
      Fail("scene", std::to_string(model_.defaultScene) + " does not exist (" +
                        Range(model_.scenes.size()) + ")");
    for (int s = 0; s < scenes; ++s) {
      if (model_.defaultScene >= 0 && s != model_.defaultScene) continue;
      const auto& nodes = model_.scenes[size_t(s)].nodes;
      for (size_t k = 0; k < nodes.size(); ++k) {
        if (nodes[k] < 0 || nodes[k] >= int(n))
          Fail("scenes[" + std::to_string(s) + "].nodes[" + std::to_string(k) + "]",
               std::to_string(nodes[k]) + " does not exist (" + Range(n) + ")");
        roots.push_back(nodes[k]);
      }
    }
    if (scenes == 0) {  // no scene: every node without a parent is a root
      roots_key = "nodes";
      for (size_t i = 0; i < n; ++i)
        if (!is_child[i]) roots.push_back(int(i));
    }
    // Every node, so a cycle is found even where no scene reaches it.
    state_.assign(n, 0);
    expansion_.assign(n, {});
    for (size_t i = 0; i < n; ++i) Expand(int(i), 1, "nodes[" + std::to_string(i) + "]");
    Expansion total;
    for (int r : roots) {
      const Expansion& e = expansion_[size_t(r)];
      total.instances = SatAdd(total.instances, e.instances);
      total.triangles = SatAdd(total.triangles, e.triangles);
      total.vertices = SatAdd(total.vertices, e.vertices);
    }
    auto limit = [&](uint64_t have, uint64_t allowed, const char* what) {
      if (have > allowed)
        Fail(roots_key, "the scene expands to " + CountText(have) + " " + what +
                            " (allowed: at most " + std::to_string(allowed) + ")");
    };
    limit(total.instances, kMaxInstances, "node instances");
    limit(total.triangles, kMaxTriangles, "triangles");
    limit(total.vertices, kMaxVertices, "vertices");
    return roots;
  }

  // What node i expands to (memoised); `key` names the reference that led here.
  const Expansion& Expand(int i, int depth, const std::string& key) {
    const size_t u = size_t(i);
    if (state_[u] == 2) return expansion_[u];
    if (state_[u] == 1)
      Fail(key, "node " + std::to_string(i) +
                    " is its own ancestor (allowed: a node tree without cycles)");
    if (depth > kMaxNodeDepth)
      Fail(key, "nodes nested deeper than " + std::to_string(kMaxNodeDepth) +
                    " levels (allowed: at most " + std::to_string(kMaxNodeDepth) + ")");
    state_[u] = 1;
    const auto& node = model_.nodes[u];
    Expansion e;
    e.instances = 1;
    e.height = 1;
    if (node.mesh >= 0)
      e.triangles = meshes_[size_t(node.mesh)].triangles,
      e.vertices = meshes_[size_t(node.mesh)].vertices;
    for (size_t k = 0; k < node.children.size(); ++k) {
      const std::string child_key =
          "nodes[" + std::to_string(i) + "].children[" + std::to_string(k) + "]";
      const Expansion& c = Expand(node.children[k], depth + 1, child_key);
      if (depth + c.height > kMaxNodeDepth)  // a shared subtree, reached here at a greater depth
        Fail(child_key, "nodes nested deeper than " + std::to_string(kMaxNodeDepth) +
                            " levels (allowed: at most " + std::to_string(kMaxNodeDepth) + ")");
      e.instances = SatAdd(e.instances, c.instances);
      e.triangles = SatAdd(e.triangles, c.triangles);
      e.vertices = SatAdd(e.vertices, c.vertices);
      e.height = std::max(e.height, c.height + 1);
    }
    state_[u] = 2;
    expansion_[u] = e;
    return expansion_[u];
  }

  // Nodes, meshes and limits are checked by now: this only composes and copies.
  void Visit(int index, const glm::mat4& parent, SemanticClass cls, std::string material,
             int depth) {
    if (depth > kMaxNodeDepth) FailNode(index, "nested too deeply");  // checked in Expand already
    const tinygltf::Node& node = model_.nodes[size_t(index)];
    const glm::mat4 M = parent * LocalMatrix(node);
    if (node.extras.IsObject()) {
      if (node.extras.Has("class")) {
        const auto& v = node.extras.Get("class");
        const auto c = v.IsString() ? ClassFromName(v.Get<std::string>()) : std::nullopt;
        if (!c || *c == SemanticClass::kNone)
          FailNode(index, "extras.class: '" +
                              (v.IsString() ? v.Get<std::string>() : std::string("?")) +
                              "' is not a class (allowed: " + std::string(AllClassNames()) + ")");
        cls = *c;
      }
      if (node.extras.Has("material")) {
        const auto& v = node.extras.Get("material");
        if (!v.IsString()) FailNode(index, "extras.material: is not a string");
        material = v.Get<std::string>();
      }
    }
    if (node.mesh >= 0)
      for (const auto& prim : meshes_[size_t(node.mesh)].primitives)
        ReadPrimitive(index, node, prim, M, cls, material);
    for (int c : node.children) Visit(c, M, cls, material, depth + 1);
  }

  void ReadPrimitive(int index, const tinygltf::Node& node, const CheckedPrimitive& c,
                     const glm::mat4& M, SemanticClass cls, const std::string& material) {
    ImportedMesh im;
    im.name = node.name.empty() ? "node_" + std::to_string(index) : node.name;
    im.cls = cls;
    im.line_node = index;
    im.material = material;
    if (im.material.empty() && c.prim->material >= 0)
      im.material = model_.materials[size_t(c.prim->material)].name;
    if (im.material.empty()) im.material = default_material_;
    im.mesh.vertices.reserve(c.positions.count);
    for (size_t i = 0; i < c.positions.count; ++i) {
      float v[3];
      std::memcpy(v, c.positions.data + i * c.positions.stride, sizeof v);
      const glm::vec4 w = M * glm::vec4(v[0], v[1], v[2], 1.0f);
      if (!std::isfinite(w.x) || !std::isfinite(w.y) || !std::isfinite(w.z))
        FailNode(index, c.key + " vertex " + std::to_string(i) +
                            " is not finite after the node transforms (allowed: finite positions)");
      im.mesh.vertices.push_back(GltfToWorld(glm::vec3(w)));
    }
    im.mesh.triangles.reserve(c.triangles);
    for (size_t t = 0; t < c.triangles; ++t) {
      const size_t i = 3 * t;
      if (c.indices.count)
        im.mesh.triangles.emplace_back(int(Index(c.indices, i)), int(Index(c.indices, i + 1)),
                                       int(Index(c.indices, i + 2)));
      else
        im.mesh.triangles.emplace_back(int(i), int(i + 1), int(i + 2));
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
  std::vector<MeshTotals> meshes_;
  std::vector<uint8_t> state_;  ///< per node: 0 not expanded, 1 being expanded, 2 done
  std::vector<Expansion> expansion_;
  std::vector<ImportedMesh> out_;
};

}  // namespace

std::vector<ImportedMesh> LoadGltf(const std::string& path, SemanticClass default_class,
                                   const std::string& default_material) {
  return Reader(path, default_class, default_material).Read();
}

std::vector<ImportedMesh> ParseGltf(const std::string& bytes, const std::string& name,
                                    SemanticClass default_class,
                                    const std::string& default_material) {
  Reader reader(name, default_class, default_material);
  reader.ParseBytes(bytes);
  return reader.Import();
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
    m.pbrMetallicRoughness.baseColorFactor = {mat.albedo[0], mat.albedo[1], mat.albedo[2],
                                              1.0 - 0.8 * mat.transparency};
    m.pbrMetallicRoughness.metallicFactor = 0.0;
    m.pbrMetallicRoughness.roughnessFactor = 1.0 - 0.8 * mat.glossiness;
    if (mat.transparency > 0) m.alphaMode = "BLEND";
    m.doubleSided = true;
    model.materials.push_back(m);
  }

  auto add_mesh = [&](const TriangleMesh& mesh, MaterialId material, InstanceId instance,
                      SemanticClass cls) {
    if (mesh.Empty()) return;
    auto align = [&] {
      while (data.size() % 4) data.push_back(0);
    };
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
