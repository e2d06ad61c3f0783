#pragma once
// Linear finite-depth dispersion relation w^2 = g k tanh(k h) (docs/design/PHYSICS.md section 2).

#include <limits>

namespace ctvsim::waves {

// Still water the waves travel on.
struct Water {
  double depth_m = std::numeric_limits<double>::infinity();  // water depth h (m), infinity = deep water
  double gravity_m_s2 = 9.80665;                               // gravitational acceleration g (m/s^2)
};

// Wavenumber k (rad/m) of frequency omega_rad_s (> 0) in water of depth depth_m (> 0, or infinity),
// solved by safeguarded Newton in kh to a relative residual |w^2 - g k tanh(kh)| <= 1e-12 w^2.
// @throws std::invalid_argument if omega_rad_s <= 0, depth_m <= 0, gravity_m_s2 <= 0, or any is NaN.
double wavenumber_rad_m(double omega_rad_s, const Water& water);

}  // namespace ctvsim::waves
