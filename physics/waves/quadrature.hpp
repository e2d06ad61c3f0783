#pragma once
// Gauss-Legendre quadrature: the n-point rule (also used by the panel solver's Green-function
// tabulations) and the composite 10-point rule for spectral energy fractions and normalisations.

#include <vector>

namespace ctvsim::waves {

// Nodes and weights of an n-point rule on [-1, 1].
struct QuadratureRule {
  std::vector<double> nodes;    // abscissae in (-1, 1), ascending
  std::vector<double> weights;  // weights, summing to 2
};

// The n-point Gauss-Legendre rule, exact for polynomials of degree 2n - 1: the roots of P_n by
// Newton iteration from Chebyshev-like starts, weights 2 / ((1 - x^2) P_n'(x)^2).
// @throws std::invalid_argument if n < 1.
QuadratureRule gauss_legendre(int n);

// The 10-point rule, computed once.
const QuadratureRule& gauss_legendre_10();

// Integral of f over [a, b] by the 10-point rule on `panels` equal panels (f is never evaluated at a or b).
template <class F>
double integrate_gauss_legendre(const F& f, double a, double b, int panels) {
  const QuadratureRule& rule = gauss_legendre_10();
  const double h = (b - a) / panels;
  double sum = 0.0;
  for (int p = 0; p < panels; ++p) {
    const double centre = a + (p + 0.5) * h;
    double panel_sum = 0.0;
    for (std::size_t q = 0; q < rule.nodes.size(); ++q) {
      panel_sum += rule.weights[q] * f(centre + 0.5 * h * rule.nodes[q]);
    }
    sum += 0.5 * h * panel_sum;
  }
  return sum;
}

}  // namespace ctvsim::waves
