// First-order wave excitation coefficients interpolated onto wave components.
//
// Convention (WAMIT): the excitation of a regular wave of amplitude a, frequency w and propagation
// heading beta is F(t) = Re{a X(w, beta) exp(+i w t)}, the phase of X relative to the incident
// elevation at the database origin (x = y = 0 of the body frame the database refers to). The wave
// module synthesises F_exc(t) = sum a_c Re{X_c exp(i (w_c t + phi_c))} with its component phases.
// Interpolation, about the body's reference point r = (x_r, y_r) (the origin of its body frame in the
// database, BodyGeometry::position_m; r = 0 without the .out geometry): the incident phase at r is
// taken out of the database's X, the rest interpolated, and the phase put back at the component,
//   X_r(w, beta) = X(w, beta) exp(+i k(w) (x_r cos beta + y_r sin beta))   (X per unit elevation at r),
//   X(w, beta)   = I[X_r](w, beta) exp(-i k(w) (x_r cos beta + y_r sin beta)),
// k(w) of w^2 = g k tanh(k h) at the database's depth and g (waves/dispersion.hpp, the phase factor
// waves/elevation_phase.hpp). I: Re and Im cubic in frequency, then cubic in heading, by the cubic
// stencils of interpolation.hpp (4-point Lagrange where the grid steps around the interval agree
// within a factor 2, linear at the grid's ends and beside its gaps; periodic, optional port/starboard
// mirror; no extrapolation: a component outside the database range is an error). The mirror acts on
// X_r, i.e. about the body's own xz plane (for several bodies the whole arrangement must be symmetric
// about it). X_r turns with the hull's length only, not with its distance from the origin: for the
// paper CTV 14.2 m from it, k x_r cos beta turns by up to 1.6 rad between neighbouring 15 deg
// headings near 2 rad/s. Against the panel solver between the committed grid points
// (tests/validation/excitation_interpolation_test.cpp) at 0.55-1.55 rad/s the loaded DOFs stay
// within 1% in |X| and 1 deg in phase; interpolating X linearly loses up to 15% there (sway, roll,
// heave at 82.5 and 97.5 deg, 1.55 rad/s) and 51% of beam-sea |X4| at 2.25 rad/s, where I[X_r] keeps
// it within 2.4%.
#pragma once

#include <complex>
#include <span>

#include <Eigen/Core>

#include "physics/hydro/database.hpp"

namespace ctvsim::hydro {

// Choices for heading interpolation.
struct ExcitationOptions {
  bool port_starboard_symmetric = false;  // serve headings outside the list by their mirror (interpolation.hpp)
};

// X(w, beta) of BODY for one component, 6 modes, N/m and N m/m.
// @throws std::out_of_range outside the frequency range or the usable headings; std::invalid_argument without
// excitation, or with the body's position but no water depth.
Vector6cd excitation_coefficient(const BodyHydro& body, double omega_rad_s, double beta_rad,
                                 const ExcitationOptions& options = {});

// X on the component grid OMEGA (n_w) x BETA (n_b): column iw * n_b + ib, 6 rows, N/m and N m/m.
Eigen::Matrix<std::complex<double>, 6, Eigen::Dynamic> excitation_coefficients(
    const BodyHydro& body, std::span<const double> omega_rad_s, std::span<const double> beta_rad,
    const ExcitationOptions& options = {});

}  // namespace ctvsim::hydro
