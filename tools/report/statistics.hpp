// Statistics of one criterion over the runs of one case (docs/design/PHYSICS.md section 6).
#pragma once

#include <limits>
#include <span>
#include <vector>

namespace ctvsim::report {

// Summary of a sample of per-run values; NaN where undefined (no values; std and CI need n >= 2).
struct SampleStatistics {
  int n = 0;                   // number of values
  double mean = 0.0;           // arithmetic mean
  double std = 0.0;            // standard deviation with the n - 1 divisor
  double p10 = 0.0;            // first decile, type 7
  double p90 = 0.0;            // last decile, type 7
  double min = 0.0;
  double max = 0.0;
  double ci95_low = 0.0;       // 95% confidence interval of the mean, Student t with n - 1 dof
  double ci95_high = 0.0;
};

// The values a quantity can take; the confidence interval of its mean is clipped to it.
struct ValueRange {
  double lowest = -std::numeric_limits<double>::infinity();
  double highest = std::numeric_limits<double>::infinity();
};

// Arithmetic mean of VALUES (NaN when empty).
double sample_mean(std::span<const double> values);

// Standard deviation with the n - 1 divisor, two-pass (NaN with fewer than two values).
double sample_std(std::span<const double> values);

// Quantile of SORTED (ascending) at probability p in [0, 1] by linear interpolation between order
// statistics, Hyndman and Fan's type 7 (R's default): h = (n - 1) p, x[floor h] + (h - floor h)(x[floor h + 1] - x[floor h]).
double quantile_type7(std::span<const double> sorted, double p);

// Every statistic of VALUES (any order), the 95% confidence interval clipped to RANGE (a fraction's
// interval stays in [0, 1] however few the runs); throws std::invalid_argument for a non-finite value.
SampleStatistics summarise_sample(std::span<const double> values, ValueRange range = {});

// Running mean and standard deviation after each value, in order (convergence against run count).
struct RunningStatistics {
  std::vector<double> mean;    // mean of the first k + 1 values
  std::vector<double> std;     // n - 1 standard deviation of the first k + 1 values (NaN for k = 0)
};

// Running mean and standard deviation of VALUES (Welford's update).
RunningStatistics running_statistics(std::span<const double> values);

}  // namespace ctvsim::report
