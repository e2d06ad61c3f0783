#include "physics/waves/elevation_phase.hpp"

#include <cmath>

namespace ctvsim::waves {

std::complex<double> elevation_phase(double k_rad_m, double beta_rad, double x_m, double y_m) {
  return std::polar(1.0, -k_rad_m * (x_m * std::cos(beta_rad) + y_m * std::sin(beta_rad)));
}

}  // namespace ctvsim::waves
