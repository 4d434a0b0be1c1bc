#pragma once
// The built world: static triangle meshes and moving actors, every triangle labelled with its
// instance, semantic class and material. Sensors ray-cast it; trials collide with it.

#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "scenes/floor_profile.h"
#include "scenes/material.h"
#include "scenes/mesh.h"
#include "scenes/scenario.h"
#include "scenes/semantic_class.h"

namespace etasim {

/// Instance id in ground truth; 0 = no surface. Stable for a given scenario.
using InstanceId = uint16_t;

struct InstanceInfo {
  SemanticClass cls = SemanticClass::kNone;
  std::string name;     ///< e.g. "wall_left", "box_3", "person_0".
  bool moving = false;  ///< people and swinging doors.
};

/// A static mesh with its labels.
struct SceneMesh {
  TriangleMesh mesh;  ///< world coordinates.
  InstanceId instance = 0;
  SemanticClass cls = SemanticClass::kNone;
  MaterialId material = 0;
};

/// A rigid part of an actor, in the part's own frame.
struct ActorPart {
  std::string name;
  TriangleMesh mesh;
  MaterialId material = 0;
};

/// Disc a walker must not enter: actor position on the floor and radius.
struct Footprint {
  Eigen::Vector2d center = Eigen::Vector2d::Zero();
  double radius = 0.0;
  double bottom = 0.0, top = 0.0;  ///< m, vertical extent.
};

/// Something that moves: a set of rigid parts whose poses depend on time. Parts are
/// instanced in the ray caster, so moving actors never force a rebuild of static geometry.
class Actor {
 public:
  virtual ~Actor() = default;
  InstanceId instance() const { return instance_; }
  SemanticClass cls() const { return cls_; }
  const std::vector<ActorPart>& parts() const { return parts_; }
  /// X_WP of each part at time t (seconds), in the order of parts().
  virtual void PartPoses(double t, std::vector<Eigen::Isometry3f>& X_WP) const = 0;
  /// Where the actor stands at time t, for collisions and ground-truth positions.
  virtual Footprint FootprintAt(double t) const = 0;

 protected:
  Actor(InstanceId id, SemanticClass cls) : instance_(id), cls_(cls) {}
  InstanceId instance_;
  SemanticClass cls_;
  std::vector<ActorPart> parts_;
};

/// Sun as a directional light.
struct SunLight {
  Eigen::Vector3d to_sun = Eigen::Vector3d::UnitZ();  ///< unit vector towards the sun, world.
  double irradiance = 0.0;                            ///< W/m^2 indoors, normal to the sun.
};

struct Scene {
  std::vector<SceneMesh> static_meshes;
  std::vector<std::unique_ptr<Actor>> actors;
  std::vector<InstanceInfo> instances;  ///< indexed by InstanceId; [0] is "none".
  MaterialLibrary materials;
  SunLight sun;
  double indoor_light = 0.6;
  FloorProfile floor;           ///< walking surface along y (flat 0 when there is no corridor).
  double corridor_width = 0.0;  ///< 0 when there is no corridor.
  double corridor_length = 0.0;

  /// Registers a new instance and returns its id.
  InstanceId AddInstance(SemanticClass cls, std::string name, bool moving = false);
  /// Adds a static mesh under an existing instance.
  void AddMesh(TriangleMesh mesh, InstanceId id, SemanticClass cls, MaterialId material);
  Aabb Bounds() const;
  size_t TriangleCount() const;
};

/// Builds the scene of a validated scenario. Geometry problems found only now (a glTF that
/// does not parse, an unknown material) are InputErrors naming the file and key.
Scene BuildScene(const Scenario& scenario);

}  // namespace etasim
