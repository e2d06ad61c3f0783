// Regular waves on the WAMIT sphere (engine/simulation.cpp: excitation synthesis, radiation memory
// by state space and by convolution, extra damping, restoring in ODE) against the frequency-domain
// RAO X = F / (C - w^2 (M + A(w)) + i w (B(w) + B_extra)) of the same database (physics/hydro/rao.hpp).
#include <cmath>
#include <complex>
#include <string>
#include <vector>

#include <doctest/doctest.h>

#include "engine/model_data.hpp"
#include "engine/ode_runtime.hpp"
#include "engine/simulation.hpp"
#include "physics/hydro/rao.hpp"
#include "physics/hydro/wamit_reader.hpp"
#include "physics/waves/heading.hpp"
#include "tests/engine/sphere_case.hpp"

using namespace ctvsim::engine;

namespace {

// Complex amplitude X of x(t) = Re{X e^{i w t}} + c by least squares over samples (t, x).
std::complex<double> complex_amplitude(const std::vector<double>& t, const std::vector<double>& x, double w) {
  Eigen::MatrixXd A(static_cast<Eigen::Index>(t.size()), 3);
  Eigen::VectorXd b(static_cast<Eigen::Index>(t.size()));
  for (std::size_t k = 0; k < t.size(); ++k) {
    const auto r = static_cast<Eigen::Index>(k);
    A(r, 0) = std::cos(w * t[k]);
    A(r, 1) = std::sin(w * t[k]);
    A(r, 2) = 1.0;
    b(r) = x[k];
  }
  const Eigen::Vector3d c = A.colPivHouseholderQr().solve(b);
  return {c(0), -c(1)};
}

}  // namespace

TEST_CASE("regular waves on the WAMIT sphere: heave and pitch RAO within 2% and 5 deg, state space and convolution") {
  REQUIRE_MESSAGE(testing::sphere_available(), "missing: the WAMIT reference runs (tests/data/wamit)");
  const OdeThread ode_thread;
  const std::array<bool, 6> free{false, false, true, false, true, false};
  const ctvsim::hydro::HydroDatabase db = ctvsim::hydro::read_wamit(testing::sphere_prefix(), {});
  const auto body = ctvsim::hydro::select_body(db, 0);
  // Database frequencies nearest these, from long to short waves, away from the lightly damped
  // pitch resonance; extra linear pitch damping (in both models) settles the start-up transient.
  const std::vector<double> omegas_rad_s{0.5, 1.0, 1.44, 2.0, 3.0, 5.0};
  const double pitch_damping_N_m_s = 1.2e6;
  for (const RadiationMethod method : {RadiationMethod::state_space, RadiationMethod::convolution}) {
    for (const double w_target : omegas_rad_s) {
      std::size_t k_db = 0;
      for (std::size_t k = 0; k < body.omega_rad_s.size(); ++k) {
        if (std::abs(body.omega_rad_s[k] - w_target) < std::abs(body.omega_rad_s[k_db] - w_target)) {
          k_db = k;
        }
      }
      const double w = body.omega_rad_s[k_db];
      CaseInputs in = testing::sphere_case(free, method);
      in.sea_state.height_m = 0.2;
      in.sea_state.period_s = 2.0 * M_PI / w;
      in.simulation.ramp_s = 40.0;
      in.simulation.duration_s = std::max(60.0, 8.0 * in.sea_state.period_s);
      in.vessel.damping.linear[4] = pitch_damping_N_m_s;
      const Model model = build_model(in);
      const ModelData& m = model.data();

      ctvsim::hydro::RaoSystem system;
      system.mass = m.M_rb_O;
      system.restoring = m.C_O;
      system.extra_linear_damping(4, 4) = pitch_damping_N_m_s;
      system.free = free;
      system.lock_point_m = m.p_OG_B_m;
      const auto raos = ctvsim::hydro::response_amplitude_operators(
          body, system, ctvsim::waves::propagation_angle_rad(in.heading_deg));

      Simulation sim(model, JobKey{0, 0, 0, in.heading_deg, 0});
      std::vector<double> t, eta, heave, pitch;
      // Fit over the last whole periods (at least 5) after the ramp and 20 s of settling.
      const double t_fit_s = in.simulation.ramp_s + in.simulation.duration_s -
                             std::floor((in.simulation.duration_s - 20.0) / in.sea_state.period_s) * in.sea_state.period_s;
      while (sim.steps_done() < m.n_steps) {
        REQUIRE(sim.step());
        if (sim.time_s() >= t_fit_s - 1e-9) {
          const Vector6d xi = sim.displacement();
          t.push_back(sim.time_s());
          eta.push_back(sim.elevation_at_fender_m());
          heave.push_back(xi[2]);
          pitch.push_back(xi[4]);
        }
      }
      const std::complex<double> E = complex_amplitude(t, eta, w);
      CHECK(std::abs(E) == doctest::Approx(0.1).scale(0.0).epsilon(1e-6));
      for (const int dof : {2, 4}) {
        const std::complex<double> X_td = complex_amplitude(t, dof == 2 ? heave : pitch, w) / E;
        const std::complex<double> X_fd = raos[k_db][dof];
        const double phase_error_deg = std::abs(std::arg(X_td / X_fd)) * 180.0 / M_PI;
        MESSAGE((method == RadiationMethod::state_space ? "state space" : "convolution")
                << ", w = " << w << " rad/s, " << std::string(ctvsim::hydro::dof_name(dof)) << ": |X| " << std::abs(X_td)
                << " vs " << std::abs(X_fd) << ", phase error " << phase_error_deg << " deg");
        CHECK(std::abs(X_td) == doctest::Approx(std::abs(X_fd)).scale(0.0).epsilon(0.02));
        CHECK(phase_error_deg < 5.0);
      }
    }
  }
}
