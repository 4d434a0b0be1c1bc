#pragma once
// etasim's own fast multi-plane extractor on organized clouds, after the published ideas of
// CAPE (Proenca & Gao, IROS 2018: cells fitted by PCA and tested against the sensor's noise
// model, pixel work only at region boundaries) and PEAC (Feng, Taguchi & Kamat, ICRA 2014:
// plane fits from merged first and second moments). Own code; none of theirs is copied.
//
// 1. Cells: the cloud is split into square cells; each cell's first and second moments give its
//    plane (smallest eigenvector of the 3x3 covariance) and mean squared residual (MSE, the
//    smallest eigenvalue). A cell is planar when it has enough valid points, no depth jump
//    between neighbouring pixels (PCL's max_depth_change test) and MSE <= (noise_factor *
//    sigma(z))^2, sigma(z) = sigma_a + sigma_b (z - sigma_c)^2 the Kinect's axial noise.
// 2. Grow: regions grow from the flattest cells over 4-neighbour planar cells whose normal is
//    within the angular threshold (widened for a noisy cell's own normal uncertainty) of the
//    region's plane and whose centroid lies within distance_threshold of it; moments are merged
//    and the plane refitted after every cell. Regions that are one plane (normals within the
//    angle, offsets d within the distance: a floor cut in two by an obstacle) are merged;
//    regions under min_inliers points go.
// 3. Refine: interior cells label their pixels within the threshold of the plane; the pixels of
//    boundary, rejected and unclaimed cells go to the nearest plane among the regions of their
//    3x3 cell neighbourhood (pixel-accurate boundaries, creases split between the two planes).
//    Regions whose pixels mostly fit a larger neighbour (bevels along creases) or that kept
//    under min_inliers pixels are dissolved into their neighbours. A breadth-first flood from
//    the boundaries then adds unlabelled pixels beyond (far, noisy floor whose cells failed)
//    within the threshold and without a depth jump.
// 4. Every plane is refitted from the moments of its labelled pixels (kept up to date while
//    labelling, so without another pass over the image); inliers = labelled pixels.
// At 320x240 it takes ~1 ms on one core, where PCL's normals + OMPS take 7-9 ms.

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "detectors/plane_extraction.h"

namespace etasim {

/// Options of the cell-based path, on top of the shared PlaneExtractionOptions (which give
/// min_inliers, angular_threshold, distance_threshold and max_depth_change).
struct FastPlaneOptions {
  /** Cell side, px. 10 at 320x240 (a 32x24 grid); CAPE uses 20 at 640x480. */
  int cell_size = 10;
  /** Fraction of a cell's pixels that must be valid for it to be fitted. */
  double min_valid_fraction = 0.5;
  /** A cell is planar when its plane-fit MSE <= (noise_factor * sigma(z))^2, sigma(z) the
      axial depth noise at the cell's mean depth (the fit residual is perpendicular to the
      plane, never larger than the axial noise, so 2 leaves margin for oblique views). */
  double noise_factor = 2.0;
  /** Axial noise model sigma(z) = sigma_a + sigma_b (z - sigma_c)^2, m: Nguyen et al. 2012
      without the angular term, the Kinect v1 defaults of KinectOptions. */
  double sigma_a = 0.0012;
  double sigma_b = 0.0019;
  double sigma_c = 0.4;
  /** Region growing: a cell joins when its normal is within max(angular_threshold,
      normal_noise_factor * its own normal's standard error) of the region's, at most
      3 * angular_threshold; the standard error is sqrt(MSE / (n * in-plane variance)). Keeps far,
      noisy cells of one wall in one region; 0 = angular_threshold only. */
  double normal_noise_factor = 2.0;
  /** Pixel refinement threshold: max(distance_threshold, refine_noise_factor * sigma(z));
      2 keeps ~95% of a plane's pixels where the noise exceeds distance_threshold (beyond ~2.5 m
      for the Kinect: 2.8 cm at 3 m, 5 cm at 4 m); 0 keeps the fixed distance_threshold, as PCL's
      refinement does. */
  double refine_noise_factor = 2.0;
  /** A region is dissolved (its pixels given to its neighbours) when at least this fraction of
      its pixels lie within the refinement threshold of a neighbouring plane with more pixels:
      the bevel of cells straddling a crease, or a tilted strip of noisy cells along one. */
  double redundant_fraction = 0.5;
  /** Pixel refinement on (pixel-accurate boundaries); off labels every valid pixel of the
      region cells and nothing else (faster, boundaries on the cell grid). */
  bool refine = true;

  /// Throws std::invalid_argument naming every bad field and its value.
  void Validate() const;
};

class FastPlaneExtractor final : public PlaneExtractor {
 public:
  /// Validates both option sets (std::invalid_argument naming the bad field).
  explicit FastPlaneExtractor(PlaneExtractionOptions options, FastPlaneOptions fast = {});
  /// Not thread-safe: the extractor reuses its buffers between calls.
  PlaneExtraction Extract(const pcl::PointCloud<pcl::PointXYZ>& cloud) override;

  const PlaneExtractionOptions& options() const { return options_; }
  const FastPlaneOptions& fast_options() const { return fast_; }

  /// First and second moments of a point set (sums, double: the covariance is their
  /// difference and float would lose it at a few metres).
  struct Moments {
    double n = 0;
    double sx = 0, sy = 0, sz = 0;
    double sxx = 0, sxy = 0, sxz = 0, syy = 0, syz = 0, szz = 0;
    void Add(const Moments& o);
  };
  /// Plane of a point set: unit normal n (origin on the positive side), n . x + d = 0,
  /// centroid, MSE (smallest covariance eigenvalue) and the middle eigenvalue.
  struct Fit {
    Eigen::Vector3d normal{0, 0, -1};
    double d = 0;
    Eigen::Vector3d centroid{0, 0, 0};
    double mse = 0;
    double spread = 0;
  };
  static Fit FitPlane(const Moments& m);

 private:
  struct Region {
    Moments moments;
    Fit fit;
    int cells = 0;
    int merged_into = -1;  ///< -1 while alive
  };

  double Sigma(double z) const;

  PlaneExtractionOptions options_;
  FastPlaneOptions fast_;
  // Buffers reused between calls.
  std::vector<Moments> cell_moments_;
  std::vector<Fit> cell_fit_;
  std::vector<double> cell_cos_;  ///< cosine of the angle a cell's normal may differ by
  std::vector<uint8_t> cell_planar_;
  std::vector<int> cell_region_;
  std::vector<int> order_, queue_;
  std::vector<Region> regions_;
  std::vector<int> pixel_queue_, edge_cells_;
  std::vector<uint64_t> cell_mask_;
};

}  // namespace etasim
