// The interior free-surface lid that removes irregular frequencies (extended boundary integral
// equation: Kleinman 1982; Lee, Newman & Zhu 1996; WAMIT IRR = 1; Capytaine's lid).
#pragma once

#include <limits>

#include <Eigen/Dense>

#include "physics/bem/panel_mesh.hpp"

namespace ctvsim::bem {

// How the lid is built.
struct LidSpec {
  double panel_size_m = 0.0;     // target lid panel size (m); <= 0: twice the mean waterline edge length
  double depth_fraction = 1.0;   // the lid lies depth_fraction lid panel sizes below the free surface
                                 // (at most 0.4 of the body's depth), inside the body's section there
  double max_depth_m = std::numeric_limits<double>::infinity();  // and at most this deep (m): the
                                 // solver keeps K * depth <= kLidLayerKd at each frequency (bem_solver.hpp)
};

// The lid inside the waterline of a wetted body mesh in the world frame: for each waterline loop
// not inside another loop of the same mesh, a polar grid at the lid depth from the loop's area
// centroid out to the body's section there (holes: from the inner wall), panels normal +z.
// Empty if the mesh has no waterline.
// @throws std::invalid_argument if a waterline loop is not closed or a region is not star-shaped
// about its centroid (the polar lid cannot cover it).
PanelMesh make_irregular_frequency_lid(const PanelMesh& body_world, const LidSpec& spec);

}  // namespace ctvsim::bem
