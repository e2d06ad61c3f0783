// The input of a panel-solver run: bodies placed in the world, water and lid settings (issue 5).
#pragma once

#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "physics/bem/damping_lid.hpp"
#include "physics/bem/hydrostatics.hpp"
#include "physics/bem/irregular_frequency_lid.hpp"
#include "physics/bem/panel_mesh.hpp"

namespace ctvsim::bem {

// One body: its wetted mesh in its own frame and where that frame sits in the world (no rotation).
struct BemBody {
  std::string name;                                    // label used in output and messages
  PanelMesh mesh;                                      // wetted surface (mesh frame, m); no waterplane panels
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();  // mesh-frame origin in the world (m); the
                                                       // reference point of its six modes (WAMIT XBODY)
  bool fixed = false;                                  // true: takes part in the flow, has no modes
  MassProperties mass;                                 // for hydrostatics and motions (cog from the origin)
  Eigen::Vector3d radii_of_gyration_m = Eigen::Vector3d::Zero();  // about the cog, world axes (m)
  std::optional<DampingLidSpec> damping_lid;           // a damping lid in the body's gap (unset: none)
};

// Water and numerical settings.
struct BemSettings {
  double water_depth_m = std::numeric_limits<double>::infinity();  // depth (m), +infinity = deep water
  double water_density_kg_m3 = 1025.0;                              // rho (kg/m^3)
  double gravity_m_s2 = 9.81;                                       // g (m/s^2)
  bool remove_irregular_frequencies = true;                         // interior lid (WAMIT IRR = 1)
  LidSpec lid;                                                      // lid panel size and depth
};

// The waterplane panels (all vertices on the world plane z = 0) of a mesh placed at offset_m.
PanelMesh waterplane_panels(const PanelMesh& mesh, const Eigen::Vector3d& offset_m);

// The mesh without its waterplane panels (WAMIT puts interior free-surface panels in the .gdf).
PanelMesh without_waterplane_panels(const PanelMesh& mesh, const Eigen::Vector3d& offset_m);

}  // namespace ctvsim::bem
