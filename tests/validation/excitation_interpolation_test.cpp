// The paper CTV + pile database's excitation interpolated between its committed frequencies and
// headings (physics/hydro/excitation.hpp) against the panel solver run directly at those points, the
// panel problem built from the committed run file (campaigns/hydro/ctv25_pile.json) by the reader of
// `ctvsim bem`, the database read from the run file's output prefix with the WAMIT reader.
//
// Rule: at frequencies between grid points from 0.575 to 2.26 rad/s (across the heave-pitch gap
// mode at 1.6-2.0 rad/s and the hull-length scale k L / 2 = 5 rad at 2 rad/s), the DOFs that carry
// each heading's load (surge, heave, pitch at 172.5 and 180 deg; sway, heave, roll at 82.5, 90 and
// 97.5 deg; at 37.5 deg every DOF whose |X| is at least 20% of its scale) within 1% in |X| and 1 deg
// in phase, and every DOF within 2% of its scale in |X_interpolated - X_direct|; the scale of a DOF
// is its largest |X| over the committed headings at that frequency (directly computed). The
// headings 90 and 180 deg are grid headings (interpolated in frequency only).
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include <fmt/core.h>

#include "physics/bem/bem_solver.hpp"
#include "physics/hydro/database.hpp"
#include "physics/hydro/excitation.hpp"
#include "physics/hydro/wamit_reader.hpp"
#include "tools/cli/bem_run_file.hpp"

namespace {

constexpr double kPi = std::numbers::pi;

// True when OMEGA lies strictly between two neighbouring values of GRID (no grid point within 1e-6).
bool between_grid_points(const std::vector<double>& grid, double omega) {
  return omega > grid.front() && omega < grid.back() &&
         std::none_of(grid.begin(), grid.end(), [&](double g) { return std::abs(g - omega) < 1e-6; });
}

}  // namespace

TEST_CASE("paper CTV + pile: excitation interpolated between the committed grid points matches the panel solver") {
  const std::string run_file = std::string(CTVSIM_SOURCE_DIR) + "/campaigns/hydro/ctv25_pile.json";
  const ctvsim::cli::BemRun run = ctvsim::cli::read_bem_run(run_file);
  const ctvsim::hydro::HydroDatabase db = ctvsim::hydro::read_wamit(run.output_prefix.string());
  REQUIRE(!run.bodies.empty());
  REQUIRE_FALSE(run.bodies[0].fixed);  // the CTV: modes 0..5 of the solver and body 0 of the database
  const ctvsim::hydro::BodyHydro ctv = ctvsim::hydro::select_body(db, 0);
  REQUIRE(ctv.geometry.has_value());
  CHECK((ctv.geometry->position_m - run.bodies[0].position_m).norm() < 1e-4);
  ctvsim::hydro::ExcitationOptions options;
  options.port_starboard_symmetric = true;

  const ctvsim::bem::BemSolver solver(run.bodies, run.settings);
  const std::vector<double> between_deg{37.5, 82.5, 97.5, 172.5};
  std::vector<double> headings_rad = db.beta_rad;  // the committed headings: the scales, and 90 and 180 deg
  for (double h : between_deg) headings_rad.push_back(h * kPi / 180.0);
  const auto n_committed = static_cast<Eigen::Index>(db.beta_rad.size());
  const auto committed_index = [&](double deg) {
    const auto it = std::find_if(db.beta_rad.begin(), db.beta_rad.end(),
                                 [&](double b) { return std::abs(b - deg * kPi / 180.0) < 1e-6; });
    REQUIRE(it != db.beta_rad.end());
    return static_cast<Eigen::Index>(it - db.beta_rad.begin());
  };
  // The tested headings: index into headings_rad and the angle in deg.
  std::vector<std::pair<Eigen::Index, double>> tested{{committed_index(90.0), 90.0}, {committed_index(180.0), 180.0}};
  for (std::size_t i = 0; i < between_deg.size(); ++i) {
    tested.emplace_back(n_committed + static_cast<Eigen::Index>(i), between_deg[i]);
  }

  std::string table = "omega  beta   dof  |X|/scale  d|X| %   dphase deg  |dX|/scale %\n";
  // The DOFs (0-based) that carry the load at a heading of the test, deg; none: those above 20% of their scale.
  const auto carrying = [](double beta_deg) -> std::vector<int> {
    if (beta_deg > 170.0) return {0, 2, 4};
    if (beta_deg > 80.0 && beta_deg < 100.0) return {1, 2, 3};
    return {};
  };
  for (const double omega : {0.575, 0.775, 1.075, 1.275, 1.5125, 1.9625, 2.0625, 2.2625}) {
    CAPTURE(omega);
    REQUIRE(between_grid_points(db.omega_rad_s, omega));
    const ctvsim::bem::FrequencyResult direct = solver.solve(omega, headings_rad);
    for (int dof = 0; dof < 6; ++dof) {
      CAPTURE(dof);
      double scale = 0.0;
      for (Eigen::Index j = 0; j < n_committed; ++j) scale = std::max(scale, std::abs(direct.excitation(dof, j)));
      for (const auto& [column, beta_deg] : tested) {
        CAPTURE(beta_deg);
        const std::complex<double> x_direct = direct.excitation(dof, column);
        const std::complex<double> x_interp =
            ctvsim::hydro::excitation_coefficient(ctv, omega, beta_deg * kPi / 180.0, options)(dof);
        const double modulus_error = std::abs(x_interp) / std::abs(x_direct) - 1.0;
        const double phase_error_deg = std::arg(x_interp / x_direct) * 180.0 / kPi;
        const double scaled_error = std::abs(x_interp - x_direct) / scale;
        table += fmt::format("{:5.2f} {:6.1f} {:4d} {:9.3f} {:8.3f} {:10.3f} {:12.3f}\n", omega, beta_deg, dof + 1,
                             std::abs(x_direct) / scale, 100.0 * modulus_error, phase_error_deg, 100.0 * scaled_error);
        CHECK(scaled_error <= 0.02);
        const std::vector<int> named = carrying(beta_deg);
        const bool carries = named.empty() ? std::abs(x_direct) >= 0.2 * scale
                                           : std::find(named.begin(), named.end(), dof) != named.end();
        if (carries) {
          CHECK(std::abs(modulus_error) <= 0.01);
          CHECK(std::abs(phase_error_deg) <= 1.0);
        }
      }
    }
  }
  MESSAGE(table);
}
