// Frequency-domain response amplitude operators of the free DOFs:
//   Z(w) = C - w^2 (M + A(w)) + i w (B(w) + B_extra)  about the database reference point O,
//   T^T Z T q = T^T F(w, beta),  X = T q,
// with q the motion of the lock point P (reference_point.hpp: T maps P's motion to O's), solved on
// the free DOFs of q only (locked DOFs of P are held at zero), at the database frequencies. X is
// O's motion. Same complex convention as the excitation (Re{X exp(i w t)}, phase relative to the
// incident elevation at the database origin): m/m for translations, rad/m for rotations. With P at
// G this is the engine's lock (a locked sway holds G, and O sways with the roll).
// The reference the time-domain engine must reproduce in regular waves.
#pragma once

#include <vector>

#include "physics/hydro/database.hpp"
#include "physics/hydro/excitation.hpp"

namespace ctvsim::hydro {

// The mechanical system of the RAO.
struct RaoSystem {
  Matrix6d mass = Matrix6d::Zero();                  // rigid-body mass about the reference point (rigid_body_mass.hpp)
  Matrix6d restoring = Matrix6d::Zero();             // C, N/m, N, N m/rad (restoring.hpp)
  Matrix6d extra_linear_damping = Matrix6d::Zero();  // added to B(w), N s/m, N s, N m s/rad
  DofMask free{true, true, true, true, true, true};  // free DOFs of the lock point
  Eigen::Vector3d lock_point_m = Eigen::Vector3d::Zero();  // P from O, body axes, m (the engine's: G)
};

// X at every database frequency (same order as BODY.omega_rad_s) for propagation heading BETA_RAD.
// @throws std::invalid_argument without excitation or with no free DOF; std::runtime_error for a singular system.
std::vector<Vector6cd> response_amplitude_operators(const BodyHydro& body, const RaoSystem& system, double beta_rad,
                                                    const ExcitationOptions& options = {});

}  // namespace ctvsim::hydro
