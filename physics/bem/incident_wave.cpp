// Incident-wave potential; its wavenumber from the dispersion relation omega^2 = g k tanh(k h) of physics/waves.
#include "physics/bem/incident_wave.hpp"

#include <cmath>

#include "physics/waves/dispersion.hpp"

namespace ctvsim::bem {

double wavenumber_1_m(double omega, double depth_m, double g) {
  return waves::wavenumber_rad_m(omega, waves::Water{.depth_m = depth_m, .gravity_m_s2 = g});
}

IncidentWave::IncidentWave(double omega, double heading_rad, double depth_m, double g)
    : omega_(omega), k_(wavenumber_1_m(omega, depth_m, g)), depth_(depth_m), gravity_(g),
      cos_beta_(std::cos(heading_rad)), sin_beta_(std::sin(heading_rad)) {}

void IncidentWave::profile(double z, double& z_value, double& z_slope) const {
  if (!std::isfinite(depth_) || k_ * depth_ > 20.0) {
    z_value = std::exp(k_ * z);
    z_slope = z_value;
    return;
  }
  // cosh(k(z+h))/cosh(kh) and sinh(k(z+h))/cosh(kh) without overflow.
  const double e = std::exp(k_ * z);
  const double a = std::exp(-2.0 * k_ * (z + depth_));
  const double b = std::exp(-2.0 * k_ * depth_);
  z_value = e * (1.0 + a) / (1.0 + b);
  z_slope = e * (1.0 - a) / (1.0 + b);
}

std::complex<double> IncidentWave::potential(const Eigen::Vector3d& x) const {
  double z_value, z_slope;
  profile(x.z(), z_value, z_slope);
  const double phase = -k_ * (x.x() * cos_beta_ + x.y() * sin_beta_);
  return std::complex<double>(0.0, gravity_ / omega_) * z_value * std::polar(1.0, phase);
}

Eigen::Vector3cd IncidentWave::velocity(const Eigen::Vector3d& x) const {
  double z_value, z_slope;
  profile(x.z(), z_value, z_slope);
  const double phase = -k_ * (x.x() * cos_beta_ + x.y() * sin_beta_);
  const std::complex<double> base = std::complex<double>(0.0, gravity_ / omega_) * std::polar(1.0, phase);
  const std::complex<double> minus_ik(0.0, -k_);
  return Eigen::Vector3cd(base * z_value * minus_ik * cos_beta_, base * z_value * minus_ik * sin_beta_,
                          base * z_slope * k_);
}

}  // namespace ctvsim::bem
