#include "sensors/kinect_options.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace etasim {

const OptionTable<KinectOptions>& KinectOptions::Table() {
  using K = KinectOptions;
  static const auto t =
      OptionTable<K>()
          .Number("min_range", &K::min_range, "m", Range::Between(0.3, 3.0),
                  "closest reported depth")
          .Number("max_range", &K::max_range, "m", Range::Between(0.4, 10.0),
                  "farthest reported depth")
          .Number("sun_gain", &K::sun_gain, "e-/(W/m^2)", Range::Between(0, 1000),
                  "sunlight electrons in the 830 nm band per W/m^2 and unit reflectance")
          .Rule([](const K& o) {
            return Need(o.max_range >= o.min_range + 0.1, "max_range", o.max_range,
                        ">= min_range + 0.1 = " + FormatValue(o.min_range + 0.1));
          });
  return t;
}

KinectOptions KinectOptions::Qvga() const {
  KinectOptions q = *this;
  q.intrinsics = intrinsics.Downsampled(2);
  q.subpixel_steps = subpixel_steps * 2;
  q.window_px = std::max(3, window_px / 2) | 1;
  q.correlation_px = std::max(1, correlation_px / 2);
  q.edge_jump_px = edge_jump_px / 2;
  q.player_min_pixels = player_min_pixels;  // scaled with the image area by the player mask
  return q;
}

void KinectOptions::Validate() const {
  std::ostringstream bad;
  auto need = [&](bool ok, const char* name, double value, const char* allowed) {
    if (!ok)
      bad << (bad.tellp() > 0 ? "; " : "") << name << " = " << value << " (allowed " << allowed
          << ")";
  };
  auto finite = [](double v) { return std::isfinite(v); };
  need(intrinsics.width >= 8 && intrinsics.width <= 4096, "intrinsics.width", intrinsics.width,
       "8..4096");
  need(intrinsics.height >= 8 && intrinsics.height <= 4096, "intrinsics.height", intrinsics.height,
       "8..4096");
  need(finite(intrinsics.fx) && intrinsics.fx > 0, "intrinsics.fx", intrinsics.fx, "> 0");
  need(finite(intrinsics.fy) && intrinsics.fy > 0, "intrinsics.fy", intrinsics.fy, "> 0");
  need(finite(baseline) && baseline > 0 && baseline < 1, "baseline", baseline, "0..1 m");
  need(finite(min_range) && min_range > 0, "min_range", min_range, "> 0 m");
  need(finite(max_range) && max_range > min_range, "max_range", max_range, "> min_range");
  need(subpixel_steps >= 1 && subpixel_steps <= 64, "subpixel_steps", subpixel_steps, "1..64");
  need(finite(nguyen_a) && nguyen_a >= 0, "nguyen_a", nguyen_a, ">= 0");
  need(finite(nguyen_b) && nguyen_b >= 0, "nguyen_b", nguyen_b, ">= 0");
  need(finite(nguyen_d) && nguyen_d >= 0, "nguyen_d", nguyen_d, ">= 0");
  need(correlation_px >= 1 && correlation_px <= 64, "correlation_px", correlation_px, "1..64");
  need(correlated_fraction >= 0 && correlated_fraction <= 1, "correlated_fraction",
       correlated_fraction, "0..1");
  need(window_px >= 1 && window_px <= 31 && window_px % 2 == 1, "window_px", window_px,
       "odd 1..31");
  need(finite(edge_jump_px) && edge_jump_px > 0, "edge_jump_px", edge_jump_px, "> 0");
  need(min_window_fill >= 0 && min_window_fill <= 1, "min_window_fill", min_window_fill, "0..1");
  need(finite(signal_1m) && signal_1m > 0, "signal_1m", signal_1m, "> 0");
  need(finite(read_noise) && read_noise >= 0, "read_noise", read_noise, ">= 0");
  need(finite(sun_gain) && sun_gain >= 0, "sun_gain", sun_gain, ">= 0");
  need(speckle_sigma >= 0 && speckle_sigma <= 2, "speckle_sigma", speckle_sigma, "0..2");
  need(finite(snr_threshold) && snr_threshold >= 0, "snr_threshold", snr_threshold, ">= 0");
  need(finite(snr_reference) && snr_reference > 0, "snr_reference", snr_reference, "> 0");
  need(finite(grazing_start) && grazing_start > 0 && grazing_start < 1.5708, "grazing_start",
       grazing_start, "0..pi/2 rad");
  need(finite(grazing_end) && grazing_end > grazing_start && grazing_end <= 1.5708, "grazing_end",
       grazing_end, "grazing_start..pi/2 rad");
  need(finite(specular_lobe) && specular_lobe > 0, "specular_lobe", specular_lobe, "> 0");
  need(finite(specular_washout) && specular_washout > 0, "specular_washout", specular_washout,
       "> 0");
  need(finite(player_max_range) && player_max_range > 0, "player_max_range", player_max_range,
       "> 0");
  need(player_edge_miss >= 0 && player_edge_miss <= 1, "player_edge_miss", player_edge_miss,
       "0..1");
  need(player_min_pixels >= 0, "player_min_pixels", player_min_pixels, ">= 0");
  need(finite(accel_noise) && accel_noise >= 0, "accel_noise", accel_noise, ">= 0");
  if (bad.tellp() > 0) throw std::invalid_argument("KinectOptions: " + bad.str());
}

}  // namespace etasim
