// Panel solver against WAMIT v7 runs of the same meshes (tests/data/wamit): added mass and
// damping within 3% of each coefficient's largest magnitude over WAMIT's frequency range, excitation
// within 3% in magnitude and 5 deg in phase where it exceeds 5% of its maximum, Haskind within 2%,
// A and B symmetric within 1e-3, B positive semi-definite. A few periods per case (test time); the
// sweep `VALIDATE=1 bench/bem/run.sh` (bench_bem_validate) runs twelve per case. RM3 is out of the
// default ctest run (about 80 s CPU for its one period): `make validate-bem` runs it.
#include "physics/bem/bem_solver.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "tests/physics/bem/bem_test_support.hpp"

namespace ctvsim::bem {
namespace {

struct BodyFile {
  const char* file;
  double z_body_m;
};

// Runs the case at the WAMIT periods nearest to periods_s and checks every coefficient, or only
// those of the modes (1-based) in compared; the Haskind check at periods from haskind_from_s up.
void check_against_wamit(const std::string& folder, const std::string& stem, const std::vector<BodyFile>& files,
                         double depth_m, const std::vector<double>& periods_s, const std::vector<int>& compared = {},
                         double haskind_from_s = 0.0) {
  std::vector<BemBody> bodies;
  for (const BodyFile& f : files) {
    BemBody body;
    body.name = f.file;
    body.position_m = Eigen::Vector3d(0, 0, f.z_body_m);
    body.mesh = without_waterplane_panels(test::load_gdf(folder, f.file).mesh, body.position_m);
    bodies.push_back(body);
  }
  BemSettings settings;
  settings.water_density_kg_m3 = 1.0;
  settings.gravity_m_s2 = 9.81;
  settings.water_depth_m = depth_m;
  const BemSolver solver(bodies, settings);
  const int modes = solver.mode_count();
  const auto w1 = test::read_wamit_1(test::wamit_dir() / folder / (stem + ".1"));
  const auto w3 = test::read_wamit_3(test::wamit_dir() / folder / (stem + ".3"));
  const test::WamitRadiationScales scales = test::wamit_radiation_scales(w1, modes);
  Eigen::VectorXd x_max = Eigen::VectorXd::Zero(modes);
  for (const auto& [key, x] : w3.value) x_max(std::get<2>(key) - 1) = std::max(x_max(std::get<2>(key) - 1), std::abs(x));
  int not_reciprocal = 0;
  for (int i = 0; i < modes; ++i) {
    for (int j = 0; j < modes; ++j) {
      not_reciprocal += scales.reciprocal(i, j, false, 0.03) && scales.reciprocal(i, j, true, 0.03) ? 0 : 1;
    }
  }
  if (not_reciprocal > 0) MESSAGE(stem << ": " << not_reciprocal << " of WAMIT's A, B pairs (i, j) not reciprocal, not compared");
  for (double wanted : periods_s) {
    double period = 0.0;
    for (double p : w1.periods_s) {
      if (p > 0.0 && std::abs(p - wanted) < std::abs(period - wanted)) period = p;
    }
    const double omega = 2.0 * std::numbers::pi / period;
    const FrequencyResult r = solver.solve(omega, {0.0});
    CAPTURE(period);
    auto is_compared = [&](int mode) {
      return compared.empty() || std::find(compared.begin(), compared.end(), mode) != compared.end();
    };
    for (int i = 1; i <= modes; ++i) {
      for (int j = 1; j <= modes; ++j) {
        if (!is_compared(i) || !is_compared(j)) continue;
        CAPTURE(i);
        CAPTURE(j);
        // Coefficients that are zero by symmetry (below 1e-3 of the largest) are checked absolutely.
        const auto it = w1.value.find({period, i, j});
        const double a_ref = it == w1.value.end() ? 0.0 : it->second.first;
        const double b_ref = it == w1.value.end() ? 0.0 : it->second.second;
        const double a = r.added_mass(i - 1, j - 1), b = r.damping(i - 1, j - 1) / omega;
        if (scales.reciprocal(i - 1, j - 1, false, 0.03)) {
          CHECK(std::abs(a - a_ref) <= 0.03 * scales.scale(i - 1, j - 1, false));
        }
        if (scales.reciprocal(i - 1, j - 1, true, 0.03)) {
          CHECK(std::abs(b - b_ref) <= 0.03 * scales.scale(i - 1, j - 1, true));
        }
      }
    }
    std::vector<int> kept;
    for (int i = 1; i <= modes; ++i) {
      if (is_compared(i)) kept.push_back(i - 1);
    }
    const Eigen::MatrixXd a_sub = r.added_mass(kept, kept), b_sub = r.damping(kept, kept);
    CHECK((a_sub - a_sub.transpose()).norm() <= 1e-3 * a_sub.norm());
    CHECK((b_sub - b_sub.transpose()).norm() <= 1e-3 * b_sub.norm());
    const Eigen::MatrixXd b_sym = 0.5 * (b_sub + b_sub.transpose());
    CHECK(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(b_sym).eigenvalues().minCoeff() >= -1e-3 * b_sub.norm());
    for (int i = 1; i <= modes; ++i) {
      CAPTURE(i);
      const std::complex<double> x = r.excitation(i - 1, 0) / 9.81;
      const std::complex<double> x_ref = w3.value.at({period, 0.0, i});
      if (x_max(i - 1) < 1e-3 * x_max.maxCoeff() || std::abs(x_ref) < 0.05 * x_max(i - 1)) continue;
      if (!is_compared(i)) continue;
      if (period >= haskind_from_s) {
        CHECK(std::abs(r.haskind(i - 1, 0) - r.excitation(i - 1, 0)) <= 0.02 * std::abs(r.excitation(i - 1, 0)));
      }
      CHECK(std::abs(std::abs(x) - std::abs(x_ref)) <= 0.03 * std::abs(x_ref));
      CHECK(std::abs(std::arg(x / x_ref)) * 180.0 / std::numbers::pi <= 5.0);
    }
  }
}

}  // namespace

// 0.48 s is a short wave (7.2 panels per wavelength, K = 17.7 /m): the scattered-potential form of
// diffraction missed |X| of surge by 12.6% there, a lid one lid panel deep by 3.2% (docs/bem.md);
// the lid is refined there (LidSpec), without which B is symmetric only within 2.6e-3. The
// Haskind excitation, a second discretisation, converges more slowly on this sharp-cornered body
// (1.5% off at 0.80 s, 3.9% at 0.65 s, 9.9% at 0.48 s; 5% with the panel size halved): checked
// from 0.7 s up.
TEST_CASE("truncated cylinder in 3 m depth vs WAMIT (finite depth, near the irregular frequencies, short waves)") {
  REQUIRE_MESSAGE(test::have_wamit(), "missing: the WAMIT reference runs (tests/data/wamit)");
  check_against_wamit("Cylinder", "cyl", {{"cyl.gdf", 0.0}}, 3.0, {4.0, 2.0, 1.0, 0.76, 0.48}, {}, 0.7);
}

TEST_CASE("hemisphere in 50 m depth vs WAMIT") {
  REQUIRE_MESSAGE(test::have_wamit(), "missing: the WAMIT reference runs (tests/data/wamit)");
  check_against_wamit("Sphere", "sphere", {{"sphere.gdf", -2.0}}, 50.0, {8.0, 4.0});
}

TEST_CASE("ellipsoid in infinite depth vs WAMIT") {
  REQUIRE_MESSAGE(test::have_wamit(), "missing: the WAMIT reference runs (tests/data/wamit)");
  check_against_wamit("Ellipsoid", "ellipsoid", {{"ellipsoid.gdf", 0.0}}, std::numeric_limits<double>::infinity(),
                      {6.0, 3.0});
}

// RM3's float meets its spar: the float's inner wall and the spar's column are both meshed as wetted
// on the same cylinder r = 3 m from z = -3 m to the surface, a zero-width gap whose flow no panel
// method resolves uniquely. Neither WAMIT's answer nor ours is reciprocal there: 36 of WAMIT's
// A, B pairs, 26 of them above 1e-3 of the largest (every float-spar coupling of surge, sway, heave,
// roll and pitch, and the float's own surge-pitch coupling), differ from their transposes by 5-90% of their size, and our
// float A_15 and A_51 by about 10%; such pairs are not compared (WamitRadiationScales::reciprocal).
// The modes that move fluid through the gap differ from WAMIT's too (measured at 8.06 and 4.99 s,
// bench_bem_validate RM3): the spar's A_ii 3-6%, B_ii 7-24%, |X| of spar surge 48%, spar pitch
// 118%, float surge 15% (the float's A_11, B_11 within 0.1%). Compared here: the float's heave,
// roll and pitch (A, B within 0.8% and 1.1%, |X| 2.0%, Haskind, symmetry and B >= 0 of that block).
TEST_CASE("RM3 float and spar (two bodies, infinite depth) vs WAMIT") {
  REQUIRE_MESSAGE(test::have_wamit(), "missing: the WAMIT reference runs (tests/data/wamit)");
  check_against_wamit("RM3", "rm3", {{"float.gdf", -0.72}, {"spar.gdf", -21.29}},
                      std::numeric_limits<double>::infinity(), {8.0}, {3, 4, 5});
}

}  // namespace ctvsim::bem
