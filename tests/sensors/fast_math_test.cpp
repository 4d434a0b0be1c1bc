// The per-pixel maths: RoundNearestEven is std::nearbyint exactly; FastAcos within its bound.

#include "sensors/fast_math.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>

namespace etasim {
namespace {

bool SameBits(float a, float b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

TEST(RoundNearestEven, IsNearbyintOnTiesEdgesAndRandomValues) {
  for (float x : {0.5f, 1.5f, 2.5f, -0.5f, -1.5f, -2.5f, 0.49999997f, 1e-30f, -1e-30f, 4194303.5f,
                  -4194303.5f, 4194304.0f, 8388609.0f, 1e30f, -1e30f, 0.0f, -0.0f})
    // The same float; only a zero result may come out as +0 where nearbyint gives -0.
    EXPECT_TRUE(SameBits(RoundNearestEven(x), std::nearbyint(x)) ||
                (std::nearbyint(x) == 0 && RoundNearestEven(x) == 0))
        << x;
  EXPECT_TRUE(std::isnan(RoundNearestEven(std::numeric_limits<float>::quiet_NaN())));
  EXPECT_EQ(RoundNearestEven(std::numeric_limits<float>::infinity()),
            std::numeric_limits<float>::infinity());
  std::mt19937 gen(3);
  std::uniform_real_distribution<float> disparity(-50.0f, 800.0f);  // 1/8 px steps of a disparity
  int differing = 0;
  for (int k = 0; k < 1000000; ++k) {
    const float x = disparity(gen);
    differing += RoundNearestEven(x) != std::nearbyint(x);
  }
  EXPECT_EQ(differing, 0);
}

TEST(FastAcos, WithinItsStatedErrorOnZeroToOne) {
  double worst = 0;
  for (int k = 0; k <= 100000; ++k) {
    const float x = float(k) / 100000.0f;
    worst = std::max(worst, std::abs(double(FastAcos(x)) - std::acos(double(x))));
  }
  EXPECT_LT(worst, 7e-5);
  EXPECT_GT(worst, 1e-6);  // it is an approximation: the bound is not vacuous
}

}  // namespace
}  // namespace etasim
