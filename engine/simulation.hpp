// The State of one run (MuJoCo's mjData): the ODE world, the run's wave realisation, the radiation
// memory, the contact phases and the previous step's acceleration; and the time step in stage
// order (docs/design/ARCHITECTURE.md, "The time step"). engine::run drives it; validation tests
// drive it directly.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include <Eigen/Core>

#include "engine/fender_contact.hpp"
#include "engine/model.hpp"
#include "engine/model_data.hpp"
#include "engine/ode_world.hpp"
#include "engine/rigid_body.hpp"
#include "engine/run_result.hpp"
#include "engine/run_workspace.hpp"
#include "physics/hydro/radiation_convolution.hpp"
#include "physics/hydro/radiation_state_space.hpp"

namespace ctvsim::engine {

// The loads of the last step, at its start time, on the vessel (W axes, moments about O).
struct StepLoads {
  Vector6d excitation = Vector6d::Zero();                        // first-order wave excitation, ramped
  Vector6d radiation_memory = Vector6d::Zero();                  // -integral K v
  Vector6d added_mass_inf = Vector6d::Zero();                    // -A_inf a (previous step's acceleration)
  Vector6d restoring = Vector6d::Zero();                         // -C xi
  Vector6d drift = Vector6d::Zero();                             // mean drift, ramped
  Vector6d viscous = Vector6d::Zero();                           // extra damping
  Vector6d thrust = Vector6d::Zero();                            // propellers
  // Sway component of excitation + radiation (memory and A_inf) + drift + viscous, N (Gamma_l).
  [[nodiscard]] double F_y_hydro_N() const {
    return excitation[1] + radiation_memory[1] + added_mass_inf[1] + drift[1] + viscous[1];
  }
};

// The ODE world of MODEL with O at P_WO_W (m) and orientation R_WB: its body, fender, tubes (with
// the rigid fender's speculative-contact margin) and the locks of the locked DOFs.
OdeWorldSpec ode_world_spec(const ModelData& model, const Eigen::Vector3d& p_WO_W, const Eigen::Matrix3d& R_WB);

// One run in progress.
class Simulation {
 public:
  // Realises KEY's waves for MODEL and places the vessel in static equilibrium at t = 0.
  // The calling thread must hold an OdeThread. MODEL must outlive the simulation. WORKSPACE: the
  // calling thread's reusable run memory (outliving the simulation, used by no other run
  // meanwhile), or null for memory of its own.
  Simulation(const Model& model, const JobKey& key, RunWorkspace* workspace = nullptr);
  ~Simulation();
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  // Moves the vessel by DXI from equilibrium (m, rad; free DOFs only) before the first step: a
  // free-decay start. @throws std::logic_error after the first step or for a locked DOF.
  void displace(const Vector6d& dxi);

  // Adds a force F_W_N (W, N) acting at the point P_W_M of the vessel (W, m) during the next step
  // only: a load from outside the model (a technician, a test's push).
  void add_external_force(const Eigen::Vector3d& F_W_N, const Eigen::Vector3d& p_W_m);

  // Advances one time step. Returns false (and keeps the failure) on NaN or blow-up.
  bool step();

  // Steps taken.
  [[nodiscard]] long steps_done() const { return step_index_; }
  // Simulated time, s.
  [[nodiscard]] double time_s() const { return static_cast<double>(step_index_) * model_.dt_s; }
  // Displacement of O from its hydrostatic pose (m, rad).
  [[nodiscard]] const Vector6d& displacement() const { return xi_; }
  // Fender axis centre in W, m (the fender's contact point height z_c is its z).
  [[nodiscard]] Eigen::Vector3d fender_position_W() const { return world_->p_WF_W(); }
  // Incident elevation at the fender's mean position at the current time, m.
  [[nodiscard]] double elevation_at_fender_m() const;
  // Loads of the last step.
  [[nodiscard]] const StepLoads& loads() const { return loads_; }
  // Force on the vessel of the added-mass share ODE's body does not carry, last step, W, N.
  [[nodiscard]] Eigen::Vector3d remainder_force_W_N() const { return remainder_force_W_N_; }
  // The fender contacts after the last step.
  [[nodiscard]] const FenderContact& fender() const { return *fender_; }
  // Lock reactions of the last step.
  [[nodiscard]] LockReactions lock_reactions() const { return world_->lock_reactions(); }
  // Why and when the run failed (empty while it has not).
  [[nodiscard]] const std::string& failure_reason() const { return failure_reason_; }
  [[nodiscard]] double failure_time_s() const { return failure_time_s_; }
  // Fractions of m0 and of the spreading the wave band discarded.
  [[nodiscard]] double energy_cut_frequency() const;
  [[nodiscard]] double energy_cut_direction() const;
  // Total thrust, N.
  [[nodiscard]] double thrust_N() const;

 private:
  // Stage 1-3: the loads at the current time from the current state.
  void compute_loads();
  // Displacement of O at the world's current pose into xi_ (once per pose: the loads and the record share it).
  void update_displacement();
  // Marks the run failed at the current time.
  bool fail(const std::string& reason);

  const ModelData& model_;
  std::unique_ptr<OdeWorld> world_;                              // this run's ODE world, body, geoms, locks
  std::unique_ptr<FenderContact> fender_;                        // the fender's contacts, phase and friction
  std::unique_ptr<RunWorkspace> own_workspace_;                  // when the caller gave none
  RunWorkspace* workspace_;                                      // wave synthesiser and series (n_samples x
                                                                 // kWaveSignals): excitation (ramped), eta_f
  Vector6d drift_full_ = Vector6d::Zero();                       // mean drift at full ramp
  std::optional<hydro::RadiationStateSpaceState> state_space_;   // radiation memory (state-space method)
  std::optional<hydro::RadiationConvolutionState> convolution_;  // velocity history (convolution method)
  Eigen::VectorXd velocity_O_;                                   // scratch (6): radiation input
  Eigen::VectorXd radiation_force_;                              // scratch (6): radiation output
  Vector6d xi_ = Vector6d::Zero();                               // displacement of O at the current pose, m and rad
  Vector6d a_prev_G_W_ = Vector6d::Zero();                       // previous step's acceleration of G and angular, W
  StepLoads loads_;                                              // loads of the last step
  Eigen::Vector3d remainder_force_W_N_ = Eigen::Vector3d::Zero();
  Vector6d external_G_W_ = Vector6d::Zero();                     // external force at G and torque for the next step
  long step_index_ = 0;                                          // steps taken; the time is step_index_ dt
  std::string failure_reason_;                                   // empty while the run is healthy
  double failure_time_s_ = 0.0;                                  // simulated time of the failure, s
  double energy_cut_frequency_ = 0.0;                            // fraction of m0 outside the frequency band
  double energy_cut_direction_ = 0.0;                            // fraction of the spreading outside the band
};

}  // namespace ctvsim::engine
