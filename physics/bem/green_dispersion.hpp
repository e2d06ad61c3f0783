// Linear water-wave dispersion in finite depth: the propagating root and the evanescent roots.
#pragma once

#include <vector>

namespace ctvsim::bem {

// k0 (1/m) with k0 tanh(k0 h) = K for K = omega^2/g > 0 (1/m) and depth h > 0 (m), by
// waves::wavenumber_rad_m (relative residual <= 1e-13).
// @throws std::invalid_argument unless K and h are finite and > 0.
double propagating_wavenumber(double wavenumber_K_1_m, double depth_m);

// The first count roots k_n (1/m) of k tan(k h) = -K, k_n in ((n - 1/2) pi/h, n pi/h), n = 1..count
// (for K = 0: k_n = n pi/h).
// @throws std::invalid_argument unless K >= 0, h > 0 and count >= 0.
std::vector<double> evanescent_wavenumbers(double wavenumber_K_1_m, double depth_m, int count);

}  // namespace ctvsim::bem
