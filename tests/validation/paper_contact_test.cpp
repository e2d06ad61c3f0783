// The paper's CTV (campaigns/paper-hs175.json: vessel, landing, database) on its landing in calm
// water, pushed along the tubes at the fender by a slow ramp, up and then down. Reference: while the
// fender is stuck the vessel cannot move, so the friction holds the initial friction minus the push
// (statics of a point held on the landing); Coulomb's law then puts the breakaway where that
// holding force reaches mu_s N, and the slide after it at mu_d N.
#include <cmath>
#include <string>

#include <doctest/doctest.h>

#include "engine/model.hpp"
#include "engine/ode_runtime.hpp"
#include "engine/rigid_body.hpp"
#include "engine/simulation.hpp"
#include "scheduler/engine_job.hpp"
#include "tools/campaign/campaign_reader.hpp"

using namespace ctvsim;
using contact::ContactPhase;

namespace {

// What one pushed run measured.
struct PushOutcome {
  double push_at_breakaway_N = 0.0;                              // external vertical force when the fender first slid
  double predicted_push_N = 0.0;                                 // where Coulomb and statics put it
  double ratio_at_breakaway = 0.0;                               // |F_t| / (mu_s N) in that step
  double max_ratio_before = 0.0;                                 // largest |F_t| / (mu_s N) while stuck
  double max_creep_m = 0.0;                                      // travel of the vessel's point at the contact
                                                                 // before breakaway
  double max_slide_dev = 0.0;                                    // largest ||F_t| / (mu_d N) - 1| after it
  engine::CoulombDiagnostics diagnostics;
};

// Pushes the calm, settled CTV along the tubes with SIGN * RATE_N_S * t at its centre of pressure.
PushOutcome push(const engine::Model& model, double sign, double rate_N_s) {
  const engine::ModelData& m = model.data();
  engine::Simulation sim(model, engine::JobKey{1, 0, 0, m.inputs.heading_deg, 0});
  for (int k = 0; k < 500; ++k) {  // 5 s: the static equilibrium settles
    REQUIRE(sim.step());
  }
  REQUIRE(sim.fender().last_step().state == ContactPhase::stick);
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  for (const engine::TubeContact& tube : sim.fender().tubes()) {
    point += 0.5 * tube.p_W_m;
  }
  const double hold0_N = sim.fender().friction_vertical_N();
  const double z0_m = sim.fender_position_W().z();
  // The vessel's material point at the contact, in B from O: held by the friction while stuck (the
  // vessel may turn about it, which moves the fender's axis but not this point).
  const auto pose = [&](const engine::Vector6d& xi, Eigen::Vector3d& p_WO_W_m) {
    p_WO_W_m = m.p_WO_hs_W_m + xi.head<3>();
    return engine::rotation_from_euler(xi[3], xi[4], xi[5]);
  };
  Eigen::Vector3d p_WO_W_m;
  Eigen::Matrix3d R_WB = pose(sim.displacement(), p_WO_W_m);
  const Eigen::Vector3d p_OP_B_m = R_WB.transpose() * (point - p_WO_W_m);
  PushOutcome out;
  double t_s = 0.0;
  bool slid = false;
  while (sim.steps_done() < m.n_steps) {
    const double push_N = sign * rate_N_s * t_s;
    sim.add_external_force(Eigen::Vector3d(0.0, 0.0, push_N), point);
    const ContactPhase phase_of_step = sim.fender().phase();
    REQUIRE(sim.step());
    t_s += m.dt_s;
    const engine::FenderStep& step = sim.fender().last_step();
    REQUIRE(step.state != ContactPhase::separated);
    if (!slid) {
      const double ratio = step.friction_N / (m.friction.mu_static * step.normal_N);
      if (step.state == ContactPhase::slip) {
        slid = true;
        out.push_at_breakaway_N = push_N;
        out.ratio_at_breakaway = ratio;
        out.predicted_push_N = hold0_N + sign * m.friction.mu_static * step.normal_N;
      } else {
        out.max_ratio_before = std::max(out.max_ratio_before, ratio);
        R_WB = pose(sim.displacement(), p_WO_W_m);
        out.max_creep_m = std::max(out.max_creep_m, ((p_WO_W_m + R_WB * p_OP_B_m) - point).norm());
      }
    } else if (step.state == ContactPhase::slip && phase_of_step == ContactPhase::slip) {
      out.max_slide_dev = std::max(out.max_slide_dev,
                                   std::abs(step.friction_N / (m.friction.mu_dynamic * step.normal_N) - 1.0));
      if (std::abs(sim.fender_position_W().z() - z0_m) > 0.5) {
        break;  // half a metre slid: enough
      }
    }
  }
  REQUIRE(slid);
  out.diagnostics = sim.fender().diagnostics();
  return out;
}

}  // namespace

TEST_CASE("paper CTV in calm water pushed up and down the landing by a slow ramp: breakaway at mu_s N, slide at mu_d N") {
  const engine::OdeThread ode_thread;
  const scheduler::Campaign campaign =
      campaign::load_campaign(std::string(CTVSIM_SOURCE_DIR) + "/campaigns/paper-hs175.json");
  engine::CaseInputs in = scheduler::case_inputs(campaign, 0, 0);
  in.sea_state.hs_m = 0.0;  // calm water
  in.simulation.ramp_s = 0.0;
  in.simulation.duration_s = 120.0;
  const engine::Model model = engine::build_model(in);
  // About 5 kN/s: the breakaway (some 100 kN) comes after about 20 s, slow against the heave and
  // pitch periods (3-6 s), so the stuck vessel is in statics.
  const double rate_N_s = 5e3;
  for (const double sign : {1.0, -1.0}) {
    CAPTURE(sign);
    const PushOutcome out = push(model, sign, rate_N_s);
    MESSAGE("push at breakaway " << out.push_at_breakaway_N << " N, predicted " << out.predicted_push_N
                                 << " N; |F|/(mu_s N) " << out.ratio_at_breakaway << " at breakaway, at most "
                                 << out.max_ratio_before << " before; creep " << out.max_creep_m
                                 << " m; slide deviation " << out.max_slide_dev << "; breaches slide "
                                 << out.diagnostics.max_slide_breach << ", stick " << out.diagnostics.max_stick_breach);
    // The ramp moves 50 N a step: the breakaway step lies within one step of the prediction.
    CHECK(out.push_at_breakaway_N == doctest::Approx(out.predicted_push_N).scale(0.0).epsilon(0.01));
    CHECK(out.ratio_at_breakaway == doctest::Approx(1.0).epsilon(0.01));
    CHECK(out.max_ratio_before < 1.0 + 1e-3);
    CHECK(out.max_creep_m < 1e-3);
    CHECK(out.max_slide_dev < 0.01);
    CHECK(out.diagnostics.max_slide_breach < 0.01);
    CHECK(out.diagnostics.max_stick_breach < 0.01);
  }
}

TEST_CASE("paper CTV, head seas: the held friction moves smoothly from step to step") {
  // Reference: in a stick the friction follows the wave loads, which change by well under 1% of
  // mu_s N in a 0.01 s step (135 kN per metre of wave amplitude at 0.56 rad/s); only the step that
  // stops a slide and the one after it jump (the stopping impulse, then the static demand), so
  // they are left out. A friction point that jumped between the tubes with ODE's choice of which
  // one carries the normal force showed as one-step spikes of 20% of mu_s N in the held friction.
  // The normal force still jumps by a few per cent in about 150 steps of the run when that choice
  // flips (printed, not checked: docs/engine.md, open items).
  const engine::OdeThread ode_thread;
  const scheduler::Campaign campaign =
      campaign::load_campaign(std::string(CTVSIM_SOURCE_DIR) + "/campaigns/paper-hs175.json");
  const engine::Model model = engine::build_model(scheduler::case_inputs(campaign, 0, 0));
  const engine::ModelData& m = model.data();
  engine::Simulation sim(model, engine::JobKey{campaign.seed, 0, 0, m.inputs.heading_deg, 1});
  double max_friction_jump = 0.0, max_normal_jump = 0.0;
  engine::FenderStep previous;
  long stuck_pairs = 0, stuck_run = 0;
  while (sim.steps_done() < m.n_steps) {
    REQUIRE(sim.step());
    const engine::FenderStep& step = sim.fender().last_step();
    stuck_run = step.state == ContactPhase::stick ? stuck_run + 1 : 0;
    if (stuck_run >= 3) {
      const double limit_N = m.friction.mu_static * step.normal_N;
      max_friction_jump = std::max(max_friction_jump, (step.friction_W_N - previous.friction_W_N).norm() / limit_N);
      max_normal_jump = std::max(max_normal_jump, std::abs(step.normal_N - previous.normal_N) / step.normal_N);
      ++stuck_pairs;
    }
    previous = step;
  }
  MESSAGE(stuck_pairs << " consecutive stuck steps: largest change of the held friction " << max_friction_jump
                      << " of mu_s N, of the normal force " << max_normal_jump << " of N");
  REQUIRE(stuck_pairs > 10000);
  CHECK(max_friction_jump < 0.05);
}
