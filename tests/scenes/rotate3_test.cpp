// Rotate3 must give Eigen's product to the bit: the sensors and the detector switched to it
// without changing a byte of their output.

#include "scenes/rotate3.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cstring>
#include <random>

namespace etasim {
namespace {

TEST(Rotate3, SameFloatsAsEigensProduct) {
  std::mt19937 gen(5);
  std::uniform_real_distribution<float> any(-3.0f, 3.0f);
  int differing = 0;
  for (int k = 0; k < 20000; ++k) {
    Eigen::Matrix3f R;
    for (int i = 0; i < 9; ++i) R(i / 3, i % 3) = any(gen);
    if (k % 2)
      R = Eigen::AngleAxisf(any(gen), Eigen::Vector3f(any(gen), any(gen), any(gen)).normalized())
              .toRotationMatrix();
    const Eigen::Vector3f v(any(gen), any(gen), any(gen));
    const Eigen::Vector3f eigen = (R * v).eval(), ours = Rotate3(R, v);
    differing += std::memcmp(eigen.data(), ours.data(), sizeof(float) * 3) != 0;
  }
  EXPECT_EQ(differing, 0);
}

// The other association, (a + b) + c, does differ somewhere: the test above can fail.
TEST(Rotate3, TheOrderOfTheSumsMatters) {
  std::mt19937 gen(6);
  std::uniform_real_distribution<float> any(-3.0f, 3.0f);
  int differing = 0;
  for (int k = 0; k < 20000; ++k) {
    const float a = any(gen), b = any(gen), c = any(gen);
    differing += (a + b) + c != a + (b + c);
  }
  EXPECT_GT(differing, 100);
}

}  // namespace
}  // namespace etasim
