#include "physics/hydro/damping.hpp"

#include <numbers>

namespace ctvsim::hydro {

Vector6d extra_damping_force(const ExtraDamping& damping, const Vector6d& v) {
  return -(damping.linear.cwiseProduct(v) + damping.quadratic.cwiseProduct(v.cwiseAbs().cwiseProduct(v)));
}

double equivalent_linear_damping(double quadratic, double omega_rad_s, double amplitude) {
  return 8.0 / (3.0 * std::numbers::pi) * omega_rad_s * amplitude * quadratic;
}

}  // namespace ctvsim::hydro
