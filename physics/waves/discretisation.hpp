#pragma once
// From a sea state to deterministic wave components on a regular grid (docs/design/PHYSICS.md
// section 2), once per case; realise() (realisation.hpp) then draws one run's phases and optional
// Rayleigh amplitudes.
//
// Frequencies: harmonics w_m = m dw of the record's FFT period (dw = 2 pi / T_fft <= 2 pi / T_record),
// from the cell holding the band's lower edge to the cell holding its upper edge; each w_m stands for
// the cell [w_m - dw/2, w_m + dw/2]. Directions: n_dir cell centres b_j = b_mean + theta_j across the
// direction band [-theta_c, theta_c], d_theta = 2 theta_c / n_dir. Amplitudes
// a_ij = sqrt(2 f_w S(w_i) dw * f_theta D(theta_j) d_theta), where f_w makes sum_i f_w S(w_i) dw = Hs^2/16
// and f_theta makes sum_j f_theta D(theta_j) d_theta = 1, so the discretised m0 is exactly Hs^2/16.
// A frequency cap (WaveSettings::omega_max_rad_s) below the band's upper edge ends the components at
// the cap; the energy above it is left out (m0 becomes Hs^2/16 less that share, frequency_cut_above).

#include <Eigen/Core>
#include <cstdint>
#include <optional>

#include "physics/waves/dispersion.hpp"
#include "physics/waves/record_grid.hpp"
#include "physics/waves/sea_state.hpp"
#include "physics/waves/spectrum.hpp"

namespace ctvsim::waves {

// What the discretisation left out or rescaled, for the run record.
struct WaveDiscardReport {
  double frequency_cut_below = 0.0;   // fraction of the continuous m0 below the first frequency cell (-)
  double frequency_cut_above = 0.0;   // fraction of the continuous m0 above the last frequency cell (-)
  double direction_cut = 0.0;         // fraction of the spreading outside the direction cells (-)
  double frequency_normalisation = 1.0;  // f_w applied to S(w_i) dw so the discretised m0 = Hs^2/16
                                         // (less the frequency cap's share, when capped) (-)
  double direction_normalisation = 1.0;  // f_theta applied to D(theta_j) d_theta so the weights sum to 1 (-)
  double spectrum_normalisation = 1.0;   // A_gamma of the continuous JONSWAP spectrum (-)
  double d_omega_rad_s = 0.0;         // frequency spacing (rad/s), 0 for a regular wave
  double d_theta_rad = 0.0;           // direction spacing (rad), 0 when long-crested
  std::int64_t n_frequencies = 0;     // number of frequencies
  std::int64_t n_directions = 0;      // number of directions
};

// Deterministic components of one case (no phases yet).
struct WaveDiscretisation {
  Eigen::VectorXd omega_rad_s;  // w_i (rad/s), n_freq
  Eigen::VectorXd k_rad_m;      // k_i (rad/m), n_freq
  Eigen::VectorXd beta_rad;     // b_j, propagation directions in W (rad), n_dir
  Eigen::MatrixXd amplitude_m;  // deterministic a_ij (m), n_freq x n_dir
  RecordGrid grid;              // record grid the frequencies sit on
  std::optional<std::int64_t> first_harmonic;  // as in WaveComponents
  bool random_amplitudes = false;  // realise() draws Rayleigh amplitudes around amplitude_m
  bool regular = false;            // one regular wave: phase 0, no random draws
  WaveDiscardReport report;        // what was cut and rescaled
};

// The harmonics m dw of a record grid that an irregular sea's frequency band occupies.
struct BandHarmonics {
  std::int64_t first = 1;  // the cell holding the band's lower edge (at least 1)
  std::int64_t last = 1;   // the cell holding its upper edge, at most omega_max_rad_s / dw
  bool capped = false;     // the upper edge lay above WaveSettings::omega_max_rad_s
};

// Returns the harmonics of SPECTRUM's band (energy cut and frequency cap of SETTINGS) on GRID.
// @throws std::invalid_argument when the cap lies below the band's first harmonic.
BandHarmonics band_harmonics(const JonswapSpectrum& spectrum, const WaveSettings& settings, const RecordGrid& grid);

// Discretises `sea_state` on `grid` for water `water`, as `settings` say.
// @throws std::invalid_argument on invalid input, or if the band reaches the grid's Nyquist frequency.
WaveDiscretisation discretise(const SeaState& sea_state, const WaveSettings& settings, const Water& water,
                              const RecordGrid& grid);

}  // namespace ctvsim::waves
