// Test support: slow, independent reference evaluations for the Green-function tests
// (direct Gauss-Legendre quadrature of the wavenumber integrals with the C++17 special functions).
#pragma once

#include <cmath>
#include <functional>

#include "physics/waves/quadrature.hpp"

namespace ctvsim::bem::test {

// PV int_0^inf F(t)/(t - pole) dt for F decaying like e^{-decay t}: the pole is removed by
// subtracting F(pole) on [0, 2 pole] (where the PV of 1/(t - pole) vanishes), then panels of width
// at most panel_width up to where e^{-decay t} < 1e-18.
inline double principal_value_integral(const std::function<double(double)>& F, double pole, double decay,
                                       double panel_width) {
  static const waves::QuadratureRule rule = waves::gauss_legendre(12);
  const double F_pole = F(pole);
  const double t_end = 2.0 * pole + 42.0 / decay;
  double sum = 0.0;
  const int panels_near = static_cast<int>(std::ceil(2.0 * pole / panel_width));
  const double width_near = 2.0 * pole / panels_near;
  for (int p = 0; p < panels_near; ++p) {
    const double mid = (p + 0.5) * width_near;
    for (std::size_t m = 0; m < rule.nodes.size(); ++m) {
      const double t = mid + 0.5 * width_near * rule.nodes[m];
      sum += 0.5 * width_near * rule.weights[m] * (F(t) - F_pole) / (t - pole);
    }
  }
  const int panels_far = static_cast<int>(std::ceil((t_end - 2.0 * pole) / panel_width));
  const double width_far = (t_end - 2.0 * pole) / panels_far;
  for (int p = 0; p < panels_far; ++p) {
    const double mid = 2.0 * pole + (p + 0.5) * width_far;
    for (std::size_t m = 0; m < rule.nodes.size(); ++m) {
      const double t = mid + 0.5 * width_far * rule.nodes[m];
      sum += 0.5 * width_far * rule.weights[m] * F(t) / (t - pole);
    }
  }
  return sum;
}

// Reference L(X, Y) = PV int_0^inf e^{tY} J0(tX)/(t-1) dt and dL/dX, for Y < 0.
inline void deep_water_integral_reference(double X, double Y, double& L, double& dL_dX) {
  const double width = std::min(0.5, 1.0 / std::max(X, 1e-3));
  L = principal_value_integral([&](double t) { return std::exp(t * Y) * std::cyl_bessel_j(0.0, t * X); }, 1.0,
                               -Y, width);
  dL_dX = principal_value_integral(
      [&](double t) { return -t * std::exp(t * Y) * std::cyl_bessel_j(1.0, t * X); }, 1.0, -Y, width);
}

}  // namespace ctvsim::bem::test
