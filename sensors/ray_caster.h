#pragma once
// Ray casting of a Scene with Embree 3. SceneGeometry holds what never changes (the static
// meshes in one BVH, each actor part in its own); a RayCaster instances the actor parts into a
// small scene of its own and moves them with SetTime(), so people walk without any rebuild of
// the static BVH. A query runs against the static BVH directly, then against the people with
// the static answer as its bound: an instance of the static scene in a top-level scene cost
// 30 % more per primary packet (measured on the default corridor). RayCasters are cheap: one
// per thread or walker shares one SceneGeometry.

#include <embree3/rtcore.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <vector>

#include "scenes/rotate3.h"
#include "scenes/scene.h"
#include "sensors/embree_device.h"

namespace etasim {

/// Ray masks: glass is its own class so the IR pattern and sun rays can pass it.
enum RayMask : unsigned { kMaskOpaque = 1u, kMaskGlass = 2u, kMaskAll = 0xffffffffu };

/// Distance along d from o to the plane through v0 with unit normal n: n.(v0 - o) / n.d, each
/// dot product summed left to right (the static-tile kernel, sensors/static_tile_avx512.cpp,
/// evaluates the same expression 16 lanes at once). `fallback` where the ray runs along the
/// plane (Embree hit an edge; the plane gives no distance). Embree's own hit distance is not
/// used: its kernels round it differently per ISA (AVX-512 and AVX2 disagreed in the last bit
/// on 9 % of a default frame's pixels, measured), and etasim gives the same bytes on every CPU.
inline float PlaneDistance(const Eigen::Vector3f& n, const Eigen::Vector3f& v0,
                           const Eigen::Vector3f& o, const Eigen::Vector3f& d, float fallback) {
  const float nd = n.x() * d.x() + n.y() * d.y() + n.z() * d.z();
  const float num = n.x() * (v0.x() - o.x()) + n.y() * (v0.y() - o.y()) + n.z() * (v0.z() - o.z());
  return std::abs(nd) > 1e-20f ? num / nd : fallback;
}

/// What a ray hit, with labels; `hit` false when it escaped.
struct HitRecord {
  bool hit = false;
  float t = 0.0f;                     ///< distance along the (unit) ray direction, m.
  Eigen::Vector3f normal_W{0, 0, 1};  ///< unit geometric normal, world frame, not yet faced.
  InstanceId instance = 0;
  SemanticClass cls = SemanticClass::kNone;
  MaterialId material = 0;
};

class SceneGeometry {
 public:
  /// Builds the BVHs. Embree uses `threads` build threads (0 = all).
  explicit SceneGeometry(std::shared_ptr<const Scene> scene, int threads = 0);
  ~SceneGeometry();

  const Scene& scene() const { return *scene_; }
  const EmbreeDevice& device() const { return *device_; }

 private:
  friend class RayCaster;
  struct Label {
    InstanceId instance;
    SemanticClass cls;
    MaterialId material;
  };
  struct Part {
    size_t actor, part;
    RTCScene scene;
    Label label;
    std::vector<Eigen::Vector3f> normals;  ///< unit normal of each triangle, part frame
    std::vector<Eigen::Vector3f> vertex0;  ///< first vertex of each triangle, part frame
  };
  std::shared_ptr<const Scene> scene_;
  std::unique_ptr<EmbreeDevice> device_;
  ScenePtr static_scene_;
  std::vector<Label> static_labels_;  ///< by geomID in the static scene
  /// Unit normal of every static triangle, at static_first_[geomID] + primID: a table lookup
  /// is cheaper than normalising Embree's Ng for every ray, and one flat table is one load
  /// less per ray than a table per mesh.
  std::vector<Eigen::Vector3f> static_normals_;
  std::vector<uint32_t> static_first_;
  /// First vertex of every static triangle, indexed as static_normals_: with the normal, the
  /// triangle's plane, from which every reported hit distance is computed (PlaneDistance).
  std::vector<Eigen::Vector3f> static_vertex0_;
  /// The same labels as 32-bit words, for 16-wide gathers (sensors/static_tile_avx512.h):
  /// instance | cls << 16 | glass << 24, and the material, by geomID.
  std::vector<uint32_t> static_label_words_, static_material_words_;
  std::vector<ScenePtr> part_scenes_;
  std::vector<Part> parts_;
};

class RayCaster {
 public:
  explicit RayCaster(std::shared_ptr<const SceneGeometry> geometry);
  ~RayCaster();
  RayCaster(const RayCaster&) = delete;
  RayCaster& operator=(const RayCaster&) = delete;

  /// Poses every actor part at time t (s) and recommits the top-level scene only.
  void SetTime(double t);
  double time() const { return time_; }
  /// World box around every actor part at the current time, widened by 1 cm so that a ray
  /// outside it cannot hit a person whatever the rounding; empty when the scene has no actors.
  const Eigen::AlignedBox3f& people_bounds() const { return people_bounds_; }
  const Scene& scene() const { return geometry_->scene(); }

  /// The static meshes' label and normal tables as flat arrays, for 16-wide gathers: by
  /// geomID, `label_words` = instance | cls << 16 | glass << 24, `materials` = material and
  /// `first` = index of the mesh's first triangle in `normals` and `vertex0` (x, y, z per
  /// triangle: its unit normal and first vertex).
  struct StaticTables {
    const uint32_t* label_words;
    const uint32_t* materials;
    const uint32_t* first;
    const float* normals;
    const float* vertex0;
  };
  StaticTables static_tables() const {
    return {geometry_->static_label_words_.data(), geometry_->static_material_words_.data(),
            static_first_, static_normals_->data(), static_vertex0_->data()};
  }

  /// Raw 16-wide packets (64-byte aligned), for hot loops. `valid[i]` = -1 active, 0 not;
  /// every lane written, active or not (sensors/ray_packet.h). tfar is Embree's distance:
  /// Decode() reports the plane distance (PlaneDistance), the same on every ISA path.
  /// `may_hit_people` false skips the people: only for packets the caller knows to miss
  /// people_bounds() (the answer is then the same; the people query cost a sixth of a primary
  /// frame even where no person was in view).
  void Intersect16(const int* valid, RTCRayHit16& rayhit, bool may_hit_people = true) const;
  void Occluded16(const int* valid, RTCRay16& ray) const;
  /// Whether 16-wide queries are traced as two 8-wide packets (off by default: see Trace);
  /// `etasim bench render` times both.
  bool split_into_8() const { return split8_; }
  void set_split_into_8(bool on) { split8_ = on; }
  /// Labels and world normal of lane `i` of an intersected packet (inline: hot path).
  HitRecord Decode(const RTCRayHit16& rh, int i) const {
    if (rh.hit.geomID[i] == RTC_INVALID_GEOMETRY_ID) return {};
    const Eigen::Vector3f* v0 = nullptr;
    HitRecord h = Label(rh.hit.instID[0][i], rh.hit.geomID[i], rh.hit.primID[i], &v0);
    const Eigen::Vector3f o(rh.ray.org_x[i], rh.ray.org_y[i], rh.ray.org_z[i]);
    const Eigen::Vector3f d(rh.ray.dir_x[i], rh.ray.dir_y[i], rh.ray.dir_z[i]);
    h.t = v0 ? PlaneDistance(h.normal_W, *v0, o, d, rh.ray.tfar[i]) : rh.ray.tfar[i];
    return h;
  }

  /// Single rays (direction need not be unit; t is then in units of |dir|).
  HitRecord Cast(const Eigen::Vector3f& origin, const Eigen::Vector3f& dir, float tnear, float tfar,
                 unsigned mask = kMaskAll) const;
  bool Occluded(const Eigen::Vector3f& origin, const Eigen::Vector3f& dir, float tnear, float tfar,
                unsigned mask = kMaskAll) const;

 private:
  // Labels and world normal of a hit; *v0 = the triangle's first vertex in the world (nullptr
  // for an unknown instance).
  HitRecord Label(unsigned inst, unsigned geom, unsigned prim, const Eigen::Vector3f** v0) const {
    HitRecord h;
    h.hit = true;
    const SceneGeometry::Label* l = nullptr;
    if (inst == RTC_INVALID_GEOMETRY_ID) {  // static meshes are not instanced
      l = &static_labels_[geom];
      const size_t k = static_first_[geom] + prim;
      h.normal_W = static_normals_[k];
      *v0 = &static_vertex0_[k];
    } else if (inst < part_of_instance_.size() && part_of_instance_[inst] >= 0) {
      // Part normals live in the part's frame: SetTime() rotated them into the world.
      const int part = part_of_instance_[inst];
      l = &geometry_->parts_[part].label;
      h.normal_W = part_normals_W_[part][prim];
      *v0 = &part_vertex0_W_[part][prim];
    }
    if (l) h.instance = l->instance, h.cls = l->cls, h.material = l->material;
    return h;
  }

  // One 16-wide query of `scene`: rtcIntersect16/rtcOccluded16, or, with split8_, two 8-wide
  // ones copied out of and back into the 16-wide packet. A bare Embree loop in native 8-wide
  // packets was 13 % faster than in 16-wide ones on an AVX2 EPYC (issue 11), but with the
  // copies the split is slower: on the avx2 path of this project's AVX-512 machine the QVGA
  // primary pass took 3.61-3.72 ms split, 3.38-3.46 ms in 16-wide calls (bench render --qvga,
  // 3 interleaved runs). Same hits either way.
  void Trace(const int* valid, RTCScene scene, RTCIntersectContext* ctx, RTCRayHit16& rh) const;
  void Trace(const int* valid, RTCScene scene, RTCIntersectContext* ctx, RTCRay16& r) const;

  std::shared_ptr<const SceneGeometry> geometry_;
  bool split8_ = false;
  // The geometry's static tables, cached: Label() runs for every ray.
  const SceneGeometry::Label* static_labels_ = nullptr;
  const Eigen::Vector3f* static_normals_ = nullptr;
  const uint32_t* static_first_ = nullptr;
  const Eigen::Vector3f* static_vertex0_ = nullptr;
  RTCScene static_ = nullptr;                ///< the geometry's static BVH
  ScenePtr people_;                          ///< instances of the actor parts, posed by SetTime()
  std::vector<unsigned> part_instance_ids_;  ///< geomID of each part in people_
  std::vector<int> part_of_instance_;        ///< geomID in people_ -> part index
  std::vector<Eigen::Matrix3f> part_rotation_;  ///< current rotation of each part, for normals
  /// Each part's triangle planes in the world at the current time: normal and first vertex.
  std::vector<std::vector<Eigen::Vector3f>> part_normals_W_, part_vertex0_W_;
  std::vector<GeometryPtr> instances_;
  Eigen::AlignedBox3f people_bounds_;  ///< empty until SetTime() poses someone
  double time_ = -1.0;
};

}  // namespace etasim
