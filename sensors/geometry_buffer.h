#pragma once
// The clean, noise-free result of casting one camera's rays: per pixel, the first surface
// (ground truth), the surface the IR pattern lands on (through glass), whether the projector
// sees that point (shadow), and the sunlight on it. Sensor models turn this into observations.

#include <Eigen/Geometry>
#include <cstdint>
#include <limits>
#include <vector>

#include "scenes/scene.h"
#include "sensors/camera_rays.h"
#include "sensors/pinhole.h"
#include "sensors/ray_caster.h"
#include "sensors/sensor_frame.h"

namespace etasim {

struct GeometryPassOptions {
  /** Projector position in camera frame C, m. Kinect v1: 7.5 cm along +x (Khoshelham &
      Elberink 2012), which puts shadows on the left of objects in the image. */
  Eigen::Vector3d projector_C{0.075, 0.0, 0.0};
  /** How projector shadows are found. kRays casts an Embree occlusion ray from every hit to
      the projector (the reference). kEpipolar finds the same shadows in image space: with the
      projector displaced along +x only, a point is in shadow iff a surface further right on
      its image row projects to a smaller projector column (u - f b / z), an O(N) scan per
      row that agrees with the rays (tests/sensors/projector_shadow_test.cpp) at a fraction
      of their cost. It misses only occluders the camera itself cannot see. */
  enum class Shadows { kNone, kRays, kEpipolar };
  Shadows shadows = Shadows::kEpipolar;
  bool sunlight = true;  ///< cast sun shadow rays (only when the scene's sun is on).
  /** Primary packets query the people only where the image rectangle of their box
      (RayCaster::people_bounds) overlaps the tile; false queries them everywhere (the
      reference: the same buffer, tests/sensors/people_culling_test.cpp). */
  bool cull_people = true;
  /** Tiles wholly inside the image that hit only static opaque surfaces are filled 16 lanes
      at once (sensors/static_tile_avx512.h) where the CPU has AVX-512; false runs the scalar
      lane loop everywhere (the reference: the same bytes, tests/sensors/static_tile_test.cpp). */
  bool simd_tiles = true;
  /** Sun visibility is sampled per 4x4 block, refined to 2x2 blocks and then to pixels
      wherever a block or its neighbours disagree or change surface; false casts one ray per
      pixel (the reference). Shadows thinner than the sampling step can be missed. */
  bool adaptive_sun = true;
  /** Sun rays are cast only for surfaces whose depth lies in this range, m. A device that
      decodes depth only inside its range needs no sun visibility beyond it (the Kinect sets
      its range when it renders no IR image); the default casts everywhere. */
  float sun_min_depth = 0.0f, sun_max_depth = std::numeric_limits<float>::infinity();
};

struct GeometryBuffer {
  int width = 0, height = 0;
  // First surface, for ground truth.
  std::vector<float> gt_depth;  ///< z in C, NaN = none
  std::vector<InstanceId> instance;
  std::vector<uint8_t> cls;
  std::vector<MaterialId> gt_material;
  std::vector<Eigen::Vector3f>
      normal_C;  ///< faced towards the camera; NaN where none (as GroundTruth)
  // Surface the IR pattern lands on (the first non-glass one); range 0 where there is none.
  std::vector<float> range;  ///< m along the ray
  std::vector<float> depth;  ///< z in C, NaN where nothing
  std::vector<float> cos_incidence;
  std::vector<MaterialId> material;
  std::vector<uint8_t> shadowed;  ///< 1 when the projector cannot light the point
  std::vector<float> sun;         ///< W/m^2 of sun on the surface (E cos theta), 0 in shade
  std::vector<Eigen::Vector3f> sensed_normal_W;  ///< faced towards the camera
  std::vector<InstanceId> sensed_instance;

  size_t size() const { return static_cast<size_t>(width) * height; }
  /// Sizes the arrays (contents are overwritten by every pass, so nothing is cleared).
  void Resize(int w, int h);
  /// Transparency of the glass in front of the sensed surface at p (0 when none).
  float Transmission(const MaterialLibrary& m, size_t p) const {
    const Material& first = m.at(gt_material[p]);
    return first.IsGlass() ? static_cast<float>(first.transparency) : 1.0f;
  }
};

/// The first-surface images of `g` (depth, instance, class, normal) into `gt`, as copies.
void CopyTruth(const GeometryBuffer& g, GroundTruth& gt);

/// Casts the camera at X_WC (primary rays in 4x4 packets, then projector and sun rays for the
/// hits). Rows of tiles run in parallel with TBB; the result does not depend on the threads.
void RunGeometryPass(const RayCaster& caster, const CameraRays& rays, const Eigen::Isometry3d& X_WC,
                     const GeometryPassOptions& options, GeometryBuffer& out);

/// Reference cost for benchmarks: the same primary rays and one Embree occlusion ray per hit
/// towards the projector, nothing else; depth of the lit hits (NaN elsewhere).
void RunRawCast(const RayCaster& caster, const CameraRays& rays, const Eigen::Isometry3d& X_WC,
                const Eigen::Vector3d& projector_C, std::vector<float>& depth_out);

}  // namespace etasim
