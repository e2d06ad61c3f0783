// Tests of tests/support/forced_stick_slip.cpp, the closed-form forced stick-slip reference, against
// Den Hartog's non-stop solution, an independent RK4 integration of each slide, the energy balance,
// the half-cycle mirror symmetry and the no-motion threshold.
#include "tests/support/forced_stick_slip.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <vector>

#include <doctest/doctest.h>

namespace {

using ctvsim::test::ForcedStickSlipCase;
using ctvsim::test::ForcedStickSlipCycle;
using ctvsim::test::ForcedStickSlipPhase;
using ctvsim::test::steady_forced_stick_slip;
using ctvsim::test::steady_forced_stick_slip_phases;

constexpr double kPi = std::numbers::pi;

// Den Hartog's (1931) non-stop amplitude and the forcing phase of the +x reversal.
struct NonStopSolution {
  double amplitude_m;
  double reversal_phase_rad;  // omega t at the reversal at x = +X (mod 2 pi)
  double reversal_net_N;      // F - k x at that reversal (non-stop needs |.| > mu N)
};

// Returns the steady non-stop solution of m x'' + k x = F0 cos(omega t) - mu N sign(xdot).
// Derivation (checked symbolically with SymPy): take the slide with xdot < 0 from x = +X at
// omega t = phi to x = -X half a period later (the steady motion is half-period antisymmetric).
// With A = F0 / (k - m omega^2), u = mu N / k, beta = pi / r, r = omega / omega_n, the two end
// conditions of x and the two of xdot give X = A cos(phi) and A r sin(phi) = -u tan(beta / 2), so
// X k / F0 = sqrt(1 / (1 - r^2)^2 - (mu N / F0)^2 (tan(pi / (2 r)) / r)^2), which is Den Hartog's
// U = sin(pi/r) / (r (1 + cos(pi/r))) = tan(pi / (2 r)) / r; the 4/pi of the equivalent viscous
// damping does not belong in the exact formula.
NonStopSolution den_hartog_non_stop(const ForcedStickSlipCase& c) {
  const double omega_n = std::sqrt(c.stiffness_N_m / c.mass_kg);
  const double r = c.omega_rad_s / omega_n;
  const double A_m = c.force_amplitude_N / (c.stiffness_N_m - c.mass_kg * c.omega_rad_s * c.omega_rad_s);
  const double u_m = c.mu_dynamic * c.normal_N / c.stiffness_N_m;
  const double sin_term_m = -u_m * std::tan(kPi / (2.0 * r)) / r;  // A sin(phi)
  const double X_m = std::sqrt(A_m * A_m - sin_term_m * sin_term_m);
  const double phi = std::atan2(sin_term_m / A_m, X_m / A_m);
  const double net_N = c.force_amplitude_N * std::cos(phi) - c.stiffness_N_m * X_m;
  return {X_m, phi, net_N};
}

// Returns ANGLE wrapped to (-pi, pi].
double wrapped_rad(double angle) { return std::remainder(angle, 2.0 * kPi); }

// The end of one slide integrated by RK4 from rest, and the work of the forcing along it.
struct Rk4Slide {
  double x_end_m, v_end_m_s, work_J;
  double min_ahead_m_s;  // min of sign * xdot over the slide's interior (1% to 99%)
};

// Integrates m x'' = F0 cos(omega t) - k x - sign mu_d N from rest at X0 over [T0, T1] by RK4 with
// STEPS steps, with the forcing's work as a third state.
Rk4Slide rk4_slide(const ForcedStickSlipCase& c, double t0_s, double t1_s, double x0_m, int sign, int steps) {
  const double h = (t1_s - t0_s) / steps;
  const auto deriv = [&](double t, double x, double v, double out[3]) {
    const double F = c.force_amplitude_N * std::cos(c.omega_rad_s * t);
    out[0] = v;
    out[1] = (F - c.stiffness_N_m * x - sign * c.mu_dynamic * c.normal_N) / c.mass_kg;
    out[2] = F * v;
  };
  double y[3] = {x0_m, 0.0, 0.0};
  double min_ahead = std::numeric_limits<double>::infinity();
  for (int i = 0; i < steps; ++i) {
    const double t = t0_s + i * h;
    double k1[3], k2[3], k3[3], k4[3], y2[3], y3[3], y4[3];
    deriv(t, y[0], y[1], k1);
    for (int j = 0; j < 3; ++j) y2[j] = y[j] + 0.5 * h * k1[j];
    deriv(t + 0.5 * h, y2[0], y2[1], k2);
    for (int j = 0; j < 3; ++j) y3[j] = y[j] + 0.5 * h * k2[j];
    deriv(t + 0.5 * h, y3[0], y3[1], k3);
    for (int j = 0; j < 3; ++j) y4[j] = y[j] + h * k3[j];
    deriv(t + h, y4[0], y4[1], k4);
    for (int j = 0; j < 3; ++j) y[j] += h / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j]);
    if (i > steps / 100 && i < steps - steps / 100) min_ahead = std::min(min_ahead, sign * y[1]);
  }
  return {y[0], y[1], y[2], min_ahead};
}

// Checks the steady period of C against the friction law with an RK4 integration of every slide,
// the energy balance, and the mirror symmetry of the two half-cycles; returns its cycle.
ForcedStickSlipCycle check_sticking_cycle(const ForcedStickSlipCase& c) {
  const ForcedStickSlipCycle cycle = steady_forced_stick_slip(c);
  const std::vector<ForcedStickSlipPhase> phases = steady_forced_stick_slip_phases(c);
  const double T_s = cycle.period_s;
  const double length_m = std::max(c.force_amplitude_N, c.mu_static * c.normal_N) / c.stiffness_N_m;
  const double speed_m_s = length_m * std::max(c.omega_rad_s, std::sqrt(c.stiffness_N_m / c.mass_kg));
  const double stick_N = c.mu_static * c.normal_N;
  const auto net_N = [&](double t, double x) {
    return c.force_amplitude_N * std::cos(c.omega_rad_s * t) - c.stiffness_N_m * x;
  };
  REQUIRE(phases.size() >= 2);
  CHECK(phases.back().end_s - phases.front().start_s == doctest::Approx(T_s).epsilon(1e-9));

  double work_J = 0.0, path_m = 0.0, stick_s = 0.0, x_min = phases[0].x_start_m, x_max = x_min;
  int slides = 0;
  for (std::size_t i = 0; i < phases.size(); ++i) {
    const ForcedStickSlipPhase& p = phases[i];
    const ForcedStickSlipPhase& next = phases[(i + 1) % phases.size()];
    CAPTURE(i);
    if (i + 1 < phases.size()) CHECK(p.end_s == doctest::Approx(next.start_s).epsilon(1e-12));
    x_min = std::min(x_min, p.x_start_m);
    x_max = std::max(x_max, p.x_start_m);
    if (p.slide_sign == 0) {
      // Stuck: the bound holds throughout and is reached at the end (or at the start it holds).
      stick_s += p.end_s - p.start_s;
      if (i + 1 < phases.size()) {
        CHECK(next.x_start_m == p.x_start_m);
      } else {
        CHECK(std::abs(next.x_start_m - p.x_start_m) <= 1e-9 * length_m);  // wraps to the next period
      }
      double worst_N = 0.0;
      for (int j = 0; j <= 1000; ++j) {
        worst_N = std::max(worst_N, std::abs(net_N(p.start_s + (p.end_s - p.start_s) * j / 1000.0, p.x_start_m)));
      }
      CHECK(worst_N <= stick_N * (1.0 + 1e-12));
      CHECK(std::abs(net_N(p.end_s, p.x_start_m)) == doctest::Approx(stick_N).epsilon(1e-9));
      CHECK(next.slide_sign * net_N(p.end_s, p.x_start_m) > 0.0);
    } else {
      // Sliding: RK4 from the phase start lands at rest where the next phase starts.
      ++slides;
      const Rk4Slide rk = rk4_slide(c, p.start_s, p.end_s, p.x_start_m, p.slide_sign, 20000);
      CHECK(std::abs(rk.x_end_m - next.x_start_m) <= 1e-9 * length_m);
      CHECK(std::abs(rk.v_end_m_s) <= 1e-9 * speed_m_s);
      CHECK(rk.min_ahead_m_s > 0.0);
      CHECK(p.slide_sign * (next.x_start_m - p.x_start_m) > 0.0);
      work_J += rk.work_J;
      path_m += std::abs(rk.x_end_m - p.x_start_m);
      // The law at the stop: a stick holds the bound, a reversal exceeds it the other way.
      const double stop_N = net_N(p.end_s, rk.x_end_m);
      if (next.slide_sign == 0) {
        CHECK(std::abs(stop_N) <= stick_N);
      } else {
        CHECK(next.slide_sign == -p.slide_sign);
        CHECK(next.slide_sign * stop_N > stick_N);
      }
    }
  }
  // Energy balance over the period (kinetic and spring energy repeat): forcing work = mu_d N path.
  CHECK(work_J == doctest::Approx(c.mu_dynamic * c.normal_N * path_m).epsilon(1e-8));
  // The cycle's figures are those of its phases.
  CHECK(cycle.stick_time_s == doctest::Approx(stick_s).epsilon(1e-12));
  CHECK(cycle.slides_per_period == slides);
  CHECK(cycle.slip_amplitude_m == doctest::Approx(0.5 * (x_max - x_min)).epsilon(1e-12));
  // Mirror symmetry: phase i + n/2 is phase i half a period later, reflected through x = 0.
  REQUIRE(phases.size() % 2 == 0);
  const std::size_t half = phases.size() / 2;
  for (std::size_t i = 0; i < half; ++i) {
    CAPTURE(i);
    CHECK(std::abs(phases[i + half].start_s - phases[i].start_s - 0.5 * T_s) <= 1e-9 * T_s);
    CHECK(std::abs(phases[i + half].end_s - phases[i].end_s - 0.5 * T_s) <= 1e-9 * T_s);
    CHECK(std::abs(phases[i + half].x_start_m + phases[i].x_start_m) <= 1e-9 * length_m);
    CHECK(phases[i + half].slide_sign == -phases[i].slide_sign);
  }
  return cycle;
}

}  // namespace

TEST_CASE("non-stop Coulomb cycle (mu_s = mu_d) matches Den Hartog's closed form") {
  // Reference: den_hartog_non_stop above; amplitude to 1e-6 relative, reversal phase to 1e-6 rad.
  // r = 1/2 is avoided: there beta = 2 pi, friction drops out of X and the cycle is only neutrally
  // stable.
  for (const double r : {0.6, 0.8, 1.5, 2.0, 3.0}) {
    CAPTURE(r);
    const ForcedStickSlipCase c{1000.0, 1e5, 1e4, 0.3, 0.3, 1e4, 10.0 * r};
    const NonStopSolution exact = den_hartog_non_stop(c);
    // The closed form holds only if the reversals leave the stick bound (no stop of finite length).
    REQUIRE(std::abs(exact.reversal_net_N) > c.mu_static * c.normal_N);
    const ForcedStickSlipCycle cycle = steady_forced_stick_slip(c);
    CHECK_FALSE(cycle.ever_sticks);
    CHECK(cycle.slides_per_period == 2);
    CHECK(cycle.stick_time_s == 0.0);
    CHECK(cycle.period_s == doctest::Approx(2.0 * kPi / c.omega_rad_s).epsilon(1e-15));
    CHECK(cycle.slip_amplitude_m == doctest::Approx(exact.amplitude_m).scale(0.0).epsilon(1e-6));

    const std::vector<ForcedStickSlipPhase> phases = steady_forced_stick_slip_phases(c);
    REQUIRE(phases.size() == 2);
    // Half-period antisymmetry: x(t + T/2) = -x(t).
    CHECK(std::abs(phases[1].start_s - phases[0].start_s - 0.5 * cycle.period_s) <= 1e-9 * cycle.period_s);
    CHECK(std::abs(phases[1].x_start_m + phases[0].x_start_m) <= 1e-9 * exact.amplitude_m);
    const ForcedStickSlipPhase& from_top = phases[0].slide_sign < 0 ? phases[0] : phases[1];
    CHECK(from_top.x_start_m == doctest::Approx(exact.amplitude_m).scale(0.0).epsilon(1e-6));
    CHECK(std::abs(wrapped_rad(c.omega_rad_s * from_top.start_s - exact.reversal_phase_rad)) <= 1e-6);
  }
}

TEST_CASE("sticking cycle (mu_s > mu_d) obeys the friction law, balances energy and mirrors its half-cycles") {
  // References: RK4 of each slide (20,000 steps; end to 1e-9 of the length scale), the energy
  // balance (1e-8 relative), the symmetry of the law under x -> -x, t -> t + T/2 (1e-9).
  SUBCASE("k = 1e5 N/m, omega = 2 rad/s (r = 0.2)") {
    const ForcedStickSlipCycle cycle = check_sticking_cycle({1000.0, 1e5, 1e4, 0.8, 0.6, 1.2e4, 2.0});
    CHECK(cycle.ever_sticks);
    CHECK(cycle.slides_per_period == 2);
    CHECK(cycle.stick_time_s > 0.0);
    CHECK(cycle.stick_time_s < cycle.period_s);
  }
  SUBCASE("k = 4e4 N/m, omega = 3 rad/s (r = 0.47)") {
    const ForcedStickSlipCycle cycle = check_sticking_cycle({1000.0, 4e4, 1e4, 0.8, 0.6, 1.5e4, 3.0});
    CHECK(cycle.ever_sticks);
    CHECK(cycle.slides_per_period == 2);
  }
}

TEST_CASE("no motion up to F0 = mu_s N; above it the cycle jumps if mu_s > mu_d, grows from rest if not") {
  const double period_s = 2.0 * kPi / 2.0;
  // Reference: Coulomb's law; from rest at x = 0 the bound mu_s N is never exceeded if F0 <= mu_s N.
  for (const double F0_N : {0.0, 4000.0, 8000.0}) {
    CAPTURE(F0_N);
    const ForcedStickSlipCycle cycle = steady_forced_stick_slip({1000.0, 1e5, 1e4, 0.8, 0.6, F0_N, 2.0});
    CHECK(cycle.slip_amplitude_m == 0.0);
    CHECK(cycle.stick_time_s == doctest::Approx(period_s).epsilon(1e-15));
    CHECK(cycle.slides_per_period == 0);
    CHECK(cycle.ever_sticks);
  }
  // mu_s > mu_d: once the mass breaks away the friction drops by (mu_s - mu_d) N, so the cycle just
  // above the threshold keeps a finite amplitude (more than (mu_s - mu_d) N / k) and stick time.
  const ForcedStickSlipCycle just_above = steady_forced_stick_slip({1000.0, 1e5, 1e4, 0.8, 0.6, 8000.0 * (1.0 + 1e-6), 2.0});
  const ForcedStickSlipCycle above = steady_forced_stick_slip({1000.0, 1e5, 1e4, 0.8, 0.6, 8000.0 * (1.0 + 1e-4), 2.0});
  CHECK(just_above.slip_amplitude_m > 0.2 * 1e4 / 1e5);
  CHECK(just_above.slip_amplitude_m == doctest::Approx(above.slip_amplitude_m).epsilon(1e-3));
  CHECK(just_above.stick_time_s < 0.8 * period_s);
  // mu_s = mu_d: no such jump; the stick time rises to the full period and the amplitude falls to 0.
  double last_stick_s = 0.0, last_amplitude_m = std::numeric_limits<double>::infinity();
  for (const double excess : {1e-1, 3e-2, 1e-2, 1e-3, 1e-5}) {
    CAPTURE(excess);
    const ForcedStickSlipCycle cycle = steady_forced_stick_slip({1000.0, 1e5, 1e4, 0.6, 0.6, 6000.0 * (1.0 + excess), 2.0});
    CHECK(cycle.stick_time_s > last_stick_s);
    CHECK(cycle.slip_amplitude_m < last_amplitude_m);
    last_stick_s = cycle.stick_time_s;
    last_amplitude_m = cycle.slip_amplitude_m;
  }
  CHECK(last_stick_s > 0.99 * period_s);
  CHECK(last_amplitude_m < 1e-8);
}

TEST_CASE("bad inputs throw naming the field; a cycle that does not settle throws runtime_error") {
  const ForcedStickSlipCase good{1000.0, 1e5, 1e4, 0.8, 0.6, 1.2e4, 2.0};
  CHECK_NOTHROW(steady_forced_stick_slip(good));
  const auto with = [&](auto field, double value) {
    ForcedStickSlipCase c = good;
    c.*field = value;
    return c;
  };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_WITH_AS(steady_forced_stick_slip(with(&ForcedStickSlipCase::mass_kg, 0.0)),
                       doctest::Contains("mass_kg"), std::invalid_argument);
  CHECK_THROWS_WITH_AS(steady_forced_stick_slip(with(&ForcedStickSlipCase::mass_kg, nan)),
                       doctest::Contains("mass_kg"), std::invalid_argument);
  CHECK_THROWS_WITH_AS(steady_forced_stick_slip(with(&ForcedStickSlipCase::stiffness_N_m, -1.0)),
                       doctest::Contains("stiffness_N_m"), std::invalid_argument);
  CHECK_THROWS_WITH_AS(steady_forced_stick_slip(with(&ForcedStickSlipCase::normal_N, -1e4)),
                       doctest::Contains("normal_N"), std::invalid_argument);
  CHECK_THROWS_WITH_AS(steady_forced_stick_slip(with(&ForcedStickSlipCase::mu_dynamic, 0.0)),
                       doctest::Contains("mu_dynamic"), std::invalid_argument);
  CHECK_THROWS_WITH_AS(steady_forced_stick_slip(with(&ForcedStickSlipCase::mu_static, 0.5)),
                       doctest::Contains("mu_static"), std::invalid_argument);
  CHECK_THROWS_WITH_AS(steady_forced_stick_slip(with(&ForcedStickSlipCase::force_amplitude_N, -1.0)),
                       doctest::Contains("force_amplitude_N"), std::invalid_argument);
  CHECK_THROWS_WITH_AS(steady_forced_stick_slip(with(&ForcedStickSlipCase::force_amplitude_N,
                                                     std::numeric_limits<double>::infinity())),
                       doctest::Contains("force_amplitude_N"), std::invalid_argument);
  CHECK_THROWS_WITH_AS(steady_forced_stick_slip(with(&ForcedStickSlipCase::omega_rad_s, 0.0)),
                       doctest::Contains("omega_rad_s"), std::invalid_argument);
  CHECK_THROWS_WITH_AS(steady_forced_stick_slip(with(&ForcedStickSlipCase::omega_rad_s, 10.0)),
                       doctest::Contains("omega_rad_s"), std::invalid_argument);
  CHECK_THROWS_WITH_AS(steady_forced_stick_slip_phases(with(&ForcedStickSlipCase::mass_kg, -1.0)),
                       doctest::Contains("mass_kg"), std::invalid_argument);
  // Friction a billionth of the forcing: each reversal damps the free vibration by about 1e-9, so
  // the transient outlives the 500 forcing periods.
  CHECK_THROWS_AS(steady_forced_stick_slip({1000.0, 1e5, 1e4, 1e-10, 1e-10, 1e4, 20.0}), std::runtime_error);
}
