// Panel solver: exact frequency limits of the floating hemisphere (Hulme 1982), symmetry; the lid
// removes the first irregular frequency of a slender box hull (closed form) and leaves long waves alone.
#include "physics/bem/bem_solver.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "physics/bem/body_generators.hpp"
#include "physics/bem/catamaran_mesh.hpp"
#include "tests/physics/bem/bem_test_support.hpp"

namespace ctvsim::bem {

TEST_CASE("hemisphere: A11(0) = A33(inf) = rho V / 2 within 1% (infinite depth, images only)") {
  BemBody body;
  body.name = "hemisphere";
  body.mesh = make_hemisphere_mesh(1.0, 40, 14);
  BemSettings settings;
  settings.water_density_kg_m3 = 1000.0;
  const BemSolver solver({body}, settings);
  const double half_rho_v = 0.5 * 1000.0 * 2.0 / 3.0 * std::numbers::pi;
  const Eigen::MatrixXd a0 = solver.limit_added_mass(false);
  const Eigen::MatrixXd ainf = solver.limit_added_mass(true);
  CHECK(a0(0, 0) == doctest::Approx(half_rho_v).epsilon(0.01));
  CHECK(a0(1, 1) == doctest::Approx(half_rho_v).epsilon(0.01));
  CHECK(ainf(2, 2) == doctest::Approx(half_rho_v).epsilon(0.01));
  // Hulme (1982): A11(inf) = 0.2732 rho V for the hemisphere.
  CHECK(ainf(0, 0) / (2.0 * half_rho_v) == doctest::Approx(0.2732).epsilon(0.02));
  for (const Eigen::MatrixXd* a : {&a0, &ainf}) {
    CHECK((*a - a->transpose()).norm() <= 1e-3 * a->norm());
  }
}

namespace {

// One demi-hull (the y > 0 half) of a catamaran with box sections, 6 m x 2 m x 1 m.
BemBody slender_box_hull() {
  CatamaranSpec spec = test::box_catamaran(6.0, 2.0, 1.0, 10.0, 0.2);  // a 0.2 m wedge at the stem:
  spec.stations = 18;                                                   // the generator needs a bow
  spec.panels_side = 3;
  spec.panels_bilge = 1;
  spec.panels_bottom = 3;
  BemBody body;
  body.name = "box demi-hull";
  for (const Panel& p : make_catamaran_mesh(spec).panels) {
    if (p.vertex_m[0].y() + p.vertex_m[1].y() + p.vertex_m[2].y() > 0.0) body.mesh.panels.push_back(p);
  }
  return body;
}

// Heave at omega: added mass (kg), damping (kg/s), and the damping from the far field of the
// excitation (Newman 1962): B_33 = k / (8 pi rho g C_g) int |X_3|^2 dbeta, C_g the group velocity,
// by the trapezoidal rule over 72 headings (kg/s).
Eigen::Vector3d heave_coefficients(const BemSolver& solver, double omega) {
  std::vector<double> headings;
  for (int n = 0; n < 72; ++n) headings.push_back(2.0 * std::numbers::pi * n / 72.0);
  const FrequencyResult r = solver.solve(omega, headings);
  const double k = r.wavenumber_1_m, kh = k * solver.settings().water_depth_m;
  const double group_velocity = omega / (2.0 * k) * (1.0 + 2.0 * kh / std::sinh(2.0 * kh));
  const double rho = solver.settings().water_density_kg_m3, g = solver.settings().gravity_m_s2;
  const double x2_integral = r.excitation.row(2).cwiseAbs2().sum() * 2.0 * std::numbers::pi / 72.0;
  return {r.added_mass(2, 2), r.damping(2, 2), k / (8.0 * std::numbers::pi * rho * g * group_velocity) * x2_integral};
}

}  // namespace

// The interior of a box L x B x T with a free surface has Dirichlet modes
// sin(m pi x / L) sin(n pi y / B) sinh(k (z + T)), K = k coth(k T): for (1, 1),
// k = pi sqrt(1/L^2 + 1/B^2) = 1.656 /m, omega = 4.18 rad/s. There the solution without lid breaks
// the far-field energy relation between heave damping and excitation (by 240% of B_33 at
// 2 rad/s, its scale); with the lid it holds as at a regular frequency (0.4%).
TEST_CASE("the lid removes the first irregular frequency of a slender box hull; long waves unchanged") {
  const BemBody body = slender_box_hull();
  BemSettings with_lid;
  with_lid.water_depth_m = 30.0;
  BemSettings without_lid = with_lid;
  without_lid.remove_irregular_frequencies = false;
  const BemSolver lid_solver({body}, with_lid), bare_solver({body}, without_lid);
  const double k = std::numbers::pi * std::sqrt(1.0 / 36.0 + 1.0 / 4.0);
  const double omega_irregular = std::sqrt(9.81 * k / std::tanh(k * 1.0));
  // A regular frequency (K L = 2.4): the energy relation holds with and without lid, and the lid
  // changes added mass and damping by less than 0.5%.
  const Eigen::Vector3d long_lid = heave_coefficients(lid_solver, 2.0), long_bare = heave_coefficients(bare_solver, 2.0);
  CHECK(long_bare(1) == doctest::Approx(long_bare(2)).epsilon(0.01));
  CHECK(long_lid(1) == doctest::Approx(long_lid(2)).epsilon(0.01));
  for (int c = 0; c < 2; ++c) CHECK(long_lid(c) == doctest::Approx(long_bare(c)).epsilon(0.005));
  const double scale = long_bare(1);
  const Eigen::Vector3d lid = heave_coefficients(lid_solver, omega_irregular);
  const Eigen::Vector3d no_lid = heave_coefficients(bare_solver, omega_irregular);
  CHECK(std::abs(no_lid(1) - no_lid(2)) > 0.5 * scale);  // the check below can fail
  CHECK(std::abs(lid(1) - lid(2)) <= 0.01 * scale);
}

}  // namespace ctvsim::bem
