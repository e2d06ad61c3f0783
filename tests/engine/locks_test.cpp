// The sway and yaw locks (engine/ode_world.cpp) in 600 s of oblique irregular waves on the landing:
// drift-free, and the sway lock's reaction is the lateral load applied to the vessel.
#include <cmath>

#include <doctest/doctest.h>

#include "engine/model_data.hpp"
#include "engine/ode_runtime.hpp"
#include "engine/simulation.hpp"
#include "tests/engine/landing_case.hpp"
#include "tests/engine/rotated_sphere.hpp"

using namespace ctvsim::engine;

TEST_CASE("locks in 600 s of waves from 45 deg: |sway| < 1 mm, |yaw| < 0.01 deg, reaction = lateral load within 0.1%") {
  REQUIRE_MESSAGE(testing::sphere_available(), "missing: the WAMIT reference runs (tests/data/wamit)");
  const OdeThread ode_thread;
  const CaseInputs in = testing::irregular_landing_case(testing::rotated_sphere_prefix(), 1.75, 11.3, 45.0);
  const Model model = build_model(in);
  const ModelData& m = model.data();
  Simulation sim(model, JobKey{7, 0, 0, in.heading_deg, 3});
  double max_sway_m = 0.0, max_yaw_rad = 0.0, sq_dev = 0.0, sq_load = 0.0;
  while (sim.steps_done() < m.n_steps) {
    REQUIRE(sim.step());
    const Vector6d xi = sim.displacement();
    max_sway_m = std::max(max_sway_m, std::abs(xi[1]));
    max_yaw_rad = std::max(max_yaw_rad, std::abs(xi[5]));
    // Lateral load applied to the vessel in the step: every sway force the engine hands ODE (the
    // hydrodynamic loads, the added-mass share ODE's body does not carry, the fender's contact
    // forces); with sway locked and the lateral friction off only the lock balances it.
    const StepLoads& loads = sim.loads();
    const double applied_N = loads.excitation[1] + loads.radiation_memory[1] + loads.drift[1] + loads.viscous[1] +
                             loads.restoring[1] + loads.thrust[1] + sim.fender().tubes()[0].forces.force_W_N.y() +
                             sim.fender().tubes()[1].forces.force_W_N.y() + sim.remainder_force_W_N().y();
    const double reaction_N = sim.lock_reactions().force_W_N.y();
    if (sim.steps_done() > m.n_ramp_steps) {
      sq_dev += (reaction_N + applied_N) * (reaction_N + applied_N);
      sq_load += applied_N * applied_N;
    }
  }
  const double relative_rms = std::sqrt(sq_dev / sq_load);
  MESSAGE("max |sway| " << max_sway_m << " m, max |yaw| " << max_yaw_rad * 180.0 / M_PI
                        << " deg, RMS(reaction + load) / RMS(load) " << relative_rms << ", RMS load "
                        << std::sqrt(sq_load / static_cast<double>(m.n_steps - m.n_ramp_steps)) << " N");
  CHECK(max_sway_m < 1e-3);
  CHECK(max_yaw_rad * 180.0 / M_PI < 0.01);
  CHECK(relative_rms < 1e-3);
}
