// Tests of physics/contact/stick_slip.cpp: the Coulomb block against its closed-form solution.
#include "physics/contact/stick_slip.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <doctest/doctest.h>

namespace {

using ctvsim::contact::ContactPhase;
using ctvsim::contact::FrictionLaw;

// One velocity-level friction row, as a constraint solver applies it: the force that stops the
// block this step, bounded by mu N (the exact solution of the one-row complementarity problem).
double friction_row_N(double v_free_m_s, double mass_kg, double dt_s, double bound_N) {
  return std::clamp(-mass_kg * v_free_m_s / dt_s, -bound_N, bound_N);
}

}  // namespace

TEST_CASE("Coulomb block: sticks to mu_s N, slides at mu_d N with the closed-form motion, sticks again") {
  // Reference: Coulomb's law for a block of mass m pressed by N and pulled by P(t) = r t until t1,
  // then by P_low < mu_d N. Breakaway at t_b = mu_s N / r; while sliding m a = P - mu_d N, so
  // v(t1) = ((mu_s - mu_d) N (t1 - t_b) + r (t1 - t_b)^2 / 2) / m and after t1 the block decelerates
  // at (mu_d N - P_low) / m to rest after d = v1^2 / (2 a) more metres, where it sticks.
  const FrictionLaw law{0.8, 0.6, 0.01};
  const double m_kg = 1000.0, N_N = 1e4, r_N_s = 100.0, dt_s = 1e-3, P_low_N = 2000.0;
  const double t_b_s = law.mu_static * N_N / r_N_s;
  const double t1_s = t_b_s + 2.0;
  const double v1_m_s = ((law.mu_static - law.mu_dynamic) * N_N * (t1_s - t_b_s) +
                         0.5 * r_N_s * (t1_s - t_b_s) * (t1_s - t_b_s)) / m_kg;
  const double decel_m_s2 = (law.mu_dynamic * N_N - P_low_N) / m_kg;
  const double stop_distance_m = v1_m_s * v1_m_s / (2.0 * decel_m_s2);

  ContactPhase phase = ContactPhase::stick;
  double x_m = 0.0, v_m_s = 0.0, t_s = 0.0;
  double breakaway_pull_N = -1.0, x_at_t1_m = 0.0, v_at_t1_m_s = 0.0, x_stop_m = -1.0;
  double max_sliding_friction_dev = 0.0, resting_friction_N = 0.0;
  ContactPhase phase_at_end = phase;
  const int steps = static_cast<int>(std::lround((t1_s + 5.0) / dt_s));
  for (int k = 0; k < steps; ++k) {
    const double pull_N = t_s < t1_s ? r_N_s * t_s : P_low_N;
    const double bound_N = ctvsim::contact::friction_coefficient(phase, law) * N_N;
    const double v_free = v_m_s + dt_s * pull_N / m_kg;
    const double f_N = friction_row_N(v_free, m_kg, dt_s, bound_N);
    v_m_s = v_free + dt_s * f_N / m_kg;
    x_m += dt_s * v_m_s;
    t_s += dt_s;
    const ContactPhase before = phase;
    phase = ctvsim::contact::phase_after_step(true, std::abs(f_N) >= (1.0 - 1e-12) * bound_N);
    if (before == ContactPhase::stick && phase == ContactPhase::slip && breakaway_pull_N < 0.0) {
      breakaway_pull_N = pull_N;
    }
    if (before == ContactPhase::slip && phase == ContactPhase::slip) {
      max_sliding_friction_dev = std::max(max_sliding_friction_dev,
                                          std::abs(std::abs(f_N) - law.mu_dynamic * N_N) / (law.mu_dynamic * N_N));
    }
    if (before == ContactPhase::slip && phase == ContactPhase::stick) {
      x_stop_m = x_m;
    }
    if (std::abs(t_s - t1_s) < 0.5 * dt_s) {
      x_at_t1_m = x_m;
      v_at_t1_m_s = v_m_s;
    }
    resting_friction_N = f_N;
    phase_at_end = phase;
  }
  CHECK(breakaway_pull_N == doctest::Approx(law.mu_static * N_N).scale(0.0).epsilon(0.01));
  CHECK(max_sliding_friction_dev < 0.01);
  CHECK(v_at_t1_m_s == doctest::Approx(v1_m_s).scale(0.0).epsilon(0.01));
  REQUIRE(x_stop_m > 0.0);
  CHECK(x_stop_m - x_at_t1_m == doctest::Approx(stop_distance_m).scale(0.0).epsilon(0.01));
  CHECK(phase_at_end == ContactPhase::stick);
  CHECK(v_m_s == 0.0);
  CHECK(resting_friction_N == doctest::Approx(-P_low_N).scale(0.0).epsilon(1e-9));
}

TEST_CASE("stick/slip transitions") {
  const FrictionLaw law{0.8, 0.6, 0.01};
  using ctvsim::contact::phase_after_step;
  using ctvsim::contact::phase_at_first_touch;
  CHECK(ctvsim::contact::friction_coefficient(ContactPhase::stick, law) == 0.8);
  CHECK(ctvsim::contact::friction_coefficient(ContactPhase::slip, law) == 0.6);
  CHECK(ctvsim::contact::friction_coefficient(ContactPhase::separated, law) == 0.0);
  // Without normal force the fender is off the landing, whatever its friction did.
  CHECK(phase_after_step(false, false) == ContactPhase::separated);
  CHECK(phase_after_step(false, true) == ContactPhase::separated);
  // First touch: slow starts stuck, fast starts sliding.
  CHECK(phase_at_first_touch(0.005, law) == ContactPhase::stick);
  CHECK(phase_at_first_touch(0.5, law) == ContactPhase::slip);
  // Friction at its bound mu N: the fender slid (stuck: broke away; sliding: goes on); held below: stuck.
  CHECK(phase_after_step(true, true) == ContactPhase::slip);
  CHECK(phase_after_step(true, false) == ContactPhase::stick);
}

TEST_CASE("friction law validation names the bad value") {
  CHECK_THROWS_WITH_AS(ctvsim::contact::validate(FrictionLaw{0.5, 0.6, 0.01}),
                       doctest::Contains("mu_dynamic"), std::invalid_argument);
  CHECK_THROWS_WITH_AS(ctvsim::contact::validate(FrictionLaw{-0.1, 0.0, 0.01}),
                       doctest::Contains("mu_static"), std::invalid_argument);
  CHECK_THROWS_WITH_AS(ctvsim::contact::validate(FrictionLaw{0.8, 0.6, 0.0}),
                       doctest::Contains("stick_speed_m_s"), std::invalid_argument);
  CHECK_NOTHROW(ctvsim::contact::validate(FrictionLaw{0.8, 0.6, 0.01}));
}
