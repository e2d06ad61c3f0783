// Recording of the analysed window's signals.
#include "engine/run_signals.hpp"

#include <cmath>
#include <numbers>

namespace ctvsim::engine {

RunSignals::RunSignals(long samples) { reset(samples); }

void RunSignals::reset(long samples) {
  const auto n = static_cast<std::size_t>(samples);
  for (auto* v : {&t_s, &eta_f_m, &z_contact_W_m, &normal_N, &friction_N, &surge_m, &heave_m, &roll_deg, &pitch_deg,
                  &F_y_hydro_N, &sway_reaction_N, &yaw_reaction_N_m}) {
    v->clear();
    v->reserve(n);
  }
  contact_state.clear();
  contact_state.reserve(n);
}

void RunSignals::record(const Simulation& simulation) {
  constexpr double kDeg = 180.0 / std::numbers::pi;
  const Vector6d& xi = simulation.displacement();
  const LockReactions reactions = simulation.lock_reactions();
  t_s.push_back(simulation.time_s());
  eta_f_m.push_back(simulation.elevation_at_fender_m());
  z_contact_W_m.push_back(simulation.fender_position_W().z());
  contact_state.push_back(static_cast<int>(simulation.fender().last_step().state));
  normal_N.push_back(simulation.fender().normal_N());
  friction_N.push_back(simulation.fender().friction_vertical_N());
  surge_m.push_back(xi[0]);
  heave_m.push_back(xi[2]);
  roll_deg.push_back(xi[3] * kDeg);
  pitch_deg.push_back(xi[4] * kDeg);
  F_y_hydro_N.push_back(simulation.loads().F_y_hydro_N());
  sway_reaction_N.push_back(reactions.force_W_N.y());
  yaw_reaction_N_m.push_back(reactions.torque_W_N_m.z());
}

TimeSeries RunSignals::decimated(long stride, double thrust_N) const {
  TimeSeries out;
  for (std::size_t k = 0; k < t_s.size(); k += static_cast<std::size_t>(stride)) {
    out.t_s.push_back(t_s[k]);
    out.eta_f_m.push_back(eta_f_m[k]);
    out.z_contact_W_m.push_back(z_contact_W_m[k]);
    out.contact_state.push_back(contact_state[k]);
    out.normal_N.push_back(normal_N[k]);
    out.friction_N.push_back(friction_N[k]);
    out.surge_m.push_back(surge_m[k]);
    out.heave_m.push_back(heave_m[k]);
    out.roll_deg.push_back(roll_deg[k]);
    out.pitch_deg.push_back(pitch_deg[k]);
    out.F_y_hydro_N.push_back(F_y_hydro_N[k]);
    out.thrust_N.push_back(thrust_N);
  }
  return out;
}

}  // namespace ctvsim::engine
