// The interior free-surface lid that removes irregular frequencies (extended boundary integral
// equation: Kleinman 1982; Lee, Newman & Zhu 1996; WAMIT IRR = 1; Capytaine's lid).
#pragma once

#include <Eigen/Dense>

#include "physics/bem/panel_mesh.hpp"

namespace ctvsim::bem {

// How the lid is built.
struct LidSpec {
  double panel_size_m = 0.0;      // nominal lid panel size (m); <= 0: twice the mean waterline edge length
  double wavenumber_K_1_m = 0.0;  // > 0: the frequency's K = omega^2 / g (1/m); panels then no larger
                                  // than 1/kLidPanelsPerWavelength of 2 pi / K, nor smaller than half
                                  // the mean waterline edge, and at most max_panels of them
  std::size_t max_panels = 0;     // cap on a refined lid's panel count (0: this body's panel count);
                                  // the panel model sets it to all bodies' panels together
};

// Lid panels per deep-water wavelength 2 pi / K in short waves (docs/bem.md: the truncated
// cylinder's B symmetric within 1e-3 at 0.49 s, 8 panels per wavelength on the body).
inline constexpr double kLidPanelsPerWavelength = 10.0;

// The lid of a wetted body mesh in the world frame: panels covering the interior free surface
// (z = 0, inside the waterline), normals +z, for each waterline loop not inside another loop of
// the same mesh: round loops and rings (a loop with one hole, covered from the inner wall) get a
// polar grid about the loop's area centroid; slender loops (radii of gyration about the principal
// axes differing by more than 1.5 times, a demi-hull) get strips across the long axis.
// Empty if the mesh has no waterline.
// @throws std::invalid_argument if a waterline loop is not closed, a round region is not
// star-shaped about its centroid or a slender one has a section of more than one interval.
PanelMesh make_irregular_frequency_lid(const PanelMesh& body_world, const LidSpec& spec);

}  // namespace ctvsim::bem
