// The per-run criteria of docs/design/PHYSICS.md section 5 from the signals recorded over the
// analysed window.
#pragma once

#include <span>

#include "engine/run_result.hpp"

namespace ctvsim::engine::criteria {

// The recorded signals of one run over the analysed window (ramp already excluded), one value per
// sample, all of the same length as t_s; SI, world frame W unless stated.
struct CriteriaSignals {
  std::span<const double> t_s;                 // sample times, strictly increasing
  std::span<const double> eta_f_m;             // incident elevation at the fender's mean position
  std::span<const double> z_contact_W_m;       // vertical position of the contact point
  std::span<const int> contact_state;          // 0 separated, 1 stick, 2 slip
  std::span<const double> normal_N;            // fender normal force (>= 0)
  std::span<const double> roll_deg;            // roll angle
  std::span<const double> heave_m;             // heave displacement of the reference point
  std::span<const double> pitch_deg;           // pitch angle
  std::span<const double> F_y_hydro_N;         // sway hydrodynamic load: excitation + radiation + drift + viscous
  std::span<const double> sway_reaction_N;     // reaction of the sway lock
  std::span<const double> yaw_reaction_N_m;    // reaction of the yaw lock
  double roll_eq_deg = 0.0;                    // static-equilibrium roll the roll RMS is taken about
  double heave_eq_m = 0.0;                     // static-equilibrium heave the heave RMS is taken about
  double pitch_eq_deg = 0.0;                   // static-equilibrium pitch (trim) the pitch RMS is taken about
};

// Parameters of the criteria (CriteriaSpec and PropulsionSpec values).
struct CriteriaParameters {
  double slip_threshold_m = 0.3;               // a slip counts for Gamma_f when its size exceeds this
  double slip_min_stick_s = 0.1;               // a stop this long (or longer) ends a slip event (>= 0)
  double bollard_pull_N = 0.0;                 // full bollard pull BP, the denominator of Gamma_l (> 0)
};

// Every field of RunCriteria except energy_cut_frequency and energy_cut_direction (the engine
// knows the band, these functions do not), from the window's signals:
// - waves: complete zero up-crossing waves of eta_f;
// - friction (Gamma_f): slip events (continuous slides, ended only by a stop of at least
//   slip_min_stick_s; find_slip_events) whose size, the largest excursion from where the slide
//   started, exceeds the threshold / max(waves, 1) (a window shorter than a wave counts as one wave
//   so its slips are not hidden and the value stays finite);
// - friction_carbon_trust: waves whose contact-point range exceeds the threshold / max(waves, 1);
// - roll_rms_deg (Gamma_r): time RMS of roll - roll_eq; lateral (Gamma_l): time RMS of F_y hydro / BP;
// - total_slid_m: distance travelled by z_c during slip events; max_slip_m: largest event size;
//   max_excursion_m: the same value, since an event's size is its largest excursion (kept for the
//   results database's column); stick_fraction: of the window's duration; contact_losses: separated
//   intervals; mean_normal_N (time mean), max_normal_N; RMS heave/pitch about equilibrium; lock
//   reaction RMS about zero. Time averages use the trapezoidal rule.
// Throws std::invalid_argument when a signal's length differs from t_s, a value is not finite,
// t_s does not increase strictly, a state is not 0/1/2, slip_threshold_m or bollard_pull_N is not
// positive, or slip_min_stick_s is not a finite number >= 0.
RunCriteria compute_run_criteria(const CriteriaSignals& signals, const CriteriaParameters& parameters);

}  // namespace ctvsim::engine::criteria
