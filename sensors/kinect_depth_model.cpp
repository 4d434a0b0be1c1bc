#include "sensors/kinect_depth_model.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "scenes/isa_dispatch.h"
#include "sensors/counter_rng.h"
#include "sensors/fast_math.h"

namespace etasim {
namespace {

const float kNaN = std::numeric_limits<float>::quiet_NaN();

// Noise channels of the frame's stream; fixed so streams never overlap between quantities.
// kPixel's 64 bits feed three draws: speckle (bits 52..63 + 28..51), white noise (bits 0..27
// via a second table cell) and the edge coin; kLattice seeds the correlated field.
enum Channel : uint32_t { kPixel = 1, kLattice = 2, kEdge = 4, kGrazing = 6, kWashout = 8 };

using RowRange = tbb::blocked_range<int>;

// Marks every pixel within `r` (Chebyshev distance) of a flagged pixel. Rows are dilated by
// runs, then each output row ORs the 2r+1 dilated rows around it, 64 pixels per word.
void Dilate(std::vector<uint8_t>& flags, std::vector<uint64_t>& rows_bits, int w, int h, int r) {
  const int words = (w + 63) / 64;
  rows_bits.assign(size_t(words) * h, 0);
  tbb::parallel_for(RowRange(0, h), [&](const RowRange& rows) {
    for (int v = rows.begin(); v < rows.end(); ++v) {
      uint64_t* bits = &rows_bits[size_t(v) * words];
      const uint8_t* f = &flags[size_t(v) * w];
      for (int u = 0; u < w; ++u) {
        if (!f[u]) continue;
        const int lo = std::max(0, u - r), hi = std::min(w - 1, u + r);
        for (int x = lo; x <= hi; ++x) bits[x >> 6] |= uint64_t(1) << (x & 63);
      }
    }
  });
  tbb::parallel_for(RowRange(0, h), [&](const RowRange& rows) {
    std::vector<uint64_t> acc(words);
    for (int v = rows.begin(); v < rows.end(); ++v) {
      std::fill(acc.begin(), acc.end(), 0);
      for (int vv = std::max(0, v - r); vv <= std::min(h - 1, v + r); ++vv)
        for (int k = 0; k < words; ++k) acc[k] |= rows_bits[size_t(vv) * words + k];
      uint8_t* f = &flags[size_t(v) * w];
      for (int u = 0; u < w; ++u) f[u] = (acc[u >> 6] >> (u & 63)) & 1;
    }
  });
}

// Working memory reused across frames by each thread: fresh allocations of a few MB per frame
// cost more in page faults than the model itself.
struct Scratch {
  std::vector<float> disp, disp2, sdisp, snr;
  std::vector<uint64_t> bits;  ///< each returning pixel's hash, drawn in pass 1, reused in pass 3
  std::vector<uint8_t> band;
  std::vector<uint64_t> band_bits;
  std::vector<uint32_t> sat;  ///< summed-area table of returning pixels
  std::vector<float> lattice;
};

Scratch& ThreadScratch() {
  thread_local Scratch s;
  return s;
}

// Pass 1 of the model (see ApplyKinectDepthModel) for rows [v0, v1): what it reads and
// writes, as raw pointers and values.
struct ReturnsPass {
  const MaterialId *material, *gt_material;
  const float *rho, *gloss, *transparency;  ///< by material
  const float *cos_incidence, *range, *depth, *sun;
  const uint8_t* shadowed;
  CounterRng rng;
  float sun_gain, signal_1m, speckle_sigma, read2, fb, inv_fb, q2_12, snr_ref, na, nb, nc, nd;
  float lobe_cut, inv_lobe2, snr_min, zmin, zmax, graze0, graze1, washout;
  bool want_snr;
  int w;
  uint64_t* bits;
  float *disp, *snr, *sdisp;
};

// One version per ISA path (scenes/isa_dispatch.h): pass 1 was 8 % faster in its AVX-512 clone.
ETASIM_DISPATCH_BODY void ReturnsOfRowsBody(const ReturnsPass& a, int v0, int v1, float* buf) {
  // Everything by value: through the reference every constant would be a load that might
  // alias the stores, and the loops would not vectorise.
  const ReturnsPass c = a;
  const CounterRng rng = c.rng;
  const float sun_gain = c.sun_gain, signal_1m = c.signal_1m, speckle_sigma = c.speckle_sigma,
              read2 = c.read2;
  const float fb = c.fb, inv_fb = c.inv_fb, q2_12 = c.q2_12, snr_ref = c.snr_ref;
  const float na = c.na, nb = c.nb, nc = c.nc, nd = c.nd, lobe_cut = c.lobe_cut,
              inv_lobe2 = c.inv_lobe2;
  const float snr_min = c.snr_min, zmin = c.zmin, zmax = c.zmax, graze0 = c.graze0,
              graze1 = c.graze1;
  const float washout = c.washout;
  const bool want_snr = c.want_snr;
  const int w = c.w;
  const MaterialId* const material_g = c.material;
  const MaterialId* const gt_material_g = c.gt_material;
  const float* const rho_m = c.rho;
  const float* const gloss_m = c.gloss;
  const float* const transparency_m = c.transparency;
  const float* const cos_g = c.cos_incidence;
  const float* const range_g = c.range;
  const float* const depth_g = c.depth;
  const float* const sun_g = c.sun;
  const uint8_t* const shadowed_g = c.shadowed;
  uint64_t* const bits_p = c.bits;
  float* const disp_p = c.disp;
  float* const snr_p = c.snr;
  float* const sdisp_p = c.sdisp;
  float* const rho_r = buf;
  float* const tr_r = rho_r + w;
  float* const gloss_r = tr_r + w;
  float* const gauss_r = gloss_r + w;
  float* const theta_r = gauss_r + w;
  float* const ret_r = theta_r + w;
  float* const k_r = ret_r + w;
  float* const sd_r = k_r + w;
  for (int v = v0; v < v1; ++v) {
    const size_t row = size_t(v) * w;
    for (int u = 0; u < w; ++u) {
      const size_t p = row + u;
      const MaterialId m = material_g[p];
      rho_r[u] = rho_m[m], gloss_r[u] = gloss_m[m], tr_r[u] = transparency_m[gt_material_g[p]];
      const uint64_t bits = rng.Bits(p, kPixel);
      bits_p[p] = bits;
      gauss_r[u] = GaussianFromBits(bits);
    }
    const float* const cos_r = cos_g + row;
    for (int u = 0; u < w; ++u) {
      const float c = std::min(1.0f, cos_r[u]);
      theta_r[u] = FastAcos(c);
      ret_r[u] = (1 - gloss_r[u]) * c;
    }
    for (int u = 0; u < w; ++u)
      if (gloss_r[u] > 0 && theta_r[u] < lobe_cut)
        ret_r[u] += gloss_r[u] * std::exp(-theta_r[u] * theta_r[u] * inv_lobe2);
    const float* const range_r = range_g + row;
    const float* const depth_r = depth_g + row;
    const float* const sun_r = sun_g + row;
    for (int u = 0; u < w; ++u) {
      // Returned speckle signal and sun pedestal (electrons per window), and the SNR.
      const float rho = rho_r[u], tr = tr_r[u], r = range_r[u];
      const float a = sun_gain * rho * tr * sun_r[u];
      const float sig = signal_1m * rho * tr * tr * ret_r[u] / (r * r);
      const float sm = sig * std::max(0.05f, 1.0f + speckle_sigma * gauss_r[u]);
      k_r[u] = sm / std::sqrt(read2 + sm + a);
    }
    // Nguyen et al. 2012 eq. 4 in disparity units, net of the quantisation's own variance;
    // the angular term is below 0.01 mm under 0.3 rad and left out there. (Apart from the
    // SNR loop: GCC 12 vectorises the two short loops, not the long one.)
    for (int u = 0; u < w; ++u) {
      const float z = depth_r[u], theta = theta_r[u], k = k_r[u];
      const float d = fb / z;
      const float zc = z - nc;
      const float sz0 = na + nb * zc * zc;
      const float th = std::min(theta, 1.55f), q = th / (1.5707963f - th);
      const float sz_angular = sz0 + nd / std::sqrt(z) * q * q;
      const float sz = theta > 0.3f ? sz_angular : sz0;
      const float sd_total = sz * d * d * inv_fb;  // sigma_z f b / z^2
      const float sd = std::sqrt(std::max(0.0f, sd_total * sd_total - q2_12));
      const float sd_weak = sd * (snr_ref / k);
      sd_r[u] = k < snr_ref ? sd_weak : sd;
    }
    for (int u = 0; u < w; ++u) {
      const size_t p = row + u;
      disp_p[p] = kNaN;
      snr_p[p] = 0.0f;
      const float z = depth_r[u];
      const bool in_range = z >= zmin && z <= zmax;
      if (range_r[u] <= 0 || ((shadowed_g[p] || !in_range) && !want_snr)) continue;
      const float k = k_r[u], theta = theta_r[u];
      snr_p[p] = k;
      if (shadowed_g[p] || k < snr_min || !in_range) continue;
      if (theta > graze0) {
        const float x = std::min(1.0f, (theta - graze0) / (graze1 - graze0));
        if (rng.Uniform(p, kGrazing) < x * x * (3 - 2 * x)) continue;  // smoothstep
      }
      if (gloss_r[u] > 0 && theta < lobe_cut) {
        // Specular washout (KinectOptions::specular_washout): mirror lobe over diffuse return.
        const float g = gloss_r[u];
        const float spec = g * std::exp(-theta * theta * inv_lobe2);
        const float diffuse = (1 - g) * std::min(1.0f, cos_g[p]);
        if (spec > washout * diffuse) {
          const float x = diffuse > 0 ? std::min(1.0f, (spec / diffuse - washout) / washout) : 1.0f;
          if (rng.Uniform(p, kWashout) < x * x * (3 - 2 * x)) continue;
        }
      }
      disp_p[p] = fb / z;
      sdisp_p[p] = sd_r[u];
    }
  }
}
ETASIM_DISPATCH(void, ReturnsOfRows, (const ReturnsPass& a, int v0, int v1, float* buf),
                (a, v0, v1, buf), ReturnsOfRowsBody)

// Pass 3 of the model for row v: correlated and white disparity noise, quantisation, depth.
struct NoisePass {
  const float *disp2, *sdisp;
  const uint64_t* bits;
  const float *lattice, *norm;
  const int *lx_of, *ix_of;  ///< lattice column and column in the cell, per image column
  int L, lw, w;
  float cf, wf, steps, fb, zmin, zmax;
};

// One version per ISA path (scenes/isa_dispatch.h).
ETASIM_DISPATCH_BODY void NoiseOfRowBody(const NoisePass& a, int v, float* row, float* buf) {
  const NoisePass c = a;  // by value, as in pass 1
  const float cf = c.cf, wf = c.wf, steps = c.steps, fb = c.fb, zmin = c.zmin, zmax = c.zmax;
  const int L = c.L, lw = c.lw, w = c.w;
  float* const lat_r = buf;
  float* const white_r = lat_r + w;
  float* const x_r = white_r + w;
  const size_t row0 = size_t(v) * w;
  const int ly = v / L, jy = v % L;
  const float fy = (jy + 0.5f) / L;
  const float* const norm_r = &c.norm[size_t(jy) * L];
  const float* const l0 = &c.lattice[size_t(ly) * lw];
  const float* const l1 = l0 + lw;
  // Table lookups first: the correlated field and the white draw of every pixel. Pixels
  // without a return get them too; their sum below is NaN whatever they are.
  for (int u = 0; u < w; ++u) {
    const int lx = c.lx_of[u], ix = c.ix_of[u];
    const float fx = (ix + 0.5f) / L;
    lat_r[u] = ((1 - fx) * (1 - fy) * l0[lx] + fx * (1 - fy) * l0[lx + 1] + (1 - fx) * fy * l1[lx] +
                fx * fy * l1[lx + 1]) *
               norm_r[ix];
    // The white part reuses the pixel's hash: its low 28 bits are independent of the
    // speckle draw's high bits.
    const uint64_t bits = c.bits[row0 + u];
    white_r[u] = GaussianFromBits(bits << 36 | (bits >> 28 & 0xfffffffull));
  }
  // Then the arithmetic, branch-free (vectorised): the noisy disparity in 1/steps px,
  // rounded to nearest even the way RoundNearestEven does below 2^22, and its depth.
  const float* const d_r = c.disp2 + row0;
  const float* const sd_r = c.sdisp + row0;
  for (int u = 0; u < w; ++u) {
    const float x = (d_r[u] + sd_r[u] * (cf * lat_r[u] + wf * white_r[u])) * steps;
    x_r[u] = x;
    const float k = (x + 12582912.0f) - 12582912.0f;
    const float z = fb * steps / k;
    row[u] = k >= 1 && z >= zmin && z <= zmax ? z : kNaN;  // NaN disparity: no return
  }
  // A disparity of 2^22 steps or more takes RoundNearestEven's libm path (never in range).
  for (int u = 0; u < w; ++u) {
    if (!(std::abs(x_r[u]) >= 4194304.0f)) continue;
    const float k = RoundNearestEven(x_r[u]);
    const float z = k >= 1 ? fb * steps / k : kNaN;
    row[u] = z >= zmin && z <= zmax ? z : kNaN;
  }
}
ETASIM_DISPATCH(void, NoiseOfRow, (const NoisePass& a, int v, float* row, float* buf),
                (a, v, row, buf), NoiseOfRowBody)

}  // namespace

double NguyenAxialSigma(const KinectOptions& o, double z, double theta) {
  const double half_pi = std::numbers::pi / 2;
  const double th = std::min(theta, half_pi - 0.02);  // the model diverges at 90 degrees
  const double zc = z - o.nguyen_c;
  return o.nguyen_a + o.nguyen_b * zc * zc +
         o.nguyen_d / std::sqrt(z) * th * th / ((half_pi - th) * (half_pi - th));
}

void ApplyKinectDepthModel(const GeometryBuffer& g, const MaterialLibrary& materials,
                           const KinectOptions& o, const CounterRng& rng, cv::Mat& depth_out,
                           cv::Mat* ir_out, KinectSignals* signals) {
  const int w = g.width, h = g.height;
  const size_t n = g.size();
  const float fb = static_cast<float>(o.intrinsics.fx * o.baseline);
  const float steps = static_cast<float>(o.subpixel_steps);
  const float q2_12 = 1.0f / (steps * steps * 12.0f);  // variance of uniform quantisation
  Scratch& S = ThreadScratch();
  S.disp.resize(n), S.sdisp.resize(n), S.snr.resize(n), S.band.resize(n), S.bits.resize(n);

  std::vector<float> rho(materials.size()), gloss(materials.size()), transparency(materials.size());
  for (size_t i = 0; i < materials.size(); ++i) {
    const Material& m = materials.at(MaterialId(i));
    rho[i] = static_cast<float>(m.ir_reflectance);
    gloss[i] = static_cast<float>(m.glossiness);
    transparency[i] = m.IsGlass() ? static_cast<float>(m.transparency) : 1.0f;
  }
  const float read2 = static_cast<float>(o.read_noise * o.read_noise);
  const float inv_lobe2 = static_cast<float>(1.0 / (2 * o.specular_lobe * o.specular_lobe));
  const float lobe_cut = static_cast<float>(4 * o.specular_lobe);
  const float signal_1m = static_cast<float>(o.signal_1m),
              sun_gain = static_cast<float>(o.sun_gain);
  const float speckle_sigma = static_cast<float>(o.speckle_sigma),
              snr_min = static_cast<float>(o.snr_threshold);
  const float snr_ref = static_cast<float>(o.snr_reference);
  const float zmin = static_cast<float>(o.min_range), zmax = static_cast<float>(o.max_range);
  const float na = float(o.nguyen_a), nb = float(o.nguyen_b), nc = float(o.nguyen_c),
              nd = float(o.nguyen_d);
  const bool want_snr = signals != nullptr;
  const float inv_fb = 1.0f / fb;
  const float graze0 = static_cast<float>(o.grazing_start),
              graze1 = static_cast<float>(o.grazing_end);

  // Returned speckle signal and sun pedestal of pixel p (electrons per window).
  const float* const rho_m = rho.data();
  const float* const gloss_m = gloss.data();
  const float* const transparency_m = transparency.data();
  const MaterialId* const material_g = g.material.data();
  const MaterialId* const gt_material_g = g.gt_material.data();
  const float* const sun_g = g.sun.data();
  auto signal_of = [&](size_t p, float theta, float* ambient) {
    const MaterialId m = material_g[p];
    const float c = std::min(1.0f, g.cos_incidence[p]);
    const float tr = transparency_m[gt_material_g[p]];
    float ret = (1 - gloss_m[m]) * c;
    if (gloss_m[m] > 0 && theta < lobe_cut)
      ret += gloss_m[m] * std::exp(-theta * theta * inv_lobe2);
    const float r = g.range[p];
    *ambient = sun_gain * rho_m[m] * tr * sun_g[p];
    return signal_1m * rho_m[m] * tr * tr * ret / (r * r);
  };

  // Raw pointers: through the references the compiler reloads each vector's data pointer in
  // the per-pixel loops.
  float* const disp_p = S.disp.data();
  float* const snr_p = S.snr.data();
  float* const sdisp_p = S.sdisp.data();
  uint64_t* const bits_p = S.bits.data();
  const float* const depth_g = g.depth.data();
  const float* const range_g = g.range.data();
  const float* const cos_g = g.cos_incidence.data();
  const uint8_t* const shadowed_g = g.shadowed.data();

  // Pass 1: which pixels return enough dots (range, projector shadow, speckle SNR with the
  // sun's shot noise), their clean disparity and their noise sigma. Per row, in four sweeps:
  // table lookups and hashes (scalar, but without branches), the arithmetic for every pixel
  // (branch-free, so the compiler vectorises it, roots and divisions included), the rare glossy
  // lobe, then the decisions. The operations and their order are those of one pixel at a time,
  // so the values are the same floats (the golden frame in tests/sensors/kinect_depth_test.cpp).
  const ReturnsPass pass1{material_g,
                          gt_material_g,
                          rho_m,
                          gloss_m,
                          transparency_m,
                          cos_g,
                          range_g,
                          depth_g,
                          sun_g,
                          shadowed_g,
                          rng,
                          sun_gain,
                          signal_1m,
                          speckle_sigma,
                          read2,
                          fb,
                          inv_fb,
                          q2_12,
                          snr_ref,
                          na,
                          nb,
                          nc,
                          nd,
                          lobe_cut,
                          inv_lobe2,
                          snr_min,
                          zmin,
                          zmax,
                          graze0,
                          graze1,
                          static_cast<float>(o.specular_washout),
                          want_snr,
                          w,
                          bits_p,
                          disp_p,
                          snr_p,
                          sdisp_p};
  tbb::parallel_for(RowRange(0, h), [&](const RowRange& rows) {
    std::vector<float> buf(size_t(8) * w);
    ReturnsOfRows(pass1, rows.begin(), rows.end(), buf.data());
  });

  // Pass 2: the 9x9 matching window. (a) Holes: a pixel whose window holds too few returning
  // pixels drops out, counted exactly with a summed-area table. (b) Depth edges: pixels within
  // half a window of a disparity jump take the dominant surface, a mix, or drop out.
  const int r = o.window_px / 2;
  const float jump = static_cast<float>(o.edge_jump_px);
  S.sat.resize(size_t(w + 1) * (h + 1));
  uint32_t* const sat_w = S.sat.data();
  for (int u = 0; u <= w; ++u) sat_w[u] = 0;
  for (int v = 0; v < h; ++v) {
    uint32_t row_sum = 0;
    const uint32_t* above = sat_w + size_t(v) * (w + 1);
    uint32_t* row = sat_w + size_t(v + 1) * (w + 1);
    row[0] = 0;
    for (int u = 0; u < w; ++u) {
      row_sum += !std::isnan(disp_p[size_t(v) * w + u]);
      row[u + 1] = above[u + 1] + row_sum;
    }
  }
  uint8_t* const band_p = S.band.data();
  tbb::parallel_for(RowRange(0, h), [&, jump](const RowRange& rows) {
    // A jump to the right or below; a comparison with NaN is false, so pixels without a
    // return (on either side) never jump, and the loops need no branch (they vectorise).
    for (int v = rows.begin(); v < rows.end(); ++v) {
      const float* const d = disp_p + size_t(v) * w;
      uint8_t* const b = band_p + size_t(v) * w;
      if (v + 1 < h) {
        const float* const below = d + w;
        for (int u = 0; u + 1 < w; ++u)
          b[u] = (std::abs(d[u] - d[u + 1]) > jump) | (std::abs(d[u] - below[u]) > jump);
        b[w - 1] = std::abs(d[w - 1] - below[w - 1]) > jump;
      } else {
        for (int u = 0; u + 1 < w; ++u) b[u] = std::abs(d[u] - d[u + 1]) > jump;
        b[w - 1] = 0;
      }
    }
  });
  Dilate(S.band, S.band_bits, w, h, r);
  S.disp2 = S.disp;
  const int stride = r >= 2 ? 2 : 1;  // sample the window on a stride-2 lattice: 25 of 81 taps
  const double min_fill = o.min_window_fill;
  const uint32_t* const sat_p = sat_w;
  float* const disp2_w = S.disp2.data();
  tbb::parallel_for(RowRange(0, h), [&](const RowRange& rows) {
    for (int v = rows.begin(); v < rows.end(); ++v) {
      const int v0 = std::max(0, v - r), v1 = std::min(h, v + r + 1);
      const uint32_t* const top = sat_p + size_t(v0) * (w + 1);
      const uint32_t* const bottom = sat_p + size_t(v1) * (w + 1);
      const float* const d_r = disp_p + size_t(v) * w;
      float* const out_r = disp2_w + size_t(v) * w;
      // (a) Holes, in three sweeps: the columns where the window is cut by the image's left
      // or right edge one at a time, the rest branch-free with one threshold (vectorised).
      // A pixel without a return stays NaN either way (disp2 starts as a copy of disp).
      auto hole = [&](int u) {
        const int u0 = std::max(0, u - r), u1 = std::min(w, u + r + 1);
        const uint32_t filled = bottom[u1] - bottom[u0] - top[u1] + top[u0];
        return double(filled) < min_fill * double((u1 - u0) * (v1 - v0));
      };
      const int ua = std::min(w, r), ub = std::max(ua, w - r);  // [ua, ub): the window is whole
      for (int u = 0; u < ua; ++u)
        if (hole(u)) out_r[u] = kNaN;
      const double full = min_fill * double((2 * r + 1) * (v1 - v0));
      for (int u = ua; u < ub; ++u) {
        // At most (2r + 1)^2 dots: as an int it converts to the same double, and vectorises.
        const int filled = int(bottom[u + r + 1] - bottom[u - r] - top[u + r + 1] + top[u - r]);
        out_r[u] = double(filled) < full ? kNaN : out_r[u];
      }
      for (int u = ub; u < w; ++u)
        if (hole(u)) out_r[u] = kNaN;
      // (b) Depth edges: pixels of the band that returned and are no hole.
      const uint8_t* const band_r = band_p + size_t(v) * w;
      for (int u = 0; u < w; ++u) {
        if (!band_r[u] || std::isnan(out_r[u])) continue;
        const size_t p = size_t(v) * w + u;
        const float d = d_r[u];
        const int u0 = std::max(0, u - r), u1 = std::min(w, u + r + 1);
        int valid = 0, own = 0;
        float other_sum = 0;
        for (int vv = v0 + (v - v0) % stride; vv < v1; vv += stride)
          for (int uu = u0 + (u - u0) % stride; uu < u1; uu += stride) {
            const float e = disp_p[size_t(vv) * w + uu];
            if (std::isnan(e)) continue;
            ++valid;
            if (std::abs(e - d) <= 0.5f * jump)
              ++own;
            else
              other_sum += e;
          }
        const float f_own = float(own) / float(std::max(valid, 1));
        if (f_own >= 0.65f) continue;
        const float other = other_sum / float(valid - own);
        if (f_own <= 0.35f) {
          out_r[u] = other;  // the window locks on the dominant surface: the edge moves
        } else if (rng.Uniform(p, kEdge) < 0.5f) {
          out_r[u] = kNaN;  // ambiguous match rejected
        } else {
          out_r[u] = f_own * d + (1 - f_own) * other;  // mixed ("flying") pixel
        }
      }
    }
  });

  // Pass 3: spatially correlated disparity noise, then quantisation to 1/steps px.
  const int L = o.correlation_px;
  const int lw = w / L + 2, lh = h / L + 2;
  S.lattice.resize(size_t(lw) * lh);
  for (size_t i = 0; i < S.lattice.size(); ++i) S.lattice[i] = rng.Gaussian(i, kLattice);
  // Bilinear interpolation of unit-variance nodes has variance sum(w^2) < 1; normalise it.
  std::vector<float> norm(size_t(L) * L);
  for (int j = 0; j < L; ++j)
    for (int i = 0; i < L; ++i) {
      const float fx = (i + 0.5f) / L, fy = (j + 0.5f) / L;
      const float w00 = (1 - fx) * (1 - fy), w10 = fx * (1 - fy), w01 = (1 - fx) * fy,
                  w11 = fx * fy;
      norm[size_t(j) * L + i] = 1.0f / std::sqrt(w00 * w00 + w10 * w10 + w01 * w01 + w11 * w11);
    }
  const float cf = std::sqrt(static_cast<float>(o.correlated_fraction));
  const float wf = std::sqrt(1.0f - static_cast<float>(o.correlated_fraction));
  depth_out.create(h, w, CV_32F);
  const float* const disp2_p = S.disp2.data();
  const float* const lattice_p = S.lattice.data();
  // Lattice column and position in the cell of every image column, once per frame.
  std::vector<int> lx_of(static_cast<size_t>(w)), ix_of(static_cast<size_t>(w));
  for (int u = 0; u < w; ++u) lx_of[size_t(u)] = u / L, ix_of[size_t(u)] = u % L;
  const NoisePass pass3{disp2_p,      sdisp_p, bits_p, lattice_p, norm.data(), lx_of.data(),
                        ix_of.data(), L,       lw,     w,         cf,          wf,
                        steps,        fb,      zmin,   zmax};
  tbb::parallel_for(RowRange(0, h), [&](const RowRange& rows) {
    std::vector<float> buf(size_t(3) * w);
    for (int v = rows.begin(); v < rows.end(); ++v)
      NoiseOfRow(pass3, v, depth_out.ptr<float>(v), buf.data());
  });

  if (ir_out) {
    // IR image: the dot pattern is fixed in projector coordinates, so a surface at disparity d
    // shows it shifted by d (u_projector = u - d); sunlight adds a flat pedestal.
    ir_out->create(h, w, CV_16U);
    tbb::parallel_for(RowRange(0, h), [&](const RowRange& rows) {
      for (int v = rows.begin(); v < rows.end(); ++v) {
        uint16_t* row = ir_out->ptr<uint16_t>(v);
        for (int u = 0; u < w; ++u) {
          const size_t p = size_t(v) * w + u;
          if (g.range[p] <= 0) {
            row[u] = 0;
            continue;
          }
          float a;
          const float s = signal_of(p, FastAcos(std::min(1.0f, g.cos_incidence[p])), &a);
          const float d = g.shadowed[p] ? 0.0f : fb / std::max(g.depth[p], 0.05f);
          const int up = static_cast<int>(std::floor(u - d));
          const bool dot =
              !g.shadowed[p] &&
              (Mix64(uint64_t(uint32_t(up)) * 0x9e37u + uint64_t(v) * 0x85ebca6bu) & 0xff) < 28;
          const float value = (dot ? 8.0f * s : 0.0f) + a + 2.0f;
          row[u] = static_cast<uint16_t>(std::min(65535.0f, value * 4.0f));
        }
      }
    });
  }
  if (signals) {
    signals->snr = cv::Mat(h, w, CV_32F, S.snr.data()).clone();
    signals->disparity = cv::Mat(h, w, CV_32F, S.disp2.data()).clone();
  }
}

}  // namespace etasim
