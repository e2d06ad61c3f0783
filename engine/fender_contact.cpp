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
  world.add_friction(FrictionRows{friction_point_W_m_, normal_sum.normalized(), direction_W, limit_N,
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
  const Eigen::Vector3d n = n_sum.normalized();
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
  double mu = contact::friction_coefficient(phase, law_);
  contact::FrictionLimitSearch search(mu, estimate_N);
  const BodyState start = world.body_state();
  contact::FrictionSolve solve;
  int solves = 0;
  while (true) {
    add_joints(world, search.limit_N(), direction, cross_row);
    world.step(dt_s_);
    ++solves;
    read_solve(world);
    solve = contact::FrictionSolve{search.limit_N(), last_.friction_N, last_.normal_N};
    bool done = false;
    if (cross_row && (contact::at_bound(solve) || !contact::consistent(solve, mu))) {
      // Two rows reached their square's edge or the cone: the fender breaks away in the direction
      // of the force that held it; solve the step again as a slide at mu_s N along that direction.
      cross_row = false;
      if (last_.friction_N > 0.0) {
        direction = last_.friction_W_N / last_.friction_N;
      }
      search = contact::FrictionLimitSearch(mu, last_.normal_N);
    } else {
      done = search.record(solve);
    }
    if (done || solves >= contact::kMaxFrictionSolves) {
      break;
    }
    world.restore(start);
    world.clear_contacts();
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
  record_diagnostics(phase == ContactPhase::slip && slid);
  phase_ = contact::phase_after_step(pressed, slid);
}

void FenderContact::record_diagnostics(bool sliding) {
  diagnostics_.solves += last_.solves;
  diagnostics_.max_solves = std::max(diagnostics_.max_solves, last_.solves);
  if (last_.state == ContactPhase::separated) {
    return;
  }
  if (sliding) {
    ++diagnostics_.sliding_steps;
    if (law_.mu_dynamic == 0.0) {
      return;
    }
    const double breach = std::abs(last_.friction_N / (law_.mu_dynamic * last_.normal_N) - 1.0);
    diagnostics_.max_slide_breach = std::max(diagnostics_.max_slide_breach, breach);
  } else {
    ++diagnostics_.stuck_steps;
    if (law_.mu_static > 0.0) {
      const double breach = last_.friction_N / (law_.mu_static * last_.normal_N) - 1.0;
      diagnostics_.max_stick_breach = std::max(diagnostics_.max_stick_breach, breach);
    }
  }
}

}  // namespace ctvsim::engine
