#pragma once
// Interval estimates and tests for trial comparisons (issue 13): Student-t intervals of a mean at
// any degrees of freedom, Wilson score intervals of a proportion, the paired t test of two arms
// walked by the same people, and Welch's t test of two arms walked by different people. The t and
// normal quantiles and tail probabilities come from Boost.Math (no table, no normal shortcut
// above 30 degrees of freedom).

#include <vector>

namespace etasim {

struct MeanInterval {
  int n = 0;
  double mean = 0, sd = 0;  ///< sd: sample standard deviation (n - 1); 0 for n < 2
  double lo = 0, hi = 0;    ///< 95 % interval of the mean; lo = hi = mean for n < 2
};

struct ProportionInterval {
  int successes = 0, n = 0;
  double p = 0;           ///< successes / n; 0 for n = 0
  double lo = 0, hi = 1;  ///< 95 % Wilson score interval; [0, 1] for n = 0
};

/// A difference of two arms, b - a, with its 95 % interval and the two-sided t test of "no
/// difference". For the paired test n is the number of pairs; for Welch's it is the two arms'
/// sizes added.
struct DifferenceTest {
  int n = 0;
  double mean = 0;  ///< mean of b - a (paired), or mean(b) - mean(a) (Welch)
  double lo = 0, hi = 0;
  double dof = 0;  ///< degrees of freedom of the t distribution used (Welch: fractional)
  /// t statistic and two-sided p value. Without any spread (every difference equal) the limit:
  /// t = 0, p = 1 for no difference, t = +-inf, p = 0 otherwise. p is NaN with too few values.
  double t = 0;
  double p = 1;
};

/// Two-sided quantile of Student's t: the t with P(|T| <= t) = `coverage` at `dof` (> 0)
/// degrees of freedom (0.95 -> 12.706 at 1, 2.042 at 30, 1.962 at 1000).
double StudentTQuantile(double coverage, double dof);

/// Mean, sample sd and the 95 % Student-t interval mean +- t(0.975, n - 1) sd / sqrt(n).
MeanInterval StudentT95(const std::vector<double>& values);

/// Wilson score 95 % interval of successes / n (Wilson 1927; Newcombe 1998, Stat Med 17:857,
/// method 3): unlike the Wald interval it stays inside [0, 1] and is not empty at 0 or n.
/// Throws std::invalid_argument unless 0 <= successes <= n.
ProportionInterval Wilson95(int successes, int n);

/// Paired t test of b - a over pairs (a[i], b[i]); the vectors must be equally long
/// (std::invalid_argument otherwise). p is NaN below 2 pairs.
DifferenceTest PairedT(const std::vector<double>& a, const std::vector<double>& b);

/// Welch's unequal-variance t test of mean(b) - mean(a) for arms walked by different people
/// (Welch-Satterthwaite degrees of freedom). p is NaN when an arm has fewer than 2 values.
DifferenceTest WelchT(const std::vector<double>& a, const std::vector<double>& b);

}  // namespace etasim
