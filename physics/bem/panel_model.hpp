// The discretised boundary of a run: every body panel and lid panel in the world frame, with the
// normal components of the rigid-body modes (WAMIT generalised normals n_1..n_6).
#pragma once

#include <vector>

#include <Eigen/Dense>

#include "physics/bem/bem_problem.hpp"
#include "physics/bem/panel_mesh.hpp"

namespace ctvsim::bem {

// All collocation panels; body panels first (body by body), then the irregular-frequency lid
// panels, then the damping lids' panels.
struct PanelModel {
  std::vector<PanelGeometry> panels;      // geometry (world frame); body normals into the fluid, lids +z
  std::vector<int> body_of_panel;         // body index of each panel (lids: the body they close)
  std::size_t body_panel_count = 0;       // panels [0, body_panel_count) are on bodies, the rest lids
  std::size_t damping_lid_begin = 0;      // panels [damping_lid_begin, end) are damping-lid panels
  std::vector<double> damping_epsilon;    // eps of each damping-lid panel (dimensionless)
  std::vector<int> first_mode_of_body;    // index of the body's first mode, -1 for fixed bodies
  int mode_count = 0;                     // 6 per moving body
  Eigen::MatrixXd mode_normal;            // (body_panel_count x mode_count) generalised normals:
                                          // n (1..3), (x - x_ref) x n (4..6) on the mode's body, else 0
  std::vector<Eigen::Vector3d> reference_m;  // reference point of each body (world frame, m)
};

// Builds the panel model; irregular-frequency lids only when with_lids (and the settings ask for
// them), the bodies' damping lids only when with_damping_lids.
// @throws std::invalid_argument if a body mesh fails check_body_mesh, a damping lid cannot be
// built (make_damping_lid) or no body has modes.
PanelModel build_panel_model(const std::vector<BemBody>& bodies, const BemSettings& settings, bool with_lids,
                             bool with_damping_lids);

}  // namespace ctvsim::bem
