// The static-tile kernel (sensors/static_tile_avx512.h) for the avx2 ISA path: the same
// values, computed 8 lanes at once (each half of the tile is two of its rows), in the same
// float operations and order as the AVX-512 kernel and the scalar lane loop (no contraction:
// -ffp-contract=off), then stored lane by lane. tests/sensors/static_tile_test.cpp compares it
// with the scalar loop byte for byte when the avx2 path is active (ETASIM_ISA=avx2, the CI's
// baseline pass).
// Inline helpers return AVX vectors from a file built for baseline x86-64; they are only
// ever inlined into AVX2 code, so the ABI note GCC gives for them does not apply.
#pragma GCC diagnostic ignored "-Wpsabi"
#include <immintrin.h>

#include <cstring>
#include <limits>

#include "sensors/static_tile_avx512.h"

namespace etasim {

#if defined(__x86_64__) && defined(__GNUC__)
#define ETASIM_AVX2 __attribute__((target("avx2")))
namespace {

ETASIM_AVX2 inline __m256 Splat8(float x) {
  return _mm256_set1_ps(x);
}

// Eigen's unrolled 3-term sum: a0 + (a1 + a2) (scenes/rotate3.h).
ETASIM_AVX2 inline __m256 Dot3Eigen8(__m256 ax, __m256 ay, __m256 az, __m256 bx, __m256 by,
                                     __m256 bz) {
  return _mm256_add_ps(_mm256_mul_ps(ax, bx),
                       _mm256_add_ps(_mm256_mul_ps(ay, by), _mm256_mul_ps(az, bz)));
}

// (a0 + a1) + a2, as C++ sums a written-out 3-term expression.
ETASIM_AVX2 inline __m256 Dot3LeftToRight8(__m256 ax, __m256 ay, __m256 az, __m256 bx, __m256 by,
                                           __m256 bz) {
  return _mm256_add_ps(_mm256_add_ps(_mm256_mul_ps(ax, bx), _mm256_mul_ps(ay, by)),
                       _mm256_mul_ps(az, bz));
}

// Masked gathers of 32-bit words (masked-off lanes read nothing and give 0).
ETASIM_AVX2 inline __m256i GatherI(const uint32_t* base, __m256i idx, __m256i mask) {
  return _mm256_mask_i32gather_epi32(_mm256_setzero_si256(), reinterpret_cast<const int*>(base),
                                     idx, mask, 4);
}
ETASIM_AVX2 inline __m256 GatherF(const float* base, __m256i idx, __m256 mask) {
  return _mm256_mask_i32gather_ps(_mm256_setzero_ps(), base, idx, mask, 4);
}
ETASIM_AVX2 inline void StoreI(uint32_t* a, __m256i x) {
  _mm256_store_si256(reinterpret_cast<__m256i*>(a), x);
}

// Per lane of the tile, what the kernel stores.
struct alignas(32) TileValues {
  float z[16], range[16], cos_incidence[16], nds[16];
  float n[3][16], c[3][16];
  uint32_t instance[16], cls[16], material[16], lit[16];
};

// Lanes 8h .. 8h + 7 into v.
ETASIM_AVX2 void Half(const StaticTileInputs& in, int h, TileValues& v) {
  const RTCRayHit16& rh = *in.rayhit;
  const int o8 = 8 * h;
  const __m256i invalid = _mm256_set1_epi32(-1);
  const __m256i geom = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(rh.hit.geomID + o8));
  const __m256i hit = _mm256_xor_si256(_mm256_cmpeq_epi32(geom, invalid), invalid);
  const __m256 hitf = _mm256_castsi256_ps(hit);
  const __m256 zero = _mm256_setzero_ps();
  const __m256 nan = _mm256_set1_ps(std::numeric_limits<float>::quiet_NaN());
  const __m256 sign = _mm256_set1_ps(-0.0f);
  const RayCaster::StaticTables& T = in.tables;
  const __m256i word = GatherI(T.label_words, geom, hit);
  const __m256i mat = GatherI(T.materials, geom, hit);
  const __m256i first = GatherI(T.first, geom, hit);
  const __m256i tri = _mm256_add_epi32(
      first, _mm256_loadu_si256(reinterpret_cast<const __m256i*>(rh.hit.primID + o8)));
  const __m256i at = _mm256_add_epi32(tri, _mm256_add_epi32(tri, tri));  // 3 floats per triangle
  __m256 nx = GatherF(T.normals, at, hitf), ny = GatherF(T.normals + 1, at, hitf),
         nz = GatherF(T.normals + 2, at, hitf);
  const __m256 dx = _mm256_load_ps(in.dir_x + o8), dy = _mm256_load_ps(in.dir_y + o8),
               dz = _mm256_load_ps(in.dir_z + o8);
  const __m256 facing_away = Dot3LeftToRight8(nx, ny, nz, dx, dy, dz);
  // The plane distance (PlaneDistance, sensors/ray_caster.h) with the normal as stored.
  const __m256 vx = GatherF(T.vertex0, at, hitf), vy = GatherF(T.vertex0 + 1, at, hitf),
               vz = GatherF(T.vertex0 + 2, at, hitf);
  const __m256 num =
      Dot3LeftToRight8(nx, ny, nz, _mm256_sub_ps(vx, _mm256_loadu_ps(rh.ray.org_x + o8)),
                       _mm256_sub_ps(vy, _mm256_loadu_ps(rh.ray.org_y + o8)),
                       _mm256_sub_ps(vz, _mm256_loadu_ps(rh.ray.org_z + o8)));
  const __m256 has_plane =
      _mm256_cmp_ps(_mm256_andnot_ps(sign, facing_away), Splat8(1e-20f), _CMP_GT_OQ);
  const __m256 t = _mm256_blendv_ps(_mm256_loadu_ps(rh.ray.tfar + o8),
                                    _mm256_div_ps(num, facing_away), has_plane);
  // Faced towards the camera: (nx dx + ny dy) + nz dz > 0 flips the sign.
  const __m256 flip = _mm256_and_ps(_mm256_cmp_ps(facing_away, zero, _CMP_GT_OQ), sign);
  nx = _mm256_xor_ps(nx, flip), ny = _mm256_xor_ps(ny, flip), nz = _mm256_xor_ps(nz, flip);

  const __m256 z = _mm256_blendv_ps(nan, _mm256_mul_ps(t, _mm256_load_ps(in.dir_z_C + o8)), hitf);
  const Eigen::Matrix3f& R = *in.R_CW;
  const __m256 n[3] = {nx, ny, nz};
  for (int r = 0; r < 3; ++r)
    _mm256_store_ps(
        v.c[r] + o8,
        _mm256_blendv_ps(
            nan, Dot3Eigen8(Splat8(R(r, 0)), Splat8(R(r, 1)), Splat8(R(r, 2)), nx, ny, nz), hitf));
  // std::max(0, -n.d) where hit, 0 elsewhere: MAXPS returns its second operand for a NaN.
  const __m256 ndir = Dot3Eigen8(nx, ny, nz, dx, dy, dz);
  const __m256 cos_incidence = _mm256_and_ps(_mm256_max_ps(_mm256_xor_ps(ndir, sign), zero), hitf);
  const __m256 range = _mm256_and_ps(t, hitf);
  _mm256_store_ps(v.z + o8, z);
  _mm256_store_ps(v.range + o8, range);
  _mm256_store_ps(v.cos_incidence + o8, cos_incidence);
  for (int r = 0; r < 3; ++r) _mm256_store_ps(v.n[r] + o8, n[r]);
  StoreI(v.instance + o8, _mm256_and_si256(word, _mm256_set1_epi32(0xffff)));
  StoreI(v.cls + o8, _mm256_and_si256(_mm256_srli_epi32(word, 16), _mm256_set1_epi32(0xff)));
  StoreI(v.material + o8, mat);
  {  // the sun preparation (stored only when the sun is on)
    const Eigen::Vector3f& s = in.to_sun;
    const __m256 nds = Dot3Eigen8(nx, ny, nz, Splat8(s.x()), Splat8(s.y()), Splat8(s.z()));
    const __m256 lit =
        _mm256_and_ps(_mm256_and_ps(_mm256_cmp_ps(range, zero, _CMP_GT_OQ),
                                    _mm256_cmp_ps(z, Splat8(in.sun_min_depth), _CMP_GE_OQ)),
                      _mm256_and_ps(_mm256_cmp_ps(z, Splat8(in.sun_max_depth), _CMP_LE_OQ),
                                    _mm256_cmp_ps(nds, zero, _CMP_GT_OQ)));
    _mm256_store_ps(v.nds + o8, nds);
    StoreI(v.lit + o8, _mm256_castps_si256(lit));
  }
}

}  // namespace

ETASIM_AVX2 bool ShadeStaticTileAvx2(const StaticTileInputs& in, const StaticTileOutputs& out,
                                     bool face[16], InstanceId id[16]) {
  const RTCRayHit16& rh = *in.rayhit;
  for (int i = 0; i < 16; ++i) {
    if (in.valid[i] != -1) return false;                               // an image edge
    if (rh.hit.instID[0][i] != RTC_INVALID_GEOMETRY_ID) return false;  // a person
    const unsigned g = rh.hit.geomID[i];
    if (g != RTC_INVALID_GEOMETRY_ID && (in.tables.label_words[g] & (1u << 24)))
      return false;  // glass
  }
  TileValues v;
  Half(in, 0, v);
  Half(in, 1, v);
  for (int i = 0; i < 16; ++i) {
    const size_t p = in.pixel0 + size_t(i / 4) * in.width + i % 4;
    out.gt_depth[p] = v.z[i], out.depth[p] = v.z[i];
    out.instance[p] = InstanceId(v.instance[i]), out.sensed_instance[p] = InstanceId(v.instance[i]);
    out.cls[p] = uint8_t(v.cls[i]);
    out.gt_material[p] = MaterialId(v.material[i]), out.material[p] = MaterialId(v.material[i]);
    out.range[p] = v.range[i];
    out.cos_incidence[p] = v.cos_incidence[i];
    for (int k = 0; k < 3; ++k)
      out.normal_C[3 * p + k] = v.c[k][i], out.sensed_normal_W[3 * p + k] = v.n[k][i];
    if (out.n_dot_sun) {
      out.n_dot_sun[p] = v.nds[i];
      out.facing[p] = v.lit[i] ? 1 : 0;
      face[i] = v.lit[i] != 0;
      id[i] = InstanceId(v.instance[i]);
    }
  }
  return true;
}

#else
bool ShadeStaticTileAvx2(const StaticTileInputs&, const StaticTileOutputs&, bool[16],
                         InstanceId[16]) {
  return false;
}
#endif

}  // namespace etasim
