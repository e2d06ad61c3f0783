// Cubic stencils: exact for cubic data inside uniform-enough grids, linear beside the grid ends and
// the gaps, outer heading neighbours from the mirror (symmetric hulls) or around the circle.
#include "physics/hydro/interpolation.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <numbers>
#include <vector>

namespace ctvsim::hydro {
namespace {

constexpr double kPi = std::numbers::pi;

// A cubic polynomial of X.
double cubic(double x) { return 1.0 + x - 0.3 * x * x + 0.1 * x * x * x; }

// Sum of the stencil's weights times F at the stencil's abscissae ANGLE_OF(index, mirrored).
template <typename F, typename A>
double apply(const CubicStencil& c, F f, A angle_of) {
  double v = 0.0;
  for (int p = 0; p < c.n; ++p) {
    const auto k = static_cast<std::size_t>(p);
    v += c.w[k] * f(angle_of(c.i[k], c.mirrored[k]));
  }
  return v;
}

// Headings FROM_DEG .. TO_DEG by STEP_DEG, rad.
std::vector<double> headings(double from_deg, double to_deg, double step_deg) {
  std::vector<double> b;
  for (double d = from_deg; d <= to_deg + 1e-9; d += step_deg) b.push_back(d * kPi / 180.0);
  return b;
}

TEST_CASE("cubic frequency stencil: exact for a cubic inside the grid, linear at its ends and beside a gap") {
  const std::vector<double> w{0.2, 0.25, 0.3, 0.35, 0.4, 0.5, 0.6, 0.7, 2.4, 2.5, 2.9, 3.0, 3.1};
  const auto at = [&](int i, bool) { return w[static_cast<std::size_t>(i)]; };
  for (const double x : {0.27, 0.33, 0.37, 0.45, 0.55}) {
    CAPTURE(x);
    const CubicStencil c = cubic_frequency_stencil(w, x);
    CHECK(c.n == 4);
    CHECK(std::abs(apply(c, cubic, at) - cubic(x)) < 1e-12);
  }
  CHECK(cubic_frequency_stencil(w, 0.22).n == 2);  // first interval
  CHECK(cubic_frequency_stencil(w, 3.05).n == 2);  // last interval
  CHECK(cubic_frequency_stencil(w, 1.5).n == 2);   // 0.7 .. 2.4: steps 0.1, 1.7, 0.1
  CHECK(cubic_frequency_stencil(w, 2.7).n == 2);   // the gap 2.5 .. 2.9 between steps of 0.1
  CHECK(cubic_frequency_stencil(w, 2.45).n == 2);  // beside it: steps 1.7, 0.1, 0.4
  const CubicStencil node = cubic_frequency_stencil(w, 0.5);
  CHECK(node.n == 1);
  CHECK(node.i[0] == 5);
  const CubicStencil linear = cubic_frequency_stencil(w, 2.7);
  CHECK(std::abs(apply(linear, cubic, at) - (0.5 * cubic(2.5) + 0.5 * cubic(2.9))) < 1e-12);
}

TEST_CASE("cubic heading stencil: mirror images beside 0 and 180 deg, wrap around a full circle") {
  const std::vector<double> half = headings(0.0, 180.0, 15.0);
  // Angle of a stencil point: the database heading, or its mirror image.
  const auto half_angle = [&](int i, bool mirrored) {
    return mirrored ? -half[static_cast<std::size_t>(i)] : half[static_cast<std::size_t>(i)];
  };
  // Inside the list: exact for a cubic in the angle.
  const CubicStencil inside = cubic_heading_stencil(half, 97.5 * kPi / 180.0, false);
  REQUIRE(inside.n == 4);
  CHECK(std::abs(apply(inside, cubic, half_angle) - cubic(97.5 * kPi / 180.0)) < 1e-12);
  // 7.5 and 172.5 deg: -15 deg (the mirror of 15) and 195 deg (the mirror of 165) are the outer points.
  const CubicStencil low = cubic_heading_stencil(half, 7.5 * kPi / 180.0, true);
  REQUIRE(low.n == 4);
  CHECK(low.i[0] == 1);
  CHECK(low.mirrored[0]);
  const CubicStencil high = cubic_heading_stencil(half, 172.5 * kPi / 180.0, true);
  REQUIRE(high.n == 4);
  CHECK(high.i[3] == 11);
  CHECK(high.mirrored[3]);
  // A y-symmetric (cos) and a y-antisymmetric (sin) dependence through the mirror: the cubic error
  // 0.5625 h^4 / 24 = 1.1e-4 (h = 15 deg), a linear stencil's 1 - cos(7.5 deg) = 8.6e-3.
  for (const CubicStencil* c : {&low, &high}) {
    double even = 0.0, odd = 0.0;
    for (int p = 0; p < c->n; ++p) {
      const auto k = static_cast<std::size_t>(p);
      const double b = half[static_cast<std::size_t>(c->i[k])];
      even += c->w[k] * std::cos(b);                                      // mirror sign +1 (surge)
      odd += c->w[k] * (c->mirrored[k] ? mirror_sign(1) : 1.0) * std::sin(b);  // mirror sign -1 (sway)
    }
    const double x = c == &low ? 7.5 * kPi / 180.0 : 172.5 * kPi / 180.0;
    CHECK(std::abs(even - std::cos(x)) < 2e-4);
    CHECK(std::abs(odd - std::sin(x)) < 2e-4);
  }
  // Served by the mirror: -97.5 deg uses the stencil of 97.5 deg.
  const CubicStencil served = cubic_heading_stencil(half, -97.5 * kPi / 180.0, true);
  CHECK(served.mirrored_heading);
  CHECK(served.n == 4);
  CHECK(std::abs(served.w[1] - inside.w[1]) < 1e-12);
  // Without the mirror, 7.5 deg has no left neighbour: linear.
  CHECK(cubic_heading_stencil(half, 7.5 * kPi / 180.0, false).n == 2);
  // A full circle by 30 deg: 345 deg from 300, 330, 360 and 390 deg.
  const std::vector<double> full = headings(0.0, 330.0, 30.0);
  const CubicStencil wrap = cubic_heading_stencil(full, 345.0 * kPi / 180.0, false);
  REQUIRE(wrap.n == 4);
  CHECK(wrap.i[0] == 10);
  CHECK(wrap.i[1] == 11);
  CHECK(wrap.i[2] == 0);
  CHECK(wrap.i[3] == 1);
  const auto unwrapped = [&](int i, bool) { return full[static_cast<std::size_t>(i)] + (i <= 1 ? 2.0 * kPi : 0.0); };
  CHECK(std::abs(apply(wrap, cubic, unwrapped) - cubic(345.0 * kPi / 180.0)) < 1e-9);
}

}  // namespace
}  // namespace ctvsim::hydro
