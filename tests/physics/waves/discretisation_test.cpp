// Tests of physics/waves/discretisation.cpp.
// References: m0 = Hs^2/16 (exact by construction); m1, m2 against independent Simpson integration of
// the continuous spectrum (reference_quadrature.hpp), over the discretised cells and over (0, infinity);
// dispersion and heading conventions of their own tests; energy fractions of the band tests.
#include "physics/waves/discretisation.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "physics/waves/band.hpp"
#include "physics/waves/heading.hpp"
#include "physics/waves/spectrum.hpp"
#include "physics/waves/spreading.hpp"
#include "tests/physics/waves/reference_quadrature.hpp"

using namespace ctvsim::waves;

namespace {

SeaState paper_sea(double spreading_s) {
  SeaState sea;
  sea.hs_m = 1.75;
  sea.tp_s = 11.3;
  sea.gamma = 3.3;
  sea.spreading_s = spreading_s;
  sea.heading_deg = 30.0;
  return sea;
}

// Discretised moment m_n = sum_ij w_i^n a_ij^2 / 2.
double discrete_moment(const WaveDiscretisation& d, int n) {
  double sum = 0.0;
  for (Eigen::Index i = 0; i < d.omega_rad_s.size(); ++i) {
    sum += std::pow(d.omega_rad_s(i), n) * 0.5 * d.amplitude_m.row(i).squaredNorm();
  }
  return sum;
}

}  // namespace

TEST_CASE("discretisation: m0 is exactly Hs^2/16, frequencies are FFT harmonics, dw <= 2 pi / T_record") {
  const RecordGrid grid = make_record_grid(630.0, 0.01);
  for (const double spreading_s : {std::numeric_limits<double>::infinity(), 2.0, 10.0}) {
    const WaveDiscretisation d = discretise(paper_sea(spreading_s), WaveSettings{}, Water{25.0, 9.81}, grid);
    CHECK(0.5 * d.amplitude_m.squaredNorm() == doctest::Approx(1.75 * 1.75 / 16.0).epsilon(1e-13));
    REQUIRE(d.first_harmonic.has_value());
    const double d_omega = grid.d_omega_rad_s();
    CHECK(d_omega <= 2.0 * std::numbers::pi / 630.0);
    for (Eigen::Index i = 0; i < d.omega_rad_s.size(); ++i) {
      CHECK(d.omega_rad_s(i) == static_cast<double>(*d.first_harmonic + i) * d_omega);
      CHECK(d.k_rad_m(i) == wavenumber_rad_m(d.omega_rad_s(i), Water{25.0, 9.81}));
    }
    CHECK(d.report.n_frequencies == d.omega_rad_s.size());
    CHECK(d.report.n_directions == d.beta_rad.size());
  }
}

TEST_CASE("discretisation: the band cells hold the band and the report states what is cut") {
  const RecordGrid grid = make_record_grid(630.0, 0.01);
  const WaveSettings settings;
  const WaveDiscretisation d = discretise(paper_sea(10.0), settings, Water{}, grid);
  const JonswapSpectrum spectrum(1.75, 11.3, 3.3);
  const FrequencyBand band = frequency_band(spectrum, settings.energy_cut);
  const double d_omega = grid.d_omega_rad_s();
  CHECK(d.omega_rad_s(0) - 0.5 * d_omega <= band.omega_lo_rad_s);
  CHECK(d.omega_rad_s(d.omega_rad_s.size() - 1) + 0.5 * d_omega >= band.omega_hi_rad_s);
  // Cells reach past the band edges by up to half a cell: each tail cut is at most energy_cut / 2.
  CHECK(d.report.frequency_cut_below <= 0.5 * settings.energy_cut * (1.0 + 1e-9));
  CHECK(d.report.frequency_cut_above <= 0.5 * settings.energy_cut * (1.0 + 1e-9));
  CHECK(d.report.frequency_cut_below > 0.0);
  CHECK(d.report.frequency_cut_above > 0.0);
  CHECK(d.report.direction_cut == doctest::Approx(settings.energy_cut).epsilon(1e-8));
  // The rescaling restores what the cut removed, up to the midpoint rule's error (< 1e-4 here).
  const double kept = 1.0 - d.report.frequency_cut_below - d.report.frequency_cut_above;
  CHECK(d.report.frequency_normalisation * kept == doctest::Approx(1.0).epsilon(1e-4));
  CHECK(d.report.direction_normalisation * (1.0 - d.report.direction_cut) == doctest::Approx(1.0).epsilon(1e-4));
  CHECK(d.report.spectrum_normalisation == spectrum.normalisation());
}

TEST_CASE("discretisation: m0, m1, m2 match the continuous spectrum (Simpson): 1e-4 over the cells, cut-limited overall") {
  const RecordGrid grid = make_record_grid(630.0, 0.01);
  const WaveDiscretisation d = discretise(paper_sea(std::numeric_limits<double>::infinity()), WaveSettings{},
                                          Water{}, grid);
  const JonswapSpectrum spectrum(1.75, 11.3, 3.3);
  const double wp = spectrum.omega_peak_rad_s();
  const double d_omega = grid.d_omega_rad_s();
  const double cells_lo = d.omega_rad_s(0) - 0.5 * d_omega;
  const double cells_hi = d.omega_rad_s(d.omega_rad_s.size() - 1) + 0.5 * d_omega;
  for (const int n : {0, 1, 2}) {
    const auto g = [&](double w) { return std::pow(w, n) * spectrum.density_m2_s(w); };
    const double over_cells = d.report.frequency_normalisation * test::simpson_log(g, cells_lo, cells_hi, wp, 40000);
    const double overall = test::simpson_log(g, 0.05 * wp, 3000.0 * wp, wp, 40000);
    // Over the same cells, only the midpoint rule differs: O(dw^2 / sigma_w^2 / 24) with cancellation.
    CHECK(discrete_moment(d, n) == doctest::Approx(over_cells).epsilon(1e-4));
    // Against (0, infinity): the upper tail cut above ~12 wp removes < 0.1 % of m1 and < 1 % of m2.
    CHECK(discrete_moment(d, n) == doctest::Approx(overall).epsilon(n == 0 ? 1e-12 : (n == 1 ? 1e-3 : 1e-2)));
  }
}

TEST_CASE("discretisation: directions are cell centres around BETA of the mean heading, weighted by D") {
  const RecordGrid grid = make_record_grid(300.0, 0.05);
  WaveSettings settings;
  settings.n_directions = 11;
  const WaveDiscretisation d = discretise(paper_sea(4.0), settings, Water{}, grid);
  REQUIRE(d.beta_rad.size() == 11);
  const double beta_mean = propagation_angle_rad(30.0);
  CHECK(d.beta_rad(5) == doctest::Approx(beta_mean).epsilon(1e-15));
  const CosineSpreading spreading(4.0);
  const double half_width = direction_half_width_rad(spreading, settings.energy_cut);
  for (Eigen::Index j = 0; j < 11; ++j) {
    CHECK(d.beta_rad(j) - beta_mean == doctest::Approx(-half_width + (j + 0.5) * 2.0 * half_width / 11.0).epsilon(1e-13));
    // Column energy over total energy = normalised D(theta_j) d_theta.
    const double share = d.amplitude_m.col(j).squaredNorm() / d.amplitude_m.squaredNorm();
    const double weight = spreading.density_per_rad(d.beta_rad(j) - beta_mean) * d.report.d_theta_rad *
                          d.report.direction_normalisation;
    CHECK(share == doctest::Approx(weight).epsilon(1e-12));
  }
}

TEST_CASE("discretisation: a regular wave has amplitude H/2 at BETA of its heading") {
  SeaState sea;
  sea.kind = SeaStateKind::regular;
  sea.height_m = 2.0;
  sea.period_s = 8.0;
  sea.heading_deg = 90.0;
  const RecordGrid grid = make_record_grid(630.0, 0.01);
  const WaveDiscretisation d = discretise(sea, WaveSettings{}, Water{10.0, 9.81}, grid);
  CHECK(d.amplitude_m(0, 0) == 1.0);
  CHECK(d.beta_rad(0) == std::numbers::pi / 2.0);
  CHECK(d.omega_rad_s(0) == doctest::Approx(2.0 * std::numbers::pi / 8.0).epsilon(1e-15));
  REQUIRE(d.first_harmonic.has_value());
  CHECK(*d.first_harmonic == 80);
  CHECK(d.regular);
}

TEST_CASE("discretisation: a frequency cap ends the components there and leaves the energy above out (closed-form tail)") {
  const RecordGrid grid = make_record_grid(630.0, 0.01);
  const JonswapSpectrum spectrum(1.75, 11.3, 3.3);
  const double d_omega = grid.d_omega_rad_s();
  WaveSettings settings;
  const WaveDiscretisation free_band = discretise(paper_sea(10.0), settings, Water{}, grid);
  settings.omega_max_rad_s = 1.2;  // well inside the band (its upper edge is near 4 rad/s)
  const BandHarmonics h = band_harmonics(spectrum, settings, grid);
  CHECK(h.capped);
  CHECK(static_cast<double>(h.last) * d_omega <= 1.2);
  CHECK(static_cast<double>(h.last + 1) * d_omega > 1.2);
  const WaveDiscretisation d = discretise(paper_sea(10.0), settings, Water{}, grid);
  CHECK(d.omega_rad_s.maxCoeff() == static_cast<double>(h.last) * d_omega);
  CHECK(d.omega_rad_s(0) == free_band.omega_rad_s(0));
  // What is left out is the spectrum above the last cell's edge, and m0 is short of Hs^2/16 by it.
  const double above = spectrum.energy_fraction_above((static_cast<double>(h.last) + 0.5) * d_omega);
  CHECK(above > 1e-2);  // a share far above the energy cut: the cap is what removed it
  CHECK(d.report.frequency_cut_above == above);
  CHECK(0.5 * d.amplitude_m.squaredNorm() == doctest::Approx(1.75 * 1.75 / 16.0 * (1.0 - above)).epsilon(1e-12));
  // Below the components the cap leaves the band as it was.
  CHECK(d.report.frequency_cut_below == free_band.report.frequency_cut_below);
  // A cap above the band changes nothing; one below the band's first cell is refused.
  settings.omega_max_rad_s = 50.0;
  CHECK_FALSE(band_harmonics(spectrum, settings, grid).capped);
  CHECK(0.5 * discretise(paper_sea(10.0), settings, Water{}, grid).amplitude_m.squaredNorm() ==
        doctest::Approx(1.75 * 1.75 / 16.0).epsilon(1e-13));
  settings.omega_max_rad_s = 0.1;
  CHECK_THROWS_WITH_AS(discretise(paper_sea(10.0), settings, Water{}, grid),
                       doctest::Contains("lies below the wave band's lower edge"), std::invalid_argument);
}

TEST_CASE("discretisation: a band beyond Nyquist and invalid input throw") {
  SeaState sea = paper_sea(10.0);
  sea.tp_s = 3.0;
  CHECK_THROWS_WITH_AS(discretise(sea, WaveSettings{}, Water{}, make_record_grid(100.0, 0.5)),
                       doctest::Contains("Nyquist"), std::invalid_argument);
  sea = paper_sea(10.0);
  sea.hs_m = 0.0;
  CHECK_THROWS_AS(discretise(sea, WaveSettings{}, Water{}, make_record_grid(100.0, 0.1)), std::invalid_argument);
  WaveSettings settings;
  settings.n_directions = 4;
  CHECK_THROWS_AS(discretise(paper_sea(10.0), settings, Water{}, make_record_grid(100.0, 0.1)), std::invalid_argument);
}
