// The vessel pushed on the landing in calm water for 600 s (engine/static_equilibrium.cpp and the
// whole step): no slip, no drift, a steady contact force, and the trim of an equilibrium solved
// independently here.
#include <cmath>

#include <doctest/doctest.h>

#include "engine/model_data.hpp"
#include "engine/ode_runtime.hpp"
#include "engine/rigid_body.hpp"
#include "engine/simulation.hpp"
#include "tests/engine/landing_case.hpp"

using namespace ctvsim::engine;

namespace {

struct Trim {
  double heave_m = 0.0;   // displacement of O
  double pitch_rad = 0.0;
  double normal_N = 0.0;  // fender normal force, both tubes
};

// Reference: heave and pitch balance of [K33 K35; K35 K55] (z, theta) = (F_z, M_y) about O with the
// thrust T along the pitched hull's x axis at the propellers, and the tubes' reaction N = T cos(theta)
// along -x at the fender (moments r x F with r rotated by the pitch), iterated to convergence.
Trim independent_trim(const CaseInputs& in) {
  const double K33 = *in.vessel.restoring.K33_N_m, K55 = *in.vessel.restoring.K55_N_m_rad;
  const double K35 = *in.vessel.restoring.K35_N_rad;
  const double T = in.operation.thrust_fraction * in.vessel.propulsion.bollard_pull_N;
  Trim trim;
  for (int iteration = 0; iteration < 200; ++iteration) {
    const double c = std::cos(trim.pitch_rad), s = std::sin(trim.pitch_rad);
    // Pitch theta about y: a body vector (x, z) turns to (x c + z s, -x s + z c); the hull x axis to (c, -s).
    const auto lever_z = [&](const Eigen::Vector3d& r) { return -r.x() * s + r.z() * c; };
    const auto lever_x = [&](const Eigen::Vector3d& r) { return r.x() * c + r.z() * s; };
    const Eigen::Vector3d p = testing::kPropellerPort_B_m;
    const double Fx = T * c, Fz = -T * s;
    const double N = Fx;
    const double My = (lever_z(p) * Fx - lever_x(p) * Fz) + lever_z(testing::kFender_B_m) * (-N);
    const double det = K33 * K55 - K35 * K35;
    trim.heave_m = (K55 * Fz - K35 * My) / det;
    trim.pitch_rad = (K33 * My - K35 * Fz) / det;
    trim.normal_N = N;
  }
  return trim;
}

// Runs the calm case IN and checks stick, drift and trim; the tubes' normals are NORMAL_X_COSINE
// off the x axis (1 on their front faces).
void check_calm(const CaseInputs& in, double normal_x_cosine = 1.0) {
  const OdeThread ode_thread;
  const Model model = build_model(in);
  const ModelData& m = model.data();
  const Trim ref = independent_trim(in);
  Simulation sim(model, JobKey{0, 0, 0, in.heading_deg, 0});
  REQUIRE(sim.step());
  const Eigen::Vector3d F0 = sim.fender_position_W();
  const double normal_ref_N = ref.normal_N / normal_x_cosine;
  double max_drift_m = 0.0, heave_sum = 0.0, pitch_sum = 0.0, normal_sum = 0.0, normal_worst_N = 0.0;
  long samples = 0, not_stuck = 0;
  while (sim.steps_done() < m.n_steps) {
    REQUIRE(sim.step());
    max_drift_m = std::max(max_drift_m, (sim.fender_position_W() - F0).norm());
    not_stuck += sim.fender().last_step().state == ctvsim::contact::ContactPhase::stick ? 0 : 1;
    const Vector6d xi = sim.displacement();
    heave_sum += xi[2];
    pitch_sum += xi[4];
    normal_sum += sim.fender().normal_N();
    normal_worst_N = std::max(normal_worst_N, std::abs(sim.fender().normal_N() - normal_ref_N));
    ++samples;
  }
  const double heave_m = heave_sum / static_cast<double>(samples);
  const double pitch_rad = pitch_sum / static_cast<double>(samples);
  MESSAGE("trim: heave " << heave_m << " m (reference " << ref.heave_m << "), pitch " << pitch_rad
                         << " rad (reference " << ref.pitch_rad << "), normal " << normal_sum / samples
                         << " N (reference " << normal_ref_N << ", worst step off by " << normal_worst_N
                         << " N), fender drift " << max_drift_m << " m");
  CHECK(not_stuck == 0);
  CHECK(max_drift_m < 1e-3);
  CHECK(heave_m == doctest::Approx(ref.heave_m).scale(0.0).epsilon(0.01));
  CHECK(pitch_rad == doctest::Approx(ref.pitch_rad).scale(0.0).epsilon(0.01));
  CHECK(normal_sum / static_cast<double>(samples) == doctest::Approx(normal_ref_N).scale(0.0).epsilon(0.01));
  // A resting contact is held every step: a contact lost and re-made (chatter) shows as steps at
  // zero force and impacts at about twice the static force.
  CHECK(normal_worst_N < 0.01 * normal_ref_N);
  CHECK(m.equilibrium.xi[4] == doctest::Approx(ref.pitch_rad).scale(0.0).epsilon(1e-6));
  CHECK(m.equilibrium.xi[2] == doctest::Approx(ref.heave_m).scale(0.0).epsilon(1e-6));
}

}  // namespace

TEST_CASE("calm water, rigid fender: 600 s stuck, drift < 1 mm, trim of the independent equilibrium within 1%") {
  REQUIRE_MESSAGE(testing::sphere_available(), "missing: the WAMIT reference runs (tests/data/wamit)");
  check_calm(testing::landing_case());
}

TEST_CASE("calm water, fender ends between the tubes: wedged on their inner sides, same trim") {
  REQUIRE_MESSAGE(testing::sphere_available(), "missing: the WAMIT reference runs (tests/data/wamit)");
  // The campaign's ctv25 fender (0.6 m straight, radius 0.25 m) on tubes 1.2 m apart (radius 0.2 m):
  // its end caps rest on the tubes' inner sides. Reference geometry: cap centre 0.3 m from the tube
  // axis laterally, 0.45 m away in all, so each normal is sqrt(0.45^2 - 0.3^2) / 0.45 off x.
  CaseInputs in = testing::landing_case();
  in.vessel.fender.width_m = 0.6;
  in.vessel.fender.radius_m = 0.25;
  in.landing.tube_spacing_m = 1.2;
  in.simulation.duration_s = 120.0;
  check_calm(in, std::sqrt(0.45 * 0.45 - 0.3 * 0.3) / 0.45);
}

TEST_CASE("calm water, compliant fender: the deflection of its curve at the contact force") {
  REQUIRE_MESSAGE(testing::sphere_available(), "missing: the WAMIT reference runs (tests/data/wamit)");
  CaseInputs in = testing::landing_case();
  in.landing.contact.model = ContactModel::compliant;
  in.landing.contact.force_deflection_m_N = {{0.05, 20e3}, {0.10, 60e3}, {0.15, 150e3}};
  in.landing.contact.damping_N_s_m = 2e4;
  in.simulation.duration_s = 60.0;
  check_calm(in);
  // Reference: the curve's inverse at half the thrust per tube.
  const OdeThread ode_thread;
  const Model model = build_model(in);
  const double per_tube_N = 0.5 * independent_trim(in).normal_N;
  const ctvsim::contact::CompliantFender fender(in.landing.contact.force_deflection_m_N, 0.0);
  Simulation sim(model, JobKey{0, 0, 0, in.heading_deg, 0});
  for (int k = 0; k < 2000; ++k) {
    REQUIRE(sim.step());
  }
  for (const TubeContact& tube : sim.fender().tubes()) {
    CHECK(tube.depth_m == doctest::Approx(fender.deflection_at_force_m(per_tube_N)).scale(0.0).epsilon(0.01));
    CHECK(tube.forces.normal_N == doctest::Approx(per_tube_N).scale(0.0).epsilon(0.01));
  }
}
