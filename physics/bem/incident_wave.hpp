// The linear incident wave of unit amplitude in WAMIT's convention (User Manual v7, eq. 2.5):
// phi_0 = (i g / omega) Z(z) exp(-i k (x cos beta + y sin beta)), elevation Re{exp(i (omega t - k.x))}.
#pragma once

#include <complex>

#include <Eigen/Dense>

namespace ctvsim::bem {

// The wavenumber k (1/m) of omega (rad/s) in depth_m (+infinity: k = omega^2 / g), by waves::wavenumber_rad_m.
// @throws std::invalid_argument unless omega and gravity are finite and > 0 and depth is > 0.
double wavenumber_1_m(double omega_rad_s, double depth_m, double gravity_m_s2);

// A regular incident wave of unit amplitude (1 m).
class IncidentWave {
 public:
  // The wave of frequency omega (rad/s) travelling towards heading beta (rad, from +x towards +y).
  IncidentWave(double omega_rad_s, double heading_rad, double depth_m, double gravity_m_s2);

  // Potential (m^2/s per m of amplitude) at x (world frame, m).
  std::complex<double> potential(const Eigen::Vector3d& x_m) const;
  // Velocity, the gradient of potential (m/s per m of amplitude, world frame).
  Eigen::Vector3cd velocity(const Eigen::Vector3d& x_m) const;
  // Wavenumber (1/m).
  double wavenumber() const { return k_; }

 private:
  // Z(z) and dZ/dz / k of the depth profile.
  void profile(double z, double& z_value, double& z_slope) const;
  double omega_, k_, depth_, gravity_, cos_beta_, sin_beta_;
};

}  // namespace ctvsim::bem
