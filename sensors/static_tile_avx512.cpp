#include "sensors/static_tile_avx512.h"

// GCC 12's AVX-512 headers start some intrinsics from _mm512_undefined_*(), which its own
// -Wmaybe-uninitialized then reports inside them (a known false positive of those headers).
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <immintrin.h>

#include <cstring>
#include <limits>

#include "scenes/isa_path.h"

namespace etasim {

#if defined(__x86_64__) && defined(__GNUC__)
// A kernel runs on the avx512 and avx2 paths (scenes/isa_path.h); on the sse2 path every
// tile goes to the scalar loop.
bool StaticTileKernelAvailable() {
  return ActiveIsa() >= IsaPath::kAvx2;
}

// The kernel alone is compiled for AVX-512 (a target attribute, not a file flag: the rest of
// etasim, and the Eigen it shares with Debian's PCL, stay at the baseline ISA). No FMA is
// enabled, so every product and sum rounds as in the scalar loop.
#define ETASIM_AVX512 __attribute__((target("avx512f,avx512bw,avx512dq,avx512vl")))
namespace {

// Lane i of a tile is pixel (i % 4, i / 4) of the tile: row r holds lanes 4r .. 4r + 3.
ETASIM_AVX512 inline void StoreRows(float* a, size_t p0, int w, __m512 v) {
  _mm_storeu_ps(a + p0, _mm512_castps512_ps128(v));
  _mm_storeu_ps(a + p0 + w, _mm512_extractf32x4_ps(v, 1));
  _mm_storeu_ps(a + p0 + 2 * size_t(w), _mm512_extractf32x4_ps(v, 2));
  _mm_storeu_ps(a + p0 + 3 * size_t(w), _mm512_extractf32x4_ps(v, 3));
}

ETASIM_AVX512 inline void StoreRows(uint16_t* a, size_t p0, int w, __m512i v) {
  const __m256i h = _mm512_cvtepi32_epi16(v);
  const __m128i lo = _mm256_castsi256_si128(h), hi = _mm256_extracti128_si256(h, 1);
  _mm_storel_epi64(reinterpret_cast<__m128i*>(a + p0), lo);
  _mm_storel_epi64(reinterpret_cast<__m128i*>(a + p0 + w), _mm_unpackhi_epi64(lo, lo));
  _mm_storel_epi64(reinterpret_cast<__m128i*>(a + p0 + 2 * size_t(w)), hi);
  _mm_storel_epi64(reinterpret_cast<__m128i*>(a + p0 + 3 * size_t(w)), _mm_unpackhi_epi64(hi, hi));
}

ETASIM_AVX512 inline void StoreRows(uint8_t* a, size_t p0, int w, __m128i bytes) {
  alignas(16) uint8_t b[16];
  _mm_store_si128(reinterpret_cast<__m128i*>(b), bytes);
  for (int r = 0; r < 4; ++r) std::memcpy(a + p0 + size_t(r) * w, b + 4 * r, 4);
}

// xyz of lanes 4r .. 4r + 3 interleaved: 12 floats per row.
ETASIM_AVX512 inline void StoreRowsXyz(float* a, size_t p0, int w, __m512 x, __m512 y, __m512 z) {
  const __m512i xy = _mm512_setr_epi32(0, 16, 0, 1, 17, 0, 2, 18, 0, 3, 19, 0, 0, 0, 0, 0);
  const __m512i zz = _mm512_setr_epi32(0, 0, 0, 0, 0, 1, 0, 0, 2, 0, 0, 3, 0, 0, 0, 0);
  for (int r = 0; r < 4; ++r) {
    const __m512i shift = _mm512_set1_epi32(4 * r);
    __m512 v = _mm512_permutex2var_ps(x, _mm512_add_epi32(xy, shift), y);
    v = _mm512_mask_permutexvar_ps(v, 0x0924, _mm512_add_epi32(zz, shift), z);
    _mm512_mask_storeu_ps(a + 3 * (p0 + size_t(r) * w), 0x0fff, v);
  }
}

// Eigen's unrolled 3-term sum halves the row: a0 + (a1 + a2) (scenes/rotate3.h).
ETASIM_AVX512 inline __m512 Dot3Eigen(__m512 ax, __m512 ay, __m512 az, __m512 bx, __m512 by,
                                      __m512 bz) {
  return _mm512_add_ps(_mm512_mul_ps(ax, bx),
                       _mm512_add_ps(_mm512_mul_ps(ay, by), _mm512_mul_ps(az, bz)));
}

// (a0 + a1) + a2, as C++ sums a written-out 3-term expression (TileDirs::Rotate, the flip test).
ETASIM_AVX512 inline __m512 Dot3LeftToRight(__m512 ax, __m512 ay, __m512 az, __m512 bx, __m512 by,
                                            __m512 bz) {
  return _mm512_add_ps(_mm512_add_ps(_mm512_mul_ps(ax, bx), _mm512_mul_ps(ay, by)),
                       _mm512_mul_ps(az, bz));
}

ETASIM_AVX512 inline __m512 Splat(float x) {
  return _mm512_set1_ps(x);
}

}  // namespace

ETASIM_AVX512 void FillPrimaryPacket(const Eigen::Matrix3f& R, const float* cam_x,
                                     const float* cam_y, const float* cam_z, float* dir_x,
                                     float* dir_y, float* dir_z, RTCRayHit16& rh) {
  const __m512 cx = _mm512_load_ps(cam_x), cy = _mm512_load_ps(cam_y), cz = _mm512_load_ps(cam_z);
  const __m512 x = Dot3LeftToRight(Splat(R(0, 0)), Splat(R(0, 1)), Splat(R(0, 2)), cx, cy, cz);
  const __m512 y = Dot3LeftToRight(Splat(R(1, 0)), Splat(R(1, 1)), Splat(R(1, 2)), cx, cy, cz);
  const __m512 z = Dot3LeftToRight(Splat(R(2, 0)), Splat(R(2, 1)), Splat(R(2, 2)), cx, cy, cz);
  _mm512_store_ps(dir_x, x), _mm512_store_ps(dir_y, y), _mm512_store_ps(dir_z, z);
  _mm512_store_ps(rh.ray.dir_x, x), _mm512_store_ps(rh.ray.dir_y, y),
      _mm512_store_ps(rh.ray.dir_z, z);
  _mm512_store_ps(rh.ray.tnear, _mm512_setzero_ps());
  _mm512_store_ps(rh.ray.tfar, _mm512_set1_ps(std::numeric_limits<float>::infinity()));
  _mm512_store_si512(rh.hit.geomID, _mm512_set1_epi32(-1));
  _mm512_store_si512(rh.hit.instID[0], _mm512_set1_epi32(-1));
}

ETASIM_AVX512 bool ShadeStaticTile(const StaticTileInputs& in, const StaticTileOutputs& out,
                                   bool face[16], InstanceId id[16]) {
  const RTCRayHit16& rh = *in.rayhit;
  const __m512i invalid = _mm512_set1_epi32(-1);  // RTC_INVALID_GEOMETRY_ID
  if (_mm512_cmpneq_epi32_mask(_mm512_load_si512(in.valid), invalid) != 0)
    return false;  // an image edge
  if (_mm512_cmpneq_epi32_mask(_mm512_loadu_si512(rh.hit.instID[0]), invalid) != 0)
    return false;  // a person
  const __m512i geom = _mm512_loadu_si512(rh.hit.geomID);
  const __mmask16 hit = _mm512_cmpneq_epi32_mask(geom, invalid);
  const __m512i zero_i = _mm512_setzero_si512();
  const __m512i word = _mm512_mask_i32gather_epi32(zero_i, hit, geom, in.tables.label_words, 4);
  if (_mm512_test_epi32_mask(word, _mm512_set1_epi32(1 << 24)) != 0) return false;  // glass

  const __m512 zero = _mm512_setzero_ps();
  const __m512 nan = _mm512_set1_ps(std::numeric_limits<float>::quiet_NaN());
  const __m512i mat = _mm512_mask_i32gather_epi32(zero_i, hit, geom, in.tables.materials, 4);
  const __m512i first = _mm512_mask_i32gather_epi32(zero_i, hit, geom, in.tables.first, 4);
  const __m512i tri = _mm512_add_epi32(first, _mm512_loadu_si512(rh.hit.primID));
  const __m512i at = _mm512_add_epi32(tri, _mm512_add_epi32(tri, tri));  // 3 floats per normal
  __m512 nx = _mm512_mask_i32gather_ps(zero, hit, at, in.tables.normals, 4);
  __m512 ny = _mm512_mask_i32gather_ps(zero, hit, at, in.tables.normals + 1, 4);
  __m512 nz = _mm512_mask_i32gather_ps(zero, hit, at, in.tables.normals + 2, 4);
  const __m512 dx = _mm512_load_ps(in.dir_x), dy = _mm512_load_ps(in.dir_y),
               dz = _mm512_load_ps(in.dir_z);
  // Faced towards the camera: the scalar loop's (nx dx + ny dy) + nz dz > 0 flips the sign.
  const __m512 facing_away = Dot3LeftToRight(nx, ny, nz, dx, dy, dz);
  // The hit distance from the triangle's plane, as PlaneDistance (sensors/ray_caster.h) with
  // the normal as stored: n.d is facing_away, n.(v0 - o) summed left to right, Embree's tfar
  // where |n.d| is not above 1e-20.
  const __m512 vx = _mm512_mask_i32gather_ps(zero, hit, at, in.tables.vertex0, 4);
  const __m512 vy = _mm512_mask_i32gather_ps(zero, hit, at, in.tables.vertex0 + 1, 4);
  const __m512 vz = _mm512_mask_i32gather_ps(zero, hit, at, in.tables.vertex0 + 2, 4);
  const __m512 num = Dot3LeftToRight(nx, ny, nz, _mm512_sub_ps(vx, _mm512_loadu_ps(rh.ray.org_x)),
                                     _mm512_sub_ps(vy, _mm512_loadu_ps(rh.ray.org_y)),
                                     _mm512_sub_ps(vz, _mm512_loadu_ps(rh.ray.org_z)));
  const __mmask16 has_plane =
      _mm512_cmp_ps_mask(_mm512_abs_ps(facing_away), _mm512_set1_ps(1e-20f), _CMP_GT_OQ);
  const __m512 t = _mm512_mask_div_ps(_mm512_loadu_ps(rh.ray.tfar), has_plane, num, facing_away);
  const __mmask16 flip = _mm512_cmp_ps_mask(facing_away, zero, _CMP_GT_OQ);
  const __m512 sign = _mm512_set1_ps(-0.0f);
  nx = _mm512_mask_xor_ps(nx, flip, nx, sign), ny = _mm512_mask_xor_ps(ny, flip, ny, sign);
  nz = _mm512_mask_xor_ps(nz, flip, nz, sign);

  const __m512 z = _mm512_mask_blend_ps(hit, nan, _mm512_mul_ps(t, _mm512_load_ps(in.dir_z_C)));
  const __m512i instance = _mm512_and_si512(word, _mm512_set1_epi32(0xffff));
  const __m512i cls = _mm512_and_si512(_mm512_srli_epi32(word, 16), _mm512_set1_epi32(0xff));
  const Eigen::Matrix3f& R = *in.R_CW;
  // Rotate3(R_CW, n): row i of R dotted with n, in Eigen's order.
  const __m512 cx = _mm512_mask_blend_ps(
      hit, nan, Dot3Eigen(Splat(R(0, 0)), Splat(R(0, 1)), Splat(R(0, 2)), nx, ny, nz));
  const __m512 cy = _mm512_mask_blend_ps(
      hit, nan, Dot3Eigen(Splat(R(1, 0)), Splat(R(1, 1)), Splat(R(1, 2)), nx, ny, nz));
  const __m512 cz = _mm512_mask_blend_ps(
      hit, nan, Dot3Eigen(Splat(R(2, 0)), Splat(R(2, 1)), Splat(R(2, 2)), nx, ny, nz));
  // std::max(0, -n.d): a NaN or a negative gives 0, as MAXPS's "first if greater" does.
  const __m512 ndir = Dot3Eigen(nx, ny, nz, dx, dy, dz);
  const __m512 cos_incidence = _mm512_maskz_max_ps(hit, _mm512_xor_ps(ndir, sign), zero);
  const __m512 range = _mm512_maskz_mov_ps(hit, t);

  const size_t p0 = in.pixel0;
  const int w = in.width;
  StoreRows(out.gt_depth, p0, w, z);
  StoreRows(out.instance, p0, w, instance);
  StoreRows(out.cls, p0, w, _mm512_cvtepi32_epi8(cls));
  StoreRows(out.gt_material, p0, w, mat);
  StoreRowsXyz(out.normal_C, p0, w, cx, cy, cz);
  StoreRows(out.range, p0, w, range);
  StoreRows(out.depth, p0, w, z);
  StoreRows(out.cos_incidence, p0, w, cos_incidence);
  StoreRows(out.material, p0, w, mat);
  // A miss senses the zero normal: the gathers filled those lanes with 0 and nothing flipped.
  StoreRowsXyz(out.sensed_normal_W, p0, w, nx, ny, nz);
  StoreRows(out.sensed_instance, p0, w, instance);
  if (out.n_dot_sun) {
    const Eigen::Vector3f& s = in.to_sun;
    const __m512 nds = Dot3Eigen(nx, ny, nz, Splat(s.x()), Splat(s.y()), Splat(s.z()));
    StoreRows(out.n_dot_sun, p0, w, nds);
    const __mmask16 lit = _mm512_cmp_ps_mask(range, zero, _CMP_GT_OQ) &
                          _mm512_cmp_ps_mask(z, _mm512_set1_ps(in.sun_min_depth), _CMP_GE_OQ) &
                          _mm512_cmp_ps_mask(z, _mm512_set1_ps(in.sun_max_depth), _CMP_LE_OQ) &
                          _mm512_cmp_ps_mask(nds, zero, _CMP_GT_OQ);
    const __m128i bytes = _mm_maskz_set1_epi8(lit, 1);
    StoreRows(out.facing, p0, w, bytes);
    _mm_storeu_si128(reinterpret_cast<__m128i*>(face), bytes);  // bool: one byte, 0 or 1
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(id), _mm512_cvtepi32_epi16(instance));
  }
  return true;
}

#else
bool StaticTileKernelAvailable() {
  return false;
}  // the scalar loop everywhere
void FillPrimaryPacket(const Eigen::Matrix3f&, const float*, const float*, const float*, float*,
                       float*, float*, RTCRayHit16&) {}
bool ShadeStaticTile(const StaticTileInputs&, const StaticTileOutputs&, bool*, InstanceId*) {
  return false;
}
#endif

}  // namespace etasim
