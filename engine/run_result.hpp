// What one run produces: its identity, criteria, per-run figures and optional time series.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace ctvsim::engine {

// The identity of one job; its waves depend on nothing else (not threads, shards or order).
struct JobKey {
  std::uint64_t campaign_seed = 0;
  int sea_state_index = 0;                                       // 0-based index into the campaign's sea states
  int heading_index = 0;                                         // 0-based index into the campaign's headings
  double heading_deg = 0.0;                                      // coming-from, relative to the bow
  std::uint64_t run_seed = 0;                                    // 0 .. runs_per_case - 1 in campaigns
};

// Per-run criteria (docs/design/PHYSICS.md section 5) over the analysed window (ramp excluded).
struct RunCriteria {
  double friction = 0.0;                                         // Gamma_f: slips > threshold per wave (fraction)
  double friction_carbon_trust = 0.0;                            // fraction of waves with contact motion > threshold
  double roll_rms_deg = 0.0;                                     // Gamma_r
  double lateral = 0.0;                                          // Gamma_l: RMS(F_y hydro) / bollard pull (fraction)
  int waves = 0;                                                 // zero up-crossing waves of eta_f
  int slip_events = 0;
  int slips_over_threshold = 0;
  double total_slid_m = 0.0;
  double max_slip_m = 0.0;                                       // largest event size: max |z_c - z_c(start)|
  double max_excursion_m = 0.0;                                  // equals max_slip_m (kept as a database column)
  double stick_fraction = 0.0;                                   // of the analysed time
  int contact_losses = 0;
  double mean_normal_N = 0.0;
  double max_normal_N = 0.0;
  double heave_rms_m = 0.0;
  double pitch_rms_deg = 0.0;
  double sway_reaction_rms_N = 0.0;                              // lateral lock reaction
  double yaw_reaction_rms_N_m = 0.0;
  double energy_cut_frequency = 0.0;                             // fraction of m0 discarded by the band
  double energy_cut_direction = 0.0;                             // fraction of the spreading discarded
  double coulomb_slide_breach = 0.0;                             // max over every sliding step of the run of
                                                                 // ||F_t| / (mu_d N) - 1| at the fender
  double coulomb_stick_breach = 0.0;                             // max over every stuck step of
                                                                 // max(0, |F_t| / (mu_s N) - 1)
};

// Sampled signals of one run, one value per recorded step (SI, world frame W).
struct TimeSeries {
  std::vector<double> t_s;
  std::vector<double> eta_f_m;                                   // incident elevation at the fender's mean position
  std::vector<double> z_contact_W_m;                             // vertical position of the contact point
  std::vector<int> contact_state;                                // 0 separated, 1 stick, 2 slip
  std::vector<double> normal_N;
  std::vector<double> friction_N;
  std::vector<double> surge_m;
  std::vector<double> heave_m;
  std::vector<double> roll_deg;
  std::vector<double> pitch_deg;
  std::vector<double> F_y_hydro_N;
  std::vector<double> thrust_N;
};

// Outcome of one run.
enum class RunStatus { ok, failed };

// One finished job.
struct RunResult {
  JobKey key;
  RunStatus status = RunStatus::ok;
  std::string failure_reason;                                    // empty when ok
  double failure_time_s = 0.0;                                   // simulated time of the failure
  RunCriteria criteria;
  double wall_time_s = 0.0;
  std::optional<TimeSeries> series;                              // when the campaign keeps time series
};

}  // namespace ctvsim::engine
