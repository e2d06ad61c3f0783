// Extra (viscous) damping per DOF, beyond the potential-flow radiation damping:
// F_i = -b1_i v_i - b2_i |v_i| v_i, e.g. roll with b2 = 1.5e6 kg m^2 (paper).
#pragma once

#include "physics/hydro/dof.hpp"

namespace ctvsim::hydro {

// Linear and quadratic coefficients per DOF.
struct ExtraDamping {
  Vector6d linear = Vector6d::Zero();     // b1: N s/m (surge..heave), N m s/rad (roll..yaw)
  Vector6d quadratic = Vector6d::Zero();  // b2: N s^2/m^2 = kg/m, N m s^2/rad^2 = kg m^2
};

// The extra damping force for velocity V (m/s, rad/s), N and N m.
Vector6d extra_damping_force(const ExtraDamping& damping, const Vector6d& v);

// The linear coefficient that dissipates, over one cycle of the harmonic motion x = X sin(omega t)
// of amplitude AMPLITUDE (m or rad) at OMEGA_RAD_S, the same energy as the quadratic damper
// QUADRATIC |v| v: b_eq = 8 / (3 pi) omega X b2 (Lorentz's equivalent linearisation).
double equivalent_linear_damping(double quadratic, double omega_rad_s, double amplitude);

}  // namespace ctvsim::hydro
