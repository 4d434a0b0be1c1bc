#include "sensors/geometry_buffer.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <cmath>
#include <limits>

#include "scenes/isa_path.h"
#include "scenes/rotate3.h"
#include "sensors/ray_packet.h"
#include "sensors/static_tile_avx512.h"

namespace etasim {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();
const float kNaN = std::numeric_limits<float>::quiet_NaN();
using Rows = tbb::blocked_range<int>;

// World directions of a tile's 16 camera rays: a 3x3 rotation on SoA arrays (vectorises).
struct TileDirs {
  alignas(64) float x[16], y[16], z[16];
  void Rotate(const Eigen::Matrix3f& R, const CameraRays& rays, int tx, int ty) {
    const float *cx = rays.x(tx, ty), *cy = rays.y(tx, ty), *cz = rays.z(tx, ty);
    for (int i = 0; i < 16; ++i) {
      x[i] = R(0, 0) * cx[i] + R(0, 1) * cy[i] + R(0, 2) * cz[i];
      y[i] = R(1, 0) * cx[i] + R(1, 1) * cy[i] + R(1, 2) * cz[i];
      z[i] = R(2, 0) * cx[i] + R(2, 1) * cy[i] + R(2, 2) * cz[i];
    }
  }
};

// Fields of a primary packet that never change within a frame.
void InitPrimary(RTCRayHit16& rh, const Eigen::Vector3f& o, unsigned mask) {
  for (int i = 0; i < 16; ++i) {
    rh.ray.org_x[i] = o.x(), rh.ray.org_y[i] = o.y(), rh.ray.org_z[i] = o.z();
    rh.ray.mask[i] = mask, rh.ray.flags[i] = 0, rh.ray.time[i] = 0, rh.ray.id[i] = unsigned(i);
  }
}

// A packet of 16 camera rays from one origin, reused tile after tile: the fields that never
// change within a frame are written once; lanes outside the image are written inactive
// (sensors/ray_packet.h) after each tile's fill, and the frame fields they overwrote are
// written again before the next tile.
class CameraPacket {
 public:
  CameraPacket(const Eigen::Vector3f& o, unsigned mask) : o_(o), mask_(mask) {
    PoisonPacket(rh);
    InitPrimary(rh, o_, mask_);
  }
  /// Before a tile's fill: the frame fields of every lane, if the last tile changed them.
  void Restore() {
    if (patched_) InitPrimary(rh, o_, mask_), patched_ = false;
  }
  /// After a tile's fill: lanes with valid 0 become inactive rays.
  void Deactivate(const int* valid) {
    for (int i = 0; i < 16; ++i)
      if (!valid[i]) SetInactiveLane(rh, i), patched_ = true;
  }
  alignas(64) RTCRayHit16 rh;

 private:
  Eigen::Vector3f o_;
  unsigned mask_;
  bool patched_ = false;
};

// Per tile: directions, interval and an empty hit (Embree writes the hit fields it finds).
void FillPrimary(RTCRayHit16& rh, const TileDirs& d) {
  for (int i = 0; i < 16; ++i) {
    rh.ray.dir_x[i] = d.x[i], rh.ray.dir_y[i] = d.y[i], rh.ray.dir_z[i] = d.z[i];
    rh.ray.tnear[i] = 0.0f, rh.ray.tfar[i] = kInf;
    rh.hit.geomID[i] = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0][i] = RTC_INVALID_GEOMETRY_ID;
  }
}

void SetShadowRay(RTCRay16& r, int i, const Eigen::Vector3f& o, const Eigen::Vector3f& d,
                  float tnear, float tfar) {
  r.org_x[i] = o.x(), r.org_y[i] = o.y(), r.org_z[i] = o.z();
  r.dir_x[i] = d.x(), r.dir_y[i] = d.y(), r.dir_z[i] = d.z();
  r.tnear[i] = tnear, r.tfar[i] = tfar;
  r.mask[i] = kMaskOpaque, r.flags[i] = 0, r.time[i] = 0, r.id[i] = unsigned(i);
}

// Pixel rectangle [u0, u1] x [v0, v1] outside which no camera ray can meet the people's box:
// the box of its projected corners, 2 px wider than the rounding of float rays could ever
// need; the whole image when the box reaches behind the camera, none without people.
struct PixelRect {
  double u0 = 0, u1 = -1, v0 = 0, v1 = -1;
  bool Overlaps(int ua, int ub, int va, int vb) const {
    return ub >= u0 && ua <= u1 && vb >= v0 && va <= v1;
  }
  static PixelRect All() { return {-1e9, 1e9, -1e9, 1e9}; }
};
PixelRect PeopleRect(const Eigen::AlignedBox3f& box_W, const PinholeIntrinsics& K,
                     const Eigen::Isometry3d& X_WC) {
  PixelRect r;
  if (box_W.isEmpty()) return r;
  const Eigen::Isometry3d X_CW = X_WC.inverse();
  r.u0 = r.v0 = std::numeric_limits<double>::infinity();
  r.u1 = r.v1 = -std::numeric_limits<double>::infinity();
  for (int k = 0; k < 8; ++k) {
    const Eigen::Vector3d p_C =
        X_CW * box_W.corner(Eigen::AlignedBox3f::CornerType(k)).cast<double>();
    if (!(p_C.z() > 1e-3)) return PixelRect::All();
    const Eigen::Vector2d uv = K.Project(p_C);
    r.u0 = std::min(r.u0, uv.x() - 2), r.u1 = std::max(r.u1, uv.x() + 2);
    r.v0 = std::min(r.v0, uv.y() - 2), r.v1 = std::max(r.v1, uv.y() + 2);
  }
  return r;
}

// Image-space projector shadows of rows [v0, v1) (see GeometryPassOptions::Shadows::kEpipolar).
void EpipolarShadows(float fb, int w, int v0, int v1, const float* range, const float* depth,
                     uint8_t* shadowed) {
  constexpr float kSlack = 0.05f;  // px: equal projector columns are the same ray, not a shadow
  for (int v = v0; v < v1; ++v) {
    float min_up = kInf;
    for (int u = w - 1; u >= 0; --u) {
      const size_t p = size_t(v) * w + u;
      if (range[p] <= 0) continue;
      const float up = float(u) - fb / depth[p];
      if (min_up < up - kSlack) shadowed[p] = 1;
      min_up = std::min(min_up, up);
    }
  }
}

// Sun shadow rays in packets of 16: Add() queues a pixel, Flush() casts and stores the sun.
class SunBatch {
 public:
  SunBatch(const RayCaster& caster, GeometryBuffer& g, const Eigen::Vector3f& o_W,
           const CameraRays& rays, const Eigen::Matrix3f& R_WC, const Eigen::Vector3f& to_sun,
           float e, uint8_t* state)
      : caster_(caster),
        g_(g),
        o_W_(o_W),
        rays_(rays),
        R_WC_(R_WC),
        to_sun_(to_sun),
        e_(e),
        state_(state) {
    PoisonPacket(r_);
  }
  ~SunBatch() { Flush(); }
  SunBatch(const SunBatch&) = delete;
  SunBatch& operator=(const SunBatch&) = delete;

  void Add(int u, int v, size_t state_index) {
    const size_t p = size_t(v) * g_.width + u;
    const Eigen::Vector3f dir = Rotate3(R_WC_, rays_.Direction(u, v));
    const Eigen::Vector3f x = o_W_ + g_.range[p] * dir + 1e-4f * g_.sensed_normal_W[p];
    SetShadowRay(r_, n_, x, to_sun_, 1e-4f, 1e4f);
    pixel_[n_] = p;
    slot_[n_] = state_index;
    valid_[n_] = -1;
    if (++n_ == 16) Flush();
  }
  // Called at the end of every batch's loop: an error thrown here (a malformed packet under
  // packet checking) then reaches the caller, and the destructor finds nothing left to cast.
  void Flush() {
    const int n = n_;
    n_ = 0;
    if (n == 0) return;
    for (int i = n; i < 16; ++i) valid_[i] = 0, SetInactiveLane(r_, i);
    caster_.Occluded16(valid_, r_);
    for (int i = 0; i < n; ++i) {
      const bool lit = r_.tfar[i] >= 0;
      const size_t p = pixel_[i];
      g_.sun[p] = lit ? e_ * g_.sensed_normal_W[p].dot(to_sun_) : 0.0f;
      if (state_) state_[slot_[i]] = lit ? 1 : 2;
    }
  }

 private:
  const RayCaster& caster_;
  GeometryBuffer& g_;
  Eigen::Vector3f o_W_;
  const CameraRays& rays_;
  Eigen::Matrix3f R_WC_;
  Eigen::Vector3f to_sun_;
  float e_;
  uint8_t* state_;
  alignas(64) RTCRay16 r_;
  alignas(64) int valid_[16];
  size_t pixel_[16], slot_[16];
  int n_ = 0;
};

// What the sun pass needs to know of every pixel and 2x2 / 4x4 block, filled by the geometry
// pass while each tile's surfaces are still in registers (a separate sweep over the buffer
// cost more than the sun rays themselves). Reused across frames by each thread.
struct SunScratch {
  std::vector<uint8_t> facing;   ///< a surface in the depth range whose normal has n.s > 0
  std::vector<float> n_dot_sun;  ///< n.s of the sensed surface (the expression SunBatch uses)
  /// Blocks that are one surface facing the sun ("whole": all their pixels inside the image
  /// face the sun and share the top-left pixel's instance); the refinement asks for every block
  /// more than once.
  std::vector<uint8_t> whole2, whole4;
  std::vector<uint8_t> s4, s2;  ///< sun state of every block: 0 none facing, 1 lit, 2 shaded
  std::vector<uint8_t> agree4, agree2;  ///< the 8 blocks around have the block's state
  void Resize(int w, int h) {
    facing.resize(size_t(w) * h), n_dot_sun.resize(size_t(w) * h);
    whole2.resize(size_t((w + 1) / 2) * ((h + 1) / 2)),
        whole4.resize(size_t((w + 3) / 4) * ((h + 3) / 4));
  }
};

// The block entries of tile (tx, ty) from its lanes' facing flags and sensed instances.
void SunTileBlocks(const CameraRays& rays, int tx, int ty, int w, int h, const bool face[16],
                   const InstanceId id[16], SunScratch& S) {
  const int* valid = rays.valid(tx, ty);
  const int bw2 = (w + 1) / 2, bh2 = (h + 1) / 2;
  bool all4 = true;
  for (int k = 0; k < 4; ++k) {
    const int cx = 2 * tx + k % 2, cy = 2 * ty + k / 2;
    if (cx >= bw2 || cy >= bh2) continue;
    const int l0 =
        (k / 2) * 2 * CameraRays::kTile + (k % 2) * 2;  // lane of the block's top-left pixel
    bool all = face[l0];
    for (const int l : {l0 + 1, l0 + CameraRays::kTile, l0 + CameraRays::kTile + 1})
      if (valid[l]) all = all && face[l] && id[l] == id[l0];
    S.whole2[size_t(cy) * bw2 + cx] = all;
    all4 = all4 && all && id[l0] == id[0];
  }
  S.whole4[size_t(ty) * ((w + 3) / 4) + tx] = all4;
}

// Fills the scratch's pixel and block entries of tile (tx, ty) from the sensed surfaces.
void PrepareSunTile(const CameraRays& rays, int tx, int ty, const GeometryBuffer& g,
                    const Eigen::Vector3f& to_sun, float zlo, float zhi, SunScratch& S) {
  const int* valid = rays.valid(tx, ty);
  bool face[16];
  InstanceId id[16];
  for (int i = 0; i < 16; ++i) {
    face[i] = false, id[i] = 0;
    if (!valid[i]) continue;
    const size_t p = rays.Pixel(tx, ty, i);
    const float d = g.sensed_normal_W[p].dot(to_sun);
    S.n_dot_sun[p] = d;
    face[i] = g.range[p] > 0 && g.depth[p] >= zlo && g.depth[p] <= zhi && d > 0;
    S.facing[p] = face[i];
    id[i] = g.sensed_instance[p];
  }
  SunTileBlocks(rays, tx, ty, g.width, g.height, face, id, S);
}

// agree[b] = 1 when every block around b (of the 8, those inside the grid) has b's state.
// Clamping a neighbour's index into the grid only repeats b itself or one of its inside
// neighbours, so the rows need no bounds tests and the interior loop vectorises.
void MarkAgreement(const uint8_t* states, int bw, int bh, uint8_t* agree) {
  for (int by = 0; by < bh; ++by) {
    const uint8_t* up = states + size_t(std::max(by - 1, 0)) * bw;
    const uint8_t* mid = states + size_t(by) * bw;
    const uint8_t* dn = states + size_t(std::min(by + 1, bh - 1)) * bw;
    uint8_t* a = agree + size_t(by) * bw;
    auto at = [&](int bx, int l, int r) {
      const uint8_t c = mid[bx];
      return uint8_t((up[l] == c) & (up[bx] == c) & (up[r] == c) & (mid[l] == c) & (mid[r] == c) &
                     (dn[l] == c) & (dn[bx] == c) & (dn[r] == c));
    };
    a[0] = at(0, 0, std::min(1, bw - 1));
    for (int bx = 1; bx + 1 < bw; ++bx) a[bx] = at(bx, bx - 1, bx + 1);
    if (bw > 1) a[bw - 1] = at(bw - 1, bw - 2, bw - 1);
  }
}

void SunPass(const RayCaster& caster, const CameraRays& rays, const Eigen::Isometry3d& X_WC,
             const GeometryPassOptions& opt, SunScratch& S, GeometryBuffer& g) {
  const bool adaptive = opt.adaptive_sun;
  const Scene& scene = caster.scene();
  const Eigen::Vector3f to_sun = scene.sun.to_sun.cast<float>();
  const float e = static_cast<float>(scene.sun.irradiance);
  const Eigen::Matrix3f R_WC = X_WC.linear().cast<float>();
  const Eigen::Vector3f o_W = X_WC.translation().cast<float>();
  const int w = g.width, h = g.height;
  // Raw pointers: the per-pixel loops store bytes, and through the vectors every such store
  // would make the compiler reload each vector's data pointer. The lambdas below run on TBB's
  // threads: they must use these pointers, never S (the scratch of the calling thread).
  float* const sun = g.sun.data();
  const uint8_t* const facing = S.facing.data();
  const float* const nd = S.n_dot_sun.data();
  if (!adaptive) {
    tbb::parallel_for(Rows(0, h), [&](const Rows& rows) {
      SunBatch batch(caster, g, o_W, rays, R_WC, to_sun, e, nullptr);
      for (int v = rows.begin(); v < rows.end(); ++v)
        for (int u = 0; u < w; ++u)
          if (facing[size_t(v) * w + u]) batch.Add(u, v, 0);
      batch.Flush();
    });
    return;
  }
  // Coarse to fine: sun visibility is sampled at the top-left pixel of every 4x4 block, then
  // of every 2x2 block where the 4x4 answer is not certain, then per pixel where the 2x2
  // answer is not. A block is certain when it is whole (SunScratch) and the samples of the 8
  // blocks around it agree with its own (so shadow edges always refine).
  auto sun_of = [&](size_t p, uint8_t state) { return state == 1 ? e * nd[p] : 0.0f; };
  const int bw4 = (w + 3) / 4, bh4 = (h + 3) / 4, bw2 = (w + 1) / 2, bh2 = (h + 1) / 2;
  const uint8_t* const whole2 = S.whole2.data();
  const uint8_t* const whole4 = S.whole4.data();
  // A block is certain when it has a state, is whole and its neighbours agree with it.
  auto certain = [](const uint8_t* states, const uint8_t* whole, const uint8_t* agree, size_t b) {
    return states[b] != 0 && whole[b] && agree[b];
  };
  S.s4.assign(size_t(bw4) * bh4, 0), S.s2.assign(size_t(bw2) * bh2, 0);
  S.agree4.resize(S.s4.size()), S.agree2.resize(S.s2.size());
  uint8_t* const s4 = S.s4.data();
  uint8_t* const s2 = S.s2.data();
  uint8_t* const agree4 = S.agree4.data();
  uint8_t* const agree2 = S.agree2.data();
  tbb::parallel_for(Rows(0, bh4), [&](const Rows& rows) {
    SunBatch batch(caster, g, o_W, rays, R_WC, to_sun, e, s4);
    for (int by = rows.begin(); by < rows.end(); ++by)
      for (int bx = 0; bx < bw4; ++bx) {
        if (facing[size_t(4 * by) * w + 4 * bx]) batch.Add(4 * bx, 4 * by, size_t(by) * bw4 + bx);
      }
    batch.Flush();
  });
  MarkAgreement(s4, bw4, bh4, agree4);
  // 2x2 states: inherited inside certain 4x4 blocks, sampled elsewhere.
  tbb::parallel_for(Rows(0, bh4), [&](const Rows& rows) {
    SunBatch batch(caster, g, o_W, rays, R_WC, to_sun, e, s2);
    for (int by = rows.begin(); by < rows.end(); ++by)
      for (int bx = 0; bx < bw4; ++bx) {
        const bool sure = certain(s4, whole4, agree4, size_t(by) * bw4 + bx);
        const uint8_t s = s4[size_t(by) * bw4 + bx];
        for (int k = 0; k < 4; ++k) {
          const int cx = 2 * bx + k % 2, cy = 2 * by + k / 2;
          if (cx >= bw2 || cy >= bh2) continue;
          const size_t p = size_t(2 * cy) * w + 2 * cx;
          const size_t slot = size_t(cy) * bw2 + cx;
          if (k == 0) {
            s2[slot] = s;  // the 4x4 sample itself
          } else if (sure) {
            s2[slot] = s;
            sun[p] = sun_of(p, s);
          } else if (facing[p]) {
            batch.Add(2 * cx, 2 * cy, slot);
          }
        }
      }
    batch.Flush();
  });
  MarkAgreement(s2, bw2, bh2, agree2);
  // Pixels: filled inside certain 2x2 blocks, cast elsewhere.
  tbb::parallel_for(Rows(0, bh2), [&](const Rows& rows) {
    SunBatch batch(caster, g, o_W, rays, R_WC, to_sun, e, nullptr);
    for (int by = rows.begin(); by < rows.end(); ++by)
      for (int bx = 0; bx < bw2; ++bx) {
        const bool sure = certain(s2, whole2, agree2, size_t(by) * bw2 + bx);
        const uint8_t s = s2[size_t(by) * bw2 + bx];
        for (int k = 1; k < 4; ++k) {
          const int u = 2 * bx + k % 2, v = 2 * by + k / 2;
          if (u >= w || v >= h) continue;
          const size_t p = size_t(v) * w + u;
          if (!facing[p]) continue;
          if (sure)
            sun[p] = sun_of(p, s);
          else
            batch.Add(u, v, 0);
        }
      }
    batch.Flush();
  });
}

}  // namespace

void GeometryBuffer::Resize(int w, int h) {
  width = w, height = h;
  const size_t n = size();
  gt_depth.resize(n), instance.resize(n), cls.resize(n), gt_material.resize(n), normal_C.resize(n);
  range.resize(n), depth.resize(n), cos_incidence.resize(n), material.resize(n), shadowed.resize(n);
  sun.resize(n), sensed_normal_W.resize(n), sensed_instance.resize(n);
}

void RunGeometryPass(const RayCaster& caster, const CameraRays& rays, const Eigen::Isometry3d& X_WC,
                     const GeometryPassOptions& opt, GeometryBuffer& out) {
  const PinholeIntrinsics& K = rays.intrinsics();
  out.Resize(K.width, K.height);
  const Eigen::Matrix3f R_WC = X_WC.linear().cast<float>();
  const Eigen::Matrix3f R_CW = R_WC.transpose();
  const Eigen::Vector3f o_W = X_WC.translation().cast<float>();
  const Eigen::Vector3f proj_W = (X_WC * opt.projector_C).cast<float>();
  const Scene& scene = caster.scene();
  const bool shadow_rays = opt.shadows == GeometryPassOptions::Shadows::kRays;
  std::vector<uint8_t> glass(scene.materials.size());
  for (size_t i = 0; i < glass.size(); ++i) glass[i] = scene.materials.at(MaterialId(i)).IsGlass();
  const bool epipolar = opt.shadows == GeometryPassOptions::Shadows::kEpipolar;
  const float fb = static_cast<float>(K.fx * opt.projector_C.x());
  const bool sunlight = opt.sunlight && scene.sun.irradiance > 0;
  const Eigen::Vector3f to_sun = scene.sun.to_sun.cast<float>();
  // A person is in few of the tiles: the others skip the people query.
  const PixelRect people =
      opt.cull_people ? PeopleRect(caster.people_bounds(), K, X_WC) : PixelRect::All();
  thread_local SunScratch sun_scratch;  // the calling thread's; tiles on other threads fill it too
  SunScratch& S = sun_scratch;
  if (sunlight) S.Resize(K.width, K.height);
  const bool simd_tiles = opt.simd_tiles && !shadow_rays && StaticTileKernelAvailable();
  const bool avx512_tiles = simd_tiles && ActiveIsa() == IsaPath::kAvx512;
  const RayCaster::StaticTables tables = caster.static_tables();

  tbb::parallel_for(Rows(0, rays.tiles_y()), [&](const Rows& tile_rows) {
    CameraPacket primary(o_W, kMaskAll), behind_packet(o_W, kMaskOpaque);
    RTCRayHit16& rh = primary.rh;
    RTCRayHit16& behind = behind_packet.rh;
    alignas(64) RTCRay16 shadow;
    PoisonPacket(shadow);
    alignas(64) int sensed_valid[16];
    alignas(64) int glass_valid[16];
    float glass_t[16];  ///< distance of each glass lane's pane
    TileDirs d;
    // Raw pointers: stores through uint8_t would otherwise make the compiler reload every
    // vector's data pointer after each one (char stores may alias anything).
    float* const gt_depth = out.gt_depth.data();
    InstanceId* const instance = out.instance.data();
    uint8_t* const cls = out.cls.data();
    MaterialId* const gt_material = out.gt_material.data();
    Eigen::Vector3f* const normal_C = out.normal_C.data();
    float* const range = out.range.data();
    float* const depth = out.depth.data();
    float* const cos_incidence = out.cos_incidence.data();
    MaterialId* const material = out.material.data();
    uint8_t* const shadowed = out.shadowed.data();
    float* const sun = out.sun.data();
    Eigen::Vector3f* const sensed_normal = out.sensed_normal_W.data();
    InstanceId* const sensed_instance = out.sensed_instance.data();
    const uint8_t* const is_glass = glass.data();
    for (int ty = tile_rows.begin(); ty < tile_rows.end(); ++ty) {
      // Shadow and sun flags of this band of rows start clear (contiguous: one memset each).
      const size_t row0 = size_t(ty) * CameraRays::kTile * K.width;
      const size_t row1 = std::min(out.size(), row0 + size_t(CameraRays::kTile) * K.width);
      std::fill(shadowed + row0, shadowed + row1, 0);
      std::fill(sun + row0, sun + row1, 0.0f);
      for (int tx = 0; tx < rays.tiles_x(); ++tx) {
        const int* valid = rays.valid(tx, ty);
        const float* dz_C = rays.z(tx, ty);
        primary.Restore();
        if (avx512_tiles) {
          FillPrimaryPacket(R_WC, rays.x(tx, ty), rays.y(tx, ty), rays.z(tx, ty), d.x, d.y, d.z,
                            rh);
        } else {
          d.Rotate(R_WC, rays, tx, ty);
          FillPrimary(rh, d);
        }
        primary.Deactivate(valid);
        const int k = CameraRays::kTile;
        const bool may_hit_people = people.Overlaps(tx * k, tx * k + k - 1, ty * k, ty * k + k - 1);
        caster.Intersect16(valid, rh, may_hit_people);
        if (simd_tiles) {
          StaticTileInputs in{
              &rh, valid, d.x, d.y, d.z, dz_C, &R_CW, tables, rays.Pixel(tx, ty, 0), K.width};
          StaticTileOutputs o{
              gt_depth, instance,      cls,      gt_material,           normal_C->data(), range,
              depth,    cos_incidence, material, sensed_normal->data(), sensed_instance};
          if (sunlight) {
            o.n_dot_sun = S.n_dot_sun.data(), o.facing = S.facing.data();
            in.to_sun = to_sun, in.sun_min_depth = opt.sun_min_depth,
            in.sun_max_depth = opt.sun_max_depth;
          }
          bool face[16];
          InstanceId id[16];
          if (avx512_tiles ? ShadeStaticTile(in, o, face, id)
                           : ShadeStaticTileAvx2(in, o, face, id)) {
            if (sunlight) SunTileBlocks(rays, tx, ty, K.width, K.height, face, id, S);
            continue;
          }
        }

        // Sensed surface of lane i is written by Sense(); first surfaces here, in one sweep.
        auto sense = [&](int i, const HitRecord& h) {
          const size_t p = rays.Pixel(tx, ty, i);
          const Eigen::Vector3f dir_W(d.x[i], d.y[i], d.z[i]);
          range[p] = h.t;
          depth[p] = h.t * dz_C[i];
          cos_incidence[p] = std::max(0.0f, -h.normal_W.dot(dir_W));
          material[p] = h.material;
          sensed_normal[p] = h.normal_W;
          sensed_instance[p] = h.instance;
          sensed_valid[i] = -1;
          if (shadow_rays) {
            const Eigen::Vector3f start = o_W + h.t * dir_W + 1e-4f * h.normal_W;
            SetShadowRay(shadow, i, start, proj_W - start, 1e-4f, 1.0f - 1e-4f);
          }
        };
        auto sense_nothing = [&](size_t p) {
          range[p] = 0.0f, depth[p] = kNaN, cos_incidence[p] = 0.0f, material[p] = 0;
          sensed_normal[p].setZero();
          sensed_instance[p] = 0;
        };
        bool any_glass = false;
        for (int i = 0; i < 16; ++i) {
          sensed_valid[i] = glass_valid[i] = 0;
          if (!valid[i]) continue;
          const size_t p = rays.Pixel(tx, ty, i);
          HitRecord h = caster.Decode(rh, i);
          if (!h.hit) {
            gt_depth[p] = kNaN, instance[p] = 0, cls[p] = 0, gt_material[p] = 0;
            normal_C[p].setConstant(kNaN);
            sense_nothing(p);
            continue;
          }
          if (h.normal_W.x() * d.x[i] + h.normal_W.y() * d.y[i] + h.normal_W.z() * d.z[i] > 0)
            h.normal_W = -h.normal_W;
          gt_depth[p] = h.t * dz_C[i];
          instance[p] = h.instance;
          cls[p] = static_cast<uint8_t>(h.cls);
          gt_material[p] = h.material;
          normal_C[p] = Rotate3(R_CW, h.normal_W);
          if (is_glass[h.material]) {
            any_glass = true;  // the pattern passes the pane: what is behind it is measured
            glass_valid[i] = -1;
            glass_t[i] = h.t;
            sense_nothing(p);
          } else {
            sense(i, h);
          }
        }
        if (any_glass) {
          behind_packet.Restore();
          FillPrimary(behind, d);
          behind_packet.Deactivate(glass_valid);
          for (int i = 0; i < 16; ++i)
            if (glass_valid[i]) behind.ray.tnear[i] = glass_t[i] + 1e-4f;
          caster.Intersect16(glass_valid, behind, may_hit_people);
          for (int i = 0; i < 16; ++i) {
            if (!glass_valid[i] || behind.hit.geomID[i] == RTC_INVALID_GEOMETRY_ID) continue;
            HitRecord h = caster.Decode(behind, i);
            if (h.normal_W.x() * d.x[i] + h.normal_W.y() * d.y[i] + h.normal_W.z() * d.z[i] > 0)
              h.normal_W = -h.normal_W;
            sense(i, h);
          }
        }
        if (shadow_rays) {
          for (int i = 0; i < 16; ++i)
            if (!sensed_valid[i]) SetInactiveLane(shadow, i);
          caster.Occluded16(sensed_valid, shadow);
          for (int i = 0; i < 16; ++i)
            if (sensed_valid[i] && shadow.tfar[i] < 0) shadowed[rays.Pixel(tx, ty, i)] = 1;
        }
        if (sunlight)
          PrepareSunTile(rays, tx, ty, out, to_sun, opt.sun_min_depth, opt.sun_max_depth, S);
      }
      // The band's rows are complete: their shadow scan runs while they are still in cache.
      if (epipolar)
        EpipolarShadows(fb, K.width, int(row0 / K.width), int(row1 / K.width), range, depth,
                        shadowed);
    }
  });
  if (sunlight) SunPass(caster, rays, X_WC, opt, S, out);
}

void RunRawCast(const RayCaster& caster, const CameraRays& rays, const Eigen::Isometry3d& X_WC,
                const Eigen::Vector3d& projector_C, std::vector<float>& depth_out) {
  const PinholeIntrinsics& K = rays.intrinsics();
  depth_out.resize(size_t(K.width) * K.height);
  const Eigen::Matrix3f R_WC = X_WC.linear().cast<float>();
  const Eigen::Vector3f o_W = X_WC.translation().cast<float>();
  const Eigen::Vector3f proj_W = (X_WC * projector_C).cast<float>();
  tbb::parallel_for(Rows(0, rays.tiles_y()), [&](const Rows& tile_rows) {
    CameraPacket primary(o_W, kMaskOpaque);
    RTCRayHit16& rh = primary.rh;
    alignas(64) RTCRay16 shadow;
    PoisonPacket(shadow);
    alignas(64) int hit_valid[16];
    TileDirs d;
    for (int ty = tile_rows.begin(); ty < tile_rows.end(); ++ty)
      for (int tx = 0; tx < rays.tiles_x(); ++tx) {
        const int* valid = rays.valid(tx, ty);
        d.Rotate(R_WC, rays, tx, ty);
        primary.Restore();
        FillPrimary(rh, d);
        primary.Deactivate(valid);
        caster.Intersect16(valid, rh);
        for (int i = 0; i < 16; ++i) {
          hit_valid[i] = valid[i] && rh.hit.geomID[i] != RTC_INVALID_GEOMETRY_ID ? -1 : 0;
          if (!hit_valid[i]) {
            SetInactiveLane(shadow, i);
            continue;
          }
          const float t = rh.ray.tfar[i];
          const Eigen::Vector3f x(o_W.x() + t * d.x[i], o_W.y() + t * d.y[i], o_W.z() + t * d.z[i]);
          SetShadowRay(shadow, i, x, proj_W - x, 1e-4f, 1.0f - 1e-4f);
        }
        caster.Occluded16(hit_valid, shadow);
        const float* dz_C = rays.z(tx, ty);
        for (int i = 0; i < 16; ++i)
          if (valid[i])
            depth_out[rays.Pixel(tx, ty, i)] =
                hit_valid[i] && shadow.tfar[i] >= 0 ? rh.ray.tfar[i] * dz_C[i] : kNaN;
      }
  });
}

void CopyTruth(const GeometryBuffer& g, GroundTruth& gt) {
  const int w = g.width, h = g.height;
  auto* gd = const_cast<float*>(g.gt_depth.data());  // cv::Mat wraps non-const data; cloned at once
  gt.depth = cv::Mat(h, w, CV_32F, gd).clone();
  gt.instance = cv::Mat(h, w, CV_16U, const_cast<InstanceId*>(g.instance.data())).clone();
  gt.cls = cv::Mat(h, w, CV_8U, const_cast<uint8_t*>(g.cls.data())).clone();
  static_assert(sizeof(Eigen::Vector3f) == 3 * sizeof(float), "normal_C must be packed xyz floats");
  gt.normal = cv::Mat(h, w, CV_32FC3, const_cast<Eigen::Vector3f*>(g.normal_C.data())).clone();
}

}  // namespace etasim
