// Memory estimate of one case from the sizes of its radiation kernels, wave record and wave components.
#include "tools/campaign/case_memory.hpp"

#include <cmath>
#include <complex>
#include <numbers>

#include "engine/wave_signals.hpp"
#include "physics/hydro/retardation.hpp"
#include "physics/waves/band.hpp"
#include "physics/waves/spectrum.hpp"

namespace ctvsim::campaign {

namespace {

constexpr double kRealBytes = sizeof(double);
constexpr double kComplexBytes = sizeof(std::complex<double>);
static_assert(static_cast<double>(hydro::kMaxRetardationSamples) * engine::kDofCount * engine::kDofCount * kRealBytes >
                  kMaxCaseMemoryBytes,
              "a case within kMaxCaseMemoryBytes must stay within hydro::kMaxRetardationSamples");

// Samples of one run's record: (ramp + duration) / dt + 1, in double (no overflow).
double record_samples(const engine::SimulationSpec& simulation) {
  return std::ceil((simulation.ramp_s + simulation.duration_s) / simulation.dt_s) + 1.0;
}

// Wave components of SEA: frequencies of its band on the record's harmonics times directions.
double component_count(const scheduler::Campaign& c, const engine::SeaStateSpec& sea) {
  if (sea.regular) return 1.0;
  const waves::JonswapSpectrum spectrum(sea.hs_m, sea.tp_s, sea.gamma);
  const waves::FrequencyBand band = waves::frequency_band(spectrum, c.waves.energy_cut);
  const double d_omega_rad_s = 2.0 * std::numbers::pi / (c.simulation.ramp_s + c.simulation.duration_s);
  const double frequencies = std::floor((band.omega_hi_rad_s - band.omega_lo_rad_s) / d_omega_rad_s) + 1.0;
  const double directions = std::isinf(sea.spreading_s) ? 1.0 : static_cast<double>(c.waves.directions);
  return frequencies * directions;
}

}  // namespace

double CaseMemory::total_bytes() const { return radiation_bytes + wave_record_bytes + wave_components_bytes; }

CaseMemory case_memory(const scheduler::Campaign& c, const engine::SeaStateSpec& sea, std::size_t n_frequencies) {
  CaseMemory memory;
  hydro::RetardationOptions options;
  options.dt_s = c.simulation.dt_s;
  options.memory_s = c.simulation.memory_s;
  memory.radiation_samples = hydro::retardation_samples(options);
  memory.radiation_bytes = hydro::retardation_memory_bytes(options, engine::kDofCount, n_frequencies);
  memory.record_samples = record_samples(c.simulation);
  // The series, one FFT period of real samples and its half spectrum of complex bins.
  memory.wave_record_bytes = memory.record_samples * (engine::kWaveSignals * kRealBytes + 2.0 * kRealBytes);
  // Per component: the transfers of every signal, the incident amplitude scratch, the drift
  // coefficients of the six DOFs and the amplitude.
  const double component_bytes = (engine::kWaveSignals + 1) * kComplexBytes + (engine::kDofCount + 1) * kRealBytes;
  memory.wave_components_bytes = component_count(c, sea) * component_bytes;
  return memory;
}

}  // namespace ctvsim::campaign
