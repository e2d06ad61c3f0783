// The radiation model held to its database: the least-squares A_inf against the file's PER = 0
// rows (sphere, WAMIT), and the paper CTV's A(w), B(w) rebuilt from K against its database.
#include "physics/hydro/radiation_fit.hpp"

#include <doctest/doctest.h>

#include <string>

#include "physics/hydro/dof.hpp"
#include "physics/hydro/wamit_reader.hpp"
#include "tests/physics/hydro/validation_data.hpp"

namespace ctvsim::hydro {
namespace {

// The paper CTV's body of the committed CTV + pile database.
BodyHydro paper_ctv() {
  return select_body(read_wamit(std::string(CTVSIM_SOURCE_DIR) + "/campaigns/hydro/ctv25_pile"), 0);
}

TEST_CASE("the fitted A_inf of a single-mode model is the trapezoid-weighted mean of Ogilvie's estimates") {
  // H(w) = i w c: A_rec - A_inf = c at every w, so the estimate is A(w) - c at each frequency.
  RadiationData d;
  d.omega_rad_s = {1.0, 2.0, 4.0};
  for (double a : {10.0, 20.0, 45.0}) {
    d.added_mass.push_back(Eigen::MatrixXd::Constant(1, 1, a));
    d.damping.push_back(Eigen::MatrixXd::Zero(1, 1));
  }
  d.added_mass_inf = Eigen::MatrixXd::Constant(1, 1, 5.0);
  const double c = 3.0;
  const RadiationTransfer h = [c](double w) { return Eigen::MatrixXcd::Constant(1, 1, std::complex<double>(0.0, w * c)); };
  const AddedMassInfFit fit = fit_added_mass_inf(d, h, 30.0);
  // Trapezoid weights 0.5, 1.5, 1.0 of the grid 1, 2, 4.
  const double expected = (0.5 * (10.0 - c) + 1.5 * (20.0 - c) + 1.0 * (45.0 - c)) / 3.0;
  CHECK(fit.added_mass_inf(0, 0) == doctest::Approx(expected).epsilon(1e-14));
  CHECK(fit.spread(0, 0) == doctest::Approx(35.0).epsilon(1e-14));
  CHECK((*fit.file_minus_fit)(0, 0) == doctest::Approx(5.0 - expected).epsilon(1e-14));
  // With that A_inf the mismatch is the largest |A(w) - c - A_inf| (at 4 rad/s) over the scale max|A| = 45.
  const RadiationMismatch e = radiation_mismatch(d, h, fit.added_mass_inf, 0.5, 5.0);
  CHECK(e.added_mass(0, 0) == doctest::Approx((45.0 - c - expected) / 45.0).epsilon(1e-12));
  CHECK(e.added_mass_at_rad_s(0, 0) == 4.0);
  CHECK(e.n_frequencies == 3);
  // Below w T = 2 pi nothing is fitted.
  CHECK_THROWS_AS(fit_added_mass_inf(d, h, 1.0), std::invalid_argument);
  CHECK_THROWS_AS(radiation_mismatch(d, h, fit.added_mass_inf, 5.0, 6.0), std::invalid_argument);
  // A band between two frequencies is checked at both.
  CHECK(radiation_mismatch(d, h, fit.added_mass_inf, 2.5, 2.6).n_frequencies == 2);
}

TEST_CASE("the fitted A_inf agrees with the file's PER = 0 rows (sphere, WAMIT)") {
  REQUIRE_MESSAGE(test::have_validation_data(), "missing: the WAMIT reference runs (tests/data/wamit)");
  const HydroDatabase db = read_wamit(test::validation_prefix("Sphere", "sphere"));
  const RadiationData data = radiation_data(db);
  RetardationOptions opt;
  opt.dt_s = 0.02;
  opt.memory_s = 60.0;
  const RetardationFunctions k = retardation_functions(data, opt);
  const AddedMassInfFit fit = fit_added_mass_inf(data, retardation_transfer(k), k.memory_s);
  CHECK(fit.n_frequencies > 100);
  for (int i : {0, 2, 4}) {
    MESSAGE("A_inf(" << i + 1 << "," << i + 1 << "): file " << (*db.added_mass_inf)(i, i) << ", fitted "
                     << fit.added_mass_inf(i, i) << ", spread " << fit.spread(i, i));
    CHECK(fit.added_mass_inf(i, i) == doctest::Approx((*db.added_mass_inf)(i, i)).epsilon(0.02));
  }
}

TEST_CASE("paper CTV: A(w) and B(w) rebuilt from K and the fitted A_inf within 2% of each pair's scale, 0.3-3 rad/s") {
  const RadiationData data = radiation_data(paper_ctv());
  // The paper campaigns' time step and memory (campaigns/paper-hs175.json, simulation): the gap's
  // damped standing wave at 2.6-2.7 rad/s rings for about a minute.
  RetardationOptions opt;
  opt.dt_s = 0.01;
  opt.memory_s = 60.0;
  const RetardationFunctions k = retardation_functions(data, opt);
  const AddedMassInfFit fit = fit_added_mass_inf(data, retardation_transfer(k), k.memory_s);
  const RadiationMismatch with_fit = radiation_mismatch(data, retardation_transfer(k), fit.added_mass_inf, 0.3, 3.0);
  const RadiationMismatch with_file = radiation_mismatch(data, retardation_transfer(k), *data.added_mass_inf, 0.3, 3.0);
  for (int i = 0; i < 6; ++i) {
    for (int j = i; j < 6; ++j) {
      const std::string pair = std::string(dof_name(i)) + "-" + dof_name(j);
      MESSAGE(pair << ": A " << with_fit.added_mass(i, j) << " at " << with_fit.added_mass_at_rad_s(i, j)
                   << " rad/s (file's A_inf: " << with_file.added_mass(i, j) << "), B " << with_fit.damping(i, j)
                   << " at " << with_fit.damping_at_rad_s(i, j) << " rad/s; file - fit " << (*fit.file_minus_fit)(i, j)
                   << " of A_inf " << fit.added_mass_inf(i, j));
      CHECK(with_fit.added_mass(i, j) <= 0.02);
      CHECK(with_fit.damping(i, j) <= 0.02);
    }
  }
}

}  // namespace
}  // namespace ctvsim::hydro
