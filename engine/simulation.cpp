// One run's State and the time step in stage order.
#include "engine/simulation.hpp"

#include <cmath>
#include <span>
#include <stdexcept>
#include <string>

#include "physics/hydro/damping.hpp"
#include "physics/hydro/restoring.hpp"
#include "physics/waves/ramp.hpp"
#include "physics/waves/realisation.hpp"
#include "physics/waves/synthesis.hpp"

namespace ctvsim::engine {

namespace {

// Beyond these the run has blown up (a CTV on a landing moves by metres at metres per second).
constexpr double kMaxSpeed_m_s = 100.0;
constexpr double kMaxAngularSpeed_rad_s = 20.0;
constexpr double kMaxDisplacement_m = 1000.0;
// Speculative-contact margin of a rigid fender: tubes this close get a contact joint that acts only
// if the fender would cross the gap within the step, so a resting contact is found every step and
// a landing stops the fender on the surface. Without it, position correction drives the depth to
// zero, the next collision finds nothing, thrust drives the fender back in and a resting contact
// chatters (a loss and a 2x-static impact every few tenths of a second). Larger than the fender's
// travel in one step at any speed the runs reach (1 m/s at dt 0.01 s is 1 cm).
constexpr double kRigidContactMargin_m = 0.05;

}  // namespace

OdeWorldSpec ode_world_spec(const ModelData& model, const Eigen::Vector3d& p_WO_W, const Eigen::Matrix3d& R_WB) {
  OdeWorldSpec spec;
  spec.mass_kg = model.split.ode_mass_kg;
  spec.inertia_G_B_kg_m2 = model.split.ode_inertia_G_kg_m2;
  spec.R_WB = R_WB;
  spec.p_WG_W_m = p_WO_W + R_WB * model.p_OG_B_m;
  spec.p_GF_B_m = model.p_OF_B_m - model.p_OG_B_m;
  spec.fender_radius_m = model.inputs.vessel.fender.radius_m;
  spec.fender_length_m = model.fender_length_m;
  spec.tubes = model.tubes;
  spec.contact_margin_m = model.compliant ? 0.0 : kRigidContactMargin_m;
  for (std::size_t i = 0; i < 6; ++i) {
    spec.locked[i] = !model.free[i];
  }
  return spec;
}

Simulation::Simulation(const Model& model, const JobKey& key, RunWorkspace* workspace)
    : model_(model.data()), own_workspace_(workspace == nullptr ? std::make_unique<RunWorkspace>() : nullptr),
      workspace_(workspace == nullptr ? own_workspace_.get() : workspace), velocity_O_(Eigen::VectorXd::Zero(6)),
      radiation_force_(Eigen::VectorXd::Zero(6)) {
  // Stage 1 for the whole run: the realisation and its linear signals, once.
  Eigen::MatrixXd& wave_series = workspace_->wave_series;
  if (model_.calm) {
    wave_series.setZero(model_.grid.n_samples, kWaveSignals);
  } else {
    const waves::PhaseKey phase_key{key.campaign_seed, static_cast<std::uint64_t>(key.sea_state_index),
                                    key.heading_deg, key.run_seed};
    const waves::WaveComponents components = waves::realise(model_.discretisation, phase_key);
    workspace_->synthesiser(model_.grid)
        .synthesise(components, std::span<const Eigen::MatrixXcd>(model_.transfers), wave_series);
    const double ramp_s = model_.inputs.simulation.ramp_s;
    for (int dof = 0; dof < 6; ++dof) {
      waves::apply_ramp(wave_series.col(dof), model_.dt_s, ramp_s);
    }
    if (model_.drift_coefficient[0].size() > 0) {
      const Eigen::ArrayXXd a2 = components.amplitude_m.array().square();
      for (int dof = 0; dof < 6; ++dof) {
        drift_full_[dof] = (a2 * model_.drift_coefficient[static_cast<std::size_t>(dof)].array()).sum();
      }
    }
    const waves::WaveDiscardReport& report = model_.discretisation.report;
    energy_cut_frequency_ = report.frequency_cut_below + report.frequency_cut_above;
    energy_cut_direction_ = report.direction_cut;
  }

  const auto& xi = model_.equilibrium.xi;
  world_ = std::make_unique<OdeWorld>(
      ode_world_spec(model_, model_.equilibrium.p_WO_W_m, rotation_from_euler(xi[3], xi[4], xi[5])));
  update_displacement();
  fender_ = std::make_unique<FenderContact>(model_.friction, model_.compliant, model_.lateral_friction, model_.dt_s,
                                            world_->tube_count());
  if (model_.state_space) {
    state_space_ = hydro::make_state(*model_.state_space);
  } else {
    convolution_ = hydro::make_state(*model_.convolution);
  }
}

Simulation::~Simulation() = default;

void Simulation::displace(const Vector6d& dxi) {
  if (step_index_ != 0) {
    throw std::logic_error("Simulation::displace: only before the first step");
  }
  for (int i = 0; i < 6; ++i) {
    if (dxi[i] != 0.0 && !model_.free[static_cast<std::size_t>(i)]) {
      throw std::logic_error(std::string("Simulation::displace: ") + hydro::dof_name(i) + " is locked");
    }
  }
  const auto& xi = model_.equilibrium.xi;
  const Eigen::Vector3d p = model_.equilibrium.p_WO_W_m + dxi.head<3>();
  world_ = std::make_unique<OdeWorld>(
      ode_world_spec(model_, p, rotation_from_euler(xi[3] + dxi[3], xi[4] + dxi[4], xi[5] + dxi[5])));
  update_displacement();
}

void Simulation::update_displacement() {
  const Eigen::Matrix3d R = world_->R_WB();
  xi_ = displacement_O(world_->p_WG_W() - R * model_.p_OG_B_m, R, model_.p_WO_hs_W_m);
}

double Simulation::elevation_at_fender_m() const {
  return workspace_->wave_series(step_index_, kElevationSignal);
}

double Simulation::energy_cut_frequency() const { return energy_cut_frequency_; }
double Simulation::energy_cut_direction() const { return energy_cut_direction_; }

double Simulation::thrust_N() const {
  return model_.thrust_per_propeller_N * static_cast<double>(model_.propellers_B_m.size());
}

void Simulation::compute_loads() {
  const Eigen::Matrix3d R = world_->R_WB();
  const Eigen::Vector3d w = world_->w_WB_W();
  const Eigen::Vector3d r_GO_W = -(R * model_.p_OG_B_m);
  const Eigen::Vector3d v_O = world_->v_WG_W() + w.cross(r_GO_W);
  Vector6d nu;
  nu << v_O, w;

  // 1. Wave loads at t from the precomputed (ramped) series.
  loads_.excitation = workspace_->wave_series.row(step_index_).head<6>().transpose();
  loads_.drift = waves::ramp_factor(time_s(), model_.inputs.simulation.ramp_s) * drift_full_;
  // 2. Radiation memory from the velocity history.
  velocity_O_ = nu;
  if (state_space_) {
    hydro::advance(*model_.state_space, *state_space_, velocity_O_, radiation_force_);
  } else {
    hydro::advance(*model_.convolution, *convolution_, velocity_O_, radiation_force_);
  }
  loads_.radiation_memory = radiation_force_;
  // 3. Restoring, extra damping, thrust, and the A_inf force of the previous acceleration (for the record).
  loads_.restoring = hydro::restoring_force(model_.C_O, xi_);
  loads_.viscous = hydro::extra_damping_force(model_.extra_damping, nu);
  loads_.thrust.setZero();
  const Eigen::Vector3d thrust_W = model_.thrust_per_propeller_N * R.col(0);
  for (const Eigen::Vector3d& r_B : model_.propellers_B_m) {
    loads_.thrust.head<3>() += thrust_W;
    loads_.thrust.tail<3>() += (R * (r_B)).cross(thrust_W);
  }
  Vector6d a_O = a_prev_G_W_;
  a_O.head<3>() += a_prev_G_W_.tail<3>().cross(r_GO_W);
  loads_.added_mass_inf = -(model_.A_inf_O * a_O);
}

void Simulation::add_external_force(const Eigen::Vector3d& F_W_N, const Eigen::Vector3d& p_W_m) {
  external_G_W_.head<3>() += F_W_N;
  external_G_W_.tail<3>() += (p_W_m - world_->p_WG_W()).cross(F_W_N);
}

bool Simulation::fail(const std::string& reason) {
  failure_reason_ = reason;
  failure_time_s_ = time_s();
  return false;
}

bool Simulation::step() {
  if (!failure_reason_.empty()) {
    return false;
  }
  if (step_index_ >= model_.n_steps) {
    throw std::logic_error("Simulation::step: the run has ended (" + std::to_string(model_.n_steps) + " steps)");
  }
  compute_loads();
  const Eigen::Matrix3d R = world_->R_WB();
  const Vector6d wrench_O = loads_.excitation + loads_.radiation_memory + loads_.restoring + loads_.drift +
                            loads_.viscous + loads_.thrust;
  Vector6d wrench_G = shift_wrench_O_to_G(wrench_O, R * model_.p_OG_B_m);
  // The share of M + A_inf that ODE's body does not carry, from the previous acceleration (B axes).
  Vector6d a_B;
  a_B << R.transpose() * a_prev_G_W_.head<3>(), R.transpose() * a_prev_G_W_.tail<3>();
  const Vector6d remainder_B = -(model_.split.remainder_G * a_B);
  remainder_force_W_N_ = R * remainder_B.head<3>();
  wrench_G.head<3>() += remainder_force_W_N_;
  wrench_G.tail<3>() += R * remainder_B.tail<3>();
  wrench_G += external_G_W_;
  external_G_W_.setZero();
  if (!wrench_G.allFinite()) {
    return fail("non-finite load (excitation, radiation or restoring) at t = " + std::to_string(time_s()) + " s");
  }
  // 4-5. Apply; the contacts from the geometry, the step solved until the fender's friction is
  // Coulomb's; then the acceleration for the next step's remainder.
  world_->add_wrench_at_G(wrench_G.head<3>(), wrench_G.tail<3>());
  const Eigen::Vector3d v0 = world_->v_WG_W();
  const Eigen::Vector3d w0 = world_->w_WB_W();
  fender_->step(*world_);
  ++step_index_;
  update_displacement();
  const Eigen::Vector3d v1 = world_->v_WG_W();
  const Eigen::Vector3d w1 = world_->w_WB_W();
  const Eigen::Vector3d p1 = world_->p_WG_W();
  if (!v1.allFinite() || !w1.allFinite() || !p1.allFinite()) {
    return fail("NaN in the vessel's motion");
  }
  if (v1.norm() > kMaxSpeed_m_s || w1.norm() > kMaxAngularSpeed_rad_s ||
      (p1 - model_.equilibrium.p_WO_W_m).norm() > kMaxDisplacement_m) {
    return fail("blow-up: speed " + std::to_string(v1.norm()) + " m/s, angular speed " + std::to_string(w1.norm()) +
                " rad/s");
  }
  a_prev_G_W_ << (v1 - v0) / model_.dt_s, (w1 - w0) / model_.dt_s;
  return true;
}

}  // namespace ctvsim::engine
