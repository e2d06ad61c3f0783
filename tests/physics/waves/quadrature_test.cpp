// Tests of physics/waves/quadrature.cpp. References: exactness of the n-point Gauss-Legendre rule for
// polynomials of degree 2n - 1 (Abramowitz & Stegun 25.4.29) and closed-form integrals.
#include "physics/waves/quadrature.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <numbers>

using namespace ctvsim::waves;

TEST_CASE("quadrature: the 10-point rule integrates x^p exactly on [-1, 1] up to p = 19") {
  const QuadratureRule& rule = gauss_legendre_10();
  for (int p = 0; p <= 19; ++p) {
    double sum = 0.0;
    for (std::size_t q = 0; q < rule.nodes.size(); ++q) {
      sum += rule.weights[q] * std::pow(rule.nodes[q], p);
    }
    const double exact = p % 2 == 1 ? 0.0 : 2.0 / (p + 1);
    CHECK(sum == doctest::Approx(exact).epsilon(1e-14).scale(1.0));
  }
}

TEST_CASE("quadrature: n-point rules integrate polynomials of degree 2n-1 exactly, nodes ascending") {
  for (const int n : {1, 2, 5, 8, 12, 96}) {
    const QuadratureRule rule = gauss_legendre(n);
    for (std::size_t i = 1; i < rule.nodes.size(); ++i) {
      CHECK(rule.nodes[i] > rule.nodes[i - 1]);
    }
    for (int degree = 0; degree <= std::min(2 * n - 1, 40); ++degree) {
      double sum = 0.0;
      for (std::size_t i = 0; i < rule.nodes.size(); ++i) {
        sum += rule.weights[i] * std::pow(rule.nodes[i], degree);
      }
      const double exact = degree % 2 == 1 ? 0.0 : 2.0 / (degree + 1.0);
      CHECK(sum == doctest::Approx(exact).epsilon(1e-13).scale(1.0));
    }
  }
  CHECK_THROWS_AS(gauss_legendre(0), std::invalid_argument);
}

TEST_CASE("quadrature: composite rule on smooth integrands matches closed forms to 1e-14") {
  const auto gaussian = [](double x) { return std::exp(-x * x); };
  CHECK(integrate_gauss_legendre(gaussian, -8.0, 8.0, 16) == doctest::Approx(std::sqrt(std::numbers::pi)).epsilon(1e-14));
  const auto cosine = [](double x) { return std::cos(x); };
  CHECK(integrate_gauss_legendre(cosine, 0.0, 1.3, 3) == doctest::Approx(std::sin(1.3)).epsilon(1e-14));
}
