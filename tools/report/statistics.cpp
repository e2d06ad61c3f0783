// Statistics of one criterion over the runs of one case.
#include "tools/report/statistics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "scheduler/student_t.hpp"

namespace ctvsim::report {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

}  // namespace

double sample_mean(std::span<const double> values) {
  if (values.empty()) {
    return kNaN;
  }
  double sum = 0.0;
  for (double v : values) {
    sum += v;
  }
  return sum / static_cast<double>(values.size());
}

double sample_std(std::span<const double> values) {
  if (values.size() < 2) {
    return kNaN;
  }
  const double mean = sample_mean(values);
  double sum_squares = 0.0;
  for (double v : values) {
    sum_squares += (v - mean) * (v - mean);
  }
  return std::sqrt(sum_squares / static_cast<double>(values.size() - 1));
}

double quantile_type7(std::span<const double> sorted, double p) {
  if (!(p >= 0.0 && p <= 1.0)) {
    throw std::invalid_argument("quantile_type7: p must lie in [0, 1], got " + std::to_string(p));
  }
  if (sorted.empty()) {
    return kNaN;
  }
  const double h = static_cast<double>(sorted.size() - 1) * p;
  const auto below = static_cast<std::size_t>(std::floor(h));
  if (below + 1 >= sorted.size()) {
    return sorted.back();
  }
  return sorted[below] + (h - static_cast<double>(below)) * (sorted[below + 1] - sorted[below]);
}

SampleStatistics summarise_sample(std::span<const double> values, ValueRange range) {
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (!std::isfinite(values[i])) {
      throw std::invalid_argument("summarise_sample: value " + std::to_string(i) + " is not finite");
    }
  }
  std::vector<double> sorted(values.begin(), values.end());
  std::sort(sorted.begin(), sorted.end());
  SampleStatistics s;
  s.n = static_cast<int>(sorted.size());
  s.mean = sample_mean(values);
  s.std = sample_std(values);
  s.p10 = quantile_type7(sorted, 0.1);
  s.p90 = quantile_type7(sorted, 0.9);
  s.min = sorted.empty() ? kNaN : sorted.front();
  s.max = sorted.empty() ? kNaN : sorted.back();
  if (s.n >= 2) {
    const double half_width = scheduler::student_t_quantile(0.975, s.n - 1.0) * s.std / std::sqrt(static_cast<double>(s.n));
    s.ci95_low = std::max(s.mean - half_width, range.lowest);
    s.ci95_high = std::min(s.mean + half_width, range.highest);
  } else {
    s.ci95_low = kNaN;
    s.ci95_high = kNaN;
  }
  return s;
}

RunningStatistics running_statistics(std::span<const double> values) {
  RunningStatistics r;
  r.mean.reserve(values.size());
  r.std.reserve(values.size());
  double mean = 0.0;
  double m2 = 0.0;  // sum of squared deviations from the running mean
  for (std::size_t k = 0; k < values.size(); ++k) {
    const double delta = values[k] - mean;
    mean += delta / static_cast<double>(k + 1);
    m2 += delta * (values[k] - mean);
    r.mean.push_back(mean);
    r.std.push_back(k == 0 ? kNaN : std::sqrt(m2 / static_cast<double>(k)));
  }
  return r;
}

}  // namespace ctvsim::report
