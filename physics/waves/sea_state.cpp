#include "physics/waves/sea_state.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "physics/waves/band.hpp"
#include "physics/waves/spreading.hpp"

namespace ctvsim::waves {

namespace {

// Throws unless value is finite and strictly positive.
void check_positive(const char* name, double value) {
  if (!(value > 0.0) || !std::isfinite(value)) {
    throw std::invalid_argument(std::string("sea state ") + name + " must be finite and > 0, got " +
                                std::to_string(value));
  }
}

}  // namespace

bool is_long_crested(const SeaState& sea_state) {
  return sea_state.kind == SeaStateKind::regular || std::isinf(sea_state.spreading_s);
}

void validate(const SeaState& sea_state) {
  if (!std::isfinite(sea_state.heading_deg)) {
    throw std::invalid_argument("sea state heading_deg must be finite, got " +
                                std::to_string(sea_state.heading_deg));
  }
  if (sea_state.kind == SeaStateKind::regular) {
    check_positive("height_m", sea_state.height_m);
    check_positive("period_s", sea_state.period_s);
    return;
  }
  check_positive("hs_m", sea_state.hs_m);
  check_positive("tp_s", sea_state.tp_s);
  if (!(sea_state.gamma >= 1.0 && sea_state.gamma <= 20.0)) {
    throw std::invalid_argument("sea state gamma = " + std::to_string(sea_state.gamma) +
                                " is outside [1, 20]");
  }
  if (!(sea_state.spreading_s > 0.0 && (sea_state.spreading_s <= CosineSpreading::kMaxSpreadingS ||
                                        std::isinf(sea_state.spreading_s)))) {
    throw std::invalid_argument("sea state spreading_s = " + std::to_string(sea_state.spreading_s) +
                                " is outside (0, " + std::to_string(CosineSpreading::kMaxSpreadingS) +
                                "] (or infinity for long-crested)");
  }
}

bool is_valid_direction_count(int n) { return n >= 1 && n <= kMaxDirections && n % 2 == 1; }

void validate(const WaveSettings& settings) {
  check_energy_cut(settings.energy_cut);
  if (!is_valid_direction_count(settings.n_directions)) {
    throw std::invalid_argument("waves n_directions = " + std::to_string(settings.n_directions) +
                                " must be odd and in [1, " + std::to_string(kMaxDirections) + "]");
  }
}

}  // namespace ctvsim::waves
