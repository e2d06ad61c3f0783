// Tests of physics/contact/fender_law.cpp: the compliant fender curve, its inverse, and the
// spring-damper to constraint-softness mapping.
#include "physics/contact/fender_law.hpp"

#include <stdexcept>

#include <doctest/doctest.h>

using ctvsim::contact::CompliantFender;

TEST_CASE("compliant fender: piecewise-linear curve, damping, no tension") {
  // Reference: the curve itself (hand-computed interpolation) and F = F(d) + c d'.
  const CompliantFender fender({{0.05, 50e3}, {0.10, 150e3}, {0.20, 500e3}}, 2e4);
  CHECK(fender.static_force_N(-0.01) == 0.0);
  CHECK(fender.static_force_N(0.025) == doctest::Approx(25e3).scale(0.0).epsilon(1e-12));
  CHECK(fender.static_force_N(0.075) == doctest::Approx(100e3).scale(0.0).epsilon(1e-12));
  CHECK(fender.static_force_N(0.15) == doctest::Approx(325e3).scale(0.0).epsilon(1e-12));
  // Past the last point the last slope (3.5e6 N/m) continues.
  CHECK(fender.static_force_N(0.30) == doctest::Approx(850e3).scale(0.0).epsilon(1e-12));
  CHECK(fender.normal_force_N(0.075, 0.5) == doctest::Approx(110e3).scale(0.0).epsilon(1e-12));
  // Fast opening cannot pull the hull onto the tube.
  CHECK(fender.normal_force_N(0.01, -10.0) == 0.0);
  CHECK(fender.normal_force_N(0.0, 1.0) == 0.0);
  CHECK(fender.secant_stiffness_N_m(0.15) == doctest::Approx(325e3 / 0.15).scale(0.0).epsilon(1e-12));
  CHECK(fender.secant_stiffness_N_m(0.0) == doctest::Approx(1e6).scale(0.0).epsilon(1e-12));
  for (double d : {0.01, 0.05, 0.07, 0.12, 0.2, 0.27}) {
    CHECK(fender.deflection_at_force_m(fender.static_force_N(d)) == doctest::Approx(d).scale(0.0).epsilon(1e-12));
  }
  CHECK(fender.deflection_at_force_m(0.0) == 0.0);
}

TEST_CASE("compliant fender: bad curves are refused with the point named") {
  CHECK_THROWS_AS(CompliantFender({}, 0.0), std::invalid_argument);
  CHECK_THROWS_WITH_AS(CompliantFender({{0.1, 10.0}, {0.1, 20.0}}, 0.0),
                       doctest::Contains("force_deflection_m_N[1]"), std::invalid_argument);
  CHECK_THROWS_WITH_AS(CompliantFender({{0.1, 10.0}, {0.2, 5.0}}, 0.0),
                       doctest::Contains("forces must increase"), std::invalid_argument);
  CHECK_THROWS_WITH_AS(CompliantFender({{0.0, 10.0}, {0.2, 50.0}}, 0.0),
                       doctest::Contains("no force at zero"), std::invalid_argument);
  CHECK_THROWS_WITH_AS(CompliantFender({{0.1, 10.0}}, -1.0), doctest::Contains("damping"),
                       std::invalid_argument);
  CHECK_THROWS_AS(CompliantFender({{0.0, 0.0}}, 0.0), std::invalid_argument);
  // A flat curve holds no position.
  CHECK_THROWS_WITH_AS(CompliantFender({{0.0, 0.0}, {0.05, 4e4}, {0.1, 4e4}}, 0.0),
                       doctest::Contains("force_deflection_m_N[2]"), std::invalid_argument);
}

TEST_CASE("compliant fender: force_deflection_point_problem is the rule the constructor applies") {
  using ctvsim::contact::force_deflection_point_problem;
  CHECK(force_deflection_point_problem(std::nullopt, 0.0, 0.0).empty());
  CHECK(force_deflection_point_problem(std::nullopt, 0.05, 4e4).empty());
  CHECK(force_deflection_point_problem(std::nullopt, 0.05, 0.0).find("forces must increase") != std::string::npos);
  CHECK(force_deflection_point_problem(std::nullopt, 0.0, 1.0).find("no force at zero") != std::string::npos);
  CHECK(force_deflection_point_problem(std::pair{0.05, 4e4}, 0.1, 4e4).find("forces must increase") !=
        std::string::npos);
  CHECK(force_deflection_point_problem(std::pair{0.05, 4e4}, 0.05, 5e4).find("deflections must increase") !=
        std::string::npos);
  CHECK(force_deflection_point_problem(std::pair{0.05, 4e4}, -1.0, 5e4).find(">= 0") != std::string::npos);
  CHECK(force_deflection_point_problem(std::pair{0.05, 4e4}, 0.1, 5e4).empty());
}

TEST_CASE("spring-damper softness reproduces the implicit spring-damper step") {
  // Reference: one implicit Euler step of m x'' = -k x - c x' for a unit mass, written as the
  // constraint update v+ = -(erp/dt) x / (1 + cfm m/dt) form: with m -> 0 the constraint force is
  // exactly k x + c v+, i.e. erp/(dt cfm) = k and 1/cfm - dt k = c.
  const double k = 2e6, c = 3e4, dt = 0.01;
  const auto s = ctvsim::contact::spring_damper_softness(k, c, dt);
  CHECK(s.erp / (dt * s.cfm) == doctest::Approx(k).scale(0.0).epsilon(1e-12));
  CHECK(1.0 / s.cfm - dt * k == doctest::Approx(c).scale(0.0).epsilon(1e-9));
  CHECK(s.erp > 0.0);
  CHECK(s.erp <= 1.0);
  CHECK_THROWS_AS(ctvsim::contact::spring_damper_softness(0.0, c, dt), std::invalid_argument);
}
