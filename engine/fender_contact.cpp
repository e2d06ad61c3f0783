// Step stages 4-5: the fender's contacts and its Coulomb friction as one body.
#include "engine/fender_contact.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "physics/contact/coulomb_limit.hpp"

namespace ctvsim::engine {

using contact::ContactPhase;

namespace {

// A tangential speed below this has no direction, m/s.
constexpr double kNoSpeed_m_s = 1e-9;
// A friction force below this, N, is none (rounding of a zero bound).
constexpr double kFrictionWithoutNormal_N = 1e-6;

// Unit vertical in the plane normal to N (the slip direction along a vertical tube).
Eigen::Vector3d vertical_tangent(const Eigen::Vector3d& n) {
  Eigen::Vector3d t = Eigen::Vector3d::UnitZ() - n.z() * n;
  if (t.norm() < 1e-9) {
    t = Eigen::Vector3d::UnitX() - n.x() * n;
  }
  return t.normalized();
}

}  // namespace

FenderContact::FenderContact(const contact::FrictionLaw& law, std::optional<contact::CompliantFender> compliant,
                             bool lateral_friction, double dt_s, int tubes)
    : law_(law), compliant_(std::move(compliant)), lateral_friction_(lateral_friction), dt_s_(dt_s),
      tubes_(static_cast<std::size_t>(tubes)), geometry_(static_cast<std::size_t>(tubes)) {
  contact::validate(law_);
}

bool FenderContact::collide(const OdeWorld& world) {
  bool any = false;
  for (int i = 0; i < world.tube_count(); ++i) {
    std::optional<ContactGeometry>& geometry = geometry_[static_cast<std::size_t>(i)];
    geometry = world.collide(i);
    if (geometry && compliant_ && geometry->depth_m < 0.0) {
      geometry.reset();  // a compliant fender only pushes when deflected: no speculative contact
    }
    TubeContact& tube = tubes_[static_cast<std::size_t>(i)];
    tube.active = geometry.has_value();
    if (geometry) {
      tube.p_W_m = geometry->p_W_m;
      tube.normal_W = geometry->normal_W;
      tube.depth_m = geometry->depth_m;
      any = true;
    }
  }
  return any;
}

void FenderContact::add_joints(OdeWorld& world, double limit_N, const Eigen::Vector3d& direction_W,
                               bool cross_row) const {
  Eigen::Vector3d normal_sum = Eigen::Vector3d::Zero();
  for (int i = 0; i < world.tube_count(); ++i) {
    const std::optional<ContactGeometry>& geometry = geometry_[static_cast<std::size_t>(i)];
    if (!geometry) {
      continue;
    }
    ContactSurface surface{std::nullopt, std::nullopt, std::max(0.0, -geometry->depth_m) / dt_s_};
    if (compliant_) {
      // Implicit spring-damper at the secant stiffness: the static force is the curve's at this depth.
      const auto softness = contact::spring_damper_softness(compliant_->secant_stiffness_N_m(geometry->depth_m),
                                                            compliant_->damping_N_s_m(), dt_s_);
      surface.soft_erp = softness.erp;
      surface.soft_cfm = softness.cfm;
    }
    world.add_contact(i, *geometry, surface);
    normal_sum += geometry->normal_W;
  }
  const Eigen::Vector3d normal_W = normal_sum.norm() > 0.0 ? Eigen::Vector3d(normal_sum.normalized())
                                                           : Eigen::Vector3d::UnitX();
  world.add_friction(FrictionRows{friction_point_W_m_, normal_W, direction_W, limit_N,
                                  cross_row ? limit_N : 0.0});
}

void FenderContact::read_solve(const OdeWorld& world) {
  last_.normal_N = 0.0;
  for (int i = 0; i < world.tube_count(); ++i) {
    TubeContact& tube = tubes_[static_cast<std::size_t>(i)];
    tube.forces = tube.active ? world.contact_forces(i) : ContactForces{};
    // Touching: the solver pressed the fender on the tube (a speculative contact that was not
    // needed, or a contact that opened, carries no force).
    tube.touching = tube.forces.normal_N > 0.0;
    if (!tube.touching) {
      tube.forces = ContactForces{};
    }
    last_.normal_N += tube.forces.normal_N;
  }
  last_.friction_W_N = world.friction_force_W_N();
  last_.friction_N = last_.friction_W_N.norm();
}

void FenderContact::step(OdeWorld& world) {
  world.clear_contacts();
  const double previous_normal_N = last_.normal_N;
  if (!collide(world)) {
    world.step(dt_s_);
    for (TubeContact& tube : tubes_) {
      tube.touching = false;
      tube.forces = ContactForces{};
    }
    last_ = FenderStep{};
    last_.solves = 1;
    normal_before_last_N_ = previous_normal_N;
    phase_ = ContactPhase::separated;
    ++diagnostics_.solves;
    diagnostics_.max_solves = std::max(diagnostics_.max_solves, 1);
    return;
  }

  // The friction acts at the middle of this step's active contacts (the tubes within the margin).
  // Not at the centre of pressure: with sway and yaw locked the rigid model does not determine how
  // the normal force splits between two tubes (ODE's LCP puts it on either, and switches), and a
  // friction point following the split would swing the friction's roll moment by F times the tube
  // spacing from one step to the next (docs/engine.md).
  Eigen::Vector3d active_sum = Eigen::Vector3d::Zero(), n_sum = Eigen::Vector3d::Zero();
  int active = 0;
  for (const TubeContact& tube : tubes_) {
    if (tube.active) {
      active_sum += tube.p_W_m;
      n_sum += tube.normal_W;
      ++active;
    }
  }
  friction_point_W_m_ = active_sum / active;
  const Eigen::Vector3d n = n_sum.norm() > 0.0 ? Eigen::Vector3d(n_sum.normalized()) : Eigen::Vector3d::UnitX();
  const Eigen::Vector3d t_vertical = vertical_tangent(n);
  Eigen::Vector3d v_t = world.point_velocity_W(friction_point_W_m_);
  v_t -= v_t.dot(n) * n;
  if (!lateral_friction_) {
    v_t = v_t.dot(t_vertical) * t_vertical;
  }

  ContactPhase phase = phase_;
  if (phase == ContactPhase::separated) {
    phase = contact::phase_at_first_touch(v_t.norm(), law_);
  }
  // Rows: along the tube alone without lateral friction; with it, two rows while stuck, and one
  // along the sliding velocity while sliding (exactly mu_d N against the motion: a cone, not a pyramid).
  Eigen::Vector3d direction = t_vertical;
  bool cross_row = lateral_friction_ && phase == ContactPhase::stick;
  if (lateral_friction_ && phase == ContactPhase::slip) {
    const Eigen::Vector3d previous = slide_direction_W_ - slide_direction_W_.dot(n) * n;
    direction = v_t.norm() > kNoSpeed_m_s ? Eigen::Vector3d(v_t.normalized())
                : previous.norm() > kNoSpeed_m_s ? Eigen::Vector3d(previous.normalized())
                                                 : t_vertical;
  }

  // The normal force expected this step, extrapolated from the last two.
  const double estimate_N = previous_normal_N > 0.0 && normal_before_last_N_ > 0.0
                                ? std::max(0.0, 2.0 * previous_normal_N - normal_before_last_N_)
                                : previous_normal_N;
  const BodyState start = world.body_state();
  world.restore(start);  // every solve starts from the same bits (restoring renormalises the orientation)
  int solves = 0;
  // Solves the step from START with coefficient MU until its bound is mu N of the same solve (or
  // kMaxFrictionSolves solves of this search ran out).
  const auto solve_consistent = [&](double mu, double normal_estimate_N, const Eigen::Vector3d& along,
                                    bool cross) {
    contact::FrictionLimitSearch search(mu, normal_estimate_N);
    contact::FrictionSolve solve;
    for (int k = 0; k < contact::kMaxFrictionSolves; ++k) {
      if (solves > 0) {
        world.restore(start);
        world.clear_contacts();
      }
      add_joints(world, search.limit_N(), along, cross);
      world.step(dt_s_);
      ++solves;
      read_solve(world);
      solve = contact::FrictionSolve{search.limit_N(), last_.friction_N, last_.normal_N};
      if (search.record(solve)) {
        break;
      }
    }
    return solve;
  };
  // A stuck step with two rows whose friction reached its bound breaks away along the force that
  // held it: solved again as one row there, at mu_s N.
  const auto break_away_across = [&](contact::FrictionSolve solve) {
    if (cross_row && contact::at_bound(solve) && last_.friction_N > 0.0) {
      cross_row = false;
      direction = last_.friction_W_N / last_.friction_N;
      solve = solve_consistent(law_.mu_static, last_.normal_N, direction, false);
    }
    return solve;
  };

  const double v_before_m_s = v_t.dot(direction);
  double mu = contact::friction_coefficient(phase, law_);
  contact::FrictionSolve solve = break_away_across(solve_consistent(mu, estimate_N, direction, cross_row));
  if (phase == ContactPhase::slip && last_.normal_N > 0.0 && contact::at_bound(solve) &&
      v_before_m_s * world.point_velocity_W(friction_point_W_m_).dot(direction) < 0.0) {
    // The slide came to rest inside the step and kinetic friction pushed it back: Coulomb stops it
    // there and holds it if mu_s N can, so the step is solved again as a stuck one.
    phase = ContactPhase::stick;
    mu = law_.mu_static;
    direction = t_vertical;
    cross_row = lateral_friction_;
    solve = break_away_across(solve_consistent(mu, last_.normal_N, direction, cross_row));
  }

  const bool pressed = last_.normal_N > 0.0;
  const bool slid = pressed && contact::at_bound(solve);
  last_.state = !pressed ? ContactPhase::separated : slid ? ContactPhase::slip : ContactPhase::stick;
  last_.mu = mu;
  last_.solves = solves;
  normal_before_last_N_ = previous_normal_N;
  if (last_.friction_N > 0.0) {
    slide_direction_W_ = last_.friction_W_N / last_.friction_N;
  }
  record_diagnostics(slid, phase == ContactPhase::slip);
  phase_ = contact::phase_after_step(pressed, slid);
}

void FenderContact::record_diagnostics(bool at_bound, bool slip_phase) {
  diagnostics_.solves += last_.solves;
  diagnostics_.max_solves = std::max(diagnostics_.max_solves, last_.solves);
  const double limit_N = last_.mu * last_.normal_N;
  if (last_.state == ContactPhase::separated) {
    // Friction without normal force breaks Coulomb whatever its size.
    if (last_.friction_N > kFrictionWithoutNormal_N) {
      diagnostics_.max_stick_breach = std::max(diagnostics_.max_stick_breach, 1.0);
    }
    return;
  }
  // Each step against its own coefficient: at the bound it must be mu N (a slide at mu_d, a
  // breakaway at mu_s); held, at most mu N (mu_d for a slide that kinetic friction stopped).
  double breach = 0.0;
  if (limit_N > 0.0) {
    breach = at_bound ? std::abs(last_.friction_N / limit_N - 1.0) : std::max(0.0, last_.friction_N / limit_N - 1.0);
  } else if (last_.friction_N > kFrictionWithoutNormal_N) {
    breach = 1.0;
  }
  if (at_bound && slip_phase) {
    ++diagnostics_.sliding_steps;
    diagnostics_.max_slide_breach = std::max(diagnostics_.max_slide_breach, breach);
  } else {
    ++diagnostics_.stuck_steps;
    diagnostics_.max_stick_breach = std::max(diagnostics_.max_stick_breach, breach);
  }
}

}  // namespace ctvsim::engine
