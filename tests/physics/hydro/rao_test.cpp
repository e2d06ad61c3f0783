// RAOs and natural frequencies of the hemisphere (reference: the long-wave limit, the body follows
// the water particles: |X3| -> 1, |X1| -> coth(kh), |X5| -> k; the one-DOF closed form of the same database; the root residual)
// and the lock point of the paper CTV (G does not sway when its sway is locked; the roll root about G by hand).
#include "physics/hydro/rao.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "physics/hydro/natural_frequency.hpp"
#include "physics/hydro/restoring.hpp"
#include "physics/hydro/rigid_body_mass.hpp"
#include "physics/hydro/wamit_reader.hpp"
#include "tests/physics/hydro/validation_data.hpp"

namespace ctvsim::hydro {
namespace {

TEST_CASE("hemisphere: heave RAO -> 1 in long waves, equals the one-DOF closed form, natural frequency is the root") {
  REQUIRE_MESSAGE(test::have_validation_data(), "missing: the WAMIT reference runs (tests/data/wamit)");
  const BodyHydro s = select_body(read_wamit(test::validation_prefix("Sphere", "sphere")), 0);
  const double mass = 1025.0 * s.geometry->volume_m3;
  RaoSystem sys;
  sys.mass = rigid_body_mass_matrix(mass, s.geometry->centre_of_gravity_m, Eigen::Vector3d(3.0, 3.0, 3.0));
  sys.restoring = *s.restoring;
  sys.free = {true, false, true, false, true, false};
  const auto x = response_amplitude_operators(s, sys, 0.0);
  REQUIRE(x.size() == s.omega_rad_s.size());
  CHECK(std::abs(x.front()(2)) == doctest::Approx(1.0).epsilon(0.01));
  CHECK(std::abs(x.back()(2)) < 0.01);
  CHECK(x[10](1) == std::complex<double>(0.0, 0.0));  // locked DOF
  // Heave decouples from surge and pitch for the axisymmetric hull: the coupled solution equals F3 / Z33.
  for (std::size_t k = 0; k < s.omega_rad_s.size(); k += 20) {
    const double w = s.omega_rad_s[k];
    const std::complex<double> z33(sys.restoring(2, 2) - w * w * (mass + s.added_mass[k](2, 2)), w * s.damping[k](2, 2));
    const std::complex<double> f3 = s.excitation[k](2, 0);
    CHECK(std::abs(x[k](2) - f3 / z33) <= 1e-3 * std::abs(f3 / z33));
  }
  const auto wn = natural_frequencies(s, sys.mass, sys.restoring, sys.free);
  REQUIRE(wn[2].has_value());
  CHECK_FALSE(wn[0].has_value());  // no surge restoring
  const double w = *wn[2];
  MESSAGE("hemisphere heave natural period " << 2.0 * std::numbers::pi / w << " s");
  std::size_t k = 0;
  while (s.omega_rad_s[k + 1] < w) ++k;
  const double t = (w - s.omega_rad_s[k]) / (s.omega_rad_s[k + 1] - s.omega_rad_s[k]);
  const double a33 = (1.0 - t) * s.added_mass[k](2, 2) + t * s.added_mass[k + 1](2, 2);
  CHECK(std::abs(sys.restoring(2, 2) - w * w * (mass + a33)) < 1e-6 * sys.restoring(2, 2));
  // Long waves (w = 0.02 rad/s in 50 m, kh = 0.045): the free body follows the water particles,
  // surge amplitude a coth(kh) (horizontal orbit at the surface, finite depth) and pitch the wave slope k a.
  const double w0 = s.omega_rad_s.front(), h = s.depth_m, g = s.g_m_s2;
  double kw = w0 / std::sqrt(g * h);
  for (int it = 0; it < 50; ++it) kw = w0 * w0 / (g * std::tanh(kw * h));
  CHECK(std::abs(x.front()(0)) == doctest::Approx(1.0 / std::tanh(kw * h)).epsilon(0.01));
  CHECK(std::abs(x.front()(4)) == doctest::Approx(kw).epsilon(0.01));
  RaoSystem none = sys;
  none.free = {false, false, false, false, false, false};
  CHECK_THROWS_AS(response_amplitude_operators(s, none, 0.0), std::invalid_argument);
}

TEST_CASE("paper CTV: locked at G, G neither sways nor yaws; all DOFs free, the lock point does not matter") {
  const BodyHydro ctv = select_body(read_wamit(std::string(CTVSIM_SOURCE_DIR) + "/campaigns/hydro/ctv25_pile"), 0);
  const Eigen::Vector3d p_OG(-1.1, 0.0, 1.0);
  RaoSystem at_g;
  at_g.mass = rigid_body_mass_matrix(100000.0, p_OG, Eigen::Vector3d(3.15, 6.25, 6.25));
  at_g.restoring = restoring_matrix(ctv.restoring, RestoringOverrides{940e3, 10.5e6, 32.5e6, 700e3});
  at_g.free = {false, false, true, true, true, false};
  at_g.lock_point_m = p_OG;
  const double beta = 0.5 * std::numbers::pi;  // beam seas
  const auto x = response_amplitude_operators(ctv, at_g, beta);
  double roll_peak = 0.0;
  for (std::size_t k = 0; k < x.size(); ++k) {
    // G's sway from O's: x_G = x_O + theta x p_OG, y component x_O2 + theta_z p_x - theta_x p_z.
    const std::complex<double> sway_G = x[k](1) + x[k](5) * p_OG.x() - x[k](3) * p_OG.z();
    CHECK(std::abs(sway_G) <= 1e-12 * (1.0 + std::abs(x[k](3))));
    CHECK(std::abs(x[k](5)) == 0.0);
    roll_peak = std::max(roll_peak, std::abs(x[k](3)));
  }
  CHECK(roll_peak > 0.0);
  RaoSystem free_o = at_g;
  free_o.free = {true, true, true, true, true, true};
  free_o.lock_point_m = Eigen::Vector3d::Zero();
  RaoSystem free_g = free_o;
  free_g.lock_point_m = p_OG;
  const auto xo = response_amplitude_operators(ctv, free_o, beta);
  const auto xg = response_amplitude_operators(ctv, free_g, beta);
  for (std::size_t k = 0; k < xo.size(); ++k) CHECK((xo[k] - xg[k]).norm() <= 1e-9 * xo[k].norm());
  // Natural frequencies about G: the roll root of C_G44 - w^2 (M_G44 + A_G44(w)), C, M, A moved by T.
  const auto wn = natural_frequencies(ctv, at_g.mass, at_g.restoring, at_g.free, p_OG);
  REQUIRE(wn[3].has_value());
  const double w = *wn[3];
  std::size_t k = 0;
  while (ctv.omega_rad_s[k + 1] < w) ++k;
  const double s = (w - ctv.omega_rad_s[k]) / (ctv.omega_rad_s[k + 1] - ctv.omega_rad_s[k]);
  // About G (z_G = 1 m above O): A_G44 = A44 + z_G (A24 + A42) + z_G^2 A22 (O sways by z_G roll when G holds),
  // the same for M and C.
  const auto about_g = [&](const Matrix6d& a) {
    return a(3, 3) + p_OG.z() * (a(1, 3) + a(3, 1)) + p_OG.z() * p_OG.z() * a(1, 1);
  };
  const double a44 = (1.0 - s) * about_g(ctv.added_mass[k]) + s * about_g(ctv.added_mass[k + 1]);
  CHECK(std::abs(about_g(at_g.restoring) - w * w * (about_g(at_g.mass) + a44)) < 1e-6 * at_g.restoring(3, 3));
  MESSAGE("paper CTV roll natural frequency locked at G: " << w << " rad/s");
}

}  // namespace
}  // namespace ctvsim::hydro
