// Crafted glTF files: each is a mutated copy of a shipped .glb (its JSON chunk or binary
// chunk edited) and must be refused with one line naming the file and the glTF path, before
// anything is read out of bounds (this binary also runs under AddressSanitizer, see
// scripts/asan-tests.sh).
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <string>

#include "scenes/gltf_io.h"
#include "scenes/input_error.h"
#include "test_support.h"

namespace etasim {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// water_cooler.glb: accessors 0 (16 float VEC3) and 1 (72 uint32 indices) in bufferViews 0
// (192 bytes) and 1 (288 bytes at 192) of mesh 0; the same again for mesh 1; nodes 0 and 1.
struct Glb {
  json gltf;
  std::string bin;  ///< the binary chunk's payload
};

uint32_t Word(const std::string& b, size_t at) {
  uint32_t v = 0;
  std::memcpy(&v, b.data() + at, 4);
  return v;
}

Glb ShippedCooler() {
  std::ifstream in(std::string(ETASIM_SOURCE_DIR) + "/assets/models/water_cooler.glb",
                   std::ios::binary);
  const std::string b((std::istreambuf_iterator<char>(in)), {});
  const uint32_t json_len = Word(b, 12);
  const uint32_t bin_len = Word(b, 20 + json_len);
  return {json::parse(b.substr(20, json_len)), b.substr(28 + json_len, bin_len)};
}

void AppendWord(std::string& out, uint32_t v) {
  out.append(reinterpret_cast<const char*>(&v), 4);
}

// Writes `json_text` and `bin` as a .glb (chunks padded to 4 bytes, as the format requires).
void WriteGlb(const std::string& path, std::string json_text, std::string bin) {
  while (json_text.size() % 4) json_text += ' ';
  while (bin.size() % 4) bin += '\0';
  std::string out = "glTF";
  AppendWord(out, 2);
  AppendWord(out, uint32_t(12 + 8 + json_text.size() + 8 + bin.size()));
  AppendWord(out, uint32_t(json_text.size()));
  AppendWord(out, 0x4E4F534A);  // JSON
  out += json_text;
  AppendWord(out, uint32_t(bin.size()));
  AppendWord(out, 0x004E4942);  // BIN
  out += bin;
  std::ofstream(path, std::ios::binary) << out;
}

class GltfHardening : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = test::TempDir("gltf_hardening"); }
  void TearDown() override { fs::remove_all(dir_); }

  // Writes the mutated model as NAME.glb and returns the InputError LoadGltf raises for it.
  std::string ErrorOf(const std::string& name, const Glb& g) {
    file_ = dir_ + "/" + name + ".glb";
    WriteGlb(file_, g.gltf.dump(), g.bin);
    return InputErrorOf([&] { LoadGltf(file_, SemanticClass::kObstacle, "plastic_grey"); });
  }
  // The start every message must have: the file (NAME.glb, or the last one) and the glTF path.
  std::string At(const std::string& name, const std::string& key) const {
    return dir_ + "/" + name + ".glb: " + key + ": ";
  }
  std::string At(const std::string& key) const { return file_ + ": " + key + ": "; }

  std::string dir_, file_;
};

TEST_F(GltfHardening, TheUnmutatedCopyLoads) {
  // The mutations below start from a model that loads: what fails is what was changed.
  const Glb g = ShippedCooler();
  const std::string file = dir_ + "/copy.glb";
  WriteGlb(file, g.gltf.dump(), g.bin);
  size_t triangles = 0;
  for (const auto& m : LoadGltf(file, SemanticClass::kObstacle, "plastic_grey"))
    triangles += m.mesh.triangles.size();
  EXPECT_EQ(triangles, (72u + 1152u) / 3);
}

TEST_F(GltfHardening, AccessorCountPastItsBufferView) {
  Glb g = ShippedCooler();
  g.gltf["accessors"][0]["count"] = 1000000;
  EXPECT_EQ(ErrorOf("count", g),
            At("count", "meshes[0].primitives[0].attributes.POSITION") +
                "accessors[0]: count 1000000 at stride 12 runs past bufferViews[0] "
                "(allowed: at most 16)");
  g = ShippedCooler();
  g.gltf["accessors"][1]["count"] = 75;  // 3 more indices than bufferViews[1] holds
  EXPECT_TRUE(
      Contains(ErrorOf("index_count", g), At("index_count", "meshes[0].primitives[0].indices") +
                                              "accessors[1]: count 75 at stride 4 runs past"));
}

TEST_F(GltfHardening, ByteOffsetsPastTheBuffer) {
  Glb g = ShippedCooler();
  g.gltf["bufferViews"][0]["byteOffset"] = 100000;
  EXPECT_EQ(ErrorOf("view_offset", g),
            At("view_offset", "meshes[0].primitives[0].attributes.POSITION") +
                "bufferViews[0]: byteOffset 100000 + byteLength 192 runs past "
                "buffers[0] (7416 bytes)");
  g = ShippedCooler();
  g.gltf["accessors"][1]["byteOffset"] = 4000;
  EXPECT_EQ(ErrorOf("accessor_offset", g),
            At("accessor_offset", "meshes[0].primitives[0].indices") +
                "accessors[1].byteOffset: 4000 runs past bufferViews[1] (288 bytes)");
  g = ShippedCooler();
  g.gltf["accessors"][0]["byteOffset"] = 8;  // inside the view, but the last vertex then is not
  EXPECT_TRUE(Contains(ErrorOf("accessor_shifted", g),
                       At("accessor_shifted", "meshes[0].primitives[0].attributes.POSITION") +
                           "accessors[0]: count 16 at stride 12 runs past"));
}

TEST_F(GltfHardening, ByteStrideTooLarge) {
  Glb g = ShippedCooler();
  g.gltf["bufferViews"][0]["byteStride"] = 1000;
  const std::string msg = ErrorOf("stride_huge", g);
  // tinygltf refuses strides over 252 itself; either way it is one line naming the file.
  EXPECT_TRUE(Contains(msg, file_ + ": ")) << msg;
  g = ShippedCooler();
  g.gltf["bufferViews"][0]["byteStride"] = 240;  // allowed, but 16 vertices then need 3612 bytes
  EXPECT_EQ(ErrorOf("stride", g),
            At("stride", "meshes[0].primitives[0].attributes.POSITION") +
                "accessors[0]: count 16 at stride 240 runs past bufferViews[0] (allowed: at "
                "most 1)");
  g = ShippedCooler();
  g.gltf["bufferViews"][0]["byteStride"] = 8;  // less than one float VEC3
  EXPECT_EQ(ErrorOf("stride_small", g),
            At("stride_small", "meshes[0].primitives[0].attributes.POSITION") +
                "bufferViews[0].byteStride: 8 (allowed: 12..252 for accessors[0], or none)");
}

TEST_F(GltfHardening, IndicesBeyondTheVertexCount) {
  for (const uint32_t bad : {0x80000000u, 0xFFFFFFFFu, 16u}) {
    Glb g = ShippedCooler();
    std::memcpy(g.bin.data() + 192 + 5 * 4, &bad, 4);  // element 5 of accessors[1]
    EXPECT_EQ(ErrorOf("index", g), At("index", "meshes[0].primitives[0].indices") +
                                       "element 5 is " + std::to_string(bad) +
                                       " (allowed: 0..15, below the POSITION count)");
  }
}

TEST_F(GltfHardening, WrongComponentTypesAndTypes) {
  Glb g = ShippedCooler();
  g.gltf["accessors"][0]["componentType"] = 5123;  // unsigned short positions
  EXPECT_EQ(ErrorOf("pos_type", g), At("pos_type", "meshes[0].primitives[0].attributes.POSITION") +
                                        "accessors[0]: componentType 5123 (allowed: 5126, float)");
  g = ShippedCooler();
  g.gltf["accessors"][1]["componentType"] = 5126;  // float indices
  EXPECT_EQ(ErrorOf("idx_type", g),
            At("idx_type", "meshes[0].primitives[0].indices") +
                "accessors[1]: componentType 5126 (allowed: 5121, 5123, 5125, unsigned "
                "integers)");
  g = ShippedCooler();
  g.gltf["accessors"][0]["type"] = "VEC2";
  EXPECT_EQ(ErrorOf("vec2", g), At("vec2", "meshes[0].primitives[0].attributes.POSITION") +
                                    "accessors[0]: type VEC2 (allowed: VEC3)");
  g = ShippedCooler();
  g.gltf["accessors"][1]["normalized"] = true;
  EXPECT_EQ(ErrorOf("normalized", g), At("normalized", "meshes[0].primitives[0].indices") +
                                          "accessors[1]: normalized (allowed: false)");
  g = ShippedCooler();
  g.gltf["meshes"][0]["primitives"][0]["indices"] = 9;
  // tinygltf checks this reference itself (without the glTF path; the file and one line still).
  EXPECT_EQ(ErrorOf("no_accessor", g),
            dir_ + "/no_accessor.glb: broken glTF: primitive indices accessor out of bounds");
  g = ShippedCooler();
  g.gltf["accessors"][1]["count"] = 71;
  EXPECT_EQ(ErrorOf("not_triangles", g),
            At("not_triangles", "meshes[0].primitives[0].indices") +
                "count 71 is not a multiple of 3 (allowed: whole triangles)");
}

TEST_F(GltfHardening, NodeReferencesOutOfRange) {
  Glb g = ShippedCooler();
  g.gltf["nodes"][0]["children"] = {1, 7};
  EXPECT_EQ(ErrorOf("child", g),
            At("child", "nodes[0].children[1]") + "7 does not exist (allowed 0..1)");
  g = ShippedCooler();
  g.gltf["nodes"][1]["mesh"] = 2;
  EXPECT_EQ(ErrorOf("mesh", g), At("mesh", "nodes[1].mesh") + "2 does not exist (allowed 0..1)");
  g = ShippedCooler();
  g.gltf["scenes"][0]["nodes"] = {0, 5};
  EXPECT_EQ(ErrorOf("root", g),
            At("root", "scenes[0].nodes[1]") + "5 does not exist (allowed 0..1)");
}

TEST_F(GltfHardening, NodeCycle) {
  Glb g = ShippedCooler();
  g.gltf["nodes"][0]["children"] = json::array({1});
  g.gltf["nodes"][1]["children"] = json::array({0});
  EXPECT_EQ(ErrorOf("cycle", g),
            At("cycle", "nodes[1].children[0]") +
                "node 0 is its own ancestor (allowed: a node tree without cycles)");
}

TEST_F(GltfHardening, NodeChainDeeperThanTheLimit) {
  Glb g = ShippedCooler();
  for (int i = 2; i < 100; ++i) g.gltf["nodes"].push_back({{"children", json::array({i + 1})}});
  g.gltf["nodes"].push_back({{"mesh", 0}});
  g.gltf["scenes"][0]["nodes"] = json::array({2});
  EXPECT_TRUE(
      Contains(ErrorOf("chain", g), ": nodes nested deeper than 64 levels (allowed: at most 64)"));
}

TEST_F(GltfHardening, SharedNodesThatExpandTo2To30InstancesAreRefusedUpFront) {
  // 30 levels of a node that holds the next one twice: 2^31 - 1 instances of 30 nodes.
  Glb g = ShippedCooler();
  for (int i = 2; i < 32; ++i) g.gltf["nodes"].push_back({{"children", {i + 1, i + 1}}});
  g.gltf["nodes"].push_back({{"mesh", 0}});
  g.gltf["scenes"][0]["nodes"] = json::array({2});
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_EQ(ErrorOf("dag", g),
            At("dag", "scenes") +
                "the scene expands to 2147483647 node instances (allowed: at most 1000000)");
  EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(2));
  // Few instances but many triangles: 2^15 copies of mesh 1's 384 triangles.
  g = ShippedCooler();
  for (int i = 2; i < 17; ++i) g.gltf["nodes"].push_back({{"children", {i + 1, i + 1}}});
  g.gltf["nodes"].push_back({{"mesh", 1}});
  for (int k = 0; k < 6; ++k) g.gltf["nodes"][2]["children"].push_back(3);  // x 4
  g.gltf["scenes"][0]["nodes"] = json::array({2});
  EXPECT_EQ(ErrorOf("dag_triangles", g),
            At("dag_triangles", "scenes") +
                "the scene expands to 50331648 triangles (allowed: at most 20000000)");
}

// The model with node 0's extras replaced by arrays nested `depth` deep (as text: building it
// as a json value would recurse as deep in the test itself).
std::string DeepExtras(int depth) {
  Glb g = ShippedCooler();
  g.gltf["nodes"][0]["extras"] = {{"deep", "@@"}};
  std::string text = g.gltf.dump();
  text.replace(text.find("\"@@\""), 4,
               std::string(size_t(depth), '[') + std::string(size_t(depth), ']'));
  return text;
}

TEST_F(GltfHardening, ExtrasNested100000DeepAreRefusedBeforeParsing) {
  file_ = dir_ + "/deep.glb";
  WriteGlb(file_, DeepExtras(100000), ShippedCooler().bin);
  EXPECT_EQ(InputErrorOf([&] { LoadGltf(file_, SemanticClass::kObstacle, "x"); }),
            At("nodes[0].extras.deep[0][0]...") +
                "JSON nested deeper than 64 levels (allowed: at most 64)");
  // A text .gltf the same.
  file_ = dir_ + "/deep.gltf";
  std::ofstream(file_) << R"({"asset": {"version": "2.0"}, "nodes": [{"extras": {"a": )"
                       << std::string(20000, '[') << std::string(20000, ']') << "}}]}";
  EXPECT_TRUE(Contains(InputErrorOf([&] { LoadGltf(file_, SemanticClass::kObstacle, "x"); }),
                       file_ + ": nodes[0].extras.a[0][0]...: JSON nested deeper"));
  // Nesting within the limit still loads (brackets in strings do not count).
  Glb g = ShippedCooler();
  g.gltf["nodes"][0]["extras"]["note"] = std::string(100, '[');
  file_ = dir_ + "/ok.glb";
  std::string text = g.gltf.dump();
  WriteGlb(file_,
           text.replace(text.find("\"note\""), 6, "\"nested\": [[[[[[[[[[]]]]]]]]]], \"note\""),
           g.bin);
  EXPECT_FALSE(LoadGltf(file_, SemanticClass::kObstacle, "x").empty());
}

TEST_F(GltfHardening, TheCliExitsTwoWithOneLine) {
  Glb g = ShippedCooler();
  const uint32_t bad = 0x80000000u;
  std::memcpy(g.bin.data() + 192, &bad, 4);
  WriteGlb(dir_ + "/bad.glb", g.gltf.dump(), g.bin);
  std::ofstream(dir_ + "/s.yaml") << "world:\n  obstacles:\n    - {mesh: bad.glb, at: [0, 3]}\n";
  std::string out;
  EXPECT_EQ(test::RunEtasim("scene info " + dir_ + "/s.yaml", &out), 2) << out;
  EXPECT_TRUE(
      Contains(out, dir_ + "/bad.glb: meshes[0].primitives[0].indices: element 0 is 2147483648"));
  EXPECT_EQ(std::count(out.begin(), out.end(), '\n'), 1) << out;
}

}  // namespace
}  // namespace etasim
