// Free decay of the WAMIT sphere (engine/simulation.cpp, the Cummins equation in ODE) against the
// natural frequency of the frequency-domain model: the root of C_ii - w^2 (M_ii + A_ii(w)) = 0 from
// the same database (physics/hydro/natural_frequency.hpp).
#include <cmath>
#include <string>
#include <vector>

#include <doctest/doctest.h>

#include "engine/model_data.hpp"
#include "engine/ode_runtime.hpp"
#include "engine/simulation.hpp"
#include "physics/hydro/natural_frequency.hpp"
#include "physics/hydro/wamit_reader.hpp"
#include "tests/engine/sphere_case.hpp"

using namespace ctvsim::engine;

namespace {

// Mean period between the zero up-crossings of x (linear interpolation), over the first CYCLES.
double upcrossing_period_s(const std::vector<double>& t, const std::vector<double>& x, int cycles) {
  std::vector<double> crossings;
  for (std::size_t k = 1; k < x.size() && static_cast<int>(crossings.size()) <= cycles; ++k) {
    if (x[k - 1] < 0.0 && x[k] >= 0.0) {
      crossings.push_back(t[k - 1] + (t[k] - t[k - 1]) * (-x[k - 1]) / (x[k] - x[k - 1]));
    }
  }
  REQUIRE(static_cast<int>(crossings.size()) > cycles);
  return (crossings.back() - crossings.front()) / cycles;
}

// Damping ratio from the logarithmic decrement of successive positive peaks of x.
double damping_ratio(const std::vector<double>& x) {
  std::vector<double> peaks;
  for (std::size_t k = 1; k + 1 < x.size() && peaks.size() < 3; ++k) {
    if (x[k] > x[k - 1] && x[k] >= x[k + 1] && x[k] > 0.0) {
      peaks.push_back(x[k]);
    }
  }
  REQUIRE(peaks.size() >= 2);
  const double delta = std::log(peaks[0] / peaks[1]);
  return delta / std::sqrt(4.0 * M_PI * M_PI + delta * delta);
}

// Runs a decay from DXI and checks each DOF of CHECK against the database's natural period.
void check_decay(const std::array<bool, 6>& free, const Vector6d& dxi, RadiationMethod method) {
  const OdeThread ode_thread;
  const Model model = build_model(testing::sphere_case(free, method));
  const ModelData& m = model.data();
  const ctvsim::hydro::HydroDatabase db = ctvsim::hydro::read_wamit(testing::sphere_prefix(), {});
  const auto body = ctvsim::hydro::select_body(db, 0);
  const auto omega_n = ctvsim::hydro::natural_frequencies(body, m.M_rb_O, m.C_O, m.free, m.p_OG_B_m);
  Simulation sim(model, JobKey{});
  sim.displace(dxi);
  std::vector<double> t;
  std::array<std::vector<double>, 6> x;
  const Vector6d xi_eq = Eigen::Map<const Vector6d>(m.equilibrium.xi.data());
  while (sim.steps_done() < m.n_steps) {
    REQUIRE(sim.step());
    t.push_back(sim.time_s());
    const Vector6d xi = sim.displacement() - xi_eq;
    for (int i = 0; i < 6; ++i) {
      x[static_cast<std::size_t>(i)].push_back(xi[i]);
    }
  }
  for (int i = 0; i < 6; ++i) {
    if (dxi[i] == 0.0) {
      continue;
    }
    REQUIRE(omega_n[static_cast<std::size_t>(i)].has_value());
    const double T_n_s = 2.0 * M_PI / *omega_n[static_cast<std::size_t>(i)];
    const auto& xs = x[static_cast<std::size_t>(i)];
    const double zeta = damping_ratio(xs);
    const double T_d_s = upcrossing_period_s(t, xs, 3);
    MESSAGE(std::string(ctvsim::hydro::dof_name(i)) << ": decay period " << T_d_s << " s (damping ratio " << zeta
                                                    << "); root of C - w^2 (M + A(w)): " << T_n_s << " s");
    CHECK(T_d_s == doctest::Approx(T_n_s).scale(0.0).epsilon(0.01));
  }
}

}  // namespace

TEST_CASE("free decay of the WAMIT sphere, heave only: period of the root of C - w^2 (M + A(w)) within 1%") {
  REQUIRE_MESSAGE(testing::sphere_available(), "missing: the WAMIT reference runs (tests/data/wamit)");
  Vector6d dxi = Vector6d::Zero();
  dxi[2] = 0.2;
  check_decay({false, false, true, false, false, false}, dxi, RadiationMethod::state_space);
  check_decay({false, false, true, false, false, false}, dxi, RadiationMethod::convolution);
}

TEST_CASE("free decay of the WAMIT sphere, heave, roll and pitch together, within 1%") {
  REQUIRE_MESSAGE(testing::sphere_available(), "missing: the WAMIT reference runs (tests/data/wamit)");
  Vector6d dxi = Vector6d::Zero();
  dxi[2] = 0.2;
  dxi[3] = 0.03;
  dxi[4] = -0.05;
  check_decay({false, false, true, true, true, false}, dxi, RadiationMethod::state_space);
}
