// Mean second-order wave drift force: F_drift = sum_c a_c^2 D(w_c, beta_c) over the wave components
// (Newman's diagonal approximation: the bidirectional terms of spread seas are left out).
// D is the .9 (pressure integration) or .8 (momentum conservation) table: real (a mean force has no
// phase) and, for one body, the same wherever the body sits in the database, so it is interpolated as
// it stands (linear in frequency, linear and periodic in heading with the optional mirror,
// interpolation.hpp), without the excitation's incident-phase referral.
#pragma once

#include <span>

#include <Eigen/Core>

#include "physics/hydro/database.hpp"

namespace ctvsim::hydro {

// D(w, beta) of BODY for one component, 6 modes, N/m^2 and N m/m^2.
// @throws std::out_of_range outside the frequency range or the usable headings; std::invalid_argument without drift.
Vector6d drift_coefficient(const BodyHydro& body, double omega_rad_s, double beta_rad, bool port_starboard_symmetric);

// The mean drift force of one run, N and N m: sum over iw, ib of AMPLITUDE_M(iw, ib)^2 D(OMEGA[iw], BETA[ib]),
// AMPLITUDE_M of size (n_w x n_b) in metres.
// @throws std::invalid_argument when the amplitude shape does not match the grids.
Vector6d mean_drift_force(const BodyHydro& body, std::span<const double> omega_rad_s, std::span<const double> beta_rad,
                          const Eigen::MatrixXd& amplitude_m, bool port_starboard_symmetric);

}  // namespace ctvsim::hydro
