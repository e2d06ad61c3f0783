// The memory one case (sea state x heading) of a campaign needs at its peak, estimated from its
// largest arrays, and the most a case may need. The cases of a campaign run side by side, one per
// worker thread, so the bound is per case.
#pragma once

#include <cstddef>

#include "scheduler/campaign.hpp"

namespace ctvsim::campaign {

// Most memory one case may need, bytes. Far below what hydro::kMaxRetardationSamples samples of the
// six-DOF kernels take, so a case within it is also within the retardation functions' own bound.
inline constexpr double kMaxCaseMemoryBytes = 2e9;

// The largest arrays of one case, bytes.
struct CaseMemory {
  double radiation_samples = 0.0;      // samples of each retardation function (hydro::retardation_samples)
  double record_samples = 0.0;         // samples of one run's wave record, (ramp_s + duration_s) / dt_s + 1
  double radiation_bytes = 0.0;        // retardation kernels and their cosine weights (hydro::retardation_memory_bytes)
  double wave_record_bytes = 0.0;      // one run's wave series (samples x engine::kWaveSignals) and FFT buffers
  double wave_components_bytes = 0.0;  // transfer, drift and amplitude coefficients of every wave component

  // The sum of the three.
  double total_bytes() const;
};

// The memory the case of SEA needs in campaign C (its simulation, waves and vessel), whose vessel
// database has N_FREQUENCIES radiation frequencies; C's simulation and waves sections and SEA must be
// valid. Computed in double: finite for any valid input, however large.
CaseMemory case_memory(const scheduler::Campaign& c, const engine::SeaStateSpec& sea, std::size_t n_frequencies);

}  // namespace ctvsim::campaign
