// Influence matrices of constant-strength source and normal-dipole panels under a free-surface
// Green function, for Green's second identity over the body surface.
#pragma once

#include <Eigen/Dense>

#include "physics/bem/green_function.hpp"
#include "physics/bem/panel_model.hpp"

namespace ctvsim::bem {

// Rows: collocation points (body centroids, then lid centroids on the interior free surface).
struct InfluenceMatrices {
  Eigen::MatrixXcd dipole;      // (rows x n_body) int_Sj dG(x_i, xi)/dn_xi dS over body panel j
                                // (dimensionless); the Rankine self term is the principal value (0)
  Eigen::MatrixXcd source;      // (rows x n_body) int_Sj G(x_i, xi) dS over body panel j (m)
  Eigen::MatrixXcd lid_source;  // (rows x n_lid) int_Sl G(x_i, xi) dS over lid panel l (m)
};

// Assembles the matrices: Rankine 1/r and its images exactly, the smooth part (by symmetry of G,
// value and xi-gradient from one call with the points swapped) by the source panel's Gauss rule
// within near_ratio panel radii and at its centroid beyond; lid panels within near_ratio radii by
// a Duffy rule about the field point (the smooth part is log-singular on the free surface).
InfluenceMatrices assemble_influence(const PanelModel& model, const GreenFunction& green, double near_ratio = 3.0);

}  // namespace ctvsim::bem
