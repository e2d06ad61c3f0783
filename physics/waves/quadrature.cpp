#include "physics/waves/quadrature.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace ctvsim::waves {

QuadratureRule gauss_legendre(int n) {
  if (n < 1) {
    throw std::invalid_argument("gauss_legendre: need at least one node, got " + std::to_string(n));
  }
  QuadratureRule rule;
  rule.nodes.assign(static_cast<std::size_t>(n), 0.0);
  rule.weights.assign(static_cast<std::size_t>(n), 0.0);
  for (int r = 0; r < n; ++r) {
    double x = -std::cos(std::numbers::pi * (r + 0.75) / (n + 0.5));
    double derivative = 1.0;
    for (int iteration = 0; iteration < 100; ++iteration) {
      double p_previous = 1.0;
      double p = x;
      for (int degree = 2; degree <= n; ++degree) {
        const double p_next = ((2.0 * degree - 1.0) * x * p - (degree - 1.0) * p_previous) / degree;
        p_previous = p;
        p = p_next;
      }
      derivative = n * (x * p - p_previous) / (x * x - 1.0);
      const double step = p / derivative;
      x -= step;
      if (std::abs(step) < 1e-16) {
        break;
      }
    }
    rule.nodes[static_cast<std::size_t>(r)] = x;
    rule.weights[static_cast<std::size_t>(r)] = 2.0 / ((1.0 - x * x) * derivative * derivative);
  }
  return rule;
}

const QuadratureRule& gauss_legendre_10() {
  static const QuadratureRule rule = gauss_legendre(10);
  return rule;
}

}  // namespace ctvsim::waves
