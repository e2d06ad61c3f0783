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
// F = rho g (Cg / C) / (pi k) int_0^2pi |A(theta)|^2 (e_beta - e_theta) dtheta, for bodies without
// external damping (fixed, or freely floating). The far field includes the damping lids' term of
// Green's identity. With damping lids the far-field momentum balance is the force on the bodies and
// the lids together, and exceeds this one by P / C along the waves (P the power the lids absorb,
// C the phase speed); the lids' own force, their dissipative pressure rho mu phi on the sloping
// surface, is P / C too (a plane wave on a lid: mean force k / omega times the dissipation), so
// this form is the bodies' share.
Eigen::MatrixXd far_field_mean_drift(const BemSolver& solver, const FrequencyResult& result,
                                     const Eigen::MatrixXcd& motions, int angle_count = 360);

}  // namespace ctvsim::bem
