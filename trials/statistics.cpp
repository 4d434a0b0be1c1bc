#include "trials/statistics.h"

#include <boost/math/distributions/normal.hpp>
#include <boost/math/distributions/students_t.hpp>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace etasim {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct Moments {
  int n = 0;
  double mean = 0, var = 0;  ///< var: sample variance (n - 1), 0 for n < 2
};

Moments MomentsOf(const std::vector<double>& v) {
  Moments m;
  m.n = int(v.size());
  if (v.empty()) return m;
  for (double x : v) m.mean += x;
  m.mean /= m.n;
  if (m.n > 1) {
    double ss = 0;
    for (double x : v) ss += (x - m.mean) * (x - m.mean);
    m.var = ss / (m.n - 1);
  }
  return m;
}

// The test of `mean` with standard error `se` at `dof` degrees of freedom (dof > 0).
DifferenceTest TTest(int n, double mean, double se, double dof) {
  DifferenceTest d;
  d.n = n, d.mean = mean, d.dof = dof;
  const double half = StudentTQuantile(0.95, dof) * se;
  d.lo = mean - half, d.hi = mean + half;
  if (se > 0) {
    d.t = mean / se;
    const boost::math::students_t_distribution<double> dist(dof);
    d.p = 2 * boost::math::cdf(boost::math::complement(dist, std::abs(d.t)));
  } else {
    d.t = mean == 0 ? 0.0 : std::copysign(std::numeric_limits<double>::infinity(), mean);
    d.p = mean == 0 ? 1.0 : 0.0;
  }
  return d;
}

}  // namespace

double StudentTQuantile(double coverage, double dof) {
  if (!(coverage > 0 && coverage < 1) || !(dof > 0))
    throw std::invalid_argument("StudentTQuantile: coverage in (0, 1) and dof > 0 required, got " +
                                std::to_string(coverage) + ", " + std::to_string(dof));
  const boost::math::students_t_distribution<double> dist(dof);
  return boost::math::quantile(dist, 0.5 + coverage / 2);
}

MeanInterval StudentT95(const std::vector<double>& values) {
  const Moments m = MomentsOf(values);
  MeanInterval r;
  r.n = m.n, r.mean = m.mean, r.sd = std::sqrt(m.var);
  const double half =
      m.n > 1 ? StudentTQuantile(0.95, m.n - 1) * r.sd / std::sqrt(double(m.n)) : 0.0;
  r.lo = r.mean - half, r.hi = r.mean + half;
  return r;
}

ProportionInterval Wilson95(int successes, int n) {
  if (n < 0 || successes < 0 || successes > n)
    throw std::invalid_argument("Wilson95: 0 <= successes <= n required, got " +
                                std::to_string(successes) + " of " + std::to_string(n));
  ProportionInterval r;
  r.successes = successes, r.n = n;
  if (n == 0) return r;  // nothing observed: every proportion is possible
  static const double z = boost::math::quantile(boost::math::normal_distribution<double>(), 0.975);
  const double p = double(successes) / n, z2n = z * z / n;
  const double centre = (p + z2n / 2) / (1 + z2n);
  const double half = z / (1 + z2n) * std::sqrt(p * (1 - p) / n + z2n / (4 * n));
  r.p = p;
  // At 0 and n the bound is 0 and 1 exactly; rounding must not leave it a hair inside.
  r.lo = successes == 0 ? 0.0 : centre - half;
  r.hi = successes == n ? 1.0 : centre + half;
  return r;
}

DifferenceTest PairedT(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size())
    throw std::invalid_argument("PairedT: arms of " + std::to_string(a.size()) + " and " +
                                std::to_string(b.size()) + " values are not paired");
  std::vector<double> d(a.size());
  for (size_t i = 0; i < a.size(); ++i) d[i] = b[i] - a[i];
  const Moments m = MomentsOf(d);
  if (m.n < 2) {
    DifferenceTest r;
    r.n = m.n, r.mean = r.lo = r.hi = m.mean, r.t = r.p = kNaN;
    return r;
  }
  return TTest(m.n, m.mean, std::sqrt(m.var / m.n), m.n - 1);
}

DifferenceTest WelchT(const std::vector<double>& a, const std::vector<double>& b) {
  const Moments ma = MomentsOf(a), mb = MomentsOf(b);
  const double mean = mb.mean - ma.mean;
  if (ma.n < 2 || mb.n < 2) {
    DifferenceTest r;
    r.n = ma.n + mb.n, r.mean = r.lo = r.hi = mean, r.t = r.p = kNaN;
    return r;
  }
  const double va = ma.var / ma.n, vb = mb.var / mb.n;
  // Welch-Satterthwaite; without any spread the pooled n_a + n_b - 2 (the limit is undefined,
  // and the interval has zero width whatever the dof).
  const double dof = va + vb > 0
                         ? (va + vb) * (va + vb) / (va * va / (ma.n - 1) + vb * vb / (mb.n - 1))
                         : double(ma.n + mb.n - 2);
  return TTest(ma.n + mb.n, mean, std::sqrt(va + vb), dof);
}

}  // namespace etasim
