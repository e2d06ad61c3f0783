// The engine's internal view of a Model: every per-case quantity the time step reads, precomputed
// once by build_model (engine/model.cpp) and immutable afterwards.
#pragma once

#include <array>
#include <complex>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "engine/model.hpp"
#include "engine/ode_world.hpp"
#include "engine/rigid_body.hpp"
#include "engine/wave_signals.hpp"
#include "physics/contact/fender_law.hpp"
#include "physics/contact/stick_slip.hpp"
#include "physics/hydro/damping.hpp"
#include "physics/hydro/radiation_convolution.hpp"
#include "physics/hydro/radiation_state_space.hpp"
#include "physics/waves/discretisation.hpp"
#include "physics/waves/record_grid.hpp"

namespace ctvsim::engine {

struct ModelData {
  CaseInputs inputs;                                             // what the model was built from

  // Vessel, about the reference point O (database origin), B axes (= W axes at equilibrium).
  Matrix6d M_rb_O;                                               // rigid-body mass: kg, kg m, kg m^2
  Matrix6d A_inf_O;                                              // infinite-frequency added mass
  Matrix6d C_O;                                                  // restoring: N/m, N, N m/rad
  hydro::ExtraDamping extra_damping;                             // viscous damping per DOF
  Eigen::Vector3d p_OG_B_m = Eigen::Vector3d::Zero();            // centre of gravity from O
  std::array<bool, 6> free{};                                    // free DOFs
  AddedMassSplit split;                                          // ODE share of M + A_inf and the lagged remainder
  RadiationFidelity radiation_fidelity;                          // the radiation model against the database

  // Radiation memory: exactly one of the two, as SimulationSpec::radiation says.
  std::optional<hydro::RadiationStateSpace> state_space;       // fitted pole-residue model, discretised for dt
  std::optional<hydro::RadiationConvolution> convolution;       // sampled retardation kernels (trapezoid weights)

  // Propulsion and landing.
  double thrust_per_propeller_N = 0.0;
  std::vector<Eigen::Vector3d> propellers_B_m;                   // from O, B frame
  Eigen::Vector3d p_OF_B_m = Eigen::Vector3d::Zero();            // fender axis centre from O, B frame
  double fender_length_m = 0.0;                                  // straight part of the fender capsule
  std::vector<TubeGeometry> tubes;                               // empty when contact is disabled
  contact::FrictionLaw friction;                                 // mu_s, mu_d, stick speed of the fender on a tube
  std::optional<contact::CompliantFender> compliant;             // empty = rigid contact
  bool lateral_friction = false;                                 // friction across the tubes (only when sway is free)

  // Start of every run.
  StaticEquilibrium equilibrium;                                 // pose and loads at t = 0
  Eigen::Vector3d p_WO_hs_W_m = Eigen::Vector3d::Zero();         // O's position where the displacement xi = 0

  // Waves of the case (phases come per run).
  bool calm = false;                                             // no waves: no components, zero wave loads
  waves::RecordGrid grid;                                        // record sampling (dt = the step)
  waves::WaveDiscretisation discretisation;                      // components without phases
  std::vector<Eigen::MatrixXcd> transfers;                       // kWaveSignals matrices (n_freq x n_dir): excitation
                                                                 // per metre of amplitude (N/m, N m/m) relative to W's
                                                                 // origin, then the fender elevation (m/m)
  std::array<Eigen::MatrixXd, 6> drift_coefficient;              // D_d(w_i, b_j) (n_freq x n_dir), N/m^2, N m/m^2;
                                                                 // empty matrices without a drift database

  // Time.
  double dt_s = 0.0;                                             // time step, s
  long n_steps = 0;                                              // steps of one run
  long n_ramp_steps = 0;                                         // steps before the analysed window
};

}  // namespace ctvsim::engine
