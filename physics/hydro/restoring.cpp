#include "physics/hydro/restoring.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace ctvsim::hydro {
namespace {

// Writes VALUE into C(I, J) (and C(J, I)) when set, after checking it is finite.
void set_term(Matrix6d& c, int i, int j, const std::optional<double>& value, const char* name) {
  if (!value) return;
  if (!std::isfinite(*value)) throw std::invalid_argument(std::string("restoring override ") + name + " is not finite");
  c(i, j) = *value;
  c(j, i) = *value;
}

}  // namespace

Matrix6d restoring_matrix(const std::optional<Matrix6d>& c_db, const RestoringOverrides& overrides) {
  Matrix6d c = c_db.value_or(Matrix6d::Zero());
  set_term(c, 2, 2, overrides.k33_N_m, "K33");
  set_term(c, 3, 3, overrides.k44_Nm_rad, "K44");
  set_term(c, 4, 4, overrides.k55_Nm_rad, "K55");
  set_term(c, 2, 4, overrides.k35_N_rad, "K35");
  return c;
}

std::vector<int> unrestored_free_dofs(const Matrix6d& c, const DofMask& free) {
  std::vector<int> dofs;
  for (const int d : {2, 3, 4}) {
    if (free[static_cast<std::size_t>(d)] && !(c(d, d) > 0.0)) dofs.push_back(d);
  }
  return dofs;
}

Vector6d restoring_force(const Matrix6d& c, const Vector6d& x_from_eq) { return -c * x_from_eq; }

}  // namespace ctvsim::hydro
