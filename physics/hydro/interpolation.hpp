// Interpolation stencils on the database grids: linear in frequency; linear and periodic in
// heading, with the port/starboard mirror for symmetric hulls; and cubic ones on the same rule
// (CubicStencil, below).
//
// Heading rule: headings are taken modulo 2 pi. Between two neighbouring database headings the
// value is linear. Across the wrap (from the last heading to the first + 2 pi) it is linear only
// when that gap is no wider than the widest gap inside the list (the database covers the circle,
// e.g. 0..330 deg by 30). Otherwise, for a hull symmetric about its xz plane, a heading beta outside
// the list is served by its mirror -beta, with the y-antisymmetric modes (sway, roll, yaw) negated:
// X_2,4,6(-beta) = -X_2,4,6(beta), X_1,3,5(-beta) = X_1,3,5(beta). WAMIT runs for such hulls often
// give 0..180 deg only. Anything else is an error.
#pragma once

#include <array>
#include <span>

namespace ctvsim::hydro {

// value = (1 - w1) v[i0] + w1 v[i1].
struct FrequencyStencil {
  int i0 = 0;       // lower database index
  int i1 = 0;       // upper database index
  double w1 = 0.0;  // weight of i1, in [0, 1]
};

// The stencil of OMEGA_RAD_S on the ascending grid OMEGA.
// @throws std::out_of_range when OMEGA_RAD_S lies outside [OMEGA.front(), OMEGA.back()] (relative tolerance 1e-9).
FrequencyStencil frequency_stencil(std::span<const double> omega, double omega_rad_s);

// value = mirror ((1 - w1) v[i0] + w1 v[i1]), mirror negating sway, roll and yaw when MIRRORED.
struct HeadingStencil {
  int i0 = 0;             // database heading index
  int i1 = 0;             // database heading index
  double w1 = 0.0;        // weight of i1, in [0, 1]
  bool mirrored = false;  // the value is that of -beta, y-antisymmetric modes negated
};

// The stencil of propagation heading BETA_RAD (any value) on the database headings BETA (rad).
// @throws std::out_of_range when the rule above gives no value.
HeadingStencil heading_stencil(std::span<const double> beta, double beta_rad, bool port_starboard_symmetric);

// value = M sum_p w[p] m_p v[i[p]] over the n points, m_p negating sway, roll and yaw when
// mirrored[p], M negating them when the heading is served by its mirror (as HeadingStencil).
// Cubic rule: the 4-point Lagrange polynomial through the two points of the linear stencil and their
// outer neighbours when the three steps lie within a factor 2 of each other; the linear stencil
// otherwise (at a grid point, in the first and last interval, beside a gap left out of the grid).
struct CubicStencil {
  int n = 0;                      // points used: 1 (a grid point), 2 (linear) or 4 (cubic)
  std::array<int, 4> i{};         // database indices
  std::array<double, 4> w{};      // weights, sum 1
  std::array<bool, 4> mirrored{};  // the point is the mirror image of database heading i[p]
  bool mirrored_heading = false;  // the heading is served by its mirror (HeadingStencil::mirrored)
};

// The cubic stencil of OMEGA_RAD_S on the ascending grid OMEGA.
// @throws std::out_of_range as frequency_stencil.
CubicStencil cubic_frequency_stencil(std::span<const double> omega, double omega_rad_s);

// The cubic stencil of BETA_RAD on the database headings BETA (rad): the outer neighbours are the
// next database headings around the circle, or, for a port/starboard symmetric hull, the mirror
// images -beta_k of database headings (e.g. -15 deg for 15 deg beside 0 deg).
// @throws std::out_of_range as heading_stencil.
CubicStencil cubic_heading_stencil(std::span<const double> beta, double beta_rad, bool port_starboard_symmetric);

// Sign of mode DOF0 (0..5) under the port/starboard mirror: -1 for sway, roll, yaw; +1 otherwise.
constexpr double mirror_sign(int dof0) { return (dof0 == 1 || dof0 == 3 || dof0 == 5) ? -1.0 : 1.0; }

}  // namespace ctvsim::hydro
