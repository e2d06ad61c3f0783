#pragma once
// Frequency and direction bands from an energy fraction (the paper's 0.01 % rule,
// docs/design/PHYSICS.md section 2): never from absolute thresholds with units.

#include "physics/waves/spectrum.hpp"
#include "physics/waves/spreading.hpp"

namespace ctvsim::waves {

// Frequency interval of a spectrum that leaves energy_cut / 2 of m0 below and energy_cut / 2 above.
struct FrequencyBand {
  double omega_lo_rad_s;  // lower edge (rad/s)
  double omega_hi_rad_s;  // upper edge (rad/s)
};

// Smallest energy cut: below it the band's upper edge, where 1 - energy_cut / 2 of m0 lies, is no
// longer distinguishable from 1 in double precision (the band is unbounded at 0).
inline constexpr double kMinEnergyCut = 1e-10;
// Largest energy cut: a tenth of m0 left out of the band.
inline constexpr double kMaxEnergyCut = 0.1;

// Throws std::invalid_argument unless energy_cut is in [kMinEnergyCut, kMaxEnergyCut].
void check_energy_cut(double energy_cut);

// Band of `spectrum` keeping 1 - energy_cut of m0, the cut split evenly between the tails.
// @throws std::invalid_argument if energy_cut is outside [kMinEnergyCut, kMaxEnergyCut].
FrequencyBand frequency_band(const JonswapSpectrum& spectrum, double energy_cut);

// Half-width (rad) about the mean direction keeping 1 - energy_cut of the spreading (cut split between sides).
// @throws std::invalid_argument if energy_cut is outside [kMinEnergyCut, kMaxEnergyCut].
double direction_half_width_rad(const CosineSpreading& spreading, double energy_cut);

}  // namespace ctvsim::waves
