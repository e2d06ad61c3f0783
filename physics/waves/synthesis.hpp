#pragma once
// Time series of linear wave signals for a whole run (docs/design/PHYSICS.md section 2;
// docs/design/ARCHITECTURE.md, "The time step", stage 1).
//
// A linear signal s is given by complex transfer coefficients H_s(i, j) per metre of wave amplitude
// (WAMIT convention): s(t) = Re{ sum_ij H_s(i, j) a_ij e^{i (w_i t + phi_ij)} }. The synthesiser first
// sums over directions, C_s(i) = sum_j H_s(i, j) a_ij e^{i phi_ij}, then evaluates
// s(t_k) = Re{ sum_i C_s(i) e^{i w_i t_k} } at t_k = k dt by one real inverse FFT of length N per
// signal: with w_i = (m_0 + i) 2 pi / (N dt), the sum is exactly the DFT with bin m_0 + i holding
// C_s(i) / 2 and its mirror the conjugate. Output: one contiguous column per signal, owned by the caller.
//
// Typical use: per case, grid = make_record_grid(ramp_s + duration_s, dt_s) and
// d = discretise(sea_state, settings, water, grid), then the case's transfers H_s (excitation per DOF
// at (w_i, b_j), elevation_transfer at the fender); per worker one WaveSynthesiser(grid); per run
// realise(d, key, components) and synthesiser.synthesise(components, transfers, series), then
// apply_ramp on the load columns. series(k, s) is signal s at t_k = k dt.

#include <Eigen/Core>
#include <complex>
#include <memory>
#include <span>
#include <vector>

#include "physics/waves/record_grid.hpp"
#include "physics/waves/wave_components.hpp"

namespace ctvsim::waves {

// Transfer coefficients H(i, j) = exp(-i k_i (x cos b_j + y sin b_j)) of the incident elevation at the
// point (x_W_m, y_W_m) of the world frame W (n_freq x n_dir, per metre of amplitude).
Eigen::MatrixXcd elevation_transfer(const WaveComponents& components, double x_W_m, double y_W_m);

// Incident complex amplitudes a_ij e^{i phi_ij} (m) at the origin of W (n_freq x n_dir).
Eigen::MatrixXcd incident_complex_amplitudes(const WaveComponents& components);

// Per-frequency complex amplitudes C(i, s) = sum_j H_s(i, j) A(i, j) of each signal (n_freq x n_signals),
// written into `per_frequency` (resized only if its shape differs).
// @throws std::invalid_argument if a transfer matrix is not n_freq x n_dir.
void sum_over_directions(const Eigen::MatrixXcd& incident_amplitudes, std::span<const Eigen::MatrixXcd> transfers,
                         Eigen::MatrixXcd& per_frequency);

// Synthesises whole-run series of linear wave signals on one record grid; owns the FFT plan and its
// scratch, so repeated runs on the same grid allocate nothing but the caller's output (once).
// Not thread-safe: one synthesiser per worker.
class WaveSynthesiser {
 public:
  // Synthesiser for records sampled as `grid` says.
  // @throws std::invalid_argument if fft_length is not a positive multiple of 4 or n_samples > fft_length + 1.
  explicit WaveSynthesiser(const RecordGrid& grid);
  // Releases the FFT plan.
  ~WaveSynthesiser();
  // Moves the plan and scratch; copying is disabled (the plan is heavy and per worker).
  WaveSynthesiser(WaveSynthesiser&&) noexcept;
  // Moves the plan and scratch.
  WaveSynthesiser& operator=(WaveSynthesiser&&) noexcept;
  WaveSynthesiser(const WaveSynthesiser&) = delete;
  WaveSynthesiser& operator=(const WaveSynthesiser&) = delete;

  // series(k, s) = Re{ sum_i per_frequency(i, s) e^{i w_i t_k} }, t_k = k dt, k < grid.n_samples;
  // `series` becomes n_samples x n_signals (resized only if its shape differs). Inverse FFT when the
  // components sit on the grid's harmonics, direct evaluation otherwise (a regular wave off the grid).
  // @throws std::invalid_argument if the components were made for another grid or shapes disagree.
  void synthesise(const WaveComponents& components, const Eigen::MatrixXcd& per_frequency,
                  Eigen::MatrixXd& series);

  // The same from transfer coefficients: sums over directions first, then synthesises.
  void synthesise(const WaveComponents& components, std::span<const Eigen::MatrixXcd> transfers,
                  Eigen::MatrixXd& series);

  // Record grid this synthesiser samples.
  const RecordGrid& grid() const { return grid_; }

 private:
  struct FftState;  // Eigen::FFT plan, half spectrum (N/2 + 1 bins) and one period (N samples)
  RecordGrid grid_;
  std::unique_ptr<FftState> fft_;
  Eigen::MatrixXcd incident_;      // scratch: a e^{i phi}, n_freq x n_dir
  Eigen::MatrixXcd per_frequency_;  // scratch: C(i, s), n_freq x n_signals
};

// Reference: the direct sum s(t_k) = sum_ij Re{ H_s(i, j) a_ij e^{i (w_i t_k + phi_ij)} } over every
// component at every sample of `components.grid` (n_samples x n_signals). O(n_t n_freq n_dir): tests only.
Eigen::MatrixXd synthesise_direct_sum(const WaveComponents& components, std::span<const Eigen::MatrixXcd> transfers);

// Reference: incident elevation (m) at (x_W_m, y_W_m) and t_s from the cosine sum of
// docs/design/PHYSICS.md section 2.
double elevation_direct(const WaveComponents& components, double x_W_m, double y_W_m, double t_s);

}  // namespace ctvsim::waves
