#pragma once
// Scalar maths for the per-pixel sensor loops: exact replacements of libm calls that cost
// more than the pixel's own work, and one documented approximation.

#include <cmath>

namespace etasim {

/// Round to nearest, ties to even: std::nearbyint's value in the default rounding mode (a zero
/// may come out +0 where nearbyint gives -0; the depth model only compares it with 1), without
/// its libm call (which saves and restores the FP environment, on every pixel). Adding
/// 1.5 * 2^23 leaves no fraction bits for |x| < 2^22, so the addition rounds; without
/// -ffast-math the compiler may not fold (x + m) - m back to x. Larger |x| and NaN go to libm.
inline float RoundNearestEven(float x) {
  constexpr float kMagic = 12582912.0f;  // 1.5 * 2^23
  if (!(std::abs(x) < 4194304.0f)) return std::nearbyint(x);
  return (x + kMagic) - kMagic;
}

/// acos to ~7e-5 rad (Abramowitz & Stegun 4.4.45), for x in [0, 1].
inline float FastAcos(float x) {
  return std::sqrt(1.0f - x) * (1.5707288f + x * (-0.2121144f + x * (0.0742610f - 0.0187293f * x)));
}

}  // namespace etasim
