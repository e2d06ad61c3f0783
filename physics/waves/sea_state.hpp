#pragma once
// The resolved sea-state input of one case and the discretisation settings (campaign `sea_states`
// entry, heading and `waves` block, docs/campaign.md), in SI units with the unit in each name.

#include <limits>

namespace ctvsim::waves {

// Which description of the sea a SeaState carries.
enum class SeaStateKind {
  irregular,  // JONSWAP spectrum (hs_m, tp_s, gamma) with cos-2s spreading (spreading_s)
  regular,    // one regular wave (height_m, period_s) from the mean heading
};

// One sea state as the campaign resolves it, plus the mean wave heading of the case.
struct SeaState {
  SeaStateKind kind = SeaStateKind::irregular;
  double hs_m = 0.0;        // significant wave height Hs = 4 sqrt(m0) (m), irregular only
  double tp_s = 0.0;        // spectral peak period Tp (s), irregular only
  double gamma = 3.3;       // JONSWAP peak enhancement factor (-), 1 = Pierson-Moskowitz
  double spreading_s = std::numeric_limits<double>::infinity();  // cos-2s exponent (-), infinity = long-crested
  double height_m = 0.0;    // regular wave height, crest to trough (m), regular only
  double period_s = 0.0;    // regular wave period (s), regular only
  double heading_deg = 0.0;  // mean coming-from heading relative to the bow (deg), 0 = head seas
};

// Most directions a short-crested sea is discretised on (one per degree of the whole circle).
inline constexpr int kMaxDirections = 361;

// How a sea state is turned into components (campaign `waves` block).
struct WaveSettings {
  double energy_cut = 1e-4;       // fraction of m0 (and of the spreading) left out of the bands (-)
  int n_directions = 21;          // directions on the direction band (odd, so the mean is one of them)
  bool random_amplitudes = false;  // Rayleigh-distributed amplitudes instead of deterministic ones
  // Highest component frequency (rad/s): the band is cut there and the spectrum's energy above the
  // cut is left out, not redistributed (e.g. the hydrodynamic database's highest frequency).
  double omega_max_rad_s = std::numeric_limits<double>::infinity();
};

// True when the sea state has one direction (regular, or spreading_s infinite).
bool is_long_crested(const SeaState& sea_state);

// Checks every field the kind uses, naming the field, value and allowed range.
// @throws std::invalid_argument on the first invalid field.
void validate(const SeaState& sea_state);

// Whether N is an allowed number of directions: odd (the mean direction is one of them) and in
// [1, kMaxDirections].
bool is_valid_direction_count(int n);

// Checks energy_cut in [kMinEnergyCut, kMaxEnergyCut] and n_directions (is_valid_direction_count).
// @throws std::invalid_argument on the first invalid field.
void validate(const WaveSettings& settings);

}  // namespace ctvsim::waves
