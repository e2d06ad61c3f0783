// Linear radiation and diffraction by constant panels and Green's second identity (issue 5).
//
// Formulation (as WAMIT's low-order potential formulation): the potential phi on each body panel,
// from Green's theorem collocated at panel centroids, normals n into the fluid,
//   body point i:  2 pi phi_i - sum_j phi_j D_ij - 4 pi sum_l mu_l E_il                 = b_i
//   lid point l:          - sum_j phi_j D_lj - 4 pi sum_m mu_m E_lm - (16 pi^2 / K) mu_l = b_l
// with D_ij = int_Sj dG/dn_xi dS and S_ij = int_Sj G dS over body panels, E_il = int_Sl G dS over
// the lid panels (on the interior free surface z = 0 inside the waterline), mu the lid source
// strengths, K = omega^2 / g. Radiation: b = - sum_j S_ij V_n,j for the mode's normal velocity V_n.
// Diffraction is solved for the total potential phi_0 + phi_s (WAMIT's ISCATT = 0): V_n = 0 and
// b = 4 pi phi_0 at the collocation point, from Green's identity of the incident wave over the
// body's interior (-2 pi phi_0 on the body, -4 pi phi_0 inside). It converges faster in short waves
// than the scattered-potential form (b = sum_j S_ij dphi_0/dn_j), and is the discretisation
// WAMIT's reference runs use (docs/bem.md, "Measured").
// Irregular frequencies (an extended boundary-integral equation after Lee, Newman & Zhu 1996,
// WAMIT IRR = 1): the field F = int (phi dG/dn - G V_n) + 4 pi int mu G (+ 4 pi phi_0) vanishes on
// the body's inner side (body rows). A source sheet on z = 0 makes (dF/dz - K F) jump by
// 16 pi^2 mu there (G ~ 2 / r on the free surface), all else satisfying the free-surface condition,
// so the lid rows, F = -(16 pi^2 / K) mu, make dF/dz = 0 on the lid: inside the body F solves a
// Laplace problem with F = 0 on the hull and dF/dz = 0 on the lid, which has no eigenvalues, so
// F = 0, mu = 0 and phi is the unique exterior solution at every frequency. The lid term scales with
// K: in long waves (no irregular frequencies) mu ~ K times the interior field's discretisation
// error, so the lid leaves phi nearly as without it; in short waves it tends to a Dirichlet lid.
// Damping lids (physics/bem/damping_lid.hpp): panels on the exterior free surface in a catamaran's
// gap with unknown phi, rows 4 pi phi_l - sum_j phi_j D_lj - 4 pi sum_m mu_m E_lm
// + i eps K sum_l' phi_l' E_ll' = b_l, and the columns + i eps K E_il in every row; the Haskind
// force gains i omega rho i eps K int_lid phi_j phi_0 dS. Without damping lids every row and column
// is as above.
// Dense complex LU (Eigen PartialPivLU), all right-hand sides at once.
// Conventions follow WAMIT: time factor e^{+i omega t}, modes about each body's mesh origin,
// A_jk - i B_jk / omega = -rho int phi_k n_j dS, X_j = i omega rho int (phi_0 + phi_s) n_j dS for
// unit wave amplitude.
#pragma once

#include <memory>
#include <vector>

#include <Eigen/Dense>

#include "physics/bem/bem_problem.hpp"
#include "physics/bem/green_function.hpp"
#include "physics/bem/hydrostatics.hpp"
#include "physics/bem/panel_model.hpp"

namespace ctvsim::bem {

// Everything the solver finds at one wave frequency (modes: 6 per moving body, in body order).
struct FrequencyResult {
  double omega_rad_s = 0.0;            // wave frequency (rad/s)
  double wavenumber_1_m = 0.0;         // k (1/m)
  std::vector<double> headings_rad;    // wave headings (rad, direction of propagation from +x to +y)
  Eigen::MatrixXd added_mass;          // (modes x modes) kg, kg m, kg m^2
  Eigen::MatrixXd damping;             // (modes x modes) kg/s, kg m/s, kg m^2/s
  Eigen::MatrixXcd excitation;         // (modes x headings) diffraction force per m of amplitude (N/m, N)
  Eigen::MatrixXcd froude_krylov;      // (modes x headings) incident-wave part (N/m, N)
  Eigen::MatrixXcd scattering;         // (modes x headings) scattered part (N/m, N)
  Eigen::MatrixXcd haskind;            // (modes x headings) the same force from the radiation potentials
  Eigen::MatrixXcd radiation_potential;   // (body panels x modes) phi_k for unit mode velocity (m^2/s per m/s)
  Eigen::MatrixXcd scattered_potential;   // (body panels x headings) phi_s for unit amplitude (m^2/s per m)
  Eigen::MatrixXcd incident_normal_velocity;  // (body panels x headings) dphi_0/dn (m/s per m)
  Eigen::MatrixXcd lid_radiation_potential;   // (damping-lid panels x modes) phi_k (m^2/s per m/s)
  Eigen::MatrixXcd lid_total_potential;       // (damping-lid panels x headings) phi_0 + phi_s (m^2/s per m)
  Eigen::MatrixXcd lid_incident_potential;    // (damping-lid panels x headings) phi_0 (m^2/s per m)
  double assembly_s = 0.0;             // wall time of the influence matrices (s)
  double solve_s = 0.0;                // wall time of the LU factorisation and solves (s)
};

// The panel solver of one set of bodies; immutable after construction and safe to share between
// threads (each call builds its own matrices).
class BemSolver {
 public:
  // Checks the meshes and places them (and their lids) in the world.
  // @throws std::invalid_argument from check_body_mesh, or for non-positive density or gravity.
  BemSolver(std::vector<BemBody> bodies, BemSettings settings);

  // Radiation and diffraction at omega (rad/s > 0) for the given headings (rad).
  FrequencyResult solve(double omega_rad_s, const std::vector<double>& headings_rad) const;

  // Radiation and diffraction with a given Green function (whose omega must be omega_rad_s).
  FrequencyResult solve_with(const GreenFunction& green, double omega_rad_s,
                             const std::vector<double>& headings_rad) const;

  // Added mass in the limit omega -> 0 (infinite_frequency false) or omega -> infinity (true).
  Eigen::MatrixXd limit_added_mass(bool infinite_frequency) const;

  // Added mass -rho Re int phi_k n_j from the radiation problem under a real Green function
  // (the zero- and infinite-frequency limits, where no irregular frequency exists), without lids.
  Eigen::MatrixXd limit_added_mass_with(const GreenFunction& green) const;

  // Hydrostatics of each body about its reference point.
  std::vector<Hydrostatics> hydrostatics() const;

  const std::vector<BemBody>& bodies() const { return bodies_; }
  const BemSettings& settings() const { return settings_; }
  // The panel model (body panels, then the lids at their nominal panel size when the settings ask
  // for them, then the damping lids; solve() refines the irregular-frequency lid panels in short waves).
  const PanelModel& model() const { return model_; }
  int mode_count() const { return model_.mode_count; }

 private:
  std::vector<BemBody> bodies_;
  BemSettings settings_;
  PanelModel model_;          // with lids when settings ask for them
  PanelModel model_no_lid_;   // for the frequency limits (no lid of either kind)
};

}  // namespace ctvsim::bem
