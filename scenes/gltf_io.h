#pragma once
// glTF 2.0 import and export (tinygltf). glTF is +y up; the world is +z up: import maps
// glTF (x, y, z) to world (x, -z, y), export maps back, so a model that stands upright in a
// glTF viewer stands upright in etasim.

#include <string>
#include <vector>

#include "scenes/mesh.h"
#include "scenes/scene.h"
#include "scenes/semantic_class.h"

namespace etasim {

/// One mesh primitive of a glTF file, in world axes, with its labels.
struct ImportedMesh {
  std::string name;  ///< node name (or "node_<i>").
  TriangleMesh mesh;
  SemanticClass cls;     ///< from the nearest `extras.class` up the node tree, else the default.
  std::string material;  ///< `extras.material`, else the glTF material's name, else the default.
  int line_node = -1;    ///< node index, for messages.
};

/// Reads every triangle primitive of the default scene (all scenes if none is marked), with
/// node transforms composed. Broken files, unknown `extras.class` values and unsupported
/// primitives are InputErrors naming the file and node.
std::vector<ImportedMesh> LoadGltf(const std::string& path, SemanticClass default_class,
                                   const std::string& default_material);

/// The same for a file's bytes in memory; `name` stands for its path in messages, and its
/// extension (.glb or not) says which form it is. External buffers resolve beside `name`.
std::vector<ImportedMesh> ParseGltf(const std::string& bytes, const std::string& name,
                                    SemanticClass default_class,
                                    const std::string& default_material);

/// Writes the scene at time t as binary glTF (.glb) or text glTF (.gltf, buffers embedded):
/// one node per mesh, named after its instance, with `extras` {class, material, instance,
/// moving}; base colours
/// from the visible albedo. Written to a temporary file and renamed.
void ExportGltf(const Scene& scene, double t, const std::string& path);

}  // namespace etasim
