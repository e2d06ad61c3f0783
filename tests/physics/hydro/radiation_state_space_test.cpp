// State-space radiation model against the direct convolution of the same retardation functions
// (reference: the convolution integral, trapezoid rule at the engine step) on a broadband record.
#include "physics/hydro/radiation_state_space.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <random>

#include "physics/hydro/radiation_convolution.hpp"
#include "physics/hydro/wamit_reader.hpp"
#include "tests/physics/hydro/validation_data.hpp"

namespace ctvsim::hydro {
namespace {

// A broadband velocity record: 200 components over 0.05..4 rad/s, equal amplitude, phases from a
// fixed-seed mt19937_64 mapped to [0, 2 pi) by our own code; unit RMS.
Eigen::VectorXd broadband_record(int n_steps, double dt, std::uint64_t seed) {
  std::mt19937_64 gen(seed);
  const int n_comp = 200;
  Eigen::VectorXd v = Eigen::VectorXd::Zero(n_steps);
  for (int c = 0; c < n_comp; ++c) {
    const double w = 0.05 + (4.0 - 0.05) * c / (n_comp - 1);
    const double phase = 2.0 * std::numbers::pi * static_cast<double>(gen() >> 11) * 0x1.0p-53;
    for (int k = 0; k < n_steps; ++k) v(k) += std::cos(w * k * dt + phase);
  }
  return v * std::sqrt(2.0 / n_comp);
}

// Relative RMS difference of the pair (i, j) force between the state-space and convolution models.
double pair_rms_error(const PairFit& pair, const RetardationFunctions& k, const Eigen::VectorXd& v) {
  StateSpaceFit one;
  one.n_modes = k.n_modes;
  one.pairs.push_back(pair);
  const RadiationStateSpace ss = discretise(one, k.dt_s);
  RadiationConvolution conv = make_convolution(k, 1e-3);
  for (std::size_t p = 0; p < conv.pairs.size(); ++p) {
    if (conv.pairs[p] == std::make_pair(pair.i, pair.j)) {
      const Eigen::VectorXd col = conv.kernels.col(static_cast<Eigen::Index>(p));
      conv.pairs = {conv.pairs[p]};
      conv.kernels = col;
      break;
    }
  }
  REQUIRE(conv.pairs.size() == 1);
  auto s_ss = make_state(ss);
  auto s_cv = make_state(conv);
  Eigen::VectorXd vel = Eigen::VectorXd::Zero(k.n_modes), f_ss(k.n_modes), f_cv(k.n_modes);
  double err2 = 0.0, ref2 = 0.0;
  for (Eigen::Index s = 0; s < v.size(); ++s) {
    vel(pair.j) = v(s);
    advance(ss, s_ss, vel, f_ss);
    advance(conv, s_cv, vel, f_cv);
    err2 += std::pow(f_ss(pair.i) - f_cv(pair.i), 2);
    ref2 += std::pow(f_cv(pair.i), 2);
  }
  return std::sqrt(err2 / ref2);
}

// Checks every significant pair of the radiation data of DB; PASSIVITY_FLOOR bounds the
// passivity margin (nothing checked when NaN).
void check_database(const HydroDatabase& db, double passivity_floor) {
  const RadiationData data = radiation_data(db);
  const RetardationFunctions k = retardation_functions(data, {});
  const StateSpaceFit fit = fit_state_space(k, {});
  CHECK(max_pole_real_part(fit) < 0.0);
  const double margin = passivity_margin(fit, db.omega_rad_s);
  MESSAGE(db.source << ": passivity margin " << margin);
  if (!std::isnan(passivity_floor)) CHECK(margin >= passivity_floor);
  const Eigen::VectorXd v = broadband_record(20000, k.dt_s, 20261212);
  double worst = 0.0;
  int worst_order = 0;
  for (const auto& pair : fit.pairs) {
    const double e = pair_rms_error(pair, k, v);
    CHECK_MESSAGE(e <= 0.01, db.source << " pair (" << pair.i + 1 << "," << pair.j + 1 << "): rel RMS " << e
                                       << ", order " << pair.order << ", K fit error " << pair.relative_rms_error);
    worst = std::max(worst, e);
    worst_order = std::max(worst_order, pair.order);
  }
  MESSAGE(db.source << ": " << fit.pairs.size() << " pairs, worst rel RMS " << worst << ", max order " << worst_order);
}

TEST_CASE("state space matches direct convolution within 1% RMS: sphere and RM3") {
  REQUIRE_MESSAGE(test::have_validation_data(), "missing: the WAMIT reference runs (tests/data/wamit)");
  // The sphere's database itself has a scaled B matrix eigenvalue of -0.020 at 8.4 rad/s (irregular
  // frequency): the fit must be no less passive. RM3's coupled 12 x 12 data reach -0.039 (1.28 rad/s)
  // and the per-pair fit -0.098: reported, not enforced (no passivity enforcement in the fit).
  check_database(read_wamit(test::validation_prefix("Sphere", "sphere")), -0.0205);
  check_database(read_wamit(test::validation_prefix("RM3", "rm3")), std::numeric_limits<double>::quiet_NaN());
}

}  // namespace
}  // namespace ctvsim::hydro
