// engine::run: one job from static equilibrium to its criteria.
#include "engine/run.hpp"

#include <chrono>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "engine/criteria/run_criteria.hpp"
#include "engine/run_signals.hpp"
#include "engine/simulation.hpp"

namespace ctvsim::engine {

namespace {

// What each thread keeps between its runs (engine/run_workspace.hpp): the wave synthesiser and
// series, and the signal buffers, rewritten by every run.
struct ThreadRunMemory {
  RunWorkspace workspace;                                        // synthesiser and wave series
  RunSignals signals{0};                                         // the analysed window's signals
};

}  // namespace

RunResult run(const Model& model, const JobKey& key, bool keep_series, double series_dt_s) {
  const auto wall_start = std::chrono::steady_clock::now();
  const ModelData& m = model.data();
  if (key.heading_deg != m.inputs.heading_deg) {
    throw std::invalid_argument("run: job heading " + std::to_string(key.heading_deg) + " deg is not the model's " +
                                std::to_string(m.inputs.heading_deg) + " deg");
  }
  if (keep_series && !(series_dt_s > 0.0)) {
    throw std::invalid_argument("run: series_dt_s = " + std::to_string(series_dt_s) + " s; allowed: > 0");
  }
  RunResult result;
  result.key = key;
  thread_local ThreadRunMemory memory;
  Simulation simulation(model, key, &memory.workspace);
  RunSignals& signals = memory.signals;
  signals.reset(m.n_steps - m.n_ramp_steps + 1);
  bool ok = true;
  while (ok && simulation.steps_done() < m.n_steps) {
    ok = simulation.step();
    if (ok && simulation.steps_done() >= m.n_ramp_steps) {
      signals.record(simulation);
    }
  }
  if (!ok) {
    result.status = RunStatus::failed;
    result.failure_reason = simulation.failure_reason();
    result.failure_time_s = simulation.failure_time_s();
  } else {
    constexpr double kDeg = 180.0 / std::numbers::pi;
    const StaticEquilibrium& eq = m.equilibrium;
    criteria::CriteriaSignals in;
    in.t_s = signals.t_s;
    in.eta_f_m = signals.eta_f_m;
    in.z_contact_W_m = signals.z_contact_W_m;
    in.contact_state = signals.contact_state;
    in.normal_N = signals.normal_N;
    in.roll_deg = signals.roll_deg;
    in.heave_m = signals.heave_m;
    in.pitch_deg = signals.pitch_deg;
    in.F_y_hydro_N = signals.F_y_hydro_N;
    in.sway_reaction_N = signals.sway_reaction_N;
    in.yaw_reaction_N_m = signals.yaw_reaction_N_m;
    in.roll_eq_deg = eq.xi[3] * kDeg;
    in.heave_eq_m = eq.xi[2];
    in.pitch_eq_deg = eq.xi[4] * kDeg;
    const criteria::CriteriaParameters parameters{.slip_threshold_m = m.inputs.criteria.slip_threshold_m,
                                                  .slip_min_stick_s = m.inputs.criteria.slip_min_stick_s,
                                                  .bollard_pull_N = m.inputs.vessel.propulsion.bollard_pull_N};
    result.criteria = criteria::compute_run_criteria(in, parameters);
    result.criteria.energy_cut_frequency = simulation.energy_cut_frequency();
    result.criteria.energy_cut_direction = simulation.energy_cut_direction();
    const CoulombDiagnostics& coulomb = simulation.fender().diagnostics();
    result.criteria.coulomb_slide_breach = coulomb.max_slide_breach;
    result.criteria.coulomb_stick_breach = coulomb.max_stick_breach;
    if (keep_series) {
      const long stride = std::max(1L, std::lround(series_dt_s / m.dt_s));
      result.series = signals.decimated(stride, simulation.thrust_N());
    }
  }
  result.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return result;
}

}  // namespace ctvsim::engine
