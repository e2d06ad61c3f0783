// Tests of physics/waves/synthesis.cpp.
// Reference: the direct sum over every component (synthesise_direct_sum, and the cosine form of
// docs/design/PHYSICS.md section 2 in elevation_direct); the FFT synthesis must equal it within
// 1e-9 of the signal's standard deviation at every sample.
#include "physics/waves/synthesis.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "physics/waves/discretisation.hpp"
#include "physics/waves/realisation.hpp"

using namespace ctvsim::waves;

namespace {

// A short-crested JONSWAP realisation on `grid` (energy_cut 1e-2 keeps the direct sums small).
WaveComponents short_crested(const RecordGrid& grid, int n_directions) {
  SeaState sea;
  sea.hs_m = 1.75;
  sea.tp_s = 11.3;
  sea.gamma = 3.3;
  sea.spreading_s = 10.0;
  sea.heading_deg = 30.0;
  WaveSettings settings;
  settings.energy_cut = 1e-2;
  settings.n_directions = n_directions;
  const WaveDiscretisation d = discretise(sea, settings, Water{25.0, 9.81}, grid);
  return realise(d, PhaseKey{2026, 0, 30.0, 1});
}

// Largest |a - b| over all samples of column s, relative to the standard deviation of b's column.
double max_error_in_std(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, Eigen::Index s) {
  const Eigen::VectorXd reference = b.col(s);
  const double mean = reference.mean();
  const double std_dev = std::sqrt((reference.array() - mean).square().mean());
  return (a.col(s) - reference).cwiseAbs().maxCoeff() / std_dev;
}

}  // namespace

TEST_CASE("synthesis: FFT equals the direct sum within 1e-9 std at every sample, for several signals") {
  const RecordGrid grid = make_record_grid(200.0, 0.05);
  const WaveComponents c = short_crested(grid, 9);
  REQUIRE(c.first_harmonic.has_value());
  // Signals: elevation at the origin, elevation at a fender-like point, and an excitation-like
  // transfer with frequency- and direction-dependent magnitude and phase.
  std::vector<Eigen::MatrixXcd> transfers{elevation_transfer(c, 0.0, 0.0), elevation_transfer(c, 30.0, -12.0),
                                          Eigen::MatrixXcd(c.n_frequencies(), c.n_directions())};
  for (Eigen::Index j = 0; j < c.n_directions(); ++j) {
    for (Eigen::Index i = 0; i < c.n_frequencies(); ++i) {
      transfers[2](i, j) = std::polar(1e5 * (1.0 + c.omega_rad_s(i)), 0.7 * c.beta_rad(j) - 2.0 * c.omega_rad_s(i));
    }
  }
  WaveSynthesiser synthesiser(grid);
  Eigen::MatrixXd series;
  synthesiser.synthesise(c, transfers, series);
  REQUIRE(series.rows() == grid.n_samples);
  REQUIRE(series.cols() == 3);
  const Eigen::MatrixXd direct = synthesise_direct_sum(c, transfers);
  for (Eigen::Index s = 0; s < 3; ++s) {
    MESSAGE("signal " << s << ": max |FFT - direct| = " << max_error_in_std(series, direct, s) << " std");
    CHECK(max_error_in_std(series, direct, s) < 1e-9);
  }
  // Elevation against the cosine form written out in docs/design/PHYSICS.md section 2.
  Eigen::MatrixXd cosine_form(grid.n_samples, 2);
  for (Eigen::Index k = 0; k < grid.n_samples; ++k) {
    const double t = static_cast<double>(k) * grid.dt_s;
    cosine_form(k, 0) = elevation_direct(c, 0.0, 0.0, t);
    cosine_form(k, 1) = elevation_direct(c, 30.0, -12.0, t);
  }
  CHECK(max_error_in_std(series, cosine_form, 0) < 1e-9);
  CHECK(max_error_in_std(series, cosine_form, 1) < 1e-9);
}

TEST_CASE("synthesis: a record one FFT period long wraps its last sample onto the first") {
  const RecordGrid grid = make_record_grid(50.0, 0.5);
  REQUIRE(grid.fft_length == 100);
  REQUIRE(grid.n_samples == 101);
  const WaveComponents c = short_crested(grid, 3);
  const std::vector<Eigen::MatrixXcd> transfers{elevation_transfer(c, 5.0, 5.0)};
  WaveSynthesiser synthesiser(grid);
  Eigen::MatrixXd series;
  synthesiser.synthesise(c, transfers, series);
  CHECK(max_error_in_std(series, synthesise_direct_sum(c, transfers), 0) < 1e-9);
}

TEST_CASE("synthesis: regular waves on and off the FFT grid equal (H/2) cos(w t) (1e-12 of H)") {
  for (const double period_s : {8.0, 11.3}) {
    SeaState sea;
    sea.kind = SeaStateKind::regular;
    sea.height_m = 1.2;
    sea.period_s = period_s;
    const RecordGrid grid = make_record_grid(630.0, 0.01);
    const WaveComponents c = realise(discretise(sea, WaveSettings{}, Water{}, grid), PhaseKey{});
    CHECK(c.first_harmonic.has_value() == (period_s == 8.0));
    WaveSynthesiser synthesiser(grid);
    Eigen::MatrixXd series;
    synthesiser.synthesise(c, std::vector<Eigen::MatrixXcd>{elevation_transfer(c, 0.0, 0.0)}, series);
    double max_error = 0.0;
    for (Eigen::Index k = 0; k < grid.n_samples; ++k) {
      const double t = static_cast<double>(k) * grid.dt_s;
      max_error = std::max(max_error, std::abs(series(k, 0) - 0.6 * std::cos(2.0 * std::numbers::pi / period_s * t)));
    }
    CHECK(max_error < 1.2e-12);
  }
}

TEST_CASE("synthesis: reusing a synthesiser gives identical bits (no stale scratch)") {
  const RecordGrid grid = make_record_grid(100.0, 0.1);
  const WaveComponents a = short_crested(grid, 5);
  SeaState sea;
  sea.hs_m = 1.0;
  sea.tp_s = 5.0;
  const WaveComponents b = realise(discretise(sea, WaveSettings{}, Water{}, grid), PhaseKey{1, 1, 0.0, 1});
  WaveSynthesiser synthesiser(grid);
  Eigen::MatrixXd first;
  Eigen::MatrixXd other;
  Eigen::MatrixXd again;
  synthesiser.synthesise(a, std::vector<Eigen::MatrixXcd>{elevation_transfer(a, 0.0, 0.0)}, first);
  synthesiser.synthesise(b, std::vector<Eigen::MatrixXcd>{elevation_transfer(b, 0.0, 0.0)}, other);
  synthesiser.synthesise(a, std::vector<Eigen::MatrixXcd>{elevation_transfer(a, 0.0, 0.0)}, again);
  CHECK((first.array() == again.array()).all());
}

TEST_CASE("synthesis: shapes and grids that disagree throw") {
  const RecordGrid grid = make_record_grid(100.0, 0.1);
  const WaveComponents c = short_crested(grid, 5);
  WaveSynthesiser synthesiser(grid);
  Eigen::MatrixXd series;
  const std::vector<Eigen::MatrixXcd> wrong{Eigen::MatrixXcd::Ones(c.n_frequencies(), c.n_directions() + 1)};
  CHECK_THROWS_AS(synthesiser.synthesise(c, wrong, series), std::invalid_argument);
  WaveSynthesiser other(make_record_grid(100.0, 0.05));
  const std::vector<Eigen::MatrixXcd> right{elevation_transfer(c, 0.0, 0.0)};
  CHECK_THROWS_AS(other.synthesise(c, right, series), std::invalid_argument);
}
