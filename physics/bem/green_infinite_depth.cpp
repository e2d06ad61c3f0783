#include "physics/bem/green_infinite_depth.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "physics/bem/green_bessel.hpp"
#include "physics/bem/green_interpolation.hpp"
#include "physics/waves/quadrature.hpp"

namespace ctvsim::bem {
namespace {

constexpr double kEulerGamma = 0.57721566490153286061;

// Bicubic interpolation of the (value, d/dX) nodes of grid at (X, Y).
std::array<double, 2> interpolate(const DeepWaterIntegralTable::Grid& grid, double X, double Y) {
  const int n = grid.cells + 1;
  double tx = 0.0;
  double ty = 0.0;
  const int i0 = cubic_stencil_start(X / grid.step, grid.cells, tx);
  const int j0 = cubic_stencil_start(-Y / grid.step, grid.cells, ty);
  const std::array<double, 4> wx = cubic_lagrange_weights(tx);
  const std::array<double, 4> wy = cubic_lagrange_weights(ty);
  std::array<double, 2> out{0.0, 0.0};
  for (int b = 0; b < 4; ++b) {
    const std::array<double, 2>* row = &grid.nodes[static_cast<std::size_t>(j0 + b) * n + i0];
    double value = 0.0;
    double d_dX = 0.0;
    for (int a = 0; a < 4; ++a) {
      value += wx[a] * row[a][0];
      d_dX += wx[a] * row[a][1];
    }
    out[0] += wy[b] * value;
    out[1] += wy[b] * d_dX;
  }
  return out;
}

// The subtracted singular part e^Y (ln(rho - Y) + rho) of L and its X-derivative.
std::array<double, 2> singular_part(double X, double Y) {
  const double rho = std::hypot(X, Y);
  const double e = std::exp(Y);
  const double gap = rho - Y;  // rho + |Y| >= rho > 0
  return {e * (std::log(gap) + rho), e * X * (1.0 / (rho * gap) + 1.0 / rho)};
}

// Regular part F = L + e^Y (ln(rho - Y) + rho) and dF/dX on a uniform grid. From dL/dY - L = 1/rho
// (the integrand's t/(t-1) = 1 + 1/(t-1)),
//   L(X, Y) = e^Y [L(X, 0) - int_Y^0 e^{-s} / sqrt(X^2 + s^2) ds],
// with L(X, 0) = -(pi/2) (H0(X) + Y0(X)) (Struve and Neumann functions). Splitting
// e^{-s} = 1 - s + (e^{-s} - 1 + s) and integrating the first two terms in closed form gives
//   F = e^Y [A(X) - Jr(X, Y)],  A(X) = -(pi/2)(H0 + Y0) + ln X + X  (A(0) = ln 2 - gamma),
//   Jr(X, Y) = int_Y^0 (e^{-s} - 1 + s) / sqrt(X^2 + s^2) ds  (bounded, smooth integrand),
// so F carries only weak (rho^2 ln rho) singularities at the origin.
DeepWaterIntegralTable::Grid regular_part_grid(double step, int cells) {
  DeepWaterIntegralTable::Grid grid;
  grid.step = step;
  grid.cells = cells;
  const int n = cells + 1;
  grid.nodes.resize(static_cast<std::size_t>(n) * n);
  const waves::QuadratureRule rule = waves::gauss_legendre(10);
  for (int i = 0; i < n; ++i) {
    const double X = i * step;
    double A = std::log(2.0) - kEulerGamma;
    double dA = 0.0;
    if (i > 0) {
      const BesselPair h = struve_h01(X);
      const BesselPair y = bessel_y01(X);
      A = -0.5 * std::numbers::pi * (h.order0 + y.order0) + std::log(X) + X;
      dA = 0.5 * std::numbers::pi * (h.order1 + y.order1) + 1.0 / X;
    }
    double Jr = 0.0;
    double dJr = 0.0;
    for (int j = 0; j < n; ++j) {
      const double Y = -j * step;
      if (j > 0) {
        const double mid = Y + 0.5 * step;
        const double half = 0.5 * step;
        for (std::size_t m = 0; m < rule.nodes.size(); ++m) {
          const double s = mid + half * rule.nodes[m];
          const double g = std::expm1(-s) + s;
          const double q2 = X * X + s * s;
          const double q = std::sqrt(q2);
          Jr += half * rule.weights[m] * g / q;
          dJr -= half * rule.weights[m] * g * X / (q2 * q);
        }
      }
      const double e = std::exp(Y);
      grid.nodes[static_cast<std::size_t>(j) * n + i] = {e * (A - Jr), e * (dA - dJr)};
    }
  }
  return grid;
}

}  // namespace

DeepWaterIntegralTable::DeepWaterIntegralTable()
    : near_(regular_part_grid(0.01, 200)), main_(regular_part_grid(0.05, 400)) {
  // The main grid holds L itself: away from the origin the subtracted terms would only add
  // large smooth parts (e^Y rho grows like X) to the interpolation error.
  const int n = main_.cells + 1;
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      std::array<double, 2>& node = main_.nodes[static_cast<std::size_t>(j) * n + i];
      if (i == 0 && j == 0) {
        node = {0.0, 0.0};
        continue;
      }
      const std::array<double, 2> singular = singular_part(i * main_.step, -j * main_.step);
      node[0] -= singular[0];
      node[1] -= singular[1];
    }
  }
}

const DeepWaterIntegralTable& DeepWaterIntegralTable::instance() {
  static const DeepWaterIntegralTable table;
  return table;
}

DeepWaterIntegral DeepWaterIntegralTable::evaluate(double X, double Y) const {
  if (X > kExtent || Y < -kExtent) {
    return deep_water_integral_far(X, Y);
  }
  const double rho = std::hypot(X, Y);
  // The main grid's stencil reaches 2 steps (0.1) towards the origin: it is used only where all its
  // nodes are at least 1.7 away from the singularity.
  if (X > kNearExtent - 0.1 || Y < -(kNearExtent - 0.1)) {
    const std::array<double, 2> L = interpolate(main_, X, Y);
    return {L[0], L[1], L[0] + 1.0 / rho};
  }
  const std::array<double, 2> F = interpolate(near_, X, Y);
  const std::array<double, 2> singular = singular_part(X, Y);
  const double L = F[0] - singular[0];
  return {L, F[1] - singular[1], L + 1.0 / rho};
}

DeepWaterIntegral deep_water_integral_far(double X, double Y) {
  // Particular solution of dL/dY - L = 1/rho: L = -sum_n d^n/dY^n (1/rho), with
  // d^n/dY^n (1/rho) = (-1)^n n! P_n(c) / rho^{n+1}, c = Y/rho, and
  // d/dX [P_n(c) / rho^{n+1}] = -(X/rho) P'_{n+1}(c) / rho^{n+2}.
  const double rho = std::hypot(X, Y);
  const double c = Y / rho;
  const double sx = X / rho;
  double p_prev = 1.0;    // P_{n-1}
  double p = 1.0;         // P_n, n = 0
  double dp_next = 1.0;   // P'_{n+1}, n = 0: P'_1 = 1
  double coefficient = 1.0 / rho;  // n! / rho^{n+1}
  double sign = 1.0;
  double value = 0.0;
  double d_dX = 0.0;
  double previous = 1e300;
  for (int k = 0; k < 200; ++k) {
    const double term = sign * coefficient * p;
    const double term_dX = -sign * coefficient * sx * dp_next / rho;
    const double magnitude = std::abs(coefficient);
    if (magnitude > previous) {
      break;
    }
    previous = magnitude;
    value -= term;
    d_dX -= term_dX;
    if (magnitude < 1e-17 * std::abs(value)) {
      break;
    }
    // Advance to n = k + 1.
    const double p_next = (k == 0) ? c : ((2.0 * k + 1.0) * c * p - k * p_prev) / (k + 1.0);
    p_prev = p;
    p = p_next;
    dp_next = (k + 2.0) * p + c * dp_next;  // P'_{n+2} = (n+2) P_{n+1} + c P'_{n+1}
    coefficient *= (k + 1.0) / rho;
    sign = -sign;
  }
  if (X > DeepWaterIntegralTable::kExtent) {
    const BesselPair y = bessel_y01(X);
    const double e = std::exp(Y);
    value -= std::numbers::pi * e * y.order0;
    d_dX += std::numbers::pi * e * y.order1;
  }
  return {value, d_dX, value + 1.0 / rho};
}

InfiniteDepthGreen::InfiniteDepthGreen(double wavenumber_K_1_m)
    : K_1_m_(wavenumber_K_1_m), images_{{{0.0, 1.0}}}, table_(&DeepWaterIntegralTable::instance()) {
  if (!std::isfinite(wavenumber_K_1_m) || wavenumber_K_1_m <= 0.0) {
    throw std::invalid_argument("infinite-depth Green function: wavenumber K = omega^2/g must be finite and > 0, got " +
                                std::to_string(wavenumber_K_1_m) + " 1/m");
  }
}

std::span<const RankineImage> InfiniteDepthGreen::rankine_images() const { return images_; }

GreenSmoothPart InfiniteDepthGreen::smooth_part(const Eigen::Vector3d& x_m, const Eigen::Vector3d& xi_m) const {
  if (x_m.z() > kWaterlineTolerance_m || xi_m.z() > kWaterlineTolerance_m) {
    throw std::invalid_argument("infinite-depth Green function: points must lie at or below z = 0 (got z = " +
                                std::to_string(x_m.z()) + " m and zeta = " + std::to_string(xi_m.z()) + " m)");
  }
  const double dx = x_m.x() - xi_m.x();
  const double dy = x_m.y() - xi_m.y();
  const double R = std::hypot(dx, dy);
  const double v = std::min(x_m.z(), 0.0) + std::min(xi_m.z(), 0.0);
  if (R == 0.0 && v == 0.0) {
    throw std::invalid_argument("infinite-depth Green function: the wave part is singular for R = 0 on z = 0");
  }
  const double K = K_1_m_;
  const double X = K * R;
  const double Y = K * v;
  const DeepWaterIntegral L = table_->evaluate(X, Y);
  const BesselPair j = bessel_j01(X);
  const double e = std::exp(Y);
  const double two_pi = 2.0 * std::numbers::pi;
  const std::complex<double> f(2.0 * L.value, -two_pi * e * j.order0);
  const std::complex<double> f_X(2.0 * L.d_dX, two_pi * e * j.order1);
  const std::complex<double> f_Y(2.0 * L.d_dY, -two_pi * e * j.order0);
  GreenSmoothPart out;
  out.value_1_m = K * f;
  const std::complex<double> dR = K * K * f_X;
  if (R > 0.0) {
    out.gradient_x_1_m2.x() = dR * (dx / R);
    out.gradient_x_1_m2.y() = dR * (dy / R);
  } else {
    out.gradient_x_1_m2.x() = 0.0;
    out.gradient_x_1_m2.y() = 0.0;
  }
  out.gradient_x_1_m2.z() = K * K * f_Y;
  return out;
}

}  // namespace ctvsim::bem
