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

/// Linear [0, 1] to the sRGB transfer curve [0, 1] (a 4096-step table): what 8-bit cameras deliver.
float LinearToSrgb(float linear);

/// Linear RGB radiance reaching each pixel of a geometry pass: albedo with procedural texture
/// under overhead indoor light and sun patches, the daylight sky where no surface is (windows,
/// open sides), glass blended over what lies behind it. Relative units: 1 is a white surface at
/// the RGB camera's full scale. Shared by the RGB camera (ShadeRgb) and the stereo camera.
class RadianceModel {
 public:
  /// `sun_per_irradiance`: radiance of a white surface per W/m^2 of sun on it, in the same
  /// units as the indoor light (each camera states its own, see sensors/README.md).
  RadianceModel(const Scene& scene, const CameraRays& rays, const Eigen::Isometry3d& X_WC,
                float sun_per_irradiance);
  Eigen::Vector3f At(const GeometryBuffer& g, int u, int v) const;

 private:
  const Scene& scene_;
  const CameraRays& rays_;
  Eigen::Matrix3f R_WC_;
  Eigen::Vector3f o_W_;
  float indoor_, sun_scale_, sky_;
};

/// Shades the RGB image (CV_8UC3, BGR) of a geometry pass cast from X_WC with `rays`.
void ShadeRgb(const GeometryBuffer& g, const Scene& scene, const CameraRays& rays,
              const Eigen::Isometry3d& X_WC, const CounterRng& rng, cv::Mat& bgr);

}  // namespace etasim
