#pragma once
// The wave components of one run: what the synthesiser and the engine consume.
//
// Incident elevation at a point p of the world frame W (docs/design/PHYSICS.md section 2):
//   eta(p, t) = sum_ij a_ij cos(w_i t - k_i (p_x cos b_j + p_y sin b_j) + phi_ij)
//             = Re{ sum_ij a_ij e^{i phi_ij} e^{-i k_i (p_x cos b_j + p_y sin b_j)} e^{i w_i t} },
// the WAMIT convention (Re{X e^{+i w t}}, phase relative to the incident elevation at the origin).

#include <Eigen/Core>
#include <cstdint>
#include <optional>

#include "physics/waves/record_grid.hpp"

namespace ctvsim::waves {

// Components of one run's incident wave field, in the world frame W.
struct WaveComponents {
  Eigen::VectorXd omega_rad_s;  // w_i, frequencies (rad/s), n_freq, ascending
  Eigen::VectorXd k_rad_m;      // k_i, wavenumbers from w^2 = g k tanh(k h) (rad/m), n_freq
  Eigen::VectorXd beta_rad;     // b_j, propagation directions in W, 0 = toward +x (rad), n_dir
  Eigen::MatrixXd amplitude_m;  // a_ij, component amplitudes (m), n_freq x n_dir
  Eigen::MatrixXd phase_rad;    // phi_ij, phases (rad), n_freq x n_dir
  RecordGrid grid;              // record the components were made for
  // When set, w_i = (first_harmonic + i) * grid.d_omega_rad_s() exactly, and synthesis uses the
  // inverse FFT; empty for components off the FFT grid (a regular wave whose period does not divide it).
  std::optional<std::int64_t> first_harmonic;

  // Number of frequencies n_freq.
  Eigen::Index n_frequencies() const { return omega_rad_s.size(); }
  // Number of directions n_dir.
  Eigen::Index n_directions() const { return beta_rad.size(); }
};

}  // namespace ctvsim::waves
