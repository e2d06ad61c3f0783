// Tests of tools/report/statistics against hand-worked examples and R's type-7 quantile definition.
#include "tools/report/statistics.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

using namespace ctvsim::report;

TEST_CASE("mean and n - 1 standard deviation by hand") {
  // Sum 40 over 8 values; squared deviations 9+1+1+1+0+0+4+16 = 32.
  const std::vector<double> x{2, 4, 4, 4, 5, 5, 7, 9};
  CHECK(sample_mean(x) == doctest::Approx(5.0).epsilon(1e-15));
  CHECK(sample_std(x) == doctest::Approx(std::sqrt(32.0 / 7.0)).epsilon(1e-15));
}

TEST_CASE("type 7 quantiles equal R's quantile(x, type = 7)") {
  // R: quantile(1:10, c(0.1, 0.9)) gives 1.9 and 9.1; quantile(1:10, 0.5) gives 5.5.
  const std::vector<double> one_to_ten{1, 2, 3, 4, 5, 6, 7, 8, 9, 10};
  CHECK(quantile_type7(one_to_ten, 0.1) == doctest::Approx(1.9).epsilon(1e-15));
  CHECK(quantile_type7(one_to_ten, 0.9) == doctest::Approx(9.1).epsilon(1e-15));
  CHECK(quantile_type7(one_to_ten, 0.5) == doctest::Approx(5.5).epsilon(1e-15));
  CHECK(quantile_type7(one_to_ten, 0.0) == 1.0);
  CHECK(quantile_type7(one_to_ten, 1.0) == 10.0);
  // R: quantile(c(3, 1, 4, 1, 5, 9, 2, 6), c(0.1, 0.9)) gives 1.0 and 6.9 (h = 0.7 and 6.3).
  std::vector<double> digits{3, 1, 4, 1, 5, 9, 2, 6};
  std::sort(digits.begin(), digits.end());
  CHECK(quantile_type7(digits, 0.1) == doctest::Approx(1.0).epsilon(1e-15));
  CHECK(quantile_type7(digits, 0.9) == doctest::Approx(6.9).epsilon(1e-15));
  CHECK_THROWS_AS(quantile_type7(digits, 1.1), std::invalid_argument);
}

TEST_CASE("summary of a sample: every statistic by hand") {
  const std::vector<double> x{9, 4, 2, 5, 4, 7, 4, 5};
  const SampleStatistics s = summarise_sample(x);
  CHECK(s.n == 8);
  CHECK(s.mean == doctest::Approx(5.0).epsilon(1e-15));
  CHECK(s.std == doctest::Approx(std::sqrt(32.0 / 7.0)).epsilon(1e-15));
  // Sorted 2 4 4 4 5 5 7 9: p10 at h = 0.7 -> 2 + 0.7 * 2; p90 at h = 6.3 -> 7 + 0.3 * 2.
  CHECK(s.p10 == doctest::Approx(3.4).epsilon(1e-15));
  CHECK(s.p90 == doctest::Approx(7.6).epsilon(1e-15));
  CHECK(s.min == 2.0);
  CHECK(s.max == 9.0);
  // Half-width t(0.975, 7) s / sqrt(n) with the table value t = 2.3646242510.
  const double half_width = 2.3646242510 * std::sqrt(32.0 / 7.0) / std::sqrt(8.0);
  CHECK(s.ci95_low == doctest::Approx(5.0 - half_width).epsilon(1e-9));
  CHECK(s.ci95_high == doctest::Approx(5.0 + half_width).epsilon(1e-9));
}

TEST_CASE("small samples: one value has no spread, none has nothing") {
  const SampleStatistics one = summarise_sample(std::vector<double>{0.04});
  CHECK(one.n == 1);
  CHECK(one.mean == 0.04);
  CHECK(one.p10 == 0.04);
  CHECK(one.p90 == 0.04);
  CHECK(std::isnan(one.std));
  CHECK(std::isnan(one.ci95_low));
  const SampleStatistics none = summarise_sample(std::vector<double>{});
  CHECK(none.n == 0);
  CHECK(std::isnan(none.mean));
  CHECK(std::isnan(none.p90));
  CHECK(std::isnan(none.max));
  CHECK_THROWS_AS(summarise_sample(std::vector<double>{1.0, std::numeric_limits<double>::quiet_NaN()}),
                  std::invalid_argument);
}

TEST_CASE("running statistics equal the two-pass statistics of every prefix") {
  std::vector<double> x;
  for (int i = 0; i < 50; ++i) {
    x.push_back(std::sin(1.3 * i) * 0.1 + 0.05);  // deterministic, irregular values
  }
  const RunningStatistics r = running_statistics(x);
  REQUIRE(r.mean.size() == x.size());
  CHECK(std::isnan(r.std[0]));
  for (std::size_t k = 1; k < x.size(); ++k) {
    const std::vector<double> prefix(x.begin(), x.begin() + static_cast<std::ptrdiff_t>(k + 1));
    CHECK(r.mean[k] == doctest::Approx(sample_mean(prefix)).epsilon(1e-13));
    CHECK(r.std[k] == doctest::Approx(sample_std(prefix)).epsilon(1e-12));
  }
}

TEST_CASE("the confidence interval is clipped to the quantity's range, the other statistics are not") {
  // Four runs without a slide and one at 20%: mean 0.04, std sqrt(0.008), t(0.975, 4) = 2.7764451052.
  const std::vector<double> x{0.0, 0.0, 0.0, 0.0, 0.2};
  const double half_width = 2.7764451052 * std::sqrt(0.008) / std::sqrt(5.0);
  const SampleStatistics free = summarise_sample(x);
  CHECK(free.ci95_low == doctest::Approx(0.04 - half_width).epsilon(1e-9));
  CHECK(free.ci95_low < 0.0);  // the unclipped interval leaves the range of a fraction
  const SampleStatistics clipped = summarise_sample(x, ValueRange{0.0, 1.0});
  CHECK(clipped.ci95_low == 0.0);
  CHECK(clipped.ci95_high == doctest::Approx(0.04 + half_width).epsilon(1e-9));
  CHECK(clipped.mean == free.mean);
  CHECK(clipped.std == free.std);
  // A sample near 1 is clipped from above.
  const SampleStatistics high = summarise_sample(std::vector<double>{1.0, 1.0, 1.0, 1.0, 0.8}, ValueRange{0.0, 1.0});
  CHECK(high.ci95_high == 1.0);
  CHECK(high.ci95_low == doctest::Approx(0.96 - half_width).epsilon(1e-9));
}
