// The incident elevation's phase at a point: a quarter wavelength down-wave lags a quarter period,
// a point across the wave's path is in phase, shifts compose.
#include "physics/waves/elevation_phase.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <complex>
#include <numbers>

namespace ctvsim::waves {
namespace {

constexpr double kPi = std::numbers::pi;

TEST_CASE("elevation phase: down-wave points lag, cross-wave points are in phase, shifts compose") {
  const double k_rad_m = 0.3;
  const double quarter_m = 0.25 * 2.0 * kPi / k_rad_m;
  // Re{E e^{i w t}} at a quarter wavelength down-wave (beta = 0, +x) peaks a quarter period later: E = -i.
  CHECK(std::abs(elevation_phase(k_rad_m, 0.0, quarter_m, 0.0) - std::complex<double>(0.0, -1.0)) < 1e-12);
  // Beta = 90 deg travels toward +y: a point on x lies across the path and is in phase.
  CHECK(std::abs(elevation_phase(k_rad_m, 0.5 * kPi, quarter_m, 0.0) - 1.0) < 1e-12);
  CHECK(std::abs(elevation_phase(k_rad_m, 0.5 * kPi, 0.0, quarter_m) - std::complex<double>(0.0, -1.0)) < 1e-12);
  // Head seas (beta = 180 deg): a point at +x is up-wave and leads.
  CHECK(std::abs(elevation_phase(k_rad_m, kPi, quarter_m, 0.0) - std::complex<double>(0.0, 1.0)) < 1e-12);
  // Unit modulus, and the shift to (x1 + x2, y1 + y2) is the product of the shifts.
  const double beta = 0.7;
  const std::complex<double> a = elevation_phase(k_rad_m, beta, -14.2, 3.0);
  const std::complex<double> b = elevation_phase(k_rad_m, beta, 5.0, -1.0);
  CHECK(std::abs(std::abs(a) - 1.0) < 1e-15);
  CHECK(std::abs(a * b - elevation_phase(k_rad_m, beta, -9.2, 2.0)) < 1e-12);
  CHECK(std::abs(a * std::conj(a) - 1.0) < 1e-15);
}

}  // namespace
}  // namespace ctvsim::waves
