#include "scenes/material.h"

#include "scenes/asset_paths.h"
#include "scenes/input_error.h"
#include "scenes/yaml_reader.h"

namespace etasim {
namespace {

Texture ReadTexture(YamlMap m) {
  Texture t;
  const std::string p =
      m.Choice("pattern", "none", {"none", "checker", "stripes", "noise", "tiles", "wood"});
  using P = Texture::Pattern;
  t.pattern = p == "checker"   ? P::kChecker
              : p == "stripes" ? P::kStripes
              : p == "noise"   ? P::kNoise
              : p == "tiles"   ? P::kTiles
              : p == "wood"    ? P::kWood
                               : P::kNone;
  t.scale = m.Number("scale", 0.5, {0, 100, true});  // m, the feature size
  t.contrast = m.Number("contrast", 0.0, Range::Between(0, 1));
  m.Finish();
  return t;
}

}  // namespace

MaterialLibrary MaterialLibrary::LoadFile(const std::string& path) {
  YamlMap root = YamlMap::LoadFile(path);
  YamlMap list = root.Map("materials");
  root.Finish();
  MaterialLibrary lib;
  if (!list.node() || list.node().size() == 0) list.Fail("", "no materials defined");
  for (const auto& kv : list.node()) {
    const std::string name = kv.first.Scalar();
    YamlMap m(kv.second, path, "materials." + name);
    if (!kv.second.IsMap()) m.Fail("", "is not a mapping of material properties");
    Material mat;
    mat.name = name;
    mat.ir_reflectance = m.RequiredNumber("ir_reflectance", Range::Between(0, 1));
    mat.albedo = m.RequiredVector<3>("albedo", Range::Between(0, 1));
    mat.texture = ReadTexture(m.Map("texture"));
    mat.glossiness = m.Number("glossiness", 0.0, Range::Between(0, 1));
    mat.transparency = m.Number("transparency", 0.0, Range::Between(0, 1));
    m.Finish();
    lib.Add(std::move(mat));
  }
  return lib;
}

const MaterialLibrary& MaterialLibrary::Default() {
  static const MaterialLibrary lib = LoadFile(AssetPath("materials.yaml"));
  return lib;
}

std::optional<MaterialId> MaterialLibrary::Find(const std::string& name) const {
  for (size_t i = 0; i < materials_.size(); ++i)
    if (materials_[i].name == name) return static_cast<MaterialId>(i);
  return std::nullopt;
}

MaterialId MaterialLibrary::Require(const std::string& name, const std::string& file, int line,
                                    const std::string& key) const {
  if (auto id = Find(name)) return *id;
  std::string names;
  for (const auto& m : materials_) names += (names.empty() ? "" : ", ") + m.name;
  ThrowInputError(file, line, key, "unknown material '" + name + "' (allowed: " + names + ")");
}

MaterialId MaterialLibrary::Add(Material m) {
  if (auto id = Find(m.name)) {
    materials_[*id] = std::move(m);
    return *id;
  }
  materials_.push_back(std::move(m));
  return static_cast<MaterialId>(materials_.size() - 1);
}

}  // namespace etasim
