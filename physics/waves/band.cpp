#include "physics/waves/band.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace ctvsim::waves {

void check_energy_cut(double energy_cut) {
  if (!(energy_cut >= kMinEnergyCut && energy_cut <= kMaxEnergyCut)) {
    std::ostringstream message;
    message << "energy_cut = " << energy_cut << " is outside [" << kMinEnergyCut << ", " << kMaxEnergyCut << "]";
    throw std::invalid_argument(message.str());
  }
}

FrequencyBand frequency_band(const JonswapSpectrum& spectrum, double energy_cut) {
  check_energy_cut(energy_cut);
  return FrequencyBand{spectrum.omega_at_energy_fraction(0.5 * energy_cut),
                       spectrum.omega_at_energy_fraction(1.0 - 0.5 * energy_cut)};
}

double direction_half_width_rad(const CosineSpreading& spreading, double energy_cut) {
  check_energy_cut(energy_cut);
  return spreading.half_width_for_fraction(1.0 - energy_cut);
}

}  // namespace ctvsim::waves
