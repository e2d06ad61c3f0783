// Tests of physics/bem/green_bessel.cpp, green_dispersion.cpp against the
// C++17 special functions, closed forms and the defining equations.
#include "physics/bem/green_bessel.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "physics/bem/green_dispersion.hpp"

namespace ctvsim::bem {

TEST_CASE("J0, J1, Y0, Y1 agree with std::cyl_bessel_j / std::cyl_neumann within 1e-11 absolute") {
  for (double x = 0.01; x < 80.0; x *= 1.07) {
    const BesselPair j = bessel_j01(x);
    const BesselPair y = bessel_y01(x);
    CHECK(std::abs(j.order0 - std::cyl_bessel_j(0.0, x)) < 1e-11);
    CHECK(std::abs(j.order1 - std::cyl_bessel_j(1.0, x)) < 1e-11);
    CHECK(std::abs(y.order0 - std::cyl_neumann(0.0, x)) < 1e-11 * std::max(1.0, std::abs(y.order0)));
    CHECK(std::abs(y.order1 - std::cyl_neumann(1.0, x)) < 1e-11 * std::max(1.0, std::abs(y.order1)));
  }
  CHECK(bessel_j01(0.0).order0 == 1.0);
  CHECK(bessel_j01(0.0).order1 == 0.0);
}

TEST_CASE("K0, K1 agree with std::cyl_bessel_k within 1e-12 relative") {
  for (double x = 0.5; x < 60.0; x *= 1.1) {
    const BesselPair k = bessel_k01(x);
    CHECK(k.order0 == doctest::Approx(std::cyl_bessel_k(0.0, x)).epsilon(1e-12));
    CHECK(k.order1 == doctest::Approx(std::cyl_bessel_k(1.0, x)).epsilon(1e-12));
  }
}

TEST_CASE("Struve H0, H1: power series (A&S 12.1.3) and H0' = 2/pi - H1") {
  for (const double x : {0.1, 1.0, 4.5, 11.0, 19.0}) {
    double h0 = 0.0;
    double h1 = 0.0;
    double t0 = x;      // (-1)^k x^{2k+1} / ((2k+1)!!)^2
    double t1 = x * x / 3.0;  // (-1)^k x^{2k+2} / ((2k+1)!! (2k+3)!!)
    for (int k = 0; k < 80; ++k) {
      h0 += t0;
      h1 += t1;
      t0 *= -x * x / ((2.0 * k + 3.0) * (2.0 * k + 3.0));
      t1 *= -x * x / ((2.0 * k + 3.0) * (2.0 * k + 5.0));
    }
    const BesselPair h = struve_h01(x);
    CHECK(std::abs(h.order0 - 2.0 / std::numbers::pi * h0) < 1e-8);  // series loses ~8 digits at x = 19
    CHECK(std::abs(h.order1 - 2.0 / std::numbers::pi * h1) < 1e-8);
    const double step = 1e-5;
    const double derivative = (struve_h01(x + step).order0 - struve_h01(x - step).order0) / (2.0 * step);
    CHECK(derivative == doctest::Approx(2.0 / std::numbers::pi - h.order1).epsilon(1e-7));
  }
}

TEST_CASE("dispersion roots satisfy k0 tanh(k0 h) = K and kn tan(kn h) = -K") {
  for (const double h : {0.5, 3.0, 50.0}) {
    for (const double K : {1e-4, 0.02, 0.4, 5.0}) {
      const double k0 = propagating_wavenumber(K, h);
      CHECK(k0 * std::tanh(k0 * h) == doctest::Approx(K).epsilon(1e-13));
      const std::vector<double> kn = evanescent_wavenumbers(K, h, 20);
      for (std::size_t n = 0; n < kn.size(); ++n) {
        const double lower = (n + 0.5) * std::numbers::pi / h;
        const double upper = (n + 1.0) * std::numbers::pi / h;
        CHECK(kn[n] > lower);
        CHECK(kn[n] < upper);
        CHECK(kn[n] * std::tan(kn[n] * h) == doctest::Approx(-K).epsilon(1e-9));
      }
    }
  }
  CHECK_THROWS_AS(propagating_wavenumber(0.0, 1.0), std::invalid_argument);
  CHECK_THROWS_AS(propagating_wavenumber(1.0, -1.0), std::invalid_argument);
}

}  // namespace ctvsim::bem
