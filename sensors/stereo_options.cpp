#include "sensors/stereo_options.h"

#include <cmath>
#include <stdexcept>

namespace etasim {

const OptionTable<StereoOptions>& StereoOptions::Table() {
  using S = StereoOptions;
  static const auto t =
      OptionTable<S>()
          .Number("baseline", &S::baseline, "m", Range::Between(0.01, 1.0),
                  "distance between the two cameras")
          .Number("min_range", &S::min_range, "m", Range::Between(0.1, 10.0),
                  "closest depth matching is meant for")
          .Number("max_range", &S::max_range, "m", Range::Between(0.2, 100.0),
                  "farthest depth matching is meant for")
          .Angle("rectification_error_deg", &S::rectification_error, Range::Between(-2, 2),
                 "pitch of the right camera left after rectification (1 mrad = 0.0573 deg)")
          .Number("sun_per_irradiance", &S::sun_per_irradiance, "1/(W/m^2)", Range::Between(0, 10),
                  "white-surface radiance per W/m^2 of sun, in indoor-light units")
          .Number("full_well", &S::full_well, "e-", Range::Between(100, 1e6), "pixel saturation")
          .Number("read_noise", &S::read_noise, "e-", Range::Between(0, 1000), "read noise rms")
          .Bool("auto_exposure", &S::auto_exposure,
                "meter the left image's median (false: fixed_exposure)")
          .Number("exposure_target", &S::exposure_target, "", Range::Between(0.01, 1),
                  "linear level of the metered median")
          .Number("max_exposure", &S::max_exposure, "e-/radiance", Range::Positive(),
                  "longest exposure")
          .Number("fixed_exposure", &S::fixed_exposure, "e-/radiance", Range::Positive(),
                  "exposure without auto exposure")
          .Number("max_gain", &S::max_gain, "", Range::Between(1, 64),
                  "largest analogue gain of auto exposure")
          .Number("accel_noise", &S::accel_noise, "m/s^2", Range::Between(0, 10),
                  "accelerometer white noise")
          .Rule([](const S& o) {
            return Need(o.max_range >= o.min_range + 0.1, "max_range", o.max_range,
                        ">= min_range + 0.1 = " + FormatValue(o.min_range + 0.1));
          });
  return t;
}

StereoOptions StereoOptions::AtTrialResolution(bool full) const {
  if (full) return *this;
  StereoOptions q = *this;
  q.intrinsics = intrinsics.Downsampled(2);
  return q;
}

void StereoOptions::Validate() const {
  std::string bad;
  auto need = [&](bool ok, const std::string& what) {
    if (!ok) bad += (bad.empty() ? "" : "; ") + what;
  };
  const PinholeIntrinsics& K = intrinsics;
  need(K.width >= 8 && K.width <= 4096,
       "intrinsics.width = " + std::to_string(K.width) + " (allowed 8..4096)");
  need(K.height >= 8 && K.height <= 4096,
       "intrinsics.height = " + std::to_string(K.height) + " (allowed 8..4096)");
  need(std::isfinite(K.fx) && K.fx > 0, "intrinsics.fx = " + FormatValue(K.fx) + " (allowed > 0)");
  need(std::isfinite(K.fy) && K.fy > 0, "intrinsics.fy = " + FormatValue(K.fy) + " (allowed > 0)");
  try {
    Table().Validate(*this);
  } catch (const std::invalid_argument& e) {
    need(false, e.what());
  }
  if (!bad.empty()) throw std::invalid_argument("StereoOptions: " + bad);
}

}  // namespace etasim
