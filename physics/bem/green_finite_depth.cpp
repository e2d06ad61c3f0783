#include "physics/bem/green_finite_depth.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <utility>

#include "physics/bem/green_bessel.hpp"
#include "physics/bem/green_dispersion.hpp"
#include "physics/bem/green_infinite_depth.hpp"
#include "physics/bem/green_interpolation.hpp"
#include "physics/waves/dispersion.hpp"
#include "physics/waves/quadrature.hpp"

namespace ctvsim::bem {
namespace {

constexpr int kSeriesTerms = 64;       // evanescent modes kept for the eigenfunction series
constexpr int kPanelNodes = 8;         // Gauss-Legendre nodes per k panel
constexpr int kMaxCells = 480;         // largest table dimension (cells)

// The wavenumber integrand, split as g_P(k, v) = a e^{kv} + b e^{-k(v+4h)} - s (function of
// v = z + zeta, surface-image part removed) and g_Q(k, d) = c (e^{kd} + e^{-kd}) - s (d = z - zeta).
struct KernelCoefficients {
  double a;  // e^{kv} coefficient of the surface-sum kernel
  double b;  // e^{-k(v+4h)} coefficient of the surface-sum kernel
  double c;  // cosh-pair coefficient of the difference kernel
  double s;  // R-independent subtraction (zero-frequency regime only)
};

// Kernel coefficients at wavenumber k > 0 (1/m) for depth h, K = omega^2/g, in the given regime.
KernelCoefficients kernel_at(FiniteDepthGreen::Regime regime, double k, double h, double K) {
  const double q = std::exp(-2.0 * k * h);
  switch (regime) {
    case FiniteDepthGreen::Regime::kWave: {
      // (k+K) e^{-kh} / (k sinh kh - K cosh kh) = 2 (k+K) q / Dn, Dn = (k - K) - (k + K) q.
      const double dn = (k - K) - (k + K) * q;
      const double e = (k + K) * q / dn;
      return {e * (k + K) / (k - K), (k + K) / dn, e, 0.0};
    }
    case FiniteDepthGreen::Regime::kZeroFrequency: {
      const double one_minus_q = -std::expm1(-2.0 * k * h);
      return {q / one_minus_q, 1.0 / one_minus_q, q / one_minus_q, std::exp(-k * h) / (k * h)};
    }
    case FiniteDepthGreen::Regime::kInfiniteFrequency:
      return {q / (1.0 + q), -1.0 / (1.0 + q), -q / (1.0 + q), 0.0};
  }
  return {0.0, 0.0, 0.0, 0.0};
}

// A simple pole of the integrand at k = p with residue rho_P(v) = ra e^{pv} + rb e^{-p(v+4h)} in the
// surface-sum kernel and rho_Q(d) = rc (e^{pd} + e^{-pd}) in the difference kernel.
struct Pole {
  double p;   // pole location (1/m)
  double ra;  // residue coefficient of e^{pv} in the surface-sum kernel (1/m)
  double rb;  // residue coefficient of e^{-p(v+4h)} in the surface-sum kernel (1/m)
  double rc;  // residue coefficient of e^{pd} + e^{-pd} in the difference kernel (1/m)
  double sigma = 0.0;  // quadrature of 1/(k-p) - 1/(k+p) over the nodes plus its tail beyond kmax (1)
};

// Composite Gauss-Legendre nodes on [0, kmax]: panels no wider than max_width nor than half the
// distance to the singularity at -singular_k, and symmetric panels centred on each pole cluster.
void build_k_nodes(double max_width, double singular_k, double kmax, const std::vector<double>& poles,
                   std::vector<double>& nodes, std::vector<double>& weights) {
  const waves::QuadratureRule rule = waves::gauss_legendre(kPanelNodes);
  auto width_at = [&](double k) { return std::min(max_width, 0.5 * (k + singular_k)); };
  // Protected intervals, each centred on one pole or on a close pair of poles.
  std::vector<std::pair<double, double>> protected_intervals;
  if (poles.size() == 2 && poles[1] - poles[0] < 0.1 * width_at(0.5 * (poles[0] + poles[1]))) {
    const double centre = 0.5 * (poles[0] + poles[1]);
    const double half = 0.5 * width_at(centre);
    protected_intervals.emplace_back(centre - half, centre + half);
  } else {
    for (std::size_t i = 0; i < poles.size(); ++i) {
      double half = 0.5 * width_at(poles[i]);
      if (poles.size() == 2) {
        half = std::min(half, 0.5 * (poles[1] - poles[0]));
      }
      protected_intervals.emplace_back(poles[i] - half, poles[i] + half);
    }
  }
  auto add_panel = [&](double lo, double hi) {
    const double mid = 0.5 * (lo + hi);
    const double half = 0.5 * (hi - lo);
    for (std::size_t m = 0; m < rule.nodes.size(); ++m) {
      nodes.push_back(mid + half * rule.nodes[m]);
      weights.push_back(half * rule.weights[m]);
    }
  };
  auto fill = [&](double lo, double hi) {
    double k = lo;
    while (k < hi) {
      double next = k + width_at(k);
      if (next > hi - 0.25 * width_at(k)) {
        next = hi;
      }
      add_panel(k, next);
      k = next;
    }
  };
  double k = 0.0;
  for (const auto& [lo, hi] : protected_intervals) {
    fill(k, lo);
    add_panel(lo, hi);
    k = hi;
  }
  fill(k, kmax);
}

// C = k0 cosh k0(z+h) cosh k0(zeta+h) / (k0 h + sinh k0h cosh k0h) and dC/dz (1/m, 1/m^2), in
// exponentials scaled by e^{-2 k0 h} so that large k0 h cannot overflow.
std::pair<double, double> propagating_mode_coefficient(double k0, double h, double z, double zeta) {
  const double c = k0 * h;
  const double a = k0 * (z + h);
  const double b = k0 * (zeta + h);
  const double den = 1.0 - std::exp(-4.0 * c) + 4.0 * c * std::exp(-2.0 * c);
  const double cosh_b = std::exp(b - c) + std::exp(-b - c);
  const double C = k0 * (std::exp(a - c) + std::exp(-a - c)) * cosh_b / den;
  const double C_z = k0 * k0 * (std::exp(a - c) - std::exp(-a - c)) * cosh_b / den;
  return {C, C_z};
}

// Number of cells of a uniform grid of step at most step_target over length, capped at kMaxCells.
int cells_for(double length, double step_target) {
  return std::clamp(static_cast<int>(std::ceil(length / step_target)), 4, kMaxCells);
}

// Adds to G (1/m) and its derivatives G_R, G_z (1/m^2) the evanescent terms of the eigenfunction
// series, sum over kn of w(kn) f(kn, z) f(kn, zeta) K0(kn R) with f' = df/dz, stopping where
// kn R > 45 (K0(45) is about 5e-21; the kn ascend).
template <class Weight, class Mode, class ModeSlope>
void add_evanescent_modes(const std::vector<double>& kn_1_m, double R, double z, double zeta, Weight w, Mode f,
                          ModeSlope f_prime, std::complex<double>& G, std::complex<double>& G_R,
                          std::complex<double>& G_z) {
  for (const double kn : kn_1_m) {
    const double x = kn * R;
    if (x > 45.0) {
      break;
    }
    const BesselPair kb = bessel_k01(x);
    const double weight = w(kn);
    const double fz = f(kn, z);
    const double fzeta = f(kn, zeta);
    G += weight * fz * fzeta * kb.order0;
    G_R += -weight * fz * fzeta * kn * kb.order1;
    G_z += weight * kn * f_prime(kn, z) * fzeta * kb.order0;
  }
}

}  // namespace

FiniteDepthGreen::FiniteDepthGreen(Regime regime, double omega_rad_s, double depth_m, double gravity_m_s2)
    : regime_(regime), h_m_(depth_m), K_1_m_(0.0), k0_1_m_(0.0), images_{} {
  if (!std::isfinite(depth_m) || depth_m <= 0.0) {
    throw std::invalid_argument("finite-depth Green function: depth must be finite and > 0, got " +
                                std::to_string(depth_m) + " m");
  }
  if (regime == Regime::kWave) {
    if (!std::isfinite(omega_rad_s) || omega_rad_s <= 0.0 || !std::isfinite(gravity_m_s2) || gravity_m_s2 <= 0.0) {
      throw std::invalid_argument("finite-depth Green function: omega and gravity must be finite and > 0, got omega = " +
                                  std::to_string(omega_rad_s) + " rad/s, g = " + std::to_string(gravity_m_s2) +
                                  " m/s^2");
    }
    K_1_m_ = omega_rad_s * omega_rad_s / gravity_m_s2;
    k0_1_m_ = waves::wavenumber_rad_m(omega_rad_s, waves::Water{.depth_m = h_m_, .gravity_m_s2 = gravity_m_s2});
  }
  if (regime == Regime::kInfiniteFrequency) {
    images_ = {{{0.0, -1.0}, {-h_m_, 1.0}}};
    for (int n = 0; n < kSeriesTerms; ++n) {
      kn_1_m_.push_back((n + 0.5) * std::numbers::pi / h_m_);
    }
  } else {
    images_ = {{{0.0, 1.0}, {-h_m_, 1.0}}};
    kn_1_m_ = evanescent_wavenumbers(K_1_m_, h_m_, kSeriesTerms);
  }
  build_tables();
}

std::span<const RankineImage> FiniteDepthGreen::rankine_images() const { return images_; }

void FiniteDepthGreen::build_tables() {
  const double h = h_m_;
  const double K = K_1_m_;
  const double k0 = k0_1_m_;
  // Wavenumber quadrature: the kernels decay at least like e^{-kh}.
  std::vector<Pole> poles;
  std::vector<double> pole_locations;
  double singular_k = std::numeric_limits<double>::infinity();
  double kmax = 40.0 / h;
  if (regime_ == Regime::kWave) {
    const double q0 = std::exp(-2.0 * k0 * h);
    const double k0_minus_K = k0 * 2.0 * q0 / (1.0 + q0);
    const double dn_prime = 1.0 - q0 + 2.0 * h * (k0 + K) * q0;
    const double res_e = (k0 + K) * q0 / dn_prime;
    poles.push_back({K, -2.0 * K, 0.0, 0.0});
    poles.push_back({k0, (k0 + K) * (k0 + K) * (1.0 + q0) / (2.0 * k0 * dn_prime), (k0 + K) / dn_prime, res_e});
    if (k0_minus_K <= 0.0) {
      poles.erase(poles.begin());  // K == k0 to rounding: the two poles cancel in the surface-sum kernel
    }
    for (const Pole& pole : poles) {
      pole_locations.push_back(pole.p);
    }
    singular_k = K;
    kmax = std::max(kmax, k0 + 30.0 / h);
  }
  std::vector<double> k_nodes;
  std::vector<double> k_weights;
  build_k_nodes(0.5 / h, singular_k, kmax, pole_locations, k_nodes, k_weights);
  for (Pole& pole : poles) {
    double sum = std::log((kmax + pole.p) / (kmax - pole.p));
    for (std::size_t i = 0; i < k_nodes.size(); ++i) {
      sum += k_weights[i] * (1.0 / (k_nodes[i] - pole.p) - 1.0 / (k_nodes[i] + pole.p));
    }
    pole.sigma = sum;
  }
  const Eigen::Index nk = static_cast<Eigen::Index>(k_nodes.size());
  std::vector<KernelCoefficients> kernel(k_nodes.size());
  for (std::size_t i = 0; i < k_nodes.size(); ++i) {
    kernel[i] = kernel_at(regime_, k_nodes[i], h, K);
  }

  // Grids: resolve the depth scale and, while its amplitude e^{-2 k0 h} is above rounding, the
  // propagating wavelength that the principal values carry.
  double step = h / 24.0;
  if (regime_ == Regime::kWave && k0 * h < 15.0) {
    step = std::min(step, 0.15 / k0);
  }
  const int cells_R = cells_for(table_radius_m(), step);
  const int cells_v = cells_for(2.0 * h, step);
  const int cells_d = cells_for(h, step);
  const double dR = table_radius_m() / cells_R;

  // Bessel matrices over (R node, k node), weights included.
  Eigen::MatrixXd bessel0(cells_R + 1, nk);
  Eigen::MatrixXd bessel1(cells_R + 1, nk);
  for (int j = 0; j <= cells_R; ++j) {
    const double R = j * dR;
    for (Eigen::Index i = 0; i < nk; ++i) {
      const double k = k_nodes[static_cast<std::size_t>(i)];
      const BesselPair b = bessel_j01(k * R);
      bessel0(j, i) = k_weights[static_cast<std::size_t>(i)] * b.order0;
      bessel1(j, i) = -k_weights[static_cast<std::size_t>(i)] * k * b.order1;
    }
  }
  // Pole Bessel factors over R nodes.
  Eigen::MatrixXd pole0(cells_R + 1, static_cast<Eigen::Index>(poles.size()));
  Eigen::MatrixXd pole1(cells_R + 1, static_cast<Eigen::Index>(poles.size()));
  for (int j = 0; j <= cells_R; ++j) {
    for (std::size_t p = 0; p < poles.size(); ++p) {
      const BesselPair b = bessel_j01(poles[p].p * j * dR);
      pole0(j, static_cast<Eigen::Index>(p)) = poles[p].sigma * b.order0;
      pole1(j, static_cast<Eigen::Index>(p)) = -poles[p].sigma * poles[p].p * b.order1;
    }
  }

  // Fills one table from kernel(k, s) and residue(pole, s) evaluators on s = s0 + l ds.
  auto fill_table = [&](Table2D& table, double s0, double ds, int cells_s, auto&& kernel_value,
                        auto&& residue_value) {
    const Eigen::Index ns = cells_s + 1;
    Eigen::MatrixXd g(nk, ns);
    Eigen::MatrixXd g_s(nk, ns);
    Eigen::MatrixXd r(static_cast<Eigen::Index>(poles.size()), ns);
    Eigen::MatrixXd r_s(static_cast<Eigen::Index>(poles.size()), ns);
    for (Eigen::Index l = 0; l < ns; ++l) {
      const double s = s0 + static_cast<double>(l) * ds;
      for (Eigen::Index i = 0; i < nk; ++i) {
        const auto [value, derivative] =
            kernel_value(k_nodes[static_cast<std::size_t>(i)], kernel[static_cast<std::size_t>(i)], s);
        g(i, l) = value;
        g_s(i, l) = derivative;
      }
      for (std::size_t p = 0; p < poles.size(); ++p) {
        const auto [value, derivative] = residue_value(poles[p], s);
        r(static_cast<Eigen::Index>(p), l) = value;
        r_s(static_cast<Eigen::Index>(p), l) = derivative;
      }
    }
    table.dR = dR;
    table.s0 = s0;
    table.ds = ds;
    table.value = bessel0 * g - pole0 * r;
    table.d_dR = bessel1 * g - pole1 * r;
    table.d_ds = bessel0 * g_s - pole0 * r_s;
  };

  const double four_h = 4.0 * h;
  fill_table(
      surface_sum_, -2.0 * h, 2.0 * h / cells_v, cells_v,
      [&](double k, const KernelCoefficients& c, double v) {
        const double up = c.a * std::exp(k * v);
        const double down = c.b * std::exp(-k * (v + four_h));
        return std::pair<double, double>{up + down - c.s, k * (up - down)};
      },
      [&](const Pole& pole, double v) {
        const double up = pole.ra * std::exp(pole.p * v);
        const double down = pole.rb * std::exp(-pole.p * (v + four_h));
        return std::pair<double, double>{up + down, pole.p * (up - down)};
      });
  fill_table(
      difference_, 0.0, h / cells_d, cells_d,
      [&](double k, const KernelCoefficients& c, double d) {
        const double up = c.c * std::exp(k * d);
        const double down = c.c * std::exp(-k * d);
        return std::pair<double, double>{up + down - c.s, k * (up - down)};
      },
      [&](const Pole& pole, double d) {
        const double up = pole.rc * std::exp(pole.p * d);
        const double down = pole.rc * std::exp(-pole.p * d);
        return std::pair<double, double>{up + down, pole.p * (up - down)};
      });
}

std::array<double, 3> FiniteDepthGreen::interpolate(const Table2D& table, double R, double s) {
  const int cells_R = static_cast<int>(table.value.rows()) - 1;
  const int cells_s = static_cast<int>(table.value.cols()) - 1;
  double tR = 0.0;
  double ts = 0.0;
  const int i0 = cubic_stencil_start(R / table.dR, cells_R, tR);
  const int j0 = cubic_stencil_start((s - table.s0) / table.ds, cells_s, ts);
  const std::array<double, 4> wR = cubic_lagrange_weights(tR);
  const std::array<double, 4> ws = cubic_lagrange_weights(ts);
  std::array<double, 3> out{0.0, 0.0, 0.0};
  for (int b = 0; b < 4; ++b) {
    const double* value = &table.value(i0, j0 + b);
    const double* d_dR = &table.d_dR(i0, j0 + b);
    const double* d_ds = &table.d_ds(i0, j0 + b);
    double v = 0.0;
    double vr = 0.0;
    double vs = 0.0;
    for (int a = 0; a < 4; ++a) {
      v += wR[a] * value[a];
      vr += wR[a] * d_dR[a];
      vs += wR[a] * d_ds[a];
    }
    out[0] += ws[b] * v;
    out[1] += ws[b] * vr;
    out[2] += ws[b] * vs;
  }
  return out;
}

GreenSmoothPart FiniteDepthGreen::smooth_part(const Eigen::Vector3d& x_m, const Eigen::Vector3d& xi_m) const {
  const double h = h_m_;
  const double tolerance = kWaterlineTolerance_m;
  if (x_m.z() > tolerance || xi_m.z() > tolerance || x_m.z() < -h - tolerance || xi_m.z() < -h - tolerance) {
    throw std::invalid_argument("finite-depth Green function: points must lie in the water, -" + std::to_string(h) +
                                " <= z <= 0 m (got z = " + std::to_string(x_m.z()) + " m and zeta = " +
                                std::to_string(xi_m.z()) + " m)");
  }
  const Eigen::Vector3d x(x_m.x(), x_m.y(), std::clamp(x_m.z(), -h, 0.0));
  const Eigen::Vector3d xi(xi_m.x(), xi_m.y(), std::clamp(xi_m.z(), -h, 0.0));
  const double R = std::hypot(x.x() - xi.x(), x.y() - xi.y());
  if (R > table_radius_m()) {
    return smooth_part_series(x, xi);
  }
  if (R == 0.0 && x.z() + xi.z() == 0.0) {
    throw std::invalid_argument("finite-depth Green function: the wave part is singular for R = 0 on z = 0");
  }
  return smooth_part_integral(x, xi);
}

GreenSmoothPart FiniteDepthGreen::smooth_part_integral(const Eigen::Vector3d& x_m, const Eigen::Vector3d& xi_m) const {
  const double h = h_m_;
  const double dx = x_m.x() - xi_m.x();
  const double dy = x_m.y() - xi_m.y();
  const double R = std::hypot(dx, dy);
  const double v = x_m.z() + xi_m.z();
  const double d = x_m.z() - xi_m.z();
  const std::array<double, 3> p = interpolate(surface_sum_, R, v);
  const std::array<double, 3> q = interpolate(difference_, R, std::abs(d));
  double value = p[0] + q[0];
  double d_dR = p[1] + q[1];
  double d_dz = p[2] + (d < 0.0 ? -q[2] : q[2]);
  double imag = 0.0;
  double imag_dR = 0.0;
  double imag_dz = 0.0;
  if (regime_ == Regime::kWave) {
    const double K = K_1_m_;
    const DeepWaterIntegral L = DeepWaterIntegralTable::instance().evaluate(K * R, K * v);
    value += 2.0 * K * L.value;
    d_dR += 2.0 * K * K * L.d_dX;
    d_dz += 2.0 * K * K * L.d_dY;
    // Residue at k0: -2 pi i C J0(k0 R).
    const double k0 = k0_1_m_;
    const auto [C, C_z] = propagating_mode_coefficient(k0, h, x_m.z(), xi_m.z());
    const BesselPair j = bessel_j01(k0 * R);
    const double two_pi = 2.0 * std::numbers::pi;
    imag = -two_pi * C * j.order0;
    imag_dR = two_pi * C * k0 * j.order1;
    imag_dz = -two_pi * C_z * j.order0;
  } else if (regime_ == Regime::kZeroFrequency) {
    // int_0^inf e^{-kh} (J0(kR) - 1)/(kh) dk = -(1/h) ln((h + sqrt(h^2 + R^2))/(2h)), once per kernel,
    // plus the constant -(2/h) ln 2 that sets the far field to -(2/h) ln(R/h).
    const double root = std::sqrt(h * h + R * R);
    value += -(2.0 / h) * std::log((h + root) / h);
    d_dR += -(2.0 / h) * (R / root) / (h + root);
  }
  GreenSmoothPart out;
  out.value_1_m = {value, imag};
  const std::complex<double> radial(d_dR, imag_dR);
  if (R > 0.0) {
    out.gradient_x_1_m2.x() = radial * (dx / R);
    out.gradient_x_1_m2.y() = radial * (dy / R);
  } else {
    out.gradient_x_1_m2.x() = 0.0;
    out.gradient_x_1_m2.y() = 0.0;
  }
  out.gradient_x_1_m2.z() = {d_dz, imag_dz};
  return out;
}

GreenSmoothPart FiniteDepthGreen::smooth_part_series(const Eigen::Vector3d& x_m, const Eigen::Vector3d& xi_m) const {
  const double h = h_m_;
  const double dx = x_m.x() - xi_m.x();
  const double dy = x_m.y() - xi_m.y();
  const double R = std::hypot(dx, dy);
  const double z = x_m.z();
  const double zeta = xi_m.z();
  std::complex<double> G(0.0, 0.0);
  std::complex<double> G_R(0.0, 0.0);
  std::complex<double> G_z(0.0, 0.0);
  switch (regime_) {
    case Regime::kWave: {
      const double K = K_1_m_;
      const double k0 = k0_1_m_;
      const auto [C, C_z] = propagating_mode_coefficient(k0, h, z, zeta);
      const BesselPair j = bessel_j01(k0 * R);
      const BesselPair y = bessel_y01(k0 * R);
      const double two_pi = 2.0 * std::numbers::pi;
      G += -two_pi * C * std::complex<double>(y.order0, j.order0);
      G_R += two_pi * C * k0 * std::complex<double>(y.order1, j.order1);
      G_z += -two_pi * C_z * std::complex<double>(y.order0, j.order0);
      add_evanescent_modes(
          kn_1_m_, R, z, zeta, [K, h](double kn) { return 4.0 * (kn * kn + K * K) / ((kn * kn + K * K) * h - K); },
          [h](double kn, double v) { return std::cos(kn * (v + h)); },
          [h](double kn, double v) { return -std::sin(kn * (v + h)); }, G, G_R, G_z);
      break;
    }
    case Regime::kZeroFrequency: {
      G += -(2.0 / h) * std::log(R / h);
      G_R += -(2.0 / h) / R;
      add_evanescent_modes(
          kn_1_m_, R, z, zeta, [h](double) { return 4.0 / h; }, [](double kn, double v) { return std::cos(kn * v); },
          [](double kn, double v) { return -std::sin(kn * v); }, G, G_R, G_z);
      break;
    }
    case Regime::kInfiniteFrequency: {
      add_evanescent_modes(
          kn_1_m_, R, z, zeta, [h](double) { return 4.0 / h; }, [](double kn, double v) { return std::sin(kn * v); },
          [](double kn, double v) { return std::cos(kn * v); }, G, G_R, G_z);
      break;
    }
  }
  // Remove the direct term and the images: G_smooth = G - 1/r - sum c / r_image.
  Eigen::Vector3cd gradient;
  gradient.x() = R > 0.0 ? G_R * (dx / R) : std::complex<double>(0.0, 0.0);
  gradient.y() = R > 0.0 ? G_R * (dy / R) : std::complex<double>(0.0, 0.0);
  gradient.z() = G_z;
  auto remove_point_source = [&](const Eigen::Vector3d& source, double coefficient) {
    const Eigen::Vector3d offset = x_m - source;
    const double r = offset.norm();
    G -= coefficient / r;
    gradient += (coefficient / (r * r * r)) * offset.cast<std::complex<double>>();
  };
  remove_point_source(xi_m, 1.0);
  for (const RankineImage& image : images_) {
    remove_point_source(Eigen::Vector3d(xi_m.x(), xi_m.y(), 2.0 * image.plane_z_m - xi_m.z()), image.coefficient);
  }
  return {G, gradient};
}

}  // namespace ctvsim::bem
