// The per-run criteria of docs/design/PHYSICS.md section 5.
#include "engine/criteria/run_criteria.hpp"

#include <algorithm>
#include <stdexcept>
#include <vector>

#include "engine/criteria/carbon_trust.hpp"
#include "engine/criteria/contact_states.hpp"
#include "engine/criteria/signal_statistics.hpp"
#include "engine/criteria/slip_events.hpp"
#include "engine/criteria/window_checks.hpp"
#include "engine/criteria/zero_crossing.hpp"

namespace ctvsim::engine::criteria {

namespace {

// Throws unless every signal has the time axis' length and finite values.
void require_signals(const CriteriaSignals& s) {
  require_time_axis(s.t_s);
  const std::size_t n = s.t_s.size();
  require_signal("eta_f_m", s.eta_f_m, n);
  require_signal("z_contact_W_m", s.z_contact_W_m, n);
  require_contact_states(s.contact_state, n);
  require_signal("normal_N", s.normal_N, n);
  require_signal("roll_deg", s.roll_deg, n);
  require_signal("heave_m", s.heave_m, n);
  require_signal("pitch_deg", s.pitch_deg, n);
  require_signal("F_y_hydro_N", s.F_y_hydro_N, n);
  require_signal("sway_reaction_N", s.sway_reaction_N, n);
  require_signal("yaw_reaction_N_m", s.yaw_reaction_N_m, n);
}

}  // namespace

RunCriteria compute_run_criteria(const CriteriaSignals& s, const CriteriaParameters& parameters) {
  require_signals(s);
  if (!(parameters.slip_threshold_m > 0.0)) {
    throw std::invalid_argument("criteria: slip_threshold_m must be > 0 m");
  }
  if (!(parameters.bollard_pull_N > 0.0)) {
    throw std::invalid_argument("criteria: bollard_pull_N must be > 0 N");
  }
  RunCriteria c;
  const std::vector<double> crossings = zero_upcrossing_times_s(s.t_s, s.eta_f_m);
  c.waves = zero_upcrossing_wave_count(crossings);
  const double wave_denominator = static_cast<double>(std::max(c.waves, 1));

  const std::vector<SlipEvent> events =
      find_slip_events(s.t_s, s.z_contact_W_m, s.contact_state, parameters.slip_min_stick_s);
  c.slip_events = static_cast<int>(events.size());
  for (const SlipEvent& e : events) {
    if (e.size_m > parameters.slip_threshold_m) {
      ++c.slips_over_threshold;
    }
    c.total_slid_m += e.path_length_m;
    c.max_slip_m = std::max(c.max_slip_m, e.size_m);
  }
  c.max_excursion_m = c.max_slip_m;
  c.friction = c.slips_over_threshold / wave_denominator;
  c.friction_carbon_trust =
      waves_with_contact_motion_over(s.t_s, s.z_contact_W_m, crossings, parameters.slip_threshold_m) /
      wave_denominator;

  c.roll_rms_deg = time_rms_about(s.t_s, s.roll_deg, s.roll_eq_deg);
  c.lateral = time_rms_about(s.t_s, s.F_y_hydro_N, 0.0) / parameters.bollard_pull_N;
  c.stick_fraction = stick_fraction(s.t_s, s.contact_state);
  c.contact_losses = contact_loss_count(s.contact_state);
  c.mean_normal_N = time_mean(s.t_s, s.normal_N);
  c.max_normal_N = max_sample(s.normal_N);
  c.heave_rms_m = time_rms_about(s.t_s, s.heave_m, s.heave_eq_m);
  c.pitch_rms_deg = time_rms_about(s.t_s, s.pitch_deg, s.pitch_eq_deg);
  c.sway_reaction_rms_N = time_rms_about(s.t_s, s.sway_reaction_N, 0.0);
  c.yaw_reaction_rms_N_m = time_rms_about(s.t_s, s.yaw_reaction_N_m, 0.0);
  return c;
}

}  // namespace ctvsim::engine::criteria
