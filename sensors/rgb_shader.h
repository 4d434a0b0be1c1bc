#pragma once
// The RGB camera (registered to the IR camera, as the Kinect SDK's aligned streams are):
// albedo with procedural texture, indoor light from overhead, sun patches, a sky behind
// windows and open sides, sensor noise. Enough for colour-based stair detection and for
// looking at; not a photometric renderer.

#include <opencv2/core.hpp>

#include "scenes/scene.h"
#include "sensors/camera_rays.h"
#include "sensors/counter_rng.h"
#include "sensors/geometry_buffer.h"

namespace etasim {

/// Texture modulation factor (around 1) of `texture` at world point p with normal n.
float TextureFactor(const Texture& texture, const Eigen::Vector3f& p, const Eigen::Vector3f& n);

/// Shades the RGB image (CV_8UC3, BGR) of a geometry pass cast from X_WC with `rays`.
void ShadeRgb(const GeometryBuffer& g, const Scene& scene, const CameraRays& rays, const Eigen::Isometry3d& X_WC,
              const CounterRng& rng, cv::Mat& bgr);

}  // namespace etasim
