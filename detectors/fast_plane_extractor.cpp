#include "detectors/fast_plane_extractor.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace etasim {
namespace {

double MsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

/// The depth-jump test of PCL's integral-image normals (max_depth_change_factor), so both
/// paths cut surfaces at the same jumps: |z_a - z_b| > 2 * factor * (|z| + 1).
inline float JumpThreshold(float factor2, float z) {
  return factor2 * (std::fabs(z) + 1.0f);
}

}  // namespace

void FastPlaneOptions::Validate() const {
  std::ostringstream bad;
  auto need = [&](bool ok, const char* name, double v, const char* allowed) {
    if (!ok)
      bad << (bad.tellp() > 0 ? "; " : "") << name << " = " << v << " (allowed " << allowed << ")";
  };
  need(cell_size >= 2 && cell_size <= 256, "cell_size", cell_size, "2..256 px");
  need(std::isfinite(min_valid_fraction) && min_valid_fraction > 0 && min_valid_fraction <= 1,
       "min_valid_fraction", min_valid_fraction, "(0, 1]");
  need(std::isfinite(noise_factor) && noise_factor > 0, "noise_factor", noise_factor, "> 0");
  need(std::isfinite(sigma_a) && sigma_a > 0, "sigma_a", sigma_a, "> 0 m");
  need(std::isfinite(sigma_b) && sigma_b >= 0, "sigma_b", sigma_b, ">= 0 m^-1");
  need(std::isfinite(sigma_c) && sigma_c >= 0, "sigma_c", sigma_c, ">= 0 m");
  need(std::isfinite(normal_noise_factor) && normal_noise_factor >= 0, "normal_noise_factor",
       normal_noise_factor, ">= 0");
  need(std::isfinite(redundant_fraction) && redundant_fraction > 0 && redundant_fraction <= 1,
       "redundant_fraction", redundant_fraction, "(0, 1]");
  need(std::isfinite(refine_noise_factor) && refine_noise_factor >= 0, "refine_noise_factor",
       refine_noise_factor, ">= 0");
  if (bad.tellp() > 0) throw std::invalid_argument("FastPlaneOptions: " + bad.str());
}

void FastPlaneExtractor::Moments::Add(const Moments& o) {
  n += o.n;
  sx += o.sx, sy += o.sy, sz += o.sz;
  sxx += o.sxx, sxy += o.sxy, sxz += o.sxz, syy += o.syy, syz += o.syz, szz += o.szz;
}

FastPlaneExtractor::Fit FastPlaneExtractor::FitPlane(const Moments& m) {
  Fit f;
  if (m.n < 3) {
    f.mse = std::numeric_limits<double>::infinity();
    return f;
  }
  const double inv = 1.0 / m.n;
  const Eigen::Vector3d c(m.sx * inv, m.sy * inv, m.sz * inv);
  Eigen::Matrix3d cov;
  cov(0, 0) = m.sxx * inv - c.x() * c.x();
  cov(0, 1) = cov(1, 0) = m.sxy * inv - c.x() * c.y();
  cov(0, 2) = cov(2, 0) = m.sxz * inv - c.x() * c.z();
  cov(1, 1) = m.syy * inv - c.y() * c.y();
  cov(1, 2) = cov(2, 1) = m.syz * inv - c.y() * c.z();
  cov(2, 2) = m.szz * inv - c.z() * c.z();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es;
  es.computeDirect(cov);  // closed form, eigenvalues ascending
  f.normal = es.eigenvectors().col(0).normalized();
  f.mse = std::max(0.0, es.eigenvalues()(0));
  f.spread = std::max(0.0, es.eigenvalues()(1));
  f.centroid = c;
  f.d = -f.normal.dot(c);
  if (f.d < 0) f.normal = -f.normal, f.d = -f.d;
  return f;
}

FastPlaneExtractor::FastPlaneExtractor(PlaneExtractionOptions options, FastPlaneOptions fast)
    : options_(options), fast_(fast) {
  options_.Validate();
  fast_.Validate();
}

// Mean squared distance of the points summarised by `m` to the plane `f` (n . p + d = 0):
// E[(n.p + d)^2] = n^T E[p p^T] n + 2 d n . E[p] + d^2.
double MeanSquaredDistance(const FastPlaneExtractor::Moments& m, const FastPlaneExtractor::Fit& f) {
  if (m.n <= 0) return 0;
  const Eigen::Vector3d& n = f.normal;
  const Eigen::Vector3d mean(m.sx / m.n, m.sy / m.n, m.sz / m.n);
  Eigen::Matrix3d second;
  second << m.sxx, m.sxy, m.sxz, m.sxy, m.syy, m.syz, m.sxz, m.syz, m.szz;
  second /= m.n;
  return std::max(0.0, n.dot(second * n) + 2 * f.d * n.dot(mean) + f.d * f.d);
}

double FastPlaneExtractor::Sigma(double z) const {
  const double zc = z - fast_.sigma_c;
  return fast_.sigma_a + fast_.sigma_b * zc * zc;
}

PlaneExtraction FastPlaneExtractor::Extract(const pcl::PointCloud<pcl::PointXYZ>& cloud) {
  if (cloud.height < 2 || cloud.width < 2 ||
      cloud.points.size() != size_t(cloud.width) * cloud.height)
    throw std::invalid_argument("FastPlaneExtractor: needs an organized cloud (got " +
                                std::to_string(cloud.width) + " x " + std::to_string(cloud.height) +
                                ")");
  PlaneExtraction out;
  const int W = int(cloud.width), H = int(cloud.height), cs = fast_.cell_size;
  const int gw = (W + cs - 1) / cs, gh = (H + cs - 1) / cs, ncells = gw * gh;
  const pcl::PointXYZ* pts = cloud.points.data();
  const float jump2 = float(2.0 * options_.max_depth_change);

  // --- 1. Cells: moments, depth jumps, plane fit, planarity ---------------------------------
  auto t0 = std::chrono::steady_clock::now();
  cell_moments_.assign(size_t(ncells), Moments{});
  cell_planar_.assign(size_t(ncells), 1);  // cleared by a depth jump; then by the tests below
  for (int v = 0; v < H; ++v) {
    const pcl::PointXYZ* row = pts + size_t(v) * size_t(W);
    const pcl::PointXYZ* up = v % cs != 0 ? row - W : nullptr;  // row above, same cell row
    const int cr = v / cs;
    for (int cu = 0; cu < gw; ++cu) {
      const int u0 = cu * cs, u1 = std::min(W, u0 + cs);
      double n = 0, sx = 0, sy = 0, sz = 0, sxx = 0, sxy = 0, sxz = 0, syy = 0, syz = 0, szz = 0;
      bool jump = false;
      float zl = std::numeric_limits<float>::quiet_NaN();
      for (int u = u0; u < u1; ++u) {
        const pcl::PointXYZ& p = row[u];
        const float z = p.z;
        if (!std::isfinite(z)) {
          zl = z;
          continue;
        }
        const float th = JumpThreshold(jump2, z);
        if (std::fabs(z - zl) > th) jump = true;  // false when zl is NaN
        if (up != nullptr && std::fabs(z - up[u].z) > th) jump = true;
        zl = z;
        const double x = p.x, y = p.y, zz = z;
        n += 1;
        sx += x, sy += y, sz += zz;
        sxx += x * x, sxy += x * y, sxz += x * zz, syy += y * y, syz += y * zz, szz += zz * zz;
      }
      Moments& m = cell_moments_[size_t(cr * gw + cu)];
      m.n += n;
      m.sx += sx, m.sy += sy, m.sz += sz;
      m.sxx += sxx, m.sxy += sxy, m.sxz += sxz, m.syy += syy, m.syz += syz, m.szz += szz;
      if (jump) cell_planar_[size_t(cr * gw + cu)] = 0;
    }
  }
  cell_fit_.resize(size_t(ncells));
  cell_cos_.resize(size_t(ncells));
  order_.clear();
  for (int cr = 0; cr < gh; ++cr)
    for (int cu = 0; cu < gw; ++cu) {
      const int c = cr * gw + cu;
      const int pixels =
          (std::min(W, cu * cs + cs) - cu * cs) * (std::min(H, cr * cs + cs) - cr * cs);
      const Moments& m = cell_moments_[size_t(c)];
      const double need = std::max(3.0, std::ceil(fast_.min_valid_fraction * pixels));
      if (m.n < need) {
        cell_planar_[size_t(c)] = 0;
        continue;
      }
      if (!cell_planar_[size_t(c)]) continue;
      const Fit f = FitPlane(m);
      cell_fit_[size_t(c)] = f;
      const double allowed = fast_.noise_factor * Sigma(f.centroid.z());
      if (!(f.mse <= allowed * allowed) || !(f.spread > 0)) {
        cell_planar_[size_t(c)] = 0;
        continue;
      }
      // The cell normal's own uncertainty, sqrt(MSE / (n * in-plane variance)), widens the
      // angle it may differ from a region's by, up to 3 x angular_threshold.
      const double sigma_angle = std::sqrt(f.mse / (m.n * f.spread));
      cell_cos_[size_t(c)] =
          std::cos(std::clamp(fast_.normal_noise_factor * sigma_angle, options_.angular_threshold,
                              3 * options_.angular_threshold));
      order_.push_back(c);
    }
  out.timings_ms.emplace_back("cells", MsSince(t0));

  // --- 2. Region growing from the flattest cells, then merging of coplanar regions ----------
  t0 = std::chrono::steady_clock::now();
  // Flattest first: MSE over the in-plane spread estimates the normal's uncertainty.
  std::stable_sort(order_.begin(), order_.end(), [&](int a, int b) {
    const Fit &fa = cell_fit_[size_t(a)], &fb = cell_fit_[size_t(b)];
    return fa.mse * fb.spread < fb.mse * fa.spread;
  });
  const double cos_thr = std::cos(options_.angular_threshold);
  const double dist_thr = options_.distance_threshold;
  cell_region_.assign(size_t(ncells), -1);
  regions_.clear();
  for (int seed : order_) {
    if (cell_region_[size_t(seed)] >= 0) continue;
    const int r = int(regions_.size());
    Region region;
    region.moments = cell_moments_[size_t(seed)];
    region.fit = cell_fit_[size_t(seed)];
    region.cells = 1;
    cell_region_[size_t(seed)] = r;
    queue_.clear();
    queue_.push_back(seed);
    for (size_t head = 0; head < queue_.size(); ++head) {
      const int c = queue_[head];
      const int cr = c / gw, cu = c % gw;
      const int nbs[4] = {cu > 0 ? c - 1 : -1, cu + 1 < gw ? c + 1 : -1, cr > 0 ? c - gw : -1,
                          cr + 1 < gh ? c + gw : -1};
      for (int nb : nbs) {
        if (nb < 0 || !cell_planar_[size_t(nb)] || cell_region_[size_t(nb)] >= 0) continue;
        const Fit& f = cell_fit_[size_t(nb)];
        if (f.normal.dot(region.fit.normal) < cell_cos_[size_t(nb)])
          continue;  // both face the origin
        if (std::fabs(region.fit.normal.dot(f.centroid) + region.fit.d) > dist_thr) continue;
        cell_region_[size_t(nb)] = r;
        region.moments.Add(cell_moments_[size_t(nb)]);
        region.fit = FitPlane(region.moments);
        ++region.cells;
        queue_.push_back(nb);
      }
    }
    regions_.push_back(region);
  }
  // Merge regions that are one plane (a floor cut in two by an obstacle), until none merge.
  // Only regions that are planes in their own right merge: two small coplanar patches far apart
  // (the sides of two boxes) would otherwise make one wide "wall".
  const int nregions = int(regions_.size());
  for (bool changed = true; changed;) {
    changed = false;
    for (int i = 0; i < nregions; ++i) {
      Region& a = regions_[size_t(i)];
      if (a.merged_into >= 0 || a.cells < 2 || a.moments.n < options_.min_inliers) continue;
      for (int j = i + 1; j < nregions; ++j) {
        Region& b = regions_[size_t(j)];
        if (b.merged_into >= 0 || b.cells < 2 || b.moments.n < options_.min_inliers) continue;
        // Signed: both face the origin, so the two walls of a corridor (opposite normals, equal d)
        // stay apart.
        // The same plane: normals and offsets agree, or (far and noisy fragments, whose own
        // normal is uncertain) the smaller region's points lie on the larger one's plane within
        // the sensor's noise.
        const bool agree =
            a.fit.normal.dot(b.fit.normal) >= cos_thr && std::fabs(a.fit.d - b.fit.d) <= dist_thr;
        const Region& big = a.moments.n >= b.moments.n ? a : b;
        const Region& small = &big == &a ? b : a;
        const bool on_plane =
            big.fit.normal.dot(small.fit.normal) >= std::cos(3 * options_.angular_threshold) &&
            std::sqrt(MeanSquaredDistance(small.moments, big.fit)) <=
                std::max(dist_thr, fast_.noise_factor * Sigma(small.fit.centroid.z()));
        if (!agree && !on_plane) continue;
        a.moments.Add(b.moments);
        a.fit = FitPlane(a.moments);
        a.cells += b.cells;
        b.merged_into = i;
        changed = true;
      }
    }
  }
  // Keep the regions with enough points; map every region to its output plane (or -1).
  std::vector<int> plane_of(static_cast<size_t>(nregions), -1);
  std::vector<Fit> planes;
  for (int i = 0; i < nregions; ++i) {
    const Region& g = regions_[size_t(i)];
    if (g.merged_into < 0 && g.moments.n >= options_.min_inliers) {
      plane_of[size_t(i)] = int(planes.size());
      planes.push_back(g.fit);
    }
  }
  for (int i = 0; i < nregions; ++i) {
    int root = i;
    while (regions_[size_t(root)].merged_into >= 0) root = regions_[size_t(root)].merged_into;
    plane_of[size_t(i)] = plane_of[size_t(root)];
  }
  for (int& r : cell_region_)
    if (r >= 0) r = plane_of[size_t(r)];
  out.timings_ms.emplace_back("grow", MsSince(t0));

  // --- 3. Pixel labels: region cells, then a flood from the region boundaries ---------------
  // pm holds the moments of every plane's labelled pixels, kept up to date as pixels are
  // labelled (interior cells add their cell moments less the few pixels they reject), so the
  // final refit needs no pass over the image.
  t0 = std::chrono::steady_clock::now();
  out.labels.create(H, W, CV_32S);
  out.labels.setTo(cv::Scalar(-1));
  int* labels = out.labels.ptr<int>();
  const int np = int(planes.size());
  std::vector<Eigen::Vector4f> plane_f(static_cast<size_t>(np));
  for (int k = 0; k < np; ++k)
    plane_f[size_t(k)] =
        Eigen::Vector4f(float(planes[size_t(k)].normal.x()), float(planes[size_t(k)].normal.y()),
                        float(planes[size_t(k)].normal.z()), float(planes[size_t(k)].d));
  std::vector<Moments> pm(static_cast<size_t>(np));
  auto add_point = [](Moments& m, const pcl::PointXYZ& p, double w) {
    const double x = p.x, y = p.y, z = p.z;
    m.n += w;
    m.sx += w * x, m.sy += w * y, m.sz += w * z;
    m.sxx += w * x * x, m.sxy += w * x * y, m.sxz += w * x * z, m.syy += w * y * y,
        m.syz += w * y * z, m.szz += w * z * z;
  };
  const float dthr = float(dist_thr);
  const float sa = float(fast_.sigma_a), sb = float(fast_.sigma_b), sc = float(fast_.sigma_c),
              kr = float(fast_.refine_noise_factor);
  auto threshold = [&](float z) { return std::max(dthr, kr * (sa + sb * (z - sc) * (z - sc))); };
  auto distance = [](const Eigen::Vector4f& pl, const pcl::PointXYZ& p) {
    return std::fabs(pl[0] * p.x + pl[1] * p.y + pl[2] * p.z + pl[3]);
  };
  // Interior cells (the cell and its 8 neighbours in one region) label their pixels within the
  // distance of the plane. Every other cell next to a region (boundary cells, rejected cells,
  // cells of dropped regions) gives each pixel to the nearest plane among the regions of the
  // cell and its 8 neighbours, if within the distance: the competition keeps a crease's pixels
  // on the two planes that meet there and cuts boundaries at the pixel.
  std::vector<uint8_t> adjacent(static_cast<size_t>(np) * size_t(np), 0);
  edge_cells_.clear();
  pixel_queue_.clear();
  // Bit r of a cell's mask: plane r is a candidate there (its pixels were tested against it).
  const bool use_masks = np <= 64;
  cell_mask_.assign(size_t(ncells), 0);
  for (int cr = 0; cr < gh; ++cr)
    for (int cu = 0; cu < gw; ++cu) {
      const int c = cr * gw + cu;
      const int own = cell_region_[size_t(c)];
      int cand[9], nc = 0;
      bool interior = own >= 0;
      for (int dr = -1; dr <= 1; ++dr)
        for (int du = -1; du <= 1; ++du) {
          const int r2 = cr + dr, u2 = cu + du;
          if (r2 < 0 || r2 >= gh || u2 < 0 || u2 >= gw) continue;
          const int r = cell_region_[size_t(r2 * gw + u2)];
          if (r != own) interior = false;
          if (r >= 0 && std::find(cand, cand + nc, r) == cand + nc) cand[nc++] = r;
        }
      if (nc == 0 || (!fast_.refine && own < 0)) continue;
      if (use_masks)
        for (int k = 0; k < nc; ++k) cell_mask_[size_t(c)] |= uint64_t(1) << cand[k];
      const int u0 = cu * cs, u1 = std::min(W, u0 + cs), v0 = cr * cs, v1 = std::min(H, v0 + cs);
      if (!fast_.refine || interior) {
        Moments& m = pm[size_t(own)];
        m.Add(cell_moments_[size_t(c)]);
        const Eigen::Vector4f& pl = plane_f[size_t(own)];
        for (int v = v0; v < v1; ++v)
          for (int u = u0; u < u1; ++u) {
            const int i = v * W + u;
            const pcl::PointXYZ& p = pts[i];
            if (!std::isfinite(p.z)) continue;
            if (!fast_.refine || distance(pl, p) <= threshold(p.z))
              labels[i] = own;
            else
              add_point(m, p, -1.0);
          }
        continue;
      }
      edge_cells_.push_back(c);
      for (int a = 0; a < nc; ++a)
        for (int b = 0; b < nc; ++b)
          adjacent[size_t(cand[a]) * size_t(np) + size_t(cand[b])] = a != b;
      for (int v = v0; v < v1; ++v)
        for (int u = u0; u < u1; ++u) {
          const int i = v * W + u;
          const pcl::PointXYZ& p = pts[i];
          if (!std::isfinite(p.z)) continue;
          int best = -1;
          float best_d = threshold(p.z);
          for (int k = 0; k < nc; ++k) {
            const float dk = distance(plane_f[size_t(cand[k])], p);
            if (dk <= best_d) best_d = dk, best = cand[k];
          }
          if (best < 0) continue;
          labels[i] = best;
          add_point(pm[size_t(best)], p, 1.0);
        }
    }
  if (fast_.refine && np > 1) {
    // Redundant regions: a region most of whose pixels lie within the distance of a neighbouring
    // plane with more pixels adds nothing: a bevel of cells straddling a floor-wall crease, or a
    // tilted strip of noisy cells along it; nor does one that kept fewer than min_inliers pixels
    // against its neighbours. Dissolve them; their pixels go to the nearest neighbour. The
    // fraction is estimated on every other row and column.
    std::vector<std::vector<int>> larger(static_cast<size_t>(np)),
        neighbours(static_cast<size_t>(np));
    for (int a = 0; a < np; ++a)
      for (int b = 0; b < np; ++b)
        if (adjacent[size_t(a) * size_t(np) + size_t(b)]) {
          neighbours[size_t(a)].push_back(b);
          if (pm[size_t(b)].n > pm[size_t(a)].n) larger[size_t(a)].push_back(b);
        }
    std::vector<int> own(static_cast<size_t>(np), 0), explained(static_cast<size_t>(np), 0);
    for (int v = 0; v < H; v += 2)
      for (int u = 0; u < W; u += 2) {
        const int i = v * W + u;
        const int r = labels[i];
        if (r < 0 || larger[size_t(r)].empty()) continue;
        ++own[size_t(r)];
        const float thr = threshold(pts[i].z);
        for (int q : larger[size_t(r)])
          if (distance(plane_f[size_t(q)], pts[i]) <= thr) {
            ++explained[size_t(r)];
            break;
          }
      }
    std::vector<uint8_t> dissolved(static_cast<size_t>(np), 0);
    bool any = false;
    for (int r = 0; r < np; ++r)
      if ((own[size_t(r)] > 0 &&
           explained[size_t(r)] >= fast_.redundant_fraction * own[size_t(r)]) ||
          (pm[size_t(r)].n < options_.min_inliers && !neighbours[size_t(r)].empty())) {
        dissolved[size_t(r)] = 1, any = true;
        pm[size_t(r)] = Moments{};
      }
    uint64_t dissolved_mask = 0;
    for (int r = 0; r < np && use_masks; ++r)
      if (dissolved[size_t(r)]) dissolved_mask |= uint64_t(1) << r;
    auto reassign = [&](int i) {
      const int r = labels[i];
      if (r < 0 || !dissolved[size_t(r)]) return;
      int best = -1;
      float best_d = threshold(pts[i].z);
      for (int q : neighbours[size_t(r)]) {
        if (dissolved[size_t(q)]) continue;
        const float dq = distance(plane_f[size_t(q)], pts[i]);
        if (dq <= best_d) best_d = dq, best = q;
      }
      labels[i] = best;
      if (best < 0) return;
      add_point(pm[size_t(best)], pts[i], 1.0);
      pixel_queue_.push_back(i);
    };
    if (any && !use_masks)
      for (int i = 0; i < W * H; ++i) reassign(i);
    if (any && use_masks)  // only the cells where a dissolved plane was a candidate
      for (int c = 0; c < ncells; ++c) {
        if (!(cell_mask_[size_t(c)] & dissolved_mask)) continue;
        const int cr = c / gw, cu = c % gw;
        const int u0 = cu * cs, u1 = std::min(W, u0 + cs), v0 = cr * cs, v1 = std::min(H, v0 + cs);
        for (int v = v0; v < v1; ++v)
          for (int u = u0; u < u1; ++u) reassign(v * W + u);
      }
  }
  if (fast_.refine) {
    // Then a flood from the boundary pixels into unlabelled pixels beyond (cells rejected for
    // noise on a far floor), within the distance of the plane and without a depth jump.
    // Only cells next to a cell where some of their planes were not tested need to seed it.
    for (int c : edge_cells_) {
      const int cr = c / gw, cu = c % gw;
      if (use_masks) {
        const uint64_t m = cell_mask_[size_t(c)];
        const bool untested = (cu > 0 && (m & ~cell_mask_[size_t(c - 1)])) ||
                              (cu + 1 < gw && (m & ~cell_mask_[size_t(c + 1)])) ||
                              (cr > 0 && (m & ~cell_mask_[size_t(c - gw)])) ||
                              (cr + 1 < gh && (m & ~cell_mask_[size_t(c + gw)]));
        if (!untested) continue;
      }
      const int u0 = cu * cs, u1 = std::min(W, u0 + cs), v0 = cr * cs, v1 = std::min(H, v0 + cs);
      for (int v = v0; v < v1; ++v)
        for (int u = u0; u < u1; ++u)
          if (labels[v * W + u] >= 0) pixel_queue_.push_back(v * W + u);
    }
    for (size_t head = 0; head < pixel_queue_.size(); ++head) {
      const int i = pixel_queue_[head];
      const int r = labels[i];
      const Eigen::Vector4f& pl = plane_f[size_t(r)];
      const float zi = pts[i].z;
      const float jt = JumpThreshold(jump2, zi);
      const int v = i / W, u = i - v * W;
      const int nbs[4] = {u > 0 ? i - 1 : -1, u + 1 < W ? i + 1 : -1, v > 0 ? i - W : -1,
                          v + 1 < H ? i + W : -1};
      for (int j : nbs) {
        if (j < 0 || labels[j] >= 0) continue;
        const pcl::PointXYZ& q = pts[j];
        if (!std::isfinite(q.z) || std::fabs(q.z - zi) > jt || distance(pl, q) > threshold(q.z))
          continue;
        labels[j] = r;
        add_point(pm[size_t(r)], q, 1.0);
        pixel_queue_.push_back(j);
      }
    }
  }

  // --- 4. Planes refitted from the moments of their labelled pixels -------------------------
  std::vector<int> final_index(static_cast<size_t>(np), -1);
  for (int k = 0; k < np; ++k) {
    if (pm[size_t(k)].n < options_.min_inliers) continue;
    const Fit f = FitPlane(pm[size_t(k)]);
    PlaneRegion region;
    region.coefficients = OrientTowardsOrigin(
        Eigen::Vector4f(float(f.normal.x()), float(f.normal.y()), float(f.normal.z()), float(f.d)));
    region.centroid = f.centroid.cast<float>();
    region.inliers = int(std::lround(pm[size_t(k)].n));
    final_index[size_t(k)] = int(out.planes.size());
    out.planes.push_back(region);
  }
  if (int(out.planes.size()) != np)
    for (int i = 0; i < W * H; ++i)
      if (labels[i] >= 0) labels[i] = final_index[size_t(labels[i])];
  out.timings_ms.emplace_back("refine", MsSince(t0));
  return out;
}

}  // namespace etasim
