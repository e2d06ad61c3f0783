// The infinite-frequency added mass with ODE's scalar body mass (docs/design/ARCHITECTURE.md,
// "ODE rules").
//
// ODE carries a body mass m_ode (the same for the three translations) and a full 3 x 3 inertia
// J_ode about G. The total M_tot = M + A_inf (6 x 6 about G) differs by DOF and couples
// translations and rotations, so the engine puts M_ode = s blockdiag(m0 I, J0) in ODE and applies
// the remainder R = M_tot - M_ode as the force -R a_{n-1} from the previous step's acceleration.
// On the free DOFs the step then solves M_ode a_n = f_n - R a_{n-1}: the lag iteration converges
// (the scheme is stable) iff the spectral radius of M_ode^-1 R, i.e. max |lambda_k / s - 1| over the
// generalised eigenvalues lambda_k of (M_tot, M_ode0) on the free DOFs, is below 1.
// Choice: m0 = mean free translational diagonal of M_tot, J0 = its rotational block; s = lambda_min
// when lambda_max / lambda_min <= 1.5 (R positive semi-definite: the lag adds a little damping,
// never removes it), else s = (lambda_min + lambda_max) / 2 (smallest radius). The sphere and any
// body whose free DOFs the split represents exactly get R = 0 on them (radius 0).
#pragma once

#include <array>

#include "engine/model.hpp"
#include "engine/rigid_body.hpp"

namespace ctvsim::engine {

// Largest spectral radius of the lag iteration build_model accepts.
inline constexpr double kMaxAddedMassLagRadius = 0.9;

// Splits M_TOT_G (M + A_inf about G, B axes) for the DOFs marked in FREE.
// @throws std::invalid_argument if M_tot is not symmetric positive definite on the free DOFs or the
// lag iteration's spectral radius is not below kMaxAddedMassLagRadius (message gives the radius).
AddedMassSplit split_added_mass(const Matrix6d& M_tot_G, const std::array<bool, 6>& free);

}  // namespace ctvsim::engine
