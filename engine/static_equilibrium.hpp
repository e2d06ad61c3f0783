// The static equilibrium every run starts from (docs/design/PHYSICS.md section 3): thrust, the
// fender's normal force on the tubes and the linear restoring in balance, pitch trim and the K35
// coupling included, with no waves and no friction (the fender lands, then the waves ramp in).
#pragma once

#include <array>
#include <optional>
#include <vector>

#include "engine/model.hpp"
#include "engine/ode_world.hpp"
#include "engine/rigid_body.hpp"
#include "physics/contact/fender_law.hpp"

namespace ctvsim::engine {

// What the equilibrium depends on.
struct EquilibriumInputs {
  Matrix6d C_O;                                                  // restoring about O, W axes: N/m, N, N m/rad
  std::array<bool, 6> free{};                                    // free DOFs
  double thrust_N = 0.0;                                         // total thrust, split equally over the propellers
  std::vector<Eigen::Vector3d> propellers_B_m;                   // propeller positions from O, B frame
  Eigen::Vector3d p_OF_B_m = Eigen::Vector3d::Zero();            // fender axis centre from O, B frame
  double fender_radius_m = 0.0;                                  // fender capsule radius, m
  double fender_length_m = 0.0;                                  // straight part of the fender capsule, along B y
  std::vector<TubeGeometry> tubes;                               // empty: no contact (the vessel floats free)
  std::optional<contact::CompliantFender> compliant;             // empty: rigid contact
  double z_O_hydrostatic_W_m = 0.0;                              // height of O in W when floating freely at rest
  double x_O_free_W_m = 0.0;                                     // surge position of O when there is no contact
};

// Solves the equilibrium by fixed-point iteration on the free heave, roll and pitch (the loads'
// lever arms and the thrust direction follow the trim). At each trim the vessel slides along +x
// until the fender capsule meets the tubes (on their front faces, or on their inner sides when the
// fender's ends sit between them: the normals are then inclined); the touched tubes share the
// thrust's surge component equally, each along its contact normal.
// @throws std::invalid_argument if a free heave/roll/pitch has no restoring (singular C block) or
// the iteration does not converge (message gives the last change).
StaticEquilibrium solve_static_equilibrium(const EquilibriumInputs& in);

}  // namespace ctvsim::engine
