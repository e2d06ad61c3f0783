// Tests of physics/waves/record_grid.cpp. Reference: the definitions of docs/design/PHYSICS.md
// section 2 (dw <= 2 pi / T_record) and exact integer arithmetic.
#include "physics/waves/record_grid.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

using namespace ctvsim::waves;

TEST_CASE("record grid: 630 s at 0.01 s samples 63001 points on an FFT period of 64000 = 2^9 5^3") {
  const RecordGrid grid = make_record_grid(630.0, 0.01);
  CHECK(grid.n_samples == 63001);
  CHECK(grid.fft_length == 64000);
  CHECK(grid.d_omega_rad_s() <= 2.0 * std::numbers::pi / 630.0);
  CHECK(grid.d_omega_rad_s() == doctest::Approx(2.0 * std::numbers::pi / 640.0).epsilon(1e-15));
}

TEST_CASE("record grid: the FFT length is the smallest multiple of 4 with prime factors <= 5") {
  CHECK(next_fast_fft_length(1) == 4);
  CHECK(next_fast_fft_length(63000) == 64000);
  CHECK(next_fast_fft_length(64000) == 64000);
  CHECK(next_fast_fft_length(6301) == 6400);
  for (std::int64_t n = 1; n < 3000; n += 7) {
    const std::int64_t length = next_fast_fft_length(n);
    CHECK(length >= n);
    CHECK(length % 4 == 0);
    std::int64_t rest = length;
    for (const std::int64_t p : {2, 3, 5}) {
      while (rest % p == 0) {
        rest /= p;
      }
    }
    CHECK(rest == 1);
    for (std::int64_t smaller = (n + 3) / 4 * 4; smaller < length; smaller += 4) {
      std::int64_t r = smaller;
      for (const std::int64_t p : {2, 3, 5}) {
        while (r % p == 0) {
          r /= p;
        }
      }
      CHECK(r != 1);
    }
  }
}

TEST_CASE("record grid: records not a multiple of dt round up; bad input throws") {
  const RecordGrid grid = make_record_grid(10.05, 0.1);
  CHECK(grid.n_samples == 102);
  CHECK(static_cast<double>(grid.n_samples - 1) * grid.dt_s >= 10.05);
  CHECK(grid.fft_period_s() >= 10.05);
  CHECK_THROWS_AS(make_record_grid(0.0, 0.01), std::invalid_argument);
  CHECK_THROWS_AS(make_record_grid(10.0, -0.01), std::invalid_argument);
  CHECK_THROWS_AS(make_record_grid(1e9, 1e-3), std::invalid_argument);
}
