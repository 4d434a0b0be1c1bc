#pragma once
// The Kinect v1 depth model as a pure clean-to-observed transform (as Habitat's
// RedwoodNoiseModel is): geometry in, observed depth out, randomness only from the
// counter-based stream of the frame. Detectors can therefore run on clean and noisy frames.

#include <opencv2/core.hpp>

#include "scenes/material.h"
#include "sensors/counter_rng.h"
#include "sensors/geometry_buffer.h"
#include "sensors/kinect_options.h"

namespace etasim {

/// Intermediate channels, exposed for tests and previews.
struct KinectSignals {
  cv::Mat snr;        ///< CV_32F speckle SNR, 0 where nothing returns
  cv::Mat disparity;  ///< CV_32F clean disparity after window effects, NaN = dropped
};

/// Observed depth (CV_32F, NaN = no reading) and, if `ir` is given, the IR image (CV_16U).
void ApplyKinectDepthModel(const GeometryBuffer& g, const MaterialLibrary& materials,
                           const KinectOptions& options, const CounterRng& rng, cv::Mat& depth,
                           cv::Mat* ir = nullptr, KinectSignals* signals = nullptr);

/// Nguyen et al. 2012 axial sigma (m) at depth z (m) and incidence angle theta (rad).
double NguyenAxialSigma(const KinectOptions& o, double z, double theta);

/// The depth ladder: the k-th representable depth, z_k = steps * f * b / k (m).
inline double LadderDepth(const KinectOptions& o, int k) {
  return o.subpixel_steps * o.intrinsics.fx * o.baseline / k;
}

}  // namespace etasim
