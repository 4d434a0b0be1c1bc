// The interval and test code against published values (issue 13): Student-t quantiles from
// the usual t tables, Wilson intervals from Newcombe (1998, Stat Med 17:857, Table I/II), and
// the paired and Welch tests on Student's sleep data (Cushny & Peebles 1905, R's `sleep`; the
// values are R's t.test output), plus a paired example computed by hand.

#include "trials/statistics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

namespace etasim {
namespace {

TEST(StatisticsTest, StudentTQuantileMatchesTheTable) {
  // Two-sided 95 %: t(0.975, dof). 1.960 would be wrong at every one of these.
  EXPECT_NEAR(StudentTQuantile(0.95, 1), 12.706, 5e-4);
  EXPECT_NEAR(StudentTQuantile(0.95, 5), 2.571, 5e-4);
  EXPECT_NEAR(StudentTQuantile(0.95, 30), 2.042, 5e-4);
  EXPECT_NEAR(StudentTQuantile(0.95, 59), 2.001, 5e-4);
  EXPECT_NEAR(StudentTQuantile(0.95, 1000), 1.962, 5e-4);
  EXPECT_NEAR(StudentTQuantile(0.99, 10), 3.169, 5e-4);  // another coverage: 0.995 quantile
  EXPECT_THROW(StudentTQuantile(0.95, 0), std::invalid_argument);
  EXPECT_THROW(StudentTQuantile(1.0, 5), std::invalid_argument);
}

TEST(StatisticsTest, StudentT95UsesTheQuantileOfItsDegreesOfFreedom) {
  // 60 values alternating 0 and 2: mean 1, sd sqrt(60/59); the half width is t(0.975, 59) sd /
  // sqrt(60) = 2.001 * 1.00844 / 7.74597 = 0.26049 (the old table's 1.96 gave 0.25518).
  std::vector<double> v;
  for (int i = 0; i < 60; ++i) v.push_back(i % 2 ? 2.0 : 0.0);
  const MeanInterval m = StudentT95(v);
  EXPECT_EQ(m.n, 60);
  EXPECT_DOUBLE_EQ(m.mean, 1.0);
  EXPECT_NEAR(m.sd, std::sqrt(60.0 / 59.0), 1e-12);
  EXPECT_NEAR(m.hi - m.mean, 0.26049, 5e-5);
  EXPECT_NEAR(m.mean - m.lo, 0.26049, 5e-5);
  // Too few values for an interval: it collapses to the mean.
  const MeanInterval one = StudentT95({3.5});
  EXPECT_EQ(one.n, 1);
  EXPECT_DOUBLE_EQ(one.lo, 3.5);
  EXPECT_DOUBLE_EQ(one.hi, 3.5);
  EXPECT_EQ(StudentT95({}).n, 0);
}

TEST(StatisticsTest, WilsonMatchesPublishedIntervals) {
  struct Case {
    int k, n;
    double lo, hi;
  };
  // Newcombe (1998) Table I, method 3 (Wilson, no continuity correction): 81/263 and 0/10 (with
  // 10/10 its mirror); 5/10 from the formula by hand: centre 0.5, half 0.26341.
  for (const Case& c :
       {Case{0, 10, 0.0, 0.2775}, Case{5, 10, 0.2366, 0.7634}, Case{10, 10, 0.7225, 1.0},
        Case{81, 263, 0.2553, 0.3662}, Case{15, 148, 0.0624, 0.1605}}) {
    const ProportionInterval w = Wilson95(c.k, c.n);
    EXPECT_NEAR(w.p, double(c.k) / c.n, 1e-12) << c.k << "/" << c.n;
    EXPECT_NEAR(w.lo, c.lo, 6e-5) << c.k << "/" << c.n;
    EXPECT_NEAR(w.hi, c.hi, 6e-5) << c.k << "/" << c.n;
  }
  // Nothing observed: every proportion is possible.
  const ProportionInterval none = Wilson95(0, 0);
  EXPECT_DOUBLE_EQ(none.lo, 0.0);
  EXPECT_DOUBLE_EQ(none.hi, 1.0);
  EXPECT_THROW(Wilson95(11, 10), std::invalid_argument);
  EXPECT_THROW(Wilson95(-1, 10), std::invalid_argument);
}

// Student's sleep data: extra hours of sleep with drug 1 and drug 2, the same 10 patients.
const std::vector<double> kDrug1 = {0.7, -1.6, -0.2, -1.2, -0.1, 3.4, 3.7, 0.8, 0.0, 2.0};
const std::vector<double> kDrug2 = {1.9, 0.8, 1.1, 0.1, -0.1, 4.4, 5.5, 1.6, 4.6, 3.4};

TEST(StatisticsTest, PairedTMatchesTheSleepData) {
  // R: t.test(extra ~ group, data = sleep, paired = TRUE) -> t = -4.0621, df = 9,
  // p-value = 0.002833, 95 % CI -2.4598858 -0.7001142 (group 1 - group 2; here b - a = 2 - 1).
  const DifferenceTest d = PairedT(kDrug1, kDrug2);
  EXPECT_EQ(d.n, 10);
  EXPECT_DOUBLE_EQ(d.dof, 9);
  EXPECT_NEAR(d.mean, 1.58, 1e-12);
  EXPECT_NEAR(d.t, 4.0621, 5e-5);
  EXPECT_NEAR(d.p, 0.002833, 5e-7);
  EXPECT_NEAR(d.lo, 0.7001142, 5e-7);
  EXPECT_NEAR(d.hi, 2.4598858, 5e-7);
  EXPECT_THROW(PairedT({1, 2}, {1}), std::invalid_argument);
}

TEST(StatisticsTest, PairedTMatchesAHandComputedExample) {
  // b - a = {1, 2, 2, 0, 3}: mean 1.6, sum of squares 5.2, sd sqrt(1.3) = 1.140175,
  // se 0.509902, t = 3.137858 at 4 dof; t(0.975, 4) = 2.776445: 1.6 +- 1.415715.
  const DifferenceTest d = PairedT({1, 2, 3, 4, 5}, {2, 4, 5, 4, 8});
  EXPECT_NEAR(d.mean, 1.6, 1e-12);
  EXPECT_NEAR(d.t, 3.137858, 1e-6);
  EXPECT_NEAR(d.lo, 0.184285, 1e-6);
  EXPECT_NEAR(d.hi, 3.015715, 1e-6);
  EXPECT_GT(d.p, 0.025);  // between the 0.05 and 0.025 two-sided columns at 4 dof
  EXPECT_LT(d.p, 0.05);
  // The same differences for everyone: no spread, the limit of the test.
  const DifferenceTest same = PairedT({1, 2, 3}, {2, 3, 4});
  EXPECT_TRUE(std::isinf(same.t) && same.t > 0);
  EXPECT_DOUBLE_EQ(same.p, 0.0);
  const DifferenceTest zero = PairedT({1, 2, 3}, {1, 2, 3});
  EXPECT_DOUBLE_EQ(zero.t, 0.0);
  EXPECT_DOUBLE_EQ(zero.p, 1.0);
  EXPECT_TRUE(std::isnan(PairedT({1}, {2}).p));
}

TEST(StatisticsTest, WelchTMatchesTheSleepData) {
  // R: t.test(extra ~ group, data = sleep) (Welch) -> t = -1.8608, df = 17.776,
  // p-value = 0.07939, 95 % CI -3.3654832 0.2054832 (group 1 - group 2).
  const DifferenceTest d = WelchT(kDrug1, kDrug2);
  EXPECT_EQ(d.n, 20);
  EXPECT_NEAR(d.mean, 1.58, 1e-12);
  EXPECT_NEAR(d.dof, 17.776, 5e-4);
  EXPECT_NEAR(d.t, 1.8608, 5e-5);
  EXPECT_NEAR(d.p, 0.07939, 5e-6);
  EXPECT_NEAR(d.lo, -0.2054832, 5e-7);
  EXPECT_NEAR(d.hi, 3.3654832, 5e-7);
  EXPECT_TRUE(std::isnan(WelchT({1}, {1, 2}).p));
}

}  // namespace
}  // namespace etasim
