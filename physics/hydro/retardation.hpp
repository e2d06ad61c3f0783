// Retardation (impulse-response) functions of the radiation force, Cummins (1962):
//   K_ij(t) = (2/pi) integral_0^inf B_ij(w) cos(w t) dw,
// and their inverse transforms (Ogilvie 1964):
//   B_ij(w) = integral_0^inf K_ij(t) cos(w t) dt,  A_ij(w) = A_inf,ij - (1/w) integral_0^inf K_ij(t) sin(w t) dt.
//
// Tail treatment: B is taken linear between the database frequencies, linear from B(0) = 0 at
// w = 0 to the first frequency, and above the last frequency w_max it follows the decay
// B(w_max) (w_max / w)^p (p = tail_power, default 4) through tail nodes spaced geometrically up
// to tail_extent w_max (default 4), the last node set to zero; no B beyond. A plain truncation at
// w_max would leave a discontinuity there (Gibbs ripple in K, B rebuilt at w_max off by half).
// The ratio |B(w_max)| / max|B| per pair is reported so a user sees when the database stops early.
// The integral of this piecewise-linear B is exact (linear_fourier.hpp), so K has no quadrature
// error. Memory T and window: K is computed on t = 0, dt, ..., T and multiplied by a cosine taper
// w(t) = 1 for t <= (1 - f) T and (1 + cos(pi (t - (1 - f) T) / (f T))) / 2 after, f = taper_fraction.
// The decay check compares max|K| over the tapered part (before the window) with max|K|.
#pragma once

#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "physics/hydro/radiation_data.hpp"

namespace ctvsim::hydro {

// Sampling of the retardation functions.
struct RetardationOptions {
  double dt_s = 0.01;           // time step of the samples, s
  double memory_s = 30.0;       // memory T: last sample time, s
  double taper_fraction = 0.2;  // fraction f of T over which the cosine window takes K to zero
  double tail_power = 4.0;      // p of the high-frequency tail B(w_max) (w_max / w)^p
  double tail_extent = 4.0;     // the tail ends (B = 0) at tail_extent w_max; 1 = plain truncation
  int tail_nodes = 40;          // nodes of the tail, geometric spacing
};

// K_ij(t) of N modes sampled on t_k = k dt, k = 0..n_samples-1, tapered.
struct RetardationFunctions {
  double dt_s = 0.0;            // sample interval, s
  double memory_s = 0.0;        // last sample time, s
  double taper_fraction = 0.0;  // window fraction f
  int n_modes = 0;              // N
  Eigen::MatrixXd values;       // (n_samples x N*N), column i*N + j: K_ij(t_k), kg/s^2, kg m/s^2, kg m^2/s^2
  Eigen::MatrixXd decay_ratio;  // (N x N): max|K_ij| over the tapered part / max|K_ij| (0 where K_ij = 0)
  Eigen::MatrixXd tail_ratio;   // (N x N): |B_ij(w_max)| / max_w |B_ij| (0 where B_ij = 0)

  // Number of samples.
  int n_samples() const { return static_cast<int>(values.rows()); }
  // K_ij at sample k.
  double at(int k, int i, int j) const { return values(k, i * n_modes + j); }
};

// Most samples of K a request may ask for (memory_s / dt_s + 1): every sample index stays an int.
inline constexpr std::int64_t kMaxRetardationSamples = 100'000'000;

// The number of samples floor(memory / dt + 1e-9) + 1 that OPTIONS ask for, in double: finite for any
// positive finite dt and memory, never overflowing (retardation_functions refuses more than
// kMaxRetardationSamples).
double retardation_samples(const RetardationOptions& options);

// The bytes retardation_functions holds at its peak for N_MODES modes and N_FREQUENCIES database
// frequencies: the cosine weights (samples x (N_FREQUENCIES + 1 + tail nodes)) and the kernels
// (samples x N_MODES^2), 8 bytes each; in double, so any request has an answer.
double retardation_memory_bytes(const RetardationOptions& options, int n_modes, std::size_t n_frequencies);

// Samples K(t) of DATA with OPTIONS.
// @throws std::invalid_argument for dt <= 0, memory < 2 dt, more than kMaxRetardationSamples
// samples, taper fraction outside [0, 1] or no data.
RetardationFunctions retardation_functions(const RadiationData& data, const RetardationOptions& options);

// The pairs (i, j) whose K_ij is significant: max|K_ij| > THRESHOLD sqrt(max|K_ii| max|K_jj|),
// among the modes marked in ACTIVE (size N; empty = all), leaving out modes whose max|K_ii| is
// below 1e-6 of the largest diagonal of its kind (translation, rotation): solver noise.
std::vector<std::pair<int, int>> significant_pairs(const RetardationFunctions& k, double threshold,
                                                   const std::vector<bool>& active = {});

// B(w) rebuilt from K: integral_0^T K(t) cos(w t) dt (K linear between samples), (N x N).
Eigen::MatrixXd damping_from_retardation(const RetardationFunctions& k, double omega_rad_s);

// A(w) rebuilt from K and A_INF: A_inf - (1/w) integral_0^T K(t) sin(w t) dt, (N x N).
Eigen::MatrixXd added_mass_from_retardation(const RetardationFunctions& k, const Eigen::MatrixXd& a_inf,
                                            double omega_rad_s);

}  // namespace ctvsim::hydro
