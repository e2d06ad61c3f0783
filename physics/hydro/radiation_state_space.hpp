// Radiation memory force by a fitted state-space (pole-residue) model per DOF pair.
//
// Method (realisation on K(t), then least squares): for each significant pair (i, j) the sampled
// retardation function K_ij(t_k) is put in a Hankel matrix; its SVD gives a balanced discrete
// realisation (Kung 1978 / the eigensystem realisation algorithm, as Kristiansen, Egeland and
// Fossen 2005 use for radiation) whose eigenvalues z map to continuous poles p = ln(z) / dt_fit.
// Poles with Re p >= 0 are reflected into the left half plane (stability enforced), poles on the
// negative real z axis (no continuous counterpart) are dropped; the residues are then the linear
// least-squares fit of K_ij(t) = sum_r Re(c_r exp(p_r t)) on every sample. The order grows until the
// relative RMS error of K_ij is below the tolerance.
// Each pole is one complex state x with dx/dt = p x + v_j(t) and contribution Re(c x) to the
// convolution integral_0^t K_ij(t - tau) v_j(tau) dtau (complex-conjugate poles are folded into
// one state with c doubled). Discretisation for the engine step dt is exact for a velocity that
// is linear over each step (first-order hold):
//   x_k = e^{p dt} x_{k-1} + (G0 - G1) v_{k-1} + G1 v_k,
//   G0 = (e^{p dt} - 1) / p,  G1 = (e^{p dt} - 1 - p dt) / (p^2 dt).
#pragma once

#include <complex>
#include <span>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "physics/hydro/retardation.hpp"

namespace ctvsim::hydro {

// Fitting choices.
struct StateSpaceFitOptions {
  double hankel_dt_s = 0.1;        // sample interval of the Hankel matrix, s (K is subsampled to it)
  double tolerance = 0.002;        // target relative RMS error of each fitted K_ij
  int max_order = 24;              // largest number of real states (a complex pair counts 2)
  double pair_threshold = 1e-3;    // significant_pairs threshold
};

// The continuous fitted model of one pair.
struct PairFit {
  int i = 0;                                   // output mode (force)
  int j = 0;                                   // input mode (velocity)
  std::vector<std::complex<double>> poles;     // p_r, 1/s, Re p_r < 0; one per real pole or conjugate pair
  std::vector<std::complex<double>> residues;  // c_r: K_ij(t) = sum_r Re(c_r exp(p_r t)), units of K
  int order = 0;                               // real states (a complex pair counts 2)
  double relative_rms_error = 0.0;             // ||K_fit - K|| / ||K|| on the samples
};

// The fitted continuous-time radiation model of N modes.
struct StateSpaceFit {
  int n_modes = 0;             // N
  std::vector<PairFit> pairs;  // the significant pairs
};

// Fits every significant pair of K among the modes marked in ACTIVE (size N; empty = all).
// @throws std::invalid_argument for a bad option; std::runtime_error if a pair cannot be fitted.
StateSpaceFit fit_state_space(const RetardationFunctions& k, const StateSpaceFitOptions& options,
                              const std::vector<bool>& active = {});

// K_ij(t) of one fitted pair.
double fitted_retardation(const PairFit& fit, double t_s);

// The fitted transfer function integral_0^inf K_ij(t) exp(-i w t) dt = B_ij(w) + i w (A_ij(w) - A_inf,ij), (N x N).
Eigen::MatrixXcd fitted_transfer(const StateSpaceFit& fit, double omega_rad_s);

// The largest real part of all poles (< 0 when stable), 1/s.
double max_pole_real_part(const StateSpaceFit& fit);

// Passivity check: the smallest eigenvalue over OMEGA_RAD_S of the Hermitian part of the fitted
// transfer matrix, (H + H^*) / 2 = fitted B(w) made symmetric, after scaling by the diagonal peaks
// (D^-1/2 H D^-1/2, D_ii = max over OMEGA of H_ii's real part) so that the modes' units cancel.
// >= 0: the fitted radiation model absorbs energy at every frequency checked; a small negative
// value follows the database (WAMIT's irregular-frequency noise gives slightly negative B).
double passivity_margin(const StateSpaceFit& fit, std::span<const double> omega_rad_s);

// The fitted model discretised for step dt (immutable; the engine shares it between runs).
// Per state s (arrays of equal length, real and imaginary parts apart for a fast inner loop):
// phi = exp(p dt), g_prev = G0 - G1 (s), g_curr = G1 (s), c = output residue (units of K).
struct RadiationStateSpace {
  double dt_s = 0.0;                  // step, s
  int n_modes = 0;                    // N: size of the velocity and force vectors
  Eigen::ArrayXd phi_re, phi_im;      // per state
  Eigen::ArrayXd g_prev_re, g_prev_im;  // per state, s
  Eigen::ArrayXd g_curr_re, g_curr_im;  // per state, s
  Eigen::ArrayXd c_re, c_im;          // per state, units of K
  Eigen::ArrayXi input;               // per state: velocity mode j
  Eigen::ArrayXi output;              // per state: force mode i
  Eigen::ArrayXi pair_begin;          // first state of each fitted pair (a pair's states are
                                      // consecutive, pairs in (i, j) order), then n_states()

  // Number of complex states.
  int n_states() const { return static_cast<int>(phi_re.size()); }
};

// Discretises FIT for step DT_S.
// @throws std::invalid_argument for dt <= 0; std::runtime_error if a discrete pole is not inside the unit circle.
RadiationStateSpace discretise(const StateSpaceFit& fit, double dt_s);

// Per-run state of a RadiationStateSpace: complex states and the previous velocity.
struct RadiationStateSpaceState {
  Eigen::ArrayXd x_re, x_im;  // per state: integral of exp(p (t - tau)) v_j(tau) dtau, m or rad
  Eigen::VectorXd v_prev;     // velocity at the previous step, m/s and rad/s (N)
  Eigen::ArrayXd term;        // scratch per state: its share Re(c x) of the force, N or N m
};

// A state at rest (zero velocity history).
RadiationStateSpaceState make_state(const RadiationStateSpace& model);

// Advances STATE by one step to velocity V (N: m/s, rad/s) and writes the radiation memory force
// F_RAD = -integral_0^t K(t - tau) v(tau) dtau (N: N, N m) acting on the body. Allocates nothing.
void advance(const RadiationStateSpace& model, RadiationStateSpaceState& state, const Eigen::Ref<const Eigen::VectorXd>& v,
             Eigen::Ref<Eigen::VectorXd> f_rad);

}  // namespace ctvsim::hydro
