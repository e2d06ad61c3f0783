#include "physics/bem/green_dispersion.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "physics/waves/dispersion.hpp"

namespace ctvsim::bem {

double propagating_wavenumber(double wavenumber_K_1_m, double depth_m) {
  if (!std::isfinite(wavenumber_K_1_m) || wavenumber_K_1_m <= 0.0 || !std::isfinite(depth_m) || depth_m <= 0.0) {
    throw std::invalid_argument("propagating_wavenumber: need finite K > 0 and depth > 0, got K = " +
                                std::to_string(wavenumber_K_1_m) + " 1/m, h = " + std::to_string(depth_m) + " m");
  }
  // K = omega^2/g: the dispersion relation of omega = sqrt(K g) in water of depth h.
  const waves::Water water{.depth_m = depth_m};
  return waves::wavenumber_rad_m(std::sqrt(wavenumber_K_1_m * water.gravity_m_s2), water);
}

std::vector<double> evanescent_wavenumbers(double wavenumber_K_1_m, double depth_m, int count) {
  if (!std::isfinite(wavenumber_K_1_m) || wavenumber_K_1_m < 0.0 || !std::isfinite(depth_m) || depth_m <= 0.0 ||
      count < 0) {
    throw std::invalid_argument("evanescent_wavenumbers: need K >= 0, depth > 0, count >= 0, got K = " +
                                std::to_string(wavenumber_K_1_m) + " 1/m, h = " + std::to_string(depth_m) +
                                " m, count = " + std::to_string(count));
  }
  const double kappa = wavenumber_K_1_m * depth_m;
  std::vector<double> roots;
  roots.reserve(static_cast<std::size_t>(count));
  for (int n = 1; n <= count; ++n) {
    // With x = n pi - y, y in (0, pi/2): (n pi - y) tan y = kappa, increasing in y: bisection.
    const double n_pi = n * std::numbers::pi;
    double lo = 0.0;
    double hi = 0.5 * std::numbers::pi;
    for (int iteration = 0; iteration < 200 && hi - lo > 1e-16; ++iteration) {
      const double y = 0.5 * (lo + hi);
      if ((n_pi - y) * std::tan(y) > kappa) {
        hi = y;
      } else {
        lo = y;
      }
    }
    roots.push_back((n_pi - 0.5 * (lo + hi)) / depth_m);
  }
  return roots;
}

}  // namespace ctvsim::bem
