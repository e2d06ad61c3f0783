// Restoring matrix overrides (paper Table 1 terms) and the force -C x.
#include "physics/hydro/restoring.hpp"

#include <doctest/doctest.h>

#include <limits>
#include <vector>

namespace ctvsim::hydro {
namespace {

TEST_CASE("restoring: overrides replace K33, K44, K55 and both K35 and K53; other terms kept") {
  Matrix6d c = Matrix6d::Zero();
  c(2, 2) = 1.0;
  c(3, 3) = 2.0;
  c(2, 4) = c(4, 2) = 0.5;
  c(1, 1) = 7.0;
  RestoringOverrides o;
  o.k33_N_m = 3.2e5;
  o.k35_N_rad = -1.0e5;
  const Matrix6d r = restoring_matrix(c, o);
  CHECK(r(2, 2) == 3.2e5);
  CHECK(r(2, 4) == -1.0e5);
  CHECK(r(4, 2) == -1.0e5);
  CHECK(r(3, 3) == 2.0);
  CHECK(r(1, 1) == 7.0);
  CHECK(restoring_matrix(std::nullopt, {}).isZero());
  Vector6d x = Vector6d::Zero();
  x(2) = 0.1;
  x(4) = 0.01;
  const Vector6d f = restoring_force(r, x);
  CHECK(f(2) == doctest::Approx(-(3.2e5 * 0.1 - 1.0e5 * 0.01)));
  CHECK(f(4) == doctest::Approx(-(-1.0e5 * 0.1)));
  RestoringOverrides bad;
  bad.k44_Nm_rad = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_AS(restoring_matrix(c, bad), std::invalid_argument);
}

TEST_CASE("unrestored_free_dofs names the free heave, roll and pitch whose restoring is not positive") {
  Matrix6d c = Matrix6d::Zero();
  c(2, 2) = 3.2e5;
  c(3, 3) = 0.0;   // a missing .hst line reads as zero
  c(4, 4) = -1.0;  // unstable
  const DofMask all{true, true, true, true, true, true};
  CHECK(unrestored_free_dofs(c, all) == std::vector<int>{3, 4});
  CHECK(unrestored_free_dofs(c, {true, false, true, false, false, false}).empty());  // surge needs none
  c(3, 3) = std::numeric_limits<double>::quiet_NaN();
  CHECK(unrestored_free_dofs(c, {false, false, false, true, false, false}) == std::vector<int>{3});
}

}  // namespace
}  // namespace ctvsim::hydro
