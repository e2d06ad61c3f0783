#include "physics/bem/green_bessel.hpp"

#include <array>
#include <cmath>
#include <numbers>

#include "physics/waves/quadrature.hpp"

namespace ctvsim::bem {
namespace {

constexpr double kEulerGamma = 0.57721566490153286061;
// Below this argument the power series, above it Hankel's expansion (its error ~ e^{-2x} < 1e-10).
constexpr double kSeriesLimit = 12.0;

// Hankel's asymptotic P and Q of order nu (A&S 9.2.9, 9.2.10), summed to the smallest term.
void hankel_pq(double nu, double x, double& p, double& q) {
  const double mu = 4.0 * nu * nu;
  p = 1.0;
  q = 0.0;
  double term = 1.0;
  double previous = 1.0;
  for (int k = 1; k < 60; ++k) {
    const double odd = 2.0 * k - 1.0;
    term *= (mu - odd * odd) / (k * 8.0 * x);
    const double magnitude = std::abs(term);
    if (magnitude > previous || magnitude < 1e-17) {
      break;
    }
    previous = magnitude;
    // Terms alternate between Q (k odd) and P (k even), each with the sign (-1)^floor(k/2).
    const double sign = ((k / 2) % 2 == 0) ? 1.0 : -1.0;
    if (k % 2 == 1) {
      q += sign * term;
    } else {
      p += sign * term;
    }
  }
}

// J_nu and Y_nu for nu = 0, 1 at large x from Hankel's expansion (A&S 9.2.5, 9.2.6).
void hankel_jy(double nu, double x, double& j, double& y) {
  double p = 0.0;
  double q = 0.0;
  hankel_pq(nu, x, p, q);
  const double chi = x - (0.5 * nu + 0.25) * std::numbers::pi;
  const double amplitude = std::sqrt(2.0 / (std::numbers::pi * x));
  const double c = std::cos(chi);
  const double s = std::sin(chi);
  j = amplitude * (p * c - q * s);
  y = amplitude * (p * s + q * c);
}

}  // namespace

BesselPair bessel_j01(double x) {
  if (x >= kSeriesLimit) {
    BesselPair out{};
    double y = 0.0;
    hankel_jy(0.0, x, out.order0, y);
    hankel_jy(1.0, x, out.order1, y);
    return out;
  }
  // J0 = sum (-x^2/4)^k / (k!)^2, J1 = (x/2) sum (-x^2/4)^k / (k! (k+1)!).
  const double w = -0.25 * x * x;
  double t0 = 1.0;
  double t1 = 0.5 * x;
  double j0 = t0;
  double j1 = t1;
  for (int k = 1; k < 60; ++k) {
    t0 *= w / (static_cast<double>(k) * k);
    t1 *= w / (static_cast<double>(k) * (k + 1));
    j0 += t0;
    j1 += t1;
    if (std::abs(t0) < 1e-17 * std::abs(j0) + 1e-300 && std::abs(t1) < 1e-17 * std::abs(j1) + 1e-300) {
      break;
    }
  }
  return {j0, j1};
}

BesselPair bessel_y01(double x) {
  if (x >= kSeriesLimit) {
    BesselPair out{};
    double j = 0.0;
    hankel_jy(0.0, x, j, out.order0);
    hankel_jy(1.0, x, j, out.order1);
    return out;
  }
  // A&S 9.1.13: Y0 = (2/pi)(ln(x/2) + gamma) J0 + (2/pi) sum_{k>=1} (-1)^{k+1} H_k (x^2/4)^k / (k!)^2.
  // A&S 9.1.11 (n = 1): Y1 = -2/(pi x) + (2/pi) ln(x/2) J1
  //                          - (x/(2 pi)) sum_{k>=0} (psi(k+1) + psi(k+2)) (-x^2/4)^k / (k! (k+1)!).
  const BesselPair j = bessel_j01(x);
  const double w = -0.25 * x * x;
  double harmonic = 0.0;  // H_k
  double t0 = 1.0;        // (-x^2/4)^k / (k!)^2
  double t1 = 1.0;        // (-x^2/4)^k / (k! (k+1)!)
  double sum0 = 0.0;
  double sum1 = (-kEulerGamma) + (1.0 - kEulerGamma);  // k = 0: psi(1) + psi(2)
  for (int k = 1; k < 80; ++k) {
    harmonic += 1.0 / k;
    t0 *= w / (static_cast<double>(k) * k);
    t1 *= w / (static_cast<double>(k) * (k + 1));
    const double term0 = -harmonic * t0;
    const double term1 = (2.0 * (harmonic - kEulerGamma) + 1.0 / (k + 1.0)) * t1;
    sum0 += term0;
    sum1 += term1;
    if (std::abs(term0) < 1e-17 * std::abs(sum0) && std::abs(term1) < 1e-17 * std::abs(sum1)) {
      break;
    }
  }
  const double log_term = std::log(0.5 * x);
  const double y0 = (2.0 / std::numbers::pi) * ((log_term + kEulerGamma) * j.order0 + sum0);
  const double y1 = -2.0 / (std::numbers::pi * x) + (2.0 / std::numbers::pi) * log_term * j.order1 -
                    (0.5 * x / std::numbers::pi) * sum1;
  return {y0, y1};
}

BesselPair bessel_k01(double x) {
  // Trapezoidal rule with step 0.25: the integrand is analytic in |Im t| < pi/2, so the error is
  // about e^{-pi^2 / 0.25} relative; the sum stops once e^{-x (cosh t - 1)} < 1e-18.
  constexpr double step = 0.25;
  const double scale = std::exp(-x);
  double k0 = 0.5 * scale;
  double k1 = 0.5 * scale;
  for (int n = 1; n < 400; ++n) {
    const double t = n * step;
    const double term = std::exp(-x * std::cosh(t));
    k0 += term;
    k1 += term * std::cosh(t);
    if (term < 1e-18 * scale) {
      break;
    }
  }
  return {step * k0, step * k1};
}

BesselPair struve_h01(double x) {
  // A&S 12.1.7: H0 = (2/pi) int_0^1 sin(x t)/sqrt(1-t^2) dt = (2/pi) int_0^{pi/2} sin(x cos u) du,
  // H1 = (2x/pi) int_0^1 sqrt(1-t^2) sin(x t) dt = (2x/pi) int_0^{pi/2} sin^2 u sin(x cos u) du.
  static const waves::QuadratureRule rule = waves::gauss_legendre(96);
  const double half = 0.25 * std::numbers::pi;
  double h0 = 0.0;
  double h1 = 0.0;
  for (std::size_t i = 0; i < rule.nodes.size(); ++i) {
    const double u = half * (rule.nodes[i] + 1.0);
    const double s = std::sin(x * std::cos(u));
    const double sin_u = std::sin(u);
    h0 += rule.weights[i] * s;
    h1 += rule.weights[i] * sin_u * sin_u * s;
  }
  return {(2.0 / std::numbers::pi) * half * h0, (2.0 * x / std::numbers::pi) * half * h1};
}

}  // namespace ctvsim::bem
