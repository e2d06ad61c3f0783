// Small rigid-body motion about another point: with P at p_OP from the database reference point O
// (body axes), O moves by x_O = x_P + theta x p_PO = x_P + p_OP x theta for the same rotation theta,
//   (x_O, theta) = T (x_P, theta),  T = [[I, S(p_OP)], [0, I]],  S(r) v = r x v.
// The same T maps velocities and accelerations; a 6 x 6 matrix about O becomes T^T M_O T about P
// and a wrench (F, M_O) becomes T^T (F, M_O) = (F, M_O + p_PO x F) about P. Locking a DOF "at P"
// (the engine locks at G) sets that component of (x_P, theta) to zero.
#pragma once

#include <Eigen/Core>

#include "physics/hydro/dof.hpp"

namespace ctvsim::hydro {

// T with (x_O, theta) = T (x_P, theta) for P at P_OP_M from O, body axes, m.
Matrix6d motion_transform_to_O(const Eigen::Vector3d& p_OP_m);

}  // namespace ctvsim::hydro
