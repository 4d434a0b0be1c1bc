#pragma once
// A Kinect-SDK-like player index image: the SDK segments people from depth and writes a
// player index (1..6) into the low bits of each depth pixel. It misses people beyond its
// tracking range, small or partly visible people, and pixels along their outline.

#include <opencv2/core.hpp>

#include "scenes/scene.h"
#include "sensors/counter_rng.h"
#include "sensors/geometry_buffer.h"

namespace etasim {

struct PlayerMaskOptions {
  double max_range = 4.0;  ///< m; Kinect SDK skeletal tracking range 0.8-4 m.
  double edge_miss = 0.5;  ///< probability of losing an outline pixel.
  int min_pixels = 600;    ///< at 640x480; scaled with the image area.
};

/// CV_8U player index (0 = none) from the sensed surfaces and the observed depth (a pixel
/// without depth has no player index, as in the SDK).
void ComputePlayerMask(const GeometryBuffer& g, const Scene& scene, const cv::Mat& observed_depth,
                       const PlayerMaskOptions& options, const CounterRng& rng, cv::Mat& player);

}  // namespace etasim
