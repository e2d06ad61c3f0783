// Linear hydrostatic-plus-gravity restoring about static equilibrium: F = -C x.
// C comes from the database (.hst, which holds the hydrostatic terms and the gravity terms of the
// WAMIT run's VCG) with per-term overrides as in the paper's Table 1.
#pragma once

#include <optional>
#include <vector>

#include "physics/hydro/dof.hpp"

namespace ctvsim::hydro {

// Terms that replace the database's (unset = keep the database value).
struct RestoringOverrides {
  std::optional<double> k33_N_m;      // heave, N/m
  std::optional<double> k44_Nm_rad;   // roll, N m/rad
  std::optional<double> k55_Nm_rad;   // pitch, N m/rad
  std::optional<double> k35_N_rad;    // heave-pitch coupling, N/rad (also sets C53, N m/m)
};

// C of the database C_DB (zero when absent) with OVERRIDES applied.
// @throws std::invalid_argument for a non-finite override.
Matrix6d restoring_matrix(const std::optional<Matrix6d>& c_db, const RestoringOverrides& overrides);

// The DOFs (0-based: 2 heave, 3 roll, 4 pitch) that FREE marks free but C holds without restoring,
// C(d, d) <= 0: nothing brings such a DOF back, and its motion drifts or diverges. The campaign
// reader refuses such a vessel; the engine builds it (a deliberate blow-up fails only its runs).
std::vector<int> unrestored_free_dofs(const Matrix6d& c, const DofMask& free);

// Restoring force -C x for the displacement X_FROM_EQ from static equilibrium (m, rad), N and N m.
Vector6d restoring_force(const Matrix6d& c, const Vector6d& x_from_eq);

}  // namespace ctvsim::hydro
