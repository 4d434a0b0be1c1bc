#pragma once
// Surface materials: what the IR sensor, the RGB camera and the sun see of a surface.

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace etasim {

using MaterialId = uint16_t;

/// Procedural visible texture, evaluated in world coordinates (no UVs needed). Texture
/// matters for the RGB camera and, later, for stereo matching: texture-less walls must fail.
struct Texture {
  enum class Pattern { kNone, kChecker, kStripes, kNoise, kTiles, kWood };
  Pattern pattern = Pattern::kNone;
  /** Feature size in metres (checker square, stripe period, noise cell). @pre > 0. */
  double scale = 0.5;
  /** Relative albedo modulation 0..1 (0: flat colour). */
  double contrast = 0.0;
};

struct Material {
  std::string name;
  /** Diffuse reflectance at 830 nm, the Kinect v1 projector band, 0..1. */
  double ir_reflectance = 0.5;
  /** Visible albedo, linear RGB, each 0..1. */
  std::array<double, 3> albedo = {0.5, 0.5, 0.5};
  Texture texture;
  /** Fraction of the reflectance that is specular, 0 (matte) .. 1 (mirror). Glossy surfaces
      return little of the speckle pattern at grazing incidence. */
  double glossiness = 0.0;
  /** 0 opaque .. 1 fully transparent. Above 0.5 the surface is glass: the IR pattern and the
      sun pass through it (the sensor sees what is behind), though it is solid to a walker. */
  double transparency = 0.0;

  bool IsGlass() const { return transparency > 0.5; }
};

/// The materials of `assets/materials.yaml` (or another file), looked up by name.
class MaterialLibrary {
 public:
  /// Loads and validates a materials file; every problem is an InputError with file:line.
  static MaterialLibrary LoadFile(const std::string& path);
  /// The library shipped in assets/materials.yaml.
  static const MaterialLibrary& Default();

  std::optional<MaterialId> Find(const std::string& name) const;
  /// Like Find, but an unknown name is an InputError at (file, line, key) listing the names.
  MaterialId Require(const std::string& name, const std::string& file, int line,
                     const std::string& key) const;
  const Material& at(MaterialId id) const { return materials_.at(id); }
  size_t size() const { return materials_.size(); }
  const std::vector<Material>& all() const { return materials_; }
  /// Adds (or replaces) a material, e.g. for tests; returns its id.
  MaterialId Add(Material m);

 private:
  std::vector<Material> materials_;
};

}  // namespace etasim
