// Excitation interpolation: exact at database points and for data linear in frequency, periodic in heading,
// mirrored for symmetric hulls (analytic tables); a body away from the database origin keeps |X| of
// a pure incident-wave phase between grid points and mirrors about its own xz plane; the long-wave
// hydrostatic limit of the hemisphere (X3 -> rho g A_wp as w -> 0, the Froude-Krylov limit).
#include "physics/hydro/excitation.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>

#include "physics/hydro/interpolation.hpp"
#include "physics/hydro/wamit_reader.hpp"
#include "physics/waves/dispersion.hpp"
#include "physics/waves/elevation_phase.hpp"
#include "tests/physics/hydro/validation_data.hpp"

namespace ctvsim::hydro {
namespace {

constexpr double kPi = std::numbers::pi;

// The analytic table value of mode D at (w, beta): linear in w, a cosine in beta.
std::complex<double> table_value(int d, double w, double beta) {
  return std::complex<double>(w * (d + 1), -2.0 * w) * (1.0 + 0.5 * std::cos(beta) + 0.25 * std::sin(beta) * (d + 1));
}

// A body with frequencies 0.5, 1, 1.5 rad/s and headings BETA_DEG filled with table_value.
BodyHydro table_body(const std::vector<double>& beta_deg) {
  BodyHydro b;
  b.source = "table";
  b.omega_rad_s = {0.5, 1.0, 1.5};
  for (double d : beta_deg) b.beta_rad.push_back(d * kPi / 180.0);
  for (double w : b.omega_rad_s) {
    Eigen::Matrix<std::complex<double>, 6, Eigen::Dynamic> x(6, static_cast<Eigen::Index>(b.beta_rad.size()));
    for (std::size_t k = 0; k < b.beta_rad.size(); ++k) {
      for (int d = 0; d < 6; ++d) x(d, static_cast<Eigen::Index>(k)) = table_value(d, w, b.beta_rad[k]);
    }
    b.excitation.push_back(x);
  }
  return b;
}

TEST_CASE("excitation: exact at the grid and for data linear in frequency, periodic in heading") {
  std::vector<double> full;
  for (int d = 0; d < 360; d += 30) full.push_back(d);
  const BodyHydro b = table_body(full);
  const Vector6cd at_node = excitation_coefficient(b, 1.0, 60.0 * kPi / 180.0);
  for (int d = 0; d < 6; ++d) CHECK(std::abs(at_node(d) - table_value(d, 1.0, kPi / 3.0)) < 1e-12);
  // Linear data in w: the midpoint is exact.
  const Vector6cd mid = excitation_coefficient(b, 0.75, 0.0);
  for (int d = 0; d < 6; ++d) CHECK(std::abs(mid(d) - table_value(d, 0.75, 0.0)) < 1e-12);
  // Across the wrap: 345 deg from 300, 330, 360 and 390 deg (cubic in heading, interpolation.hpp) within
  // 1e-3 of the smooth table (the linear average misses it by 3e-3 to 1e-2); -15 and 705 deg are the same heading.
  const Vector6cd wrap = excitation_coefficient(b, 1.0, 345.0 * kPi / 180.0);
  for (int d = 0; d < 6; ++d) {
    const std::complex<double> exact = table_value(d, 1.0, 345.0 * kPi / 180.0);
    CHECK(std::abs(wrap(d) - exact) < 1e-3 * std::abs(exact));
  }
  CHECK((excitation_coefficient(b, 1.0, -15.0 * kPi / 180.0) - wrap).norm() < 1e-12);
  CHECK((excitation_coefficient(b, 1.0, 705.0 * kPi / 180.0) - wrap).norm() < 1e-12);
  // The grid form equals the single-component form.
  const std::vector<double> om{0.6, 1.4}, be{0.1, 2.0, 4.0};
  const auto grid = excitation_coefficients(b, om, be);
  CHECK(grid.cols() == 6);
  CHECK((grid.col(1 * 3 + 2) - excitation_coefficient(b, 1.4, 4.0)).norm() < 1e-12);
}

TEST_CASE("excitation: headings 0..180 serve 180..360 by the port/starboard mirror only when declared symmetric") {
  const BodyHydro b = table_body({0.0, 45.0, 90.0, 135.0, 180.0});
  CHECK_THROWS_WITH_AS(excitation_coefficient(b, 1.0, -90.0 * kPi / 180.0),
                       doctest::Contains("declare the hull port/starboard symmetric"), std::out_of_range);
  ExcitationOptions sym;
  sym.port_starboard_symmetric = true;
  const Vector6cd m = excitation_coefficient(b, 1.0, -90.0 * kPi / 180.0, sym);
  const Vector6cd p = excitation_coefficient(b, 1.0, 90.0 * kPi / 180.0, sym);
  for (int d = 0; d < 6; ++d) CHECK(std::abs(m(d) - mirror_sign(d) * p(d)) < 1e-12);
  CHECK(mirror_sign(0) == 1.0);
  CHECK(mirror_sign(3) == -1.0);
  // Between database headings, no mirror is used.
  CHECK_FALSE(heading_stencil(b.beta_rad, 100.0 * kPi / 180.0, true).mirrored);
  CHECK(heading_stencil(b.beta_rad, 200.0 * kPi / 180.0, true).mirrored);
}

// X(w, beta) = f_d(beta) exp(-i k(w) (x0 cos beta + y0 sin beta)) of a body at (x0, y0) in 14 m of
// water: the body's own coefficient f_d times the incident phase at the body, f_d even in beta for
// surge, heave, pitch and odd for sway, roll, yaw (a hull symmetric about its xz plane).
std::complex<double> body_value(int d, double beta, double k_rad_m, double x0_m, double y0_m, bool pure_phase) {
  const std::complex<double> c(1.0e5 * (d + 1), -3.0e4 * d);
  const double shape = pure_phase ? 1.0 : (mirror_sign(d) > 0.0 ? 1.0 + 0.3 * std::cos(beta) : std::sin(beta));
  return c * shape * waves::elevation_phase(k_rad_m, beta, x0_m, y0_m);
}

// A database of body_value at 0.5 .. 2.5 rad/s by 0.1 and 0 .. 180 deg by 15, the body at (x0, y0).
BodyHydro offset_body(double x0_m, double y0_m, bool pure_phase) {
  BodyHydro b;
  b.source = "offset";
  b.depth_m = 14.0;
  b.g_m_s2 = 9.81;
  b.geometry = BodyGeometry{};
  b.geometry->position_m = Eigen::Vector3d(x0_m, y0_m, 0.0);
  for (int i = 0; i <= 20; ++i) b.omega_rad_s.push_back(0.5 + 0.1 * i);
  for (int i = 0; i <= 12; ++i) b.beta_rad.push_back(15.0 * i * kPi / 180.0);
  for (double w : b.omega_rad_s) {
    const double k = waves::wavenumber_rad_m(w, waves::Water{b.depth_m, b.g_m_s2});
    Eigen::Matrix<std::complex<double>, 6, Eigen::Dynamic> x(6, static_cast<Eigen::Index>(b.beta_rad.size()));
    for (std::size_t j = 0; j < b.beta_rad.size(); ++j) {
      for (int d = 0; d < 6; ++d) {
        x(d, static_cast<Eigen::Index>(j)) = body_value(d, b.beta_rad[j], k, x0_m, y0_m, pure_phase);
      }
    }
    b.excitation.push_back(x);
  }
  return b;
}

TEST_CASE("excitation: a pure incident phase at a body 14.2 m from the origin keeps its modulus between grid points") {
  const double x0_m = -14.2;
  const BodyHydro b = offset_body(x0_m, 0.0, true);
  double shrink_linear = 0.0;  // the largest |X| loss of Re/Im interpolation of the raw table
  for (const double w : {1.05, 1.55, 1.95, 2.05, 2.25}) {
    const double k = waves::wavenumber_rad_m(w, waves::Water{b.depth_m, b.g_m_s2});
    for (const double beta_deg : {37.5, 82.5, 97.5, 172.5}) {
      CAPTURE(w);
      CAPTURE(beta_deg);
      const double beta = beta_deg * kPi / 180.0;
      const Vector6cd x = excitation_coefficient(b, w, beta);
      for (int d = 0; d < 6; ++d) {
        const std::complex<double> expect = body_value(d, beta, k, x0_m, 0.0, true);
        CHECK(std::abs(x(d) - expect) < 1e-9 * std::abs(expect));
      }
      const FrequencyStencil f = frequency_stencil(b.omega_rad_s, w);
      const HeadingStencil h = heading_stencil(b.beta_rad, beta, false);
      const auto raw = [&](int iw, int ib) { return b.excitation[static_cast<std::size_t>(iw)](0, ib); };
      const std::complex<double> linear = (1.0 - f.w1) * ((1.0 - h.w1) * raw(f.i0, h.i0) + h.w1 * raw(f.i0, h.i1)) +
                                          f.w1 * ((1.0 - h.w1) * raw(f.i1, h.i0) + h.w1 * raw(f.i1, h.i1));
      shrink_linear = std::max(shrink_linear, 1.0 - std::abs(linear) / std::abs(raw(f.i0, h.i0)));
    }
  }
  // The raw table's incident phase turns by up to 1.5 rad between neighbours here: |X| would lose far more than 1e-9.
  CHECK(shrink_linear > 0.05);
}

TEST_CASE("excitation: the mirror of a body off the xz plane of the database is about the body's own xz plane") {
  const double x0_m = -14.2, y0_m = 3.5;
  const BodyHydro b = offset_body(x0_m, y0_m, false);
  ExcitationOptions sym;
  sym.port_starboard_symmetric = true;
  const double w = 1.5;
  const double k = waves::wavenumber_rad_m(w, waves::Water{b.depth_m, b.g_m_s2});
  for (const double beta_deg : {-60.0, -90.0, 225.0}) {
    CAPTURE(beta_deg);
    const double beta = beta_deg * kPi / 180.0;
    REQUIRE(heading_stencil(b.beta_rad, beta, true).mirrored);
    const Vector6cd x = excitation_coefficient(b, w, beta, sym);
    for (int d = 0; d < 6; ++d) {
      const std::complex<double> expect = body_value(d, beta, k, x0_m, y0_m, false);
      CHECK(std::abs(x(d) - expect) < 1e-9 * std::abs(expect));
    }
  }
}

TEST_CASE("excitation: frequencies outside the database and bodies without excitation are errors") {
  const BodyHydro b = table_body({0.0});
  CHECK_THROWS_WITH_AS(excitation_coefficient(b, 1.6, 0.0), doctest::Contains("outside the database range"),
                       std::out_of_range);
  CHECK_THROWS_AS(excitation_coefficient(b, 1.0, 0.5), std::out_of_range);  // single heading: exact only
  BodyHydro none = b;
  none.excitation.clear();
  CHECK_THROWS_AS(excitation_coefficient(none, 1.0, 0.0), std::invalid_argument);
}

TEST_CASE("hemisphere heave excitation tends to rho g pi R^2 in long waves") {
  REQUIRE_MESSAGE(test::have_validation_data(), "missing: the WAMIT reference runs (tests/data/wamit)");
  const BodyHydro s = select_body(read_wamit(test::validation_prefix("Sphere", "sphere")), 0);
  const Vector6cd x = excitation_coefficient(s, s.omega_rad_s.front(), 0.0);
  CHECK(std::abs(x(2)) == doctest::Approx(1025.0 * 9.81 * kPi * 25.0).epsilon(0.005));
  CHECK(std::abs(std::arg(x(2))) < 0.01);  // in phase with the elevation at the origin
}

}  // namespace
}  // namespace ctvsim::hydro
