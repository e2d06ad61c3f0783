// The signals of docs/design/PHYSICS.md section 5 over a run's analysed window, in buffers sized
// once.
#pragma once

#include <vector>

#include "engine/run_result.hpp"
#include "engine/simulation.hpp"

namespace ctvsim::engine {

// One value per step of the analysed window (SI, W frame; angles in degrees as the criteria use them).
struct RunSignals {
  std::vector<double> t_s;                                       // sample times, s
  std::vector<double> eta_f_m;                                   // incident elevation at the fender's mean position
  std::vector<double> z_contact_W_m;                             // fender axis centre height: the contact point's z
  std::vector<int> contact_state;                                // 0 separated, 1 stick, 2 slip
  std::vector<double> normal_N;                                  // total fender normal force
  std::vector<double> friction_N;                                // total vertical friction on the vessel (up +)
  std::vector<double> surge_m;                                   // displacement of O from the hydrostatic pose
  std::vector<double> heave_m;                                   // heave of O from the hydrostatic pose
  std::vector<double> roll_deg;                                  // roll angle
  std::vector<double> pitch_deg;                                 // pitch angle (bow down +)
  std::vector<double> F_y_hydro_N;                               // sway: excitation + radiation + drift + viscous
  std::vector<double> sway_reaction_N;                           // sway lock reaction on the vessel
  std::vector<double> yaw_reaction_N_m;                          // yaw lock reaction on the vessel

  // Buffers for SAMPLES values each (allocated here, never again).
  explicit RunSignals(long samples);
  // Empties every buffer for a new run of SAMPLES values, keeping the memory already allocated.
  void reset(long samples);
  // Appends the simulation's current state (after a step).
  void record(const Simulation& simulation);
  // Every STRIDE-th sample as the result's time series.
  [[nodiscard]] TimeSeries decimated(long stride, double thrust_N) const;
};

}  // namespace ctvsim::engine
