// Tests of physics/waves/band.cpp.
// References: the closed-form Pierson-Moskowitz cumulative exp(-5/4 (wp/w)^4); independent Simpson
// quadrature of the JONSWAP spectrum and of the cos-2s spreading (reference_quadrature.hpp).
#include "physics/waves/band.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <stdexcept>

#include "tests/physics/waves/reference_quadrature.hpp"

using namespace ctvsim::waves;

TEST_CASE("band: Pierson-Moskowitz tails each hold energy_cut / 2 (closed form, 1e-10)") {
  const JonswapSpectrum pm(1.75, 11.3, 1.0);
  for (const double cut : {1e-4, 1e-3, 0.05}) {
    const FrequencyBand band = frequency_band(pm, cut);
    const double wp = pm.omega_peak_rad_s();
    const double below = std::exp(-1.25 * std::pow(wp / band.omega_lo_rad_s, 4));
    const double above = -std::expm1(-1.25 * std::pow(wp / band.omega_hi_rad_s, 4));
    CHECK(below == doctest::Approx(0.5 * cut).epsilon(1e-10));
    CHECK(above == doctest::Approx(0.5 * cut).epsilon(1e-10));
  }
}

TEST_CASE("band: JONSWAP band keeps 1 - energy_cut of m0 (Simpson, 1e-7 of the cut)") {
  const JonswapSpectrum s(1.75, 11.3, 3.3);
  const double cut = 1e-4;
  const FrequencyBand band = frequency_band(s, cut);
  const double wp = s.omega_peak_rad_s();
  const auto g = [&](double w) { return s.density_m2_s(w); };
  const double below = test::simpson_log(g, 0.05 * wp, band.omega_lo_rad_s, wp, 40000) / s.m0_m2();
  const double above = test::simpson_log(g, band.omega_hi_rad_s, 3000.0 * wp, wp, 40000) / s.m0_m2();
  CHECK(below == doctest::Approx(0.5 * cut).epsilon(1e-7));
  CHECK(above == doctest::Approx(0.5 * cut).epsilon(1e-7));
}

TEST_CASE("band: the direction band keeps 1 - energy_cut of the spreading (Simpson, 1e-10)") {
  for (const double spreading_s : {1.0, 2.0, 10.0, 50.0}) {
    const CosineSpreading d(spreading_s);
    const double half_width = direction_half_width_rad(d, 1e-4);
    const auto density = [&](double theta) { return d.density_per_rad(theta); };
    CHECK(test::simpson(density, -half_width, half_width, 40000) == doctest::Approx(1.0 - 1e-4).epsilon(1e-10));
  }
}

TEST_CASE("band: energy_cut outside [kMinEnergyCut, kMaxEnergyCut] throws") {
  const JonswapSpectrum s(1.0, 8.0, 3.3);
  CHECK_THROWS_WITH_AS(frequency_band(s, 0.0), doctest::Contains("energy_cut"), std::invalid_argument);
  CHECK_THROWS_AS(frequency_band(s, 0.2), std::invalid_argument);
  // 1e-16 would ask for the frequency below which 1 - 5e-17 of m0 lies: 1 in double precision.
  CHECK_THROWS_WITH_AS(frequency_band(s, 1e-16), doctest::Contains("[1e-10, 0.1]"), std::invalid_argument);
  const FrequencyBand widest = frequency_band(s, kMinEnergyCut);
  CHECK(std::isfinite(widest.omega_hi_rad_s));
  CHECK(widest.omega_hi_rad_s > frequency_band(s, 1e-4).omega_hi_rad_s);
  CHECK_THROWS_AS(direction_half_width_rad(CosineSpreading(2.0), -1.0), std::invalid_argument);
}
