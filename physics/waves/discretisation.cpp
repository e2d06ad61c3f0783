#include "physics/waves/discretisation.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "physics/waves/band.hpp"
#include "physics/waves/heading.hpp"
#include "physics/waves/spectrum.hpp"
#include "physics/waves/spreading.hpp"

namespace ctvsim::waves {

namespace {

// Discretisation of one regular wave: a = H / 2, on the FFT grid when T_fft is a multiple of the period.
WaveDiscretisation discretise_regular(const SeaState& sea_state, const Water& water, const RecordGrid& grid) {
  WaveDiscretisation d;
  const double omega = 2.0 * std::numbers::pi / sea_state.period_s;
  if (omega >= grid.nyquist_rad_s()) {
    throw std::invalid_argument("regular wave period_s = " + std::to_string(sea_state.period_s) +
                                " s is not resolved by dt_s = " + std::to_string(grid.dt_s) + " s");
  }
  d.omega_rad_s = Eigen::VectorXd::Constant(1, omega);
  d.k_rad_m = Eigen::VectorXd::Constant(1, wavenumber_rad_m(omega, water));
  d.beta_rad = Eigen::VectorXd::Constant(1, propagation_angle_rad(sea_state.heading_deg));
  d.amplitude_m = Eigen::MatrixXd::Constant(1, 1, 0.5 * sea_state.height_m);
  d.grid = grid;
  const double harmonic = omega / grid.d_omega_rad_s();
  const double nearest = std::round(harmonic);
  if (nearest >= 1.0 && std::abs(harmonic - nearest) <= 1e-9 * nearest) {
    d.first_harmonic = static_cast<std::int64_t>(nearest);
    d.omega_rad_s(0) = nearest * grid.d_omega_rad_s();
  }
  d.regular = true;
  d.report.n_frequencies = 1;
  d.report.n_directions = 1;
  return d;
}

}  // namespace

BandHarmonics band_harmonics(const JonswapSpectrum& spectrum, const WaveSettings& settings, const RecordGrid& grid) {
  const FrequencyBand band = frequency_band(spectrum, settings.energy_cut);
  const double d_omega = grid.d_omega_rad_s();
  BandHarmonics h;
  h.first = std::max<std::int64_t>(1, std::llround(band.omega_lo_rad_s / d_omega));
  h.last = std::max<std::int64_t>(h.first, std::llround(band.omega_hi_rad_s / d_omega));
  if (static_cast<double>(h.last) * d_omega > settings.omega_max_rad_s) {
    h.capped = true;
    h.last = static_cast<std::int64_t>(std::floor(settings.omega_max_rad_s / d_omega));
    if (h.last < h.first) {
      throw std::invalid_argument("the frequency cap " + std::to_string(settings.omega_max_rad_s) +
                                  " rad/s lies below the wave band's lower edge (" +
                                  std::to_string(static_cast<double>(h.first) * d_omega) + " rad/s)");
    }
  }
  return h;
}

WaveDiscretisation discretise(const SeaState& sea_state, const WaveSettings& settings, const Water& water,
                              const RecordGrid& grid) {
  validate(sea_state);
  validate(settings);
  if (sea_state.kind == SeaStateKind::regular) {
    return discretise_regular(sea_state, water, grid);
  }
  const JonswapSpectrum spectrum(sea_state.hs_m, sea_state.tp_s, sea_state.gamma);
  const BandHarmonics harmonics = band_harmonics(spectrum, settings, grid);
  const double d_omega = grid.d_omega_rad_s();
  const std::int64_t m_lo = harmonics.first;
  const std::int64_t m_hi = harmonics.last;
  if (static_cast<double>(m_hi) + 0.5 >= 0.5 * static_cast<double>(grid.fft_length)) {
    throw std::invalid_argument("wave band up to " + std::to_string(static_cast<double>(m_hi) * d_omega) +
                                " rad/s reaches the Nyquist frequency of dt_s = " + std::to_string(grid.dt_s) +
                                " s; reduce dt_s");
  }
  const Eigen::Index n_freq = m_hi - m_lo + 1;

  WaveDiscretisation d;
  d.grid = grid;
  d.first_harmonic = m_lo;
  d.random_amplitudes = settings.random_amplitudes;
  d.omega_rad_s.resize(n_freq);
  d.k_rad_m.resize(n_freq);
  Eigen::VectorXd energy_m2(n_freq);  // S(w_i) dw before normalisation
  for (Eigen::Index i = 0; i < n_freq; ++i) {
    const double omega = static_cast<double>(m_lo + i) * d_omega;
    d.omega_rad_s(i) = omega;
    d.k_rad_m(i) = wavenumber_rad_m(omega, water);
    energy_m2(i) = spectrum.density_m2_s(omega) * d_omega;
  }
  d.report.frequency_cut_below = spectrum.energy_fraction_below((static_cast<double>(m_lo) - 0.5) * d_omega);
  d.report.frequency_cut_above = spectrum.energy_fraction_above((static_cast<double>(m_hi) + 0.5) * d_omega);
  // The energy cut is spread over the components (they carry m0); a frequency cap's share is left out.
  const double kept_m2 = spectrum.m0_m2() * (harmonics.capped ? 1.0 - d.report.frequency_cut_above : 1.0);
  d.report.frequency_normalisation = kept_m2 / energy_m2.sum();
  d.report.spectrum_normalisation = spectrum.normalisation();
  d.report.d_omega_rad_s = d_omega;
  energy_m2 *= d.report.frequency_normalisation;

  const double beta_mean = propagation_angle_rad(sea_state.heading_deg);
  Eigen::VectorXd weight;  // D(theta_j) d_theta after normalisation, sums to 1
  if (is_long_crested(sea_state)) {
    d.beta_rad = Eigen::VectorXd::Constant(1, beta_mean);
    weight = Eigen::VectorXd::Ones(1);
  } else {
    const CosineSpreading spreading(sea_state.spreading_s);
    const double half_width = direction_half_width_rad(spreading, settings.energy_cut);
    const int n_dir = settings.n_directions;
    const double d_theta = 2.0 * half_width / n_dir;
    d.beta_rad.resize(n_dir);
    weight.resize(n_dir);
    for (int j = 0; j < n_dir; ++j) {
      const double theta = -half_width + (j + 0.5) * d_theta;
      d.beta_rad(j) = beta_mean + theta;
      weight(j) = spreading.density_per_rad(theta) * d_theta;
    }
    d.report.direction_cut = 1.0 - spreading.fraction_within(half_width);
    d.report.direction_normalisation = 1.0 / weight.sum();
    d.report.d_theta_rad = d_theta;
    weight *= d.report.direction_normalisation;
  }
  d.amplitude_m = (2.0 * energy_m2 * weight.transpose()).cwiseSqrt();
  d.report.n_frequencies = n_freq;
  d.report.n_directions = d.beta_rad.size();
  return d;
}

}  // namespace ctvsim::waves
