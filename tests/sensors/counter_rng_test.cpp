#include "sensors/counter_rng.h"

#include <gtest/gtest.h>

#include <cmath>

namespace etasim {
namespace {

TEST(CounterRng, GaussianHasUnitMomentsAndLightTails) {
  const CounterRng rng(42, HashString("test"), 7);
  double sum = 0, sum2 = 0, sum4 = 0;
  const int n = 400000;
  int beyond3 = 0;
  for (int i = 0; i < n; ++i) {
    const double x = rng.Gaussian(uint64_t(i));
    sum += x, sum2 += x * x, sum4 += x * x * x * x;
    beyond3 += std::abs(x) > 3;
  }
  const double mean = sum / n, var = sum2 / n - mean * mean;
  EXPECT_NEAR(mean, 0.0, 0.01);
  EXPECT_NEAR(var, 1.0, 0.02);
  EXPECT_NEAR(sum4 / n, 3.0, 0.1);  // kurtosis of a normal
  EXPECT_NEAR(double(beyond3) / n, 0.0027, 0.0008);
}

TEST(CounterRng, UniformIsUniform) {
  const CounterRng rng(1, 2, 3);
  int bins[10] = {};
  for (int i = 0; i < 100000; ++i) {
    const float u = rng.Uniform(uint64_t(i));
    ASSERT_GE(u, 0.0f);
    ASSERT_LT(u, 1.0f);
    ++bins[int(u * 10)];
  }
  for (int b : bins) EXPECT_NEAR(b, 10000, 400);
}

TEST(CounterRng, PureFunctionOfItsKey) {
  const CounterRng a(5, 6, 7), b(5, 6, 7), other_seed(9, 6, 7), other_frame(5, 6, 8);
  int same_seed = 0, same_frame = 0;
  for (uint64_t i = 0; i < 1000; ++i) {
    EXPECT_EQ(a.Bits(i, 3), b.Bits(i, 3));
    same_seed += a.Bits(i) == other_seed.Bits(i);
    same_frame += a.Bits(i) == other_frame.Bits(i);
    EXPECT_NE(a.Bits(i, 1), a.Bits(i, 2));
  }
  EXPECT_EQ(same_seed, 0);
  EXPECT_EQ(same_frame, 0);
}

}  // namespace
}  // namespace etasim
