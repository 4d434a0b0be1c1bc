#pragma once
// The geometry pass's per-lane bookkeeping for its most common tile, 16 lanes at once in
// AVX-512: a 4x4 tile wholly inside the image whose rays hit only static, opaque surfaces (or
// nothing). The scalar lane loop in geometry_buffer.cpp is the reference: this kernel writes
// the same bytes into every buffer array (the same float operations in the same order, no
// contraction; tests/sensors/static_tile_test.cpp). Any other tile (an image edge, a person,
// glass) is left to the scalar loop.

#include <embree3/rtcore.h>

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>

#include "scenes/material.h"
#include "scenes/scene.h"
#include "sensors/ray_caster.h"

namespace etasim {

/// True when the active ISA path (scenes/isa_path.h) has a kernel: avx512 (ShadeStaticTile)
/// or avx2 (ShadeStaticTileAvx2, sensors/static_tile_avx2.cpp).
bool StaticTileKernelAvailable();

/// Where the tile's results go: the GeometryBuffer's arrays (pixel-indexed).
struct StaticTileOutputs {
  float* gt_depth;
  InstanceId* instance;
  uint8_t* cls;
  MaterialId* gt_material;
  float* normal_C;  ///< xyz per pixel
  float* range;
  float* depth;
  float* cos_incidence;
  MaterialId* material;
  float* sensed_normal_W;  ///< xyz per pixel
  InstanceId* sensed_instance;
  /// Sun preparation (nullptr when the sun is off): n.s and the facing flag per pixel.
  float* n_dot_sun = nullptr;
  uint8_t* facing = nullptr;
};

struct StaticTileInputs {
  const RTCRayHit16* rayhit;           ///< the intersected primary packet
  const int* valid;                    ///< the tile's lane mask (64-byte aligned)
  const float *dir_x, *dir_y, *dir_z;  ///< world ray directions (64-byte aligned)
  const float* dir_z_C;                ///< camera-frame z of the unit rays (depth = t dir_z_C)
  const Eigen::Matrix3f* R_CW;
  RayCaster::StaticTables tables;
  size_t pixel0;  ///< pixel of lane 0 (the tile's top-left)
  int width;      ///< image width (row stride)
  // Sun (used only when outputs.n_dot_sun is set).
  Eigen::Vector3f to_sun{0, 0, 1};
  float sun_min_depth = 0, sun_max_depth = 0;
};

/// The primary packet of a tile, 16 lanes at once: world directions R_WC * cam (the scalar
/// TileDirs::Rotate's sums, in its order) into dir_x/y/z and the packet, tnear 0, tfar
/// infinity, no hit yet. Whole-register stores: Embree reads the packet with 16-wide loads,
/// which narrower stores cannot forward to. Requires StaticTileKernelAvailable().
void FillPrimaryPacket(const Eigen::Matrix3f& R_WC, const float* cam_x, const float* cam_y,
                       const float* cam_z, float* dir_x, float* dir_y, float* dir_z,
                       RTCRayHit16& rayhit);

/// Fills the tile's pixels and returns true, or returns false having written nothing when
/// the tile is not one the kernel handles. `face` and `id` get, per lane, the facing flag and
/// the sensed instance (what PrepareSunTile's block flags need), when the sun is on.
bool ShadeStaticTile(const StaticTileInputs& in, const StaticTileOutputs& out, bool face[16],
                     InstanceId id[16]);

/// The same for the avx2 path: 8 lanes at once, the same bytes (requires AVX2).
bool ShadeStaticTileAvx2(const StaticTileInputs& in, const StaticTileOutputs& out, bool face[16],
                         InstanceId id[16]);

}  // namespace etasim
