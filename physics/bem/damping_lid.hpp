// The damping lid: a dissipative free-surface condition on the exterior free surface between the
// demi-hulls of a catamaran, which damps the undamped standing waves of potential flow in the gap
// (Chen 2004, "Hydrodynamics in offshore and naval applications - Part I", 6th ICHD Perth; Chen 2005,
// "Hydrodynamic analysis for offshore LNG terminals", 2nd Int. Workshop on Applied Offshore
// Hydrodynamics; Pauw, Huijsmans & Voogt 2007, OMAE2007-29374; WAMIT's damping lid).
//
// Condition (time factor e^{+i omega t}, K = omega^2 / g, z up): a Rayleigh term mu phi added to
// the dynamic condition, phi_t + g eta + mu phi = 0 with eta_t = phi_z, gives
//   phi_z - K phi = -i eps K phi   on the lid,   eps = mu / omega >= 0 (dimensionless),
// and everywhere else the exact phi_z = K phi of the Green function. A wave e^{i(omega t - k x)} on
// a lid has k = K (1 - i eps) in deep water: it decays as e^{-eps K x}, and the lid absorbs the
// power (rho omega / 2) eps K int_lid |phi|^2 dS per unit of |phi|^2 (for Re{phi e^{i omega t}}).
//
// Integral equation (normals n into the fluid on the body, G(x, xi) satisfying G_zeta = K G on
// zeta = 0): Green's second identity over the fluid, whose free-surface boundary contributes
// - int_FS (phi G_zeta - G phi_zeta) dS, which vanishes except on the lid, where the integrand is
// phi K G - G K (1 - i eps) phi = i eps K G phi. With the scattered potential the same holds for
// the total potential phi_0 + phi_s on the lid (the incident wave satisfies phi_0,z = K phi_0), so
//   4 pi phi(x) = int_Sb (phi dG/dn - G V_n) dS - i eps K int_lid G phi dS   (+ 4 pi phi_0(x)).
// Collocation at the lid's panel centroids on z = 0: the free term is 4 pi, as in the fluid. Near
// x on z = 0, G = 2 / r + O(K ln r) (the source and its image coincide), so the excluded hemisphere
// of radius delta contributes 2 x 2 pi phi(x), and the lid integral over the excluded disc (G phi,
// integrable) vanishes as delta -> 0; the body integral is continuous there. The lid therefore adds
// to the panel system the columns + i eps K int_Sl G dS for its unknown phi_l, and rows
//   4 pi phi_l - sum_j phi_j D_lj - 4 pi sum_m mu_m E_lm + i eps K sum_l' phi_l' E_ll' = b_l.
// With eps = 0 the body rows do not see the lid, and the lid rows return the potential on the free
// surface from the body solution. The zero- and infinite-frequency limits are unchanged
// (K -> 0; G -> 0 on z = 0).
//
// Energy (Green's identity of phi and its conjugate): B_jj = B_far,jj + rho omega eps K int_lid
// |phi_j|^2 dS, B_far from the far field (Newman's relation with the excitation). Haskind with the
// lid: X_j = i omega rho [int_Sb (phi_0 n_j - phi_j dphi_0/dn) dS + i eps K int_lid phi_j phi_0 dS].
#pragma once

#include <optional>

#include <Eigen/Dense>

#include "physics/bem/panel_mesh.hpp"

namespace ctvsim::bem {

// Where the damping lid lies and how strongly it damps.
struct DampingLidSpec {
  double epsilon = 0.0;                    // dimensionless damping eps >= 0 of phi_z - K phi = -i eps K phi
  std::optional<double> x_min_m;           // aft end of the lid (body mesh frame, m); unset: the
                                           // aft end of the overlap of the two demi-hulls' waterlines
  std::optional<double> x_max_m;           // fore end (body mesh frame, m); unset: the fore end of the overlap
  double panel_size_m = 0.0;               // nominal panel size (m); <= 0: the mean waterline edge length
};

// Largest eps accepted (Chen 2004: 0.01-0.1 for side-by-side gaps; eps = 1 damps a gap wave within
// 1 / (2 pi) of a wavelength).
inline constexpr double kMaxDampingLidEpsilon = 1.0;

// The damping-lid panels of a catamaran-like body mesh placed at offset_m (world frame): on z = 0
// between the inner waterlines of the two demi-hulls (the waterline parts at y above and below the
// waterline's mean y), from x_min to x_max in strips across x, each strip's section split into
// equal panels (at least 4), normals +z.
// @throws std::invalid_argument if the mesh has no waterline on both sides, the x range is empty
// or outside the demi-hulls' overlap, or the demi-hulls' inner waterlines do not leave a gap.
PanelMesh make_damping_lid(const PanelMesh& body_mesh, const Eigen::Vector3d& offset_m, const DampingLidSpec& spec);

}  // namespace ctvsim::bem
