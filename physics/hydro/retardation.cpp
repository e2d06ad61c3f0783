#include "physics/hydro/retardation.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "physics/hydro/dof.hpp"
#include "physics/hydro/linear_fourier.hpp"

namespace ctvsim::hydro {
namespace {

// A diagonal K_ii below this fraction of the largest diagonal of its kind (translation or
// rotation) is solver noise (e.g. yaw of an axisymmetric body), and so are its couplings.
constexpr double kDiagonalNoiseFloor = 1e-6;

// Cosine taper over the last fraction F of [0, T], at time T_S.
double taper(double t_s, double memory_s, double f) {
  const double start = (1.0 - f) * memory_s;
  if (t_s <= start || f <= 0.0) return 1.0;
  return 0.5 * (1.0 + std::cos(std::numbers::pi * (t_s - start) / (f * memory_s)));
}

// The sample times of K.
std::vector<double> sample_times(const RetardationFunctions& k) {
  std::vector<double> t(static_cast<std::size_t>(k.n_samples()));
  for (std::size_t i = 0; i < t.size(); ++i) t[i] = static_cast<double>(i) * k.dt_s;
  return t;
}

// integral_0^T K(t) f(w t) dt for all pairs, with weights from WEIGHTS (cosine or sine), as (N x N).
template <typename Weights>
Eigen::MatrixXd transform(const RetardationFunctions& k, double omega, Weights weights) {
  const auto t = sample_times(k);
  Eigen::VectorXd w(k.n_samples());
  weights(std::span<const double>(t), omega, std::span<double>(w.data(), static_cast<std::size_t>(w.size())));
  const Eigen::RowVectorXd flat = w.transpose() * k.values;
  Eigen::MatrixXd out(k.n_modes, k.n_modes);
  for (int i = 0; i < k.n_modes; ++i) {
    for (int j = 0; j < k.n_modes; ++j) out(i, j) = flat(i * k.n_modes + j);
  }
  return out;
}

}  // namespace

double retardation_samples(const RetardationOptions& options) {
  return std::floor(options.memory_s / options.dt_s + 1e-9) + 1.0;
}

double retardation_memory_bytes(const RetardationOptions& options, int n_modes, std::size_t n_frequencies) {
  const double tail_nodes = options.tail_extent > 1.0 ? static_cast<double>(options.tail_nodes) : 0.0;
  const double nodes = static_cast<double>(n_frequencies) + 1.0 + tail_nodes;
  const double pairs = static_cast<double>(n_modes) * static_cast<double>(n_modes);
  return static_cast<double>(sizeof(double)) * retardation_samples(options) * (nodes + pairs);
}

RetardationFunctions retardation_functions(const RadiationData& data, const RetardationOptions& options) {
  if (!(options.dt_s > 0.0) || !(options.memory_s >= 2.0 * options.dt_s) || !std::isfinite(options.memory_s)) {
    throw std::invalid_argument("retardation: need dt > 0 and memory >= 2 dt, got dt = " + std::to_string(options.dt_s) +
                                " s, memory = " + std::to_string(options.memory_s) + " s");
  }
  const double sample_count = retardation_samples(options);
  if (!(sample_count <= static_cast<double>(kMaxRetardationSamples))) {
    throw std::invalid_argument("retardation: memory / dt = " + std::to_string(options.memory_s) + " s / " +
                                std::to_string(options.dt_s) + " s asks for " + std::to_string(sample_count) +
                                " samples; allowed: at most " + std::to_string(kMaxRetardationSamples));
  }
  if (!(options.taper_fraction >= 0.0 && options.taper_fraction <= 1.0)) {
    throw std::invalid_argument("retardation: taper fraction must be in [0, 1], got " +
                                std::to_string(options.taper_fraction));
  }
  if (data.omega_rad_s.empty() || data.damping.size() != data.omega_rad_s.size()) {
    throw std::invalid_argument("retardation: no frequency-domain damping");
  }
  if (!(options.tail_extent >= 1.0) || options.tail_nodes < 1 || !(options.tail_power >= 0.0)) {
    throw std::invalid_argument("retardation: need tail_extent >= 1, tail_nodes >= 1, tail_power >= 0");
  }
  const int n = data.n_modes();
  const std::size_t nw = data.omega_rad_s.size();
  const double w_max = data.omega_rad_s.back();
  const bool tail = options.tail_extent > 1.0;
  const std::size_t nt = tail ? static_cast<std::size_t>(options.tail_nodes) : 0;
  // Nodes: w = 0 (B = 0), the database frequencies, the tail.
  std::vector<double> nodes(nw + 1 + nt, 0.0);
  Eigen::MatrixXd b(static_cast<Eigen::Index>(nodes.size()), n * n);
  b.row(0).setZero();
  for (std::size_t k = 0; k < nw; ++k) {
    nodes[k + 1] = data.omega_rad_s[k];
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) b(static_cast<Eigen::Index>(k) + 1, i * n + j) = data.damping[k](i, j);
    }
  }
  for (std::size_t k = 1; k <= nt; ++k) {
    const double w = w_max * std::pow(options.tail_extent, static_cast<double>(k) / static_cast<double>(nt));
    nodes[nw + k] = w;
    const double factor = (k == nt) ? 0.0 : std::pow(w_max / w, options.tail_power);
    b.row(static_cast<Eigen::Index>(nw + k)) = factor * b.row(static_cast<Eigen::Index>(nw));
  }
  RetardationFunctions out;
  out.dt_s = options.dt_s;
  out.n_modes = n;
  out.taper_fraction = options.taper_fraction;
  const int n_samples = static_cast<int>(sample_count);
  out.memory_s = (n_samples - 1) * options.dt_s;
  Eigen::MatrixXd w(n_samples, static_cast<Eigen::Index>(nodes.size()));
  Eigen::VectorXd row(static_cast<Eigen::Index>(nodes.size()));
  for (int s = 0; s < n_samples; ++s) {
    cosine_weights(nodes, s * options.dt_s, std::span<double>(row.data(), static_cast<std::size_t>(row.size())));
    w.row(s) = row.transpose();
  }
  out.values = (2.0 / std::numbers::pi) * (w * b);
  const double taper_start = (1.0 - options.taper_fraction) * out.memory_s;
  out.decay_ratio = Eigen::MatrixXd::Zero(n, n);
  out.tail_ratio = Eigen::MatrixXd::Zero(n, n);
  for (int c = 0; c < n * n; ++c) {
    const double peak = out.values.col(c).cwiseAbs().maxCoeff();
    double tail = 0.0;
    for (int s = 0; s < n_samples; ++s) {
      if (s * options.dt_s >= taper_start) tail = std::max(tail, std::abs(out.values(s, c)));
    }
    out.decay_ratio(c / n, c % n) = peak > 0.0 ? tail / peak : 0.0;
    const double bmax = b.col(c).cwiseAbs().maxCoeff();
    out.tail_ratio(c / n, c % n) = bmax > 0.0 ? std::abs(b(static_cast<Eigen::Index>(nw), c)) / bmax : 0.0;
  }
  for (int s = 0; s < n_samples; ++s) out.values.row(s) *= taper(s * options.dt_s, out.memory_s, options.taper_fraction);
  return out;
}

std::vector<std::pair<int, int>> significant_pairs(const RetardationFunctions& k, double threshold,
                                                   const std::vector<bool>& active) {
  const int n = k.n_modes;
  Eigen::VectorXd peak(n * n);
  for (int c = 0; c < n * n; ++c) peak(c) = k.values.col(c).cwiseAbs().maxCoeff();
  // Largest diagonal peak among translations (0) and rotations (1).
  std::array<double, 2> kind_max{0.0, 0.0};
  for (int i = 0; i < n; ++i) {
    auto& m = kind_max[is_rotational(i) ? 1 : 0];
    m = std::max(m, peak(i * n + i));
  }
  const auto diagonal_significant = [&](int i) {
    return peak(i * n + i) > kDiagonalNoiseFloor * kind_max[is_rotational(i) ? 1 : 0];
  };
  std::vector<std::pair<int, int>> pairs;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      if (!active.empty() && (!active[static_cast<std::size_t>(i)] || !active[static_cast<std::size_t>(j)])) continue;
      if (!diagonal_significant(i) || !diagonal_significant(j)) continue;
      const double scale = std::sqrt(peak(i * n + i) * peak(j * n + j));
      if (peak(i * n + j) > threshold * scale) pairs.emplace_back(i, j);
    }
  }
  return pairs;
}

Eigen::MatrixXd damping_from_retardation(const RetardationFunctions& k, double omega_rad_s) {
  return transform(k, omega_rad_s, [](auto x, double s, auto w) { cosine_weights(x, s, w); });
}

Eigen::MatrixXd added_mass_from_retardation(const RetardationFunctions& k, const Eigen::MatrixXd& a_inf,
                                            double omega_rad_s) {
  if (!(omega_rad_s > 0.0)) throw std::invalid_argument("added_mass_from_retardation: frequency must be > 0");
  return a_inf - transform(k, omega_rad_s, [](auto x, double s, auto w) { sine_weights(x, s, w); }) / omega_rad_s;
}

}  // namespace ctvsim::hydro
