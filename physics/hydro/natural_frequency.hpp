// Undamped natural frequency of each free DOF: the root w of C_ii - w^2 (M_ii + A_ii(w)) = 0
// (uncoupled, per DOF), with the matrices about the lock point P (T^T X T, reference_point.hpp;
// the engine locks at G), A linear between database frequencies and, below the first frequency,
// linear towards A(0) when the database has it (else constant). The free-decay period of the
// time-domain model must match 2 pi / w.
#pragma once

#include <array>
#include <optional>

#include "physics/hydro/database.hpp"

namespace ctvsim::hydro {

// For each DOF marked in FREE: the lowest root in (0, w_max], rad/s; nullopt when C_ii <= 0 or no root.
// MASS and RESTORING about O; LOCK_POINT_M: P from O, body axes, m.
std::array<std::optional<double>, 6> natural_frequencies(const BodyHydro& body, const Matrix6d& mass,
                                                         const Matrix6d& restoring, const DofMask& free,
                                                         const Eigen::Vector3d& lock_point_m = Eigen::Vector3d::Zero());

}  // namespace ctvsim::hydro
