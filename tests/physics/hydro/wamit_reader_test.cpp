// WAMIT reader against the validation runs (file values times the documented factors, hemisphere
// limits of Hulme 1982) and against every malformed-input rule of issue 4.
#include "physics/hydro/wamit_reader.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>

#include "physics/hydro/wamit_text.hpp"
#include "tests/physics/hydro/validation_data.hpp"

namespace ctvsim::hydro {
namespace {

constexpr double kPi = std::numbers::pi;

// The fields of line LINE_NO (1-based) of FILE, as numbers.
std::vector<double> file_line(const std::string& file, int line_no) {
  std::ifstream in(file);
  std::string line;
  for (int k = 0; k < line_no; ++k) std::getline(in, line);
  std::istringstream ss(line);
  std::vector<double> v;
  double x = 0.0;
  while (ss >> x) v.push_back(x);
  return v;
}

// A small valid one-body run: 2 frequencies (periods 10 s and 5 s), heading 0 and 90 deg.
WamitTexts small_run() {
  WamitTexts t;
  t.prefix = "mem/small";
  t.radiation =
      " WAMIT Numeric Output -- header\n"
      " -1.0 1 1 2.0\n -1.0 3 3 4.0\n"
      "  0.0 1 1 1.0\n  0.0 3 3 3.0\n"
      " 10.0 1 1 1.5 0.10\n 10.0 3 3 3.5 0.20\n 10.0 5 5 9.0 0.30\n"
      "  5.0 1 1 1.2 0.40\n  5.0 3 3 3.2 0.50\n  5.0 5 5 8.0 0.60\n";
  t.diffraction =
      " 10.0 0.0 1 1.0 90.0 0.0 1.0\n 10.0 0.0 3 2.0 0.0 2.0 0.0\n"
      " 10.0 90.0 3 2.0 0.0 2.0 0.0\n"
      "  5.0 0.0 1 1.0 90.0 0.0 1.0\n  5.0 0.0 3 2.0 0.0 2.0 0.0\n"
      "  5.0 90.0 3 2.0 0.0 2.0 0.0\n";
  t.hydrostatics = " 3 3 3.0\n 4 4 5.0\n 3 5 0.5\n";
  t.summary =
      " Gravity:     9.81000                Length scale:        2.00000\n"
      " Water depth:        infinite\n"
      " XBODY =    1.0000 YBODY =    0.0000 ZBODY =   -1.0000 PHIBODY =   0.0\n"
      " Volumes (VOLX,VOLY,VOLZ):           10.0  10.0  10.0\n"
      " Center of Buoyancy (Xb,Yb,Zb):     0.000000     0.000000    -0.5\n"
      " Center of Gravity  (Xg,Yg,Zg):     0.000000     0.000000     0.2\n";
  return t;
}

// Expects building TEXTS to throw a WamitParseError whose message contains FILE_LINE and WHAT.
void expect_error(const WamitTexts& texts, const std::string& file_line_text, const std::string& what,
                  const WamitReadOptions& options = {}) {
  try {
    build_wamit_database(texts, options);
    FAIL("no error for: " << what);
  } catch (const WamitParseError& e) {
    const std::string msg = e.what();
    CHECK_MESSAGE(msg.find(file_line_text) != std::string::npos, msg);
    CHECK_MESSAGE(msg.find(what) != std::string::npos, msg);
  }
}

TEST_CASE("all four validation runs read, with their grids, depths and bodies") {
  REQUIRE_MESSAGE(test::have_validation_data(), "missing: the WAMIT reference runs (tests/data/wamit)");
  struct Run {
    const char* folder;
    const char* stem;
    int bodies;
    std::size_t n_omega;
    double depth_m;
  };
  const double inf = std::numeric_limits<double>::infinity();
  for (const Run& r : {Run{"Sphere", "sphere", 1, 420, 50.0}, Run{"Cylinder", "cyl", 1, 525, 3.0},
                       Run{"Ellipsoid", "ellipsoid", 1, 308, inf}, Run{"RM3", "rm3", 2, 260, inf}}) {
    const HydroDatabase db = read_wamit(test::validation_prefix(r.folder, r.stem));
    CAPTURE(r.folder);
    CHECK(db.n_bodies == r.bodies);
    CHECK(db.omega_rad_s.size() == r.n_omega);
    CHECK(db.depth_m == r.depth_m);
    CHECK(db.g_m_s2 == 9.81);
    CHECK(db.beta_rad.size() == 1);
    CHECK(db.added_mass_zero.has_value());
    CHECK(db.added_mass_inf.has_value());
    CHECK(db.excitation.has_value());
    CHECK(db.froude_krylov.has_value());
    CHECK(db.scattering.has_value());
    CHECK(db.restoring.has_value());
    CHECK(db.bodies.size() == static_cast<std::size_t>(r.bodies));
    CHECK(std::is_sorted(db.omega_rad_s.begin(), db.omega_rad_s.end()));
    CHECK(db.added_mass.front().rows() == 6 * r.bodies);
    // Excitation total = FK + scattering (WAMIT's decomposition), within print precision.
    for (std::size_t k = 0; k < db.omega_rad_s.size(); k += 37) {
      const Eigen::MatrixXcd sum = db.froude_krylov->value[k] + db.scattering->value[k];
      CHECK((sum - db.excitation->value[k]).norm() <= 1e-4 * db.excitation->value[k].norm());
    }
  }
}

TEST_CASE("RM3: 12 x 12 coupled matrices equal the file values times rho L^k, rho w L^k, rho g L^m") {
  REQUIRE_MESSAGE(test::have_validation_data(), "missing: the WAMIT reference runs (tests/data/wamit)");
  const std::string prefix = test::validation_prefix("RM3", "rm3");
  WamitReadOptions opt;
  opt.rho_kg_m3 = 1000.0;
  const HydroDatabase db = read_wamit(prefix, opt);
  REQUIRE(db.n_modes() == 12);
  CHECK(db.added_mass_inf->rows() == 12);
  CHECK(db.bodies[1].position_m.z() == doctest::Approx(-21.29));
  CHECK(db.bodies[0].volume_m3 == doctest::Approx(725.834));
  // Independent read of chosen lines of the files (ULEN = 1 here, so L^k = 1).
  const double rho = 1000.0, g = 9.81;
  std::ifstream in(prefix + ".1");
  std::string line;
  std::getline(in, line);
  int checked = 0, line_no = 1;
  while (std::getline(in, line)) {
    ++line_no;
    if (line_no % 997 != 0) continue;
    std::istringstream ss(line);
    double per = 0.0, a = 0.0, b = 0.0;
    int i = 0, j = 0;
    ss >> per >> i >> j >> a >> b;
    if (per <= 0.0) continue;
    const double w = 2.0 * kPi / per;
    const auto it = std::min_element(db.omega_rad_s.begin(), db.omega_rad_s.end(),
                                     [&](double x, double y) { return std::abs(x - w) < std::abs(y - w); });
    const auto k = static_cast<std::size_t>(it - db.omega_rad_s.begin());
    CHECK(db.added_mass[k](i - 1, j - 1) == doctest::Approx(a * rho).epsilon(1e-12));
    CHECK(db.damping[k](i - 1, j - 1) == doctest::Approx(b * rho * w).epsilon(1e-5));
    ++checked;
  }
  CHECK(checked > 30);
  const auto x = file_line(prefix + ".3", 2);  // PER BETA I |X| phase Re Im
  REQUIRE(x.size() == 7);
  // The first row is the longest period, the database's lowest frequency.
  CHECK(2.0 * kPi / x[0] == doctest::Approx(db.omega_rad_s.front()).epsilon(1e-6));
  CHECK(db.excitation->value.front()(0, 0).real() == doctest::Approx(x[5] * rho * g).epsilon(1e-12));
  CHECK(db.excitation->value.front()(0, 0).imag() == doctest::Approx(x[6] * rho * g).epsilon(1e-12));
  const auto c = file_line(prefix + ".hst", 4 * 12 + 10);  // row 4, column 9 (spar heave)
  REQUIRE(c.size() == 3);
  CHECK((*db.restoring)(static_cast<int>(c[0]) - 1, static_cast<int>(c[1]) - 1) ==
        doctest::Approx(c[2] * rho * g).epsilon(1e-12));
}

TEST_CASE("hemisphere R = 5 m: Hulme's limits and the waterplane restoring") {
  REQUIRE_MESSAGE(test::have_validation_data(), "missing: the WAMIT reference runs (tests/data/wamit)");
  WamitReadOptions opt;
  opt.rho_kg_m3 = 1025.0;
  const HydroDatabase db = read_wamit(test::validation_prefix("Sphere", "sphere"), opt);
  const double r = 5.0, rho = 1025.0, g = 9.81;
  const double rho_v = rho * 2.0 / 3.0 * kPi * r * r * r;  // exact hemisphere volume
  CHECK((*db.added_mass_zero)(0, 0) == doctest::Approx(0.5 * rho_v).epsilon(0.005));
  CHECK((*db.added_mass_inf)(2, 2) == doctest::Approx(0.5 * rho_v).epsilon(0.005));
  CHECK((*db.added_mass_inf)(0, 0) == doctest::Approx(0.2732 * rho_v).epsilon(0.01));
  CHECK((*db.restoring)(2, 2) == doctest::Approx(rho * g * kPi * r * r).epsilon(0.005));
  CHECK(db.bodies[0].position_m.z() == doctest::Approx(-2.0));
  CHECK(db.depth_m == 50.0);
}

TEST_CASE("nondimensional factors per DOF pair with ULEN = 2 (k = 3, 4, 5; m = 2, 3; restoring 2, 3, 4)") {
  WamitReadOptions opt;
  opt.rho_kg_m3 = 1000.0;
  const HydroDatabase db = build_wamit_database(small_run(), opt);
  const double rho = 1000.0, g = 9.81, L = 2.0;
  CHECK(db.ulen_m == 2.0);
  CHECK(db.omega_rad_s == std::vector<double>{2.0 * kPi / 10.0, 2.0 * kPi / 5.0});
  CHECK((*db.added_mass_zero)(0, 0) == doctest::Approx(2.0 * rho * std::pow(L, 3)));
  CHECK((*db.added_mass_inf)(2, 2) == doctest::Approx(3.0 * rho * std::pow(L, 3)));
  CHECK(db.added_mass[0](4, 4) == doctest::Approx(9.0 * rho * std::pow(L, 5)));
  CHECK(db.damping[0](4, 4) == doctest::Approx(0.3 * rho * (2.0 * kPi / 10.0) * std::pow(L, 5)));
  CHECK(db.damping[1](0, 0) == doctest::Approx(0.4 * rho * (2.0 * kPi / 5.0) * std::pow(L, 3)));
  CHECK(db.excitation->value[0](0, 0).imag() == doctest::Approx(1.0 * rho * g * L * L));
  CHECK((*db.restoring)(2, 2) == doctest::Approx(3.0 * rho * g * L * L));
  CHECK((*db.restoring)(2, 4) == doctest::Approx(0.5 * rho * g * std::pow(L, 3)));
  CHECK((*db.restoring)(3, 3) == doctest::Approx(5.0 * rho * g * std::pow(L, 4)));
  CHECK(db.beta_rad.size() == 2);
  CHECK(db.beta_rad[1] == doctest::Approx(kPi / 2.0));
  CHECK(db.bodies[0].centre_of_gravity_m.z() == doctest::Approx(0.2));
  // Sparse: entries WAMIT omitted are zero, and flagged absent.
  CHECK(db.added_mass[0](1, 1) == 0.0);
  CHECK_FALSE(db.radiation_present(0, 1));
  CHECK(db.radiation_present(0, 0));
}

TEST_CASE("mixed couplings k = 4 and mean drift m = 1, 2 with ULEN = 2") {
  WamitTexts t = small_run();
  *t.radiation += " 10.0 1 5 1.0 1.0\n";
  t.drift_pressure =
      " 10.0 0.0 0.0 1 1.0 0.0 -1.0 0.0\n 10.0 0.0 0.0 5 1.0 0.0 2.0 0.0\n 10.0 0.0 90.0 1 9.0 0.0 9.0 0.0\n"
      "  5.0 0.0 0.0 1 1.0 0.0 -3.0 0.0\n";
  WamitReadOptions opt;
  opt.rho_kg_m3 = 1000.0;
  const HydroDatabase db = build_wamit_database(t, opt);
  const double rho = 1000.0, g = 9.81, L = 2.0;
  CHECK(db.added_mass[0](0, 4) == doctest::Approx(rho * std::pow(L, 4)));
  REQUIRE(db.drift.has_value());
  CHECK(db.drift->file == "mem/small.9");
  CHECK(db.drift->beta_rad.size() == 1);
  CHECK(db.drift->value[0](0, 0) == doctest::Approx(-1.0 * rho * g * L));
  CHECK(db.drift->value[0](4, 0) == doctest::Approx(2.0 * rho * g * L * L));
  CHECK(db.drift->value[1](0, 0) == doctest::Approx(-3.0 * rho * g * L));
}

TEST_CASE("format: no header, tabs and any spacing, Fortran D exponents, frequency column by IPEROUT = 2") {
  WamitTexts t = small_run();
  t.radiation =
      "-1.0\t1 1 2.0D0\n 0.0 1 1 1.0d0\n0.0 3 3 3.0\n"
      "10.0   1\t1   1.5D+00   1.0D-01\n 10.0 3 3 3.5 0.2\n 5.0 1 1 1.2 0.4\n 5.0 3 3 3.2 0.5\n";
  const HydroDatabase db = build_wamit_database(t, {});
  CHECK((*db.added_mass_zero)(0, 0) == doctest::Approx(2.0 * 1025.0 * 8.0));
  CHECK(db.damping[0](0, 0) == doctest::Approx(0.1 * 1025.0 * (2.0 * kPi / 10.0) * 8.0));
  WamitTexts f = small_run();
  f.config = " IPEROUT=2   (frequencies in rad/s)\n";
  const HydroDatabase dbf = build_wamit_database(f, {});
  CHECK(dbf.omega_rad_s == std::vector<double>{5.0, 10.0});
  f.config = "IPEROUT = 3\n";
  expect_error(f, "mem/small.cfg:1", "not supported");
}

TEST_CASE("malformed input: every rule gives the file and line") {
  WamitTexts t = small_run();
  SUBCASE("truncated line") {
    *t.radiation += " 5.0 5 5\n";
    expect_error(t, "mem/small.1:12", "truncated line");
  }
  SUBCASE("truncated file: cut inside a finite-frequency row") {
    *t.radiation += " 5.0 2 2 1.0";
    expect_error(t, "mem/small.1:12", "truncated line: expected 5 numbers");
  }
  SUBCASE("truncated file: no data") {
    t.diffraction = " WAMIT header only\n";
    expect_error(t, "mem/small.3:0", "no data rows");
  }
  SUBCASE("non-numeric field") {
    *t.diffraction += " 5.0 0.0 5 1.0 9O.0 0.0 1.0\n";
    expect_error(t, "mem/small.3:7", "field 5 '9O.0' is not a number");
  }
  SUBCASE("Fortran overflow stars") {
    t.hydrostatics = " 3 3 ********\n";
    expect_error(t, "mem/small.hst:1", "is not a number");
  }
  SUBCASE("bad DOF index: 7 for one body") {
    *t.radiation += " 5.0 7 1 1.0 1.0\n";
    expect_error(t, "mem/small.1:12", "bad DOF index");
  }
  SUBCASE("bad DOF index: 0 and non-integer") {
    t.hydrostatics = " 0 3 1.0\n";
    expect_error(t, "mem/small.hst:1", "bad DOF index");
    t.hydrostatics = " 3 2.5 1.0\n";
    expect_error(t, "mem/small.hst:1", "bad DOF index");
  }
  SUBCASE("NaN and Inf") {
    *t.radiation += " 5.0 2 2 NaN 1.0\n";
    expect_error(t, "mem/small.1:12", "NaN or infinite");
    t = small_run();
    *t.diffraction += " 5.0 90.0 1 inf 0.0 1.0 0.0\n";
    expect_error(t, "mem/small.3:7", "NaN or infinite");
  }
  SUBCASE("inconsistent frequency sets: a period the .1 lacks") {
    *t.diffraction += " 7.0 0.0 1 1.0 0.0 1.0 0.0\n";
    expect_error(t, "mem/small.3:7", "inconsistent frequency sets");
  }
  SUBCASE("inconsistent frequency sets: a period of the .1 missing") {
    t.froude_krylov = " 10.0 0.0 1 1.0 0.0 1.0 0.0\n 10.0 90.0 1 1.0 0.0 1.0 0.0\n";
    expect_error(t, "mem/small.3fk:2", "no rows for period 5");
  }
  SUBCASE("inconsistent heading sets") {
    t.scattering = " 10.0 0.0 1 1.0 0.0 1.0 0.0\n 5.0 45.0 1 1.0 0.0 1.0 0.0\n";
    expect_error(t, "mem/small.3sc:2", "heading 45");
  }
  SUBCASE("missing infinite-frequency rows, unless Ogilvie was asked for") {
    t.radiation = " 10.0 1 1 1.5 0.1\n 5.0 1 1 1.2 0.4\n";
    expect_error(t, "mem/small.1:2", "no infinite-frequency rows");
    WamitReadOptions ogilvie;
    ogilvie.allow_missing_infinite_frequency = true;
    const HydroDatabase db = build_wamit_database(t, ogilvie);
    CHECK_FALSE(db.added_mass_inf.has_value());
  }
  SUBCASE("negative diagonal damping beyond the tolerance") {
    *t.radiation += " 2.5 1 1 1.0 -0.05\n 2.5 3 3 1.0 0.1\n";
    t.diffraction.reset();
    t.froude_krylov.reset();
    expect_error(t, "mem/small.1:12", "negative damping B(1,1)");
    t = small_run();
    *t.radiation += " 2.5 1 1 1.0 -0.001\n";
    t.diffraction.reset();
    CHECK_NOTHROW(build_wamit_database(t, {}));
  }
  SUBCASE("duplicate entry") {
    *t.radiation += " 5.0 3 3 3.2 0.5\n";
    expect_error(t, "mem/small.1:12", "duplicate entry");
  }
  SUBCASE("first column neither positive nor a limit flag") {
    *t.radiation += " -2.0 1 1 1.0\n";
    expect_error(t, "mem/small.1:12", "neither positive nor a limit flag");
  }
  SUBCASE("too many fields") {
    t.hydrostatics = " 3 3 1.0 2.0\n";
    expect_error(t, "mem/small.hst:1", "at most 3 numbers");
  }
  SUBCASE("malformed .out value") {
    *t.summary += " Water depth:   deep\n";
    expect_error(t, "mem/small.out:7", "Water depth");
  }
}

TEST_CASE("sparse files: a missing frequency or heading of a free DOF is an error, of a locked one not") {
  const HydroDatabase db = build_wamit_database(small_run(), {});
  // Heave has every entry; surge lacks heading 90 deg; sway has no radiation entries at all.
  DofMask heave_only{false, false, true, false, false, false};
  CHECK_NOTHROW(require_complete(db, 0, heave_only));
  DofMask surge{true, false, false, false, false, false};
  CHECK_THROWS_WITH_AS(require_complete(db, 0, surge),
                       doctest::Contains("mem/small.3: no excitation for free DOF surge (mode 1) at period"),
                       std::runtime_error);
  DofMask sway{false, true, false, false, false, false};
  CHECK_THROWS_WITH_AS(require_complete(db, 0, sway), doctest::Contains("mem/small.1: no added mass and damping for free DOF sway"),
                       std::runtime_error);
}

TEST_CASE("without .out, g and ULEN must be given and the body count follows the largest mode") {
  WamitTexts t = small_run();
  t.summary.reset();
  CHECK_THROWS_WITH_AS(build_wamit_database(t, {}), doctest::Contains("no gravity"), std::runtime_error);
  WamitReadOptions opt;
  opt.g_m_s2 = 9.80665;
  opt.ulen_m = 1.0;
  *t.radiation += " 5.0 12 12 1.0 1.0\n";
  const HydroDatabase db = build_wamit_database(t, opt);
  CHECK(db.n_bodies == 2);
  CHECK(std::isnan(db.depth_m));
  CHECK(db.bodies.empty());
}

TEST_CASE("read_wamit names a missing .1") {
  CHECK_THROWS_WITH_AS(read_wamit("/nonexistent/prefix"), doctest::Contains("/nonexistent/prefix.1: cannot open"),
                       std::runtime_error);
}

}  // namespace
}  // namespace ctvsim::hydro
