// Tests of engine/fender_contact.cpp with engine/ode_world.cpp: the Coulomb block in ODE, the
// speculative contact of a rigid fender, and a resting contact held through waves.
#include "engine/fender_contact.hpp"

#include <cmath>

#include <doctest/doctest.h>

#include "engine/model_data.hpp"
#include "engine/ode_runtime.hpp"
#include "engine/ode_world.hpp"
#include "engine/simulation.hpp"
#include "tests/engine/landing_case.hpp"
#include "tests/engine/rotated_sphere.hpp"
#include "tests/support/forced_stick_slip.hpp"

using ctvsim::contact::ContactPhase;
using namespace ctvsim::engine;

namespace {

// A 1000 kg "block" carrying the fender, free in surge and heave only, against one vertical tube,
// or against two tubes 0.4 m apart across the fender (redundant supports: how the normal force
// splits between them is not determined, and Coulomb must not depend on it).
OdeWorldSpec block_on_tube(int tubes = 1) {
  OdeWorldSpec spec;
  spec.mass_kg = 1000.0;
  spec.inertia_G_B_kg_m2 = Eigen::Matrix3d::Identity() * 1000.0;
  spec.fender_radius_m = 0.2;
  spec.fender_length_m = 0.6;
  spec.tubes = tubes == 1 ? std::vector<TubeGeometry>{TubeGeometry{0.0, 0.0, -5.0, 50.0, 0.2}}
                          : std::vector<TubeGeometry>{TubeGeometry{0.0, -0.2, -5.0, 50.0, 0.2},
                                                      TubeGeometry{0.0, 0.2, -5.0, 50.0, 0.2}};
  spec.p_WG_W_m = Eigen::Vector3d(-0.4, 0.0, 0.0);  // surfaces just touching
  spec.locked = {false, true, false, true, true, true};
  return spec;
}

// The Coulomb block on TUBES tubes: sticks to mu_s N, slides at mu_d N, decelerates in closed form, re-sticks.
void check_coulomb_block(int tubes) {
  // Reference: Coulomb's law (see tests/physics/contact/stick_slip_test.cpp): pressed by N along +x,
  // pulled up by P = r t until t1 = t_b + 2 s, then by P_low < mu_d N; t_b = mu_s N / r,
  // sliding acceleration (P - mu_d N)/m, deceleration (mu_d N - P_low)/m, stop distance v1^2 / (2 a).
  const OdeThread ode_thread;
  const ctvsim::contact::FrictionLaw law{0.8, 0.6, 0.01};
  const double dt_s = 0.002, m_kg = 1000.0, N_N = 1e4, r_N_s = 100.0, P_low_N = 2000.0;
  const double t_b_s = law.mu_static * N_N / r_N_s;
  const double t1_s = t_b_s + 2.0;
  const double v1_m_s = ((law.mu_static - law.mu_dynamic) * N_N * (t1_s - t_b_s) +
                         0.5 * r_N_s * (t1_s - t_b_s) * (t1_s - t_b_s)) / m_kg;
  const double decel_m_s2 = (law.mu_dynamic * N_N - P_low_N) / m_kg;
  const double stop_distance_m = v1_m_s * v1_m_s / (2.0 * decel_m_s2);

  OdeWorld world(block_on_tube(tubes));
  FenderContact fender(law, std::nullopt, false, dt_s, world.tube_count());
  double t_s = 0.0, breakaway_pull_N = -1.0, z_at_t1_m = 0.0, v_at_t1_m_s = 0.0, z_stop_m = -1.0;
  double max_sliding_friction_dev = 0.0, max_decel_dev = 0.0, z_before_breakaway_m = 0.0;
  double max_normal_dev = 0.0;
  double v_prev_m_s = 0.0;
  const long steps = std::lround((t1_s + 4.0) / dt_s);
  for (long k = 0; k < steps; ++k) {
    const double pull_N = t_s < t1_s - 0.5 * dt_s ? r_N_s * t_s : P_low_N;
    world.add_wrench_at_G(Eigen::Vector3d(N_N, 0.0, pull_N), Eigen::Vector3d::Zero());
    const ContactPhase before = fender.phase();
    fender.step(world);
    t_s += dt_s;
    const ContactPhase after = fender.phase();
    const double z_m = world.p_WG_W().z(), v_m_s = world.v_WG_W().z();
    max_normal_dev = std::max(max_normal_dev, std::abs(fender.normal_N() - N_N) / N_N);
    if (before == ContactPhase::stick && after == ContactPhase::slip && breakaway_pull_N < 0.0) {
      breakaway_pull_N = pull_N;
    }
    if (breakaway_pull_N < 0.0) {
      z_before_breakaway_m = std::max(z_before_breakaway_m, std::abs(z_m));
    }
    if (before == ContactPhase::slip && after == ContactPhase::slip) {
      max_sliding_friction_dev = std::max(
          max_sliding_friction_dev, std::abs(std::abs(fender.friction_vertical_N()) - law.mu_dynamic * N_N) /
                                        (law.mu_dynamic * N_N));
      if (t_s > t1_s + dt_s) {
        max_decel_dev = std::max(max_decel_dev, std::abs((v_prev_m_s - v_m_s) / dt_s - decel_m_s2) / decel_m_s2);
      }
    }
    if (before == ContactPhase::slip && after == ContactPhase::stick && z_stop_m < 0.0) {
      z_stop_m = z_m;
    }
    if (std::abs(t_s - t1_s) < 0.5 * dt_s) {
      z_at_t1_m = z_m;
      v_at_t1_m_s = v_m_s;
    }
    v_prev_m_s = v_m_s;
  }
  CHECK(max_normal_dev < 1e-4);
  // Stuck up to breakaway: only the constraint compliance (world CFM) creeps, < 0.1 mm in 80 s at 8 kN.
  CHECK(z_before_breakaway_m < 1e-4);
  CHECK(breakaway_pull_N == doctest::Approx(law.mu_static * N_N).scale(0.0).epsilon(0.01));
  CHECK(max_sliding_friction_dev < 0.01);
  CHECK(max_decel_dev < 0.01);
  CHECK(v_at_t1_m_s == doctest::Approx(v1_m_s).scale(0.0).epsilon(0.01));
  REQUIRE(z_stop_m > 0.0);
  CHECK(z_stop_m - z_at_t1_m == doctest::Approx(stop_distance_m).scale(0.0).epsilon(0.01));
  CHECK(fender.phase() == ContactPhase::stick);
  CHECK(std::abs(world.v_WG_W().z()) < 1e-5);
  CHECK(fender.friction_vertical_N() == doctest::Approx(-P_low_N).scale(0.0).epsilon(1e-6));
  // Every step, not only those sampled above: Coulomb at the fender as a whole.
  const CoulombDiagnostics& coulomb = fender.diagnostics();
  MESSAGE("slide breach " << coulomb.max_slide_breach << ", stick breach " << coulomb.max_stick_breach << ", "
                          << coulomb.sliding_steps << " sliding steps, at most " << coulomb.max_solves << " solves");
  CHECK(coulomb.sliding_steps > 0);
  CHECK(coulomb.max_slide_breach < 1e-3);
  CHECK(coulomb.max_stick_breach < 1e-3);
}

}  // namespace

TEST_CASE("Coulomb block in ODE on one tube: sticks to mu_s N, slides at mu_d N, decelerates in closed form, re-sticks") {
  check_coulomb_block(1);
}

TEST_CASE("Coulomb block on two redundant tubes: breaks away at mu_s times the total normal force, slides at mu_d N") {
  check_coulomb_block(2);
}

TEST_CASE("a slide that kinetic friction stops is held by static friction against a load between mu_d N and mu_s N") {
  // Reference: Coulomb's law. The block slides up at 0.495 m/s against a 7 kN pull down, with
  // mu_d N = 6 kN and mu_s N = 8 kN: it decelerates at (7 + 6) kN / 1000 kg = 13 m/s^2, stops after
  // 38 ms and 9.42 mm, and stays there, held by 7 kN of static friction (a constant-bound row at
  // mu_d N alone would push it back down through zero velocity and slide on).
  const OdeThread ode_thread;
  const ctvsim::contact::FrictionLaw law{0.8, 0.6, 0.01};
  const double dt_s = 0.002, m_kg = 1000.0, N_N = 1e4, pull_N = -7e3, v0_m_s = 0.495;
  OdeWorld world(block_on_tube(2));
  const double z0_m = world.p_WG_W().z();
  world.set_velocity({0.0, 0.0, v0_m_s}, Eigen::Vector3d::Zero());
  FenderContact fender(law, std::nullopt, false, dt_s, world.tube_count());
  for (int k = 0; k < 500; ++k) {
    world.add_wrench_at_G(Eigen::Vector3d(N_N, 0.0, pull_N), Eigen::Vector3d::Zero());
    fender.step(world);
  }
  const double decel_m_s2 = (law.mu_dynamic * N_N - pull_N) / m_kg;
  const double stop_m = v0_m_s * v0_m_s / (2.0 * decel_m_s2);
  // The semi-implicit step moves by dt v_(n+1), half a step's travel short of the continuous
  // stopping distance: within one step's travel (1 mm).
  CHECK(std::abs(world.p_WG_W().z() - z0_m - stop_m) < v0_m_s * dt_s);
  CHECK(std::abs(world.v_WG_W().z()) < 1e-5);
  CHECK(fender.phase() == ContactPhase::stick);
  CHECK(fender.friction_vertical_N() == doctest::Approx(-pull_N).scale(0.0).epsilon(1e-6));
  CHECK(fender.diagnostics().max_slide_breach < 1e-3);
  CHECK(fender.diagnostics().max_stick_breach < 1e-3);
}

TEST_CASE("forced stick-slip: a block on a spring, pressed onto the tube and shaken along it, runs the steady cycle "
          "of the exact piecewise solution (Den Hartog 1931)") {
  // Reference: tests/support/forced_stick_slip (the exact solution phase by phase). The block is
  // pressed by N along x onto the tube, held by a spring k along the tube and driven by F0 cos(W t).
  const OdeThread ode_thread;
  const double dt_s = 1e-3;
  for (const ctvsim::test::ForcedStickSlipCase c :
       {ctvsim::test::ForcedStickSlipCase{1000.0, 1e5, 1e4, 0.8, 0.6, 1.2e4, 2.0},
        ctvsim::test::ForcedStickSlipCase{1000.0, 4e4, 1e4, 0.8, 0.6, 1.5e4, 3.0}}) {
    CAPTURE(c.stiffness_N_m);
    const ctvsim::test::ForcedStickSlipCycle reference = ctvsim::test::steady_forced_stick_slip(c);
    OdeWorld world(block_on_tube(2));
    const double z0_m = world.p_WG_W().z();
    FenderContact fender({c.mu_static, c.mu_dynamic, 0.01}, std::nullopt, false, dt_s, world.tube_count());
    const long steps_per_period = std::lround(reference.period_s / dt_s);
    const int periods = 30, measured = 5;
    double z_min_m = 1e300, z_max_m = -1e300;
    long stuck_steps = 0;
    for (long k = 0; k < periods * steps_per_period; ++k) {
      const double t_s = static_cast<double>(k) * dt_s;
      const double z_m = world.p_WG_W().z() - z0_m;
      const double along_N = c.force_amplitude_N * std::cos(c.omega_rad_s * t_s) - c.stiffness_N_m * z_m;
      world.add_wrench_at_G(Eigen::Vector3d(c.normal_N, 0.0, along_N), Eigen::Vector3d::Zero());
      fender.step(world);
      if (k >= (periods - measured) * steps_per_period) {
        z_min_m = std::min(z_min_m, world.p_WG_W().z() - z0_m);
        z_max_m = std::max(z_max_m, world.p_WG_W().z() - z0_m);
        stuck_steps += fender.last_step().state == ContactPhase::stick ? 1 : 0;
      }
    }
    const double amplitude_m = 0.5 * (z_max_m - z_min_m);
    const double stick_time_s = static_cast<double>(stuck_steps) * dt_s / measured;
    MESSAGE("slip amplitude " << amplitude_m << " m (reference " << reference.slip_amplitude_m << "), stick time "
                              << stick_time_s << " s per period (reference " << reference.stick_time_s
                              << "), breaches slide " << fender.diagnostics().max_slide_breach << " stick "
                              << fender.diagnostics().max_stick_breach);
    REQUIRE(reference.ever_sticks);
    CHECK(amplitude_m == doctest::Approx(reference.slip_amplitude_m).scale(0.0).epsilon(0.02));
    CHECK(stick_time_s == doctest::Approx(reference.stick_time_s).scale(0.0).epsilon(0.02));
    CHECK(fender.diagnostics().max_slide_breach < 1e-3);
    CHECK(fender.diagnostics().max_stick_breach < 1e-3);
  }
}

TEST_CASE("locks hold sway and yaw exactly and their reactions balance the applied loads") {
  // Reference: a locked DOF does not move, so its reaction is minus the applied load.
  const OdeThread ode_thread;
  OdeWorldSpec spec = block_on_tube();
  spec.tubes.clear();
  spec.inertia_G_B_kg_m2 = Eigen::Vector3d(2e5, 8e5, 9e5).asDiagonal();
  spec.locked = {false, true, false, false, false, true};
  OdeWorld world(spec);
  double max_sway = 0.0, max_yaw = 0.0, max_force_dev = 0.0, max_torque_dev = 0.0;
  const double dt = 0.01;
  for (int k = 0; k < 20000; ++k) {
    const double t = k * dt;
    const Eigen::Vector3d F(100.0 * std::sin(0.7 * t), 5e3 * std::sin(0.5 * t) + 2e3, 50.0 * std::cos(0.9 * t));
    const Eigen::Vector3d T(1e4 * std::sin(0.6 * t), 2e4 * std::sin(0.4 * t), 3e4 * std::cos(0.3 * t) + 1e4);
    // Roll and pitch restoring keeps the free rotations small, as the hull's hydrostatics do.
    const Eigen::Matrix3d R0 = world.R_WB();
    const double roll = std::atan2(R0(2, 1), R0(2, 2)), pitch = -std::asin(R0(2, 0));
    const Eigen::Vector3d T_restoring(-1e6 * roll, -3e6 * pitch, 0.0);
    world.add_wrench_at_G(F, T + T_restoring);
    const Eigen::Matrix3d I_W = R0 * spec.inertia_G_B_kg_m2 * R0.transpose();
    const Eigen::Vector3d w0 = world.w_WB_W();
    world.step(dt);
    // Angular momentum balance of the step as ODE integrates it (semi-implicit, gyroscopic explicit).
    const Eigen::Vector3d inertial = I_W * (world.w_WB_W() - w0) / dt + w0.cross(I_W * w0);
    const Eigen::Vector3d T_total = T + T_restoring;
    const Eigen::Matrix3d R = world.R_WB();
    max_sway = std::max(max_sway, std::abs(world.p_WG_W().y() - spec.p_WG_W_m.y()));
    max_yaw = std::max(max_yaw, std::abs(std::atan2(R(1, 0), R(0, 0))));
    const LockReactions reactions = world.lock_reactions();
    max_force_dev = std::max(max_force_dev, std::abs(reactions.force_W_N.y() + F.y()) / 7e3);
    // The yaw stop's torque (about world z) closes the angular momentum balance of the step.
    max_torque_dev = std::max(max_torque_dev,
                              std::abs(reactions.torque_W_N_m.z() - (inertial.z() - T_total.z())) / 4e4);
  }
  CHECK(max_sway < 1e-6);
  CHECK(max_yaw < 1e-6);
  CHECK(max_force_dev < 1e-3);
  CHECK(max_torque_dev < 1e-3);
}

TEST_CASE("speculative contact: a block flying at a tube lands on its surface, no deeper, and does not rebound") {
  const OdeThread ode_thread;
  OdeWorldSpec spec = block_on_tube();
  spec.contact_margin_m = 0.05;
  spec.p_WG_W_m.x() = -0.43;  // a 30 mm gap
  OdeWorld world(spec);
  FenderContact fender({0.8, 0.6, 1e-3}, std::nullopt, false, 0.01, 1);
  world.set_velocity({2.0, 0.0, 0.0}, Eigen::Vector3d::Zero());  // 20 mm per step
  const double surface_x_m = -0.4;                                // G's x with the surfaces touching
  int first_touch_step = -1;
  for (int k = 0; k < 10; ++k) {
    fender.step(world);
    if (first_touch_step < 0 && fender.tubes()[0].touching) {
      first_touch_step = k;
    }
    // Never through the surface by more than the solver's compliance (CFM: a fraction of a micron).
    CHECK(world.p_WG_W().x() - surface_x_m < 1e-6);
  }
  // Reference (plastic impact, no restitution): the first step covers 20 of the 30 mm, the second
  // closes the last 10 mm and stops on the surface, the momentum 1000 kg x 2 m/s absorbed; then at
  // rest (up to the error correction of that sub-micron overlap).
  CHECK(first_touch_step == 1);
  CHECK(std::abs(world.p_WG_W().x() - surface_x_m) < 1e-6);
  CHECK(std::abs(world.v_WG_W().x()) < 1e-5);
}

TEST_CASE("rigid fender in low waves: the resting contact is held every step, never lost and re-made") {
  REQUIRE_MESSAGE(testing::sphere_available(), "missing: the WAMIT reference runs (tests/data/wamit)");
  const OdeThread ode_thread;
  CaseInputs in = testing::irregular_landing_case(testing::rotated_sphere_prefix(), 0.5, 11.3, 0.0);
  in.simulation.duration_s = 300.0;
  const Model model = build_model(in);
  const ModelData& m = model.data();
  Simulation sim(model, JobKey{3, 0, 0, in.heading_deg, 5});
  long steps_apart = 0;
  double max_normal_N = 0.0, min_normal_N = 1e300, max_surge_load_N = 0.0;
  while (sim.steps_done() < m.n_steps) {
    REQUIRE(sim.step());
    const double normal_N = sim.fender().normal_N();
    steps_apart += sim.fender().last_step().state == ContactPhase::separated ? 1 : 0;
    max_normal_N = std::max(max_normal_N, normal_N);
    min_normal_N = std::min(min_normal_N, normal_N);
    max_surge_load_N = std::max(max_surge_load_N, std::abs(sim.loads().excitation[0]));
  }
  const double thrust_N = sim.thrust_N();
  MESSAGE("normal force " << min_normal_N << " to " << max_normal_N << " N, thrust " << thrust_N
                          << " N, largest surge excitation " << max_surge_load_N << " N, steps apart " << steps_apart);
  // The surge wave load never beats the thrust here, so the tubes must push back every step; a
  // chattering contact shows steps at zero force and impacts far above thrust + surge load.
  REQUIRE(max_surge_load_N < 0.75 * thrust_N);
  CHECK(steps_apart == 0);
  CHECK(min_normal_N > 0.25 * thrust_N);
  CHECK(max_normal_N < 1.75 * thrust_N);
}
