#pragma once
// Phase of the incident elevation at a horizontal point (WAMIT convention, time factor e^{+i w t}):
// a plane wave of wavenumber k and propagation heading beta (0 = toward +x, anticlockwise) has the
// complex elevation exp(-i k (x cos beta + y sin beta)) at (x, y) per unit elevation at the origin.
// Multiplying a transfer coefficient referred to the origin's elevation by its conjugate refers it
// to the elevation at (x, y); multiplying one referred to (x, y) by it refers it back to the origin.

#include <complex>

namespace ctvsim::waves {

// exp(-i K_RAD_M (X_M cos BETA_RAD + Y_M sin BETA_RAD)): the elevation at (X_M, Y_M) per unit elevation at the origin.
std::complex<double> elevation_phase(double k_rad_m, double beta_rad, double x_m, double y_m);

}  // namespace ctvsim::waves
