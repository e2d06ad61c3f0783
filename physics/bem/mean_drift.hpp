// Mean horizontal drift force by the far-field (momentum) method of Maruo (1960) and Newman (1967).
#pragma once

#include <Eigen/Dense>

#include "physics/bem/bem_solver.hpp"

namespace ctvsim::bem {

// Far-field amplitude A(theta) of the perturbation waves for unit incident amplitude: far from the
// bodies the perturbation elevation is A(theta) sqrt(2 / (pi k R)) exp(-i (k R - pi/4)) (e^{i omega t}).
// Computed from Green's identity with the finite-depth (or deep-water) far-field Green function.
// motions: (modes x headings) body motions per m of amplitude (zero for restrained bodies).
Eigen::MatrixXcd far_field_amplitude(const BemSolver& solver, const FrequencyResult& result,
                                     const Eigen::MatrixXcd& motions, const Eigen::VectorXd& angles_rad);

// Mean drift force (2 x headings: Fx, Fy in N per m^2 of amplitude squared, world axes) on all bodies
// together, from the energy-conserving form of the far-field momentum balance,
// F = rho g (Cg / C) / (pi k) int_0^2pi |A(theta)|^2 (e_beta - e_theta) dtheta + (P / C) e_beta, for
// bodies without external damping (fixed, or freely floating). P is the mean power the damping lids
// absorb, (rho omega / 2) eps K int_lid |phi|^2 dS (physics/bem/damping_lid.hpp), and P / C the
// momentum of the absorbed waves (Longuet-Higgins 1977, J. Fluid Mech. 82: an absorber of power P
// feels P / C along the waves); without damping lids P = 0.
// The far field includes the lids' term of Green's identity.
Eigen::MatrixXd far_field_mean_drift(const BemSolver& solver, const FrequencyResult& result,
                                     const Eigen::MatrixXcd& motions, int angle_count = 360);

}  // namespace ctvsim::bem
