// Step stage 4-5 of the fender on the landing: one normal contact per tube from the fender and tube
// geometry (rigid with speculative contacts, or the compliant fender as an implicit spring-damper),
// one friction joint for the fender as a whole at the middle of its contacts, and the step solved again
// until that friction obeys Coulomb against the step's own total normal force (docs/engine.md).
#pragma once

#include <optional>
#include <vector>

#include <Eigen/Core>

#include "engine/ode_world.hpp"
#include "physics/contact/fender_law.hpp"
#include "physics/contact/stick_slip.hpp"

namespace ctvsim::engine {

// One tube's normal contact over the last step.
struct TubeContact {
  bool active = false;                                           // a contact joint existed (touching, or a
                                                                 // speculative one across a gap within the margin)
  bool touching = false;                                         // the solver pressed fender and tube together
  ContactForces forces;                                          // what the solver applied in the last step
  Eigen::Vector3d p_W_m = Eigen::Vector3d::Zero();               // contact point of the last step
  Eigen::Vector3d normal_W = Eigen::Vector3d::UnitX();           // contact normal of the last step (off the tube)
  double depth_m = 0.0;                                          // penetration (compliant: fender deflection);
                                                                 // negative: the gap of a speculative contact
};

// What the fender as a whole did in the last step.
struct FenderStep {
  contact::ContactPhase state = contact::ContactPhase::separated;  // separated; stick: held below the bound;
                                                                 // slip: friction at mu N, the fender slid
  double mu = 0.0;                                               // coefficient of the step (mu_s or mu_d)
  double normal_N = 0.0;                                         // total normal force over the tubes
  Eigen::Vector3d friction_W_N = Eigen::Vector3d::Zero();        // friction on the vessel, W
  double friction_N = 0.0;                                       // its magnitude
  int solves = 0;                                                // dWorldStep calls the step took
};

// Largest breaches of Coulomb's law at the fender over every step of a run.
struct CoulombDiagnostics {
  double max_slide_breach = 0.0;                                 // max over sliding steps of ||F| / (mu_d N) - 1|
  double max_stick_breach = 0.0;                                 // max over stuck steps of max(0, |F| / (mu_s N) - 1)
  long sliding_steps = 0;                                        // steps in which the fender slid at mu_d N
  long stuck_steps = 0;                                          // steps in contact otherwise (held, or breaking away)
  long solves = 0;                                               // dWorldStep calls over the run
  int max_solves = 0;                                            // most calls in one step
};

// The fender's contacts with every tube of the landing; one per run.
class FenderContact {
 public:
  // LATERAL_FRICTION: the friction also acts across the tubes (off when sway is locked, so that the
  // lock carries the whole lateral load). COMPLIANT empty = rigid normal.
  FenderContact(const contact::FrictionLaw& law, std::optional<contact::CompliantFender> compliant,
                bool lateral_friction, double dt_s, int tubes);

  // Stages 4-5: collides the fender with each tube, makes the step's joints and steps WORLD by dt,
  // solving the step again from the same start until its friction is Coulomb's (at most
  // contact::kMaxFrictionSolves solves per search). The loads of the step must already be applied.
  void step(OdeWorld& world);

  // What the fender did in the last step.
  [[nodiscard]] const FenderStep& last_step() const { return last_; }
  // Phase the next step starts in.
  [[nodiscard]] contact::ContactPhase phase() const { return phase_; }
  // Total normal force over the tubes in the last step, N.
  [[nodiscard]] double normal_N() const { return last_.normal_N; }
  // Vertical friction on the vessel in the last step (signed, up positive), N.
  [[nodiscard]] double friction_vertical_N() const { return last_.friction_W_N.z(); }
  // Per tube.
  [[nodiscard]] const std::vector<TubeContact>& tubes() const { return tubes_; }
  // Coulomb breaches and solver effort so far.
  [[nodiscard]] const CoulombDiagnostics& diagnostics() const { return diagnostics_; }

 private:
  // Collides every tube and keeps the geometry of the step; returns true when any tube is active.
  bool collide(const OdeWorld& world);
  // Creates the tube joints and the friction joint bounded by LIMIT_N (along DIRECTION_W, plus the
  // cross row while stuck with lateral friction).
  void add_joints(OdeWorld& world, double limit_N, const Eigen::Vector3d& direction_W, bool cross_row) const;
  // Reads the tube forces and the friction of the solve just made.
  void read_solve(const OdeWorld& world);
  // Updates the diagnostics with the accepted step (AT_BOUND: its friction reached the bound;
  // SLIP_PHASE: it was solved sliding).
  void record_diagnostics(bool at_bound, bool slip_phase);

  contact::FrictionLaw law_;                                     // Coulomb coefficients and stick speed
  std::optional<contact::CompliantFender> compliant_;            // empty = rigid normal
  bool lateral_friction_ = false;                                // friction across the tubes too
  double dt_s_ = 0.0;                                            // time step, s
  std::vector<TubeContact> tubes_;                               // one per landing tube
  std::vector<std::optional<ContactGeometry>> geometry_;         // this step's collision per tube
  contact::ContactPhase phase_ = contact::ContactPhase::separated;  // phase of the coming step
  FenderStep last_;                                              // the last step
  double normal_before_last_N_ = 0.0;                            // total normal force of the step before it
  Eigen::Vector3d friction_point_W_m_ = Eigen::Vector3d::Zero(); // where the friction acts this step
  Eigen::Vector3d slide_direction_W_ = Eigen::Vector3d::UnitZ(); // direction of the last friction force
  CoulombDiagnostics diagnostics_;                               // over the run
};

}  // namespace ctvsim::engine
