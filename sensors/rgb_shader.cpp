#include "sensors/rgb_shader.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <cmath>
#include <numbers>

namespace etasim {
namespace {

enum Channel : uint32_t { kPixelNoise = 11 };

// Cheap lattice hash in [0, 1): textures need decorrelation, not cryptographic quality.
inline float Hash01(int64_t a, int64_t b, int64_t c) {
  uint64_t x = uint64_t(a) * 0x9e3779b97f4a7c15ull ^ uint64_t(b) * 0xc2b2ae3d27d4eb4full ^
               uint64_t(c) * 0x165667b19e3779f9ull;
  x ^= x >> 29;
  x *= 0xbf58476d1ce4e5b9ull;
  x ^= x >> 32;
  return float(x >> 40) * (1.0f / 16777216.0f);
}

// Smooth value noise on a lattice of unit spacing, in [-1, 1].
float ValueNoise(float a, float b) {
  const float fa = std::floor(a), fb = std::floor(b);
  const int64_t ia = int64_t(fa), ib = int64_t(fb);
  float ta = a - fa, tb = b - fb;
  ta = ta * ta * (3 - 2 * ta);
  tb = tb * tb * (3 - 2 * tb);
  const float v00 = Hash01(ia, ib, 7), v10 = Hash01(ia + 1, ib, 7), v01 = Hash01(ia, ib + 1, 7),
              v11 = Hash01(ia + 1, ib + 1, 7);
  return 2 * ((v00 * (1 - ta) + v10 * ta) * (1 - tb) + (v01 * (1 - ta) + v11 * ta) * tb) - 1;
}

// Linear [0, 1] to sRGB in 4096 steps (a table: pow per channel per pixel is the slow part).
struct SrgbTable {
  float v[4097];
  SrgbTable() {
    for (int i = 0; i <= 4096; ++i) {
      const float x = float(i) / 4096.0f;
      v[i] = x <= 0.0031308f ? 12.92f * x : 1.055f * std::pow(x, 1 / 2.4f) - 0.055f;
    }
  }
};
inline float ToSrgb(float linear) {
  static const SrgbTable table;
  return table.v[int(std::clamp(linear, 0.0f, 1.0f) * 4096.0f)];
}

}  // namespace

float LinearToSrgb(float linear) {
  return ToSrgb(linear);
}

float TextureFactor(const Texture& t, const Eigen::Vector3f& p, const Eigen::Vector3f& n) {
  if (t.pattern == Texture::Pattern::kNone || t.contrast <= 0) return 1.0f;
  // Planar projection along the dominant normal axis (no UVs needed).
  const Eigen::Vector3f an = n.cwiseAbs();
  float a, b;
  if (an.z() >= an.x() && an.z() >= an.y())
    a = p.x(), b = p.y();
  else if (an.x() >= an.y())
    a = p.y(), b = p.z();
  else
    a = p.x(), b = p.z();
  const float s = static_cast<float>(t.scale), c = static_cast<float>(t.contrast);
  a /= s, b /= s;
  switch (t.pattern) {
    case Texture::Pattern::kChecker:
      return ((int64_t(std::floor(a)) + int64_t(std::floor(b))) & 1) ? 1 + c : 1 - c;
    case Texture::Pattern::kStripes:
      return 1 + c * (std::sin(2 * std::numbers::pi_v<float> * a) > 0 ? 1.0f : -1.0f);
    case Texture::Pattern::kNoise:
      return 1 + c * (0.65f * ValueNoise(a, b) + 0.35f * ValueNoise(2.7f * a, 2.7f * b));
    case Texture::Pattern::kTiles: {
      const float fa = a - std::floor(a), fb = b - std::floor(b);
      if (fa < 0.02f || fb < 0.02f) return 1 - c;  // grout
      return 1 + 0.3f * c * (2 * Hash01(int64_t(std::floor(a)), int64_t(std::floor(b)), 3) - 1);
    }
    case Texture::Pattern::kWood:
      return 1 + c * std::sin(2 * std::numbers::pi_v<float> *
                              (a + 0.6f * ValueNoise(0.2f * a, 3.0f * b)));
    default:
      return 1.0f;
  }
}

RadianceModel::RadianceModel(const Scene& scene, const CameraRays& rays,
                             const Eigen::Isometry3d& X_WC, float sun_per_irradiance)
    : scene_(scene),
      rays_(rays),
      R_WC_(X_WC.linear().cast<float>()),
      o_W_(X_WC.translation().cast<float>()),
      indoor_(static_cast<float>(scene.indoor_light)),
      sun_scale_(sun_per_irradiance),
      sky_(0.6f + 0.4f * std::min(1.0f, float(scene.sun.irradiance) / 500.0f)) {}

Eigen::Vector3f RadianceModel::At(const GeometryBuffer& g, int u, int v) const {
  const size_t p = size_t(v) * g.width + u;
  Eigen::Vector3f c(0.80f * sky_, 0.88f * sky_, 1.0f * sky_);  // daylight behind windows
  if (g.range[p] > 0) {
    const Material& m = scene_.materials.at(g.material[p]);
    const Eigen::Vector3f n = g.sensed_normal_W[p];
    const float tex =
        m.texture.pattern == Texture::Pattern::kNone
            ? 1.0f
            : TextureFactor(m.texture, o_W_ + g.range[p] * (R_WC_ * rays_.Direction(u, v)), n);
    // Overhead lights: floors get all of it, walls part, ceilings only what bounces back.
    const float light = indoor_ * (0.55f + 0.45f * n.z()) + g.sun[p] * sun_scale_;
    c = Eigen::Vector3f(float(m.albedo[0]), float(m.albedo[1]), float(m.albedo[2])) * (tex * light);
  }
  if (!std::isnan(g.gt_depth[p])) {
    const Material& first = scene_.materials.at(g.gt_material[p]);
    if (first.IsGlass()) {
      const float t = static_cast<float>(first.transparency);
      const Eigen::Vector3f tint(float(first.albedo[0]), float(first.albedo[1]),
                                 float(first.albedo[2]));
      c = t * c.cwiseProduct(Eigen::Vector3f::Constant(0.5f) + 0.5f * tint) +
          (1 - t) * tint * indoor_;
    }
  }
  return c;
}

void ShadeRgb(const GeometryBuffer& g, const Scene& scene, const CameraRays& rays,
              const Eigen::Isometry3d& X_WC, const CounterRng& rng, cv::Mat& bgr) {
  const int w = g.width, h = g.height;
  bgr.create(h, w, CV_8UC3);
  // Full sun (~1000 W/m^2) saturates a matte white: a look, not photometry (the stereo camera
  // states a physical ratio instead, sensors/stereo_options.h).
  const RadianceModel radiance(scene, rays, X_WC, 1.2f / 1000.0f);
  tbb::parallel_for(tbb::blocked_range<int>(0, h), [&](const tbb::blocked_range<int>& rows) {
    for (int v = rows.begin(); v < rows.end(); ++v) {
      auto* row = bgr.ptr<cv::Vec3b>(v);
      for (int u = 0; u < w; ++u) {
        const size_t p = size_t(v) * w + u;
        const Eigen::Vector3f c = radiance.At(g, u, v);
        // Sensor noise: three 21-bit fields of one hash, each a uniform of unit variance
        // (sigma 2 grey levels; the shape of camera noise matters little here).
        const uint64_t bits = rng.Bits(p, kPixelNoise);
        for (int k = 0; k < 3; ++k) {
          const float uni = float((bits >> (21 * k)) & 0x1fffff) * (1.0f / 2097152.0f) - 0.5f;
          const float noisy = ToSrgb(c[k]) * 255.0f + 6.93f * uni;
          row[u][2 - k] = static_cast<uint8_t>(std::clamp(noisy + 0.5f, 0.0f, 255.0f));
        }
      }
    }
  });
}

}  // namespace etasim
