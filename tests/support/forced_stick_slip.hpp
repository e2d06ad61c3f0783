// Test-only reference: the steady forced stick-slip cycle of a mass on a spring with Coulomb
// friction, marched phase by phase in closed form (no time stepping).
//
// The system: mass m on a spring k to ground along x (spring at rest at x = 0), pressed onto a wall
// by a constant normal force N and driven by F(t) = F0 cos(omega t) along x. While stuck (xdot = 0)
// the contact holds as long as |F(t) - k x| <= mu_s N; while sliding the friction is exactly
// -mu_d N sign(xdot). The classical reference is Den Hartog, J. P. (1931), "Forced vibrations with
// combined Coulomb and viscous friction", Trans. ASME APM-53-9, whose non-stop amplitude is
// X k / F0 = sqrt(1 / (1 - r^2)^2 - (mu N / F0)^2 (sin(pi/r) / (r (1 + cos(pi/r))))^2),
// r = omega / sqrt(k / m).
#pragma once

#include <vector>

namespace ctvsim::test {

// One forced stick-slip system; every field is SI.
struct ForcedStickSlipCase {
  double mass_kg = 0.0;            // sliding mass m (> 0)
  double stiffness_N_m = 0.0;      // spring to ground k (> 0), at rest at x = 0
  double normal_N = 0.0;           // constant normal force pressing the mass onto the wall N (> 0)
  double mu_static = 0.0;          // static friction coefficient (>= mu_dynamic)
  double mu_dynamic = 0.0;         // dynamic friction coefficient (> 0)
  double force_amplitude_N = 0.0;  // amplitude F0 of the tangential forcing F0 cos(omega t) (>= 0)
  double omega_rad_s = 0.0;        // forcing frequency omega (> 0, not sqrt(k / m))
};

// The steady cycle over one forcing period.
struct ForcedStickSlipCycle {
  double slip_amplitude_m = 0.0;  // half of (max x - min x) over the steady period
  double stick_time_s = 0.0;      // total stuck time per forcing period
  int slides_per_period = 0;      // number of sliding phases per forcing period
  bool ever_sticks = false;       // whether the steady cycle has a stuck phase
  double period_s = 0.0;          // forcing period 2 pi / omega
};

// One phase of the steady period: a slide (slide_sign +1 or -1, the sign of xdot) or a stick (0).
// Times are on the forcing clock, F(t) = F0 cos(omega t); every phase starts with xdot = 0.
struct ForcedStickSlipPhase {
  double start_s = 0.0;    // start time of the phase
  double end_s = 0.0;      // end time of the phase
  double x_start_m = 0.0;  // position at start_s (xdot is 0 there)
  int slide_sign = 0;      // +1 / -1 sliding towards +x / -x, 0 stuck
};

// Returns the steady cycle reached from rest at x = 0, t = 0.
// @throws std::invalid_argument naming the field if an input is not finite or not physical
//         (m, k, N, omega, mu_dynamic <= 0; mu_static < mu_dynamic; F0 < 0; omega at resonance).
// @throws std::runtime_error if the motion is not periodic within 500 forcing periods.
ForcedStickSlipCycle steady_forced_stick_slip(const ForcedStickSlipCase& c);

// Returns the phases of one steady period in time order, from the first phase start after
// convergence to one period later (one stick from 0 to the period when the mass never moves).
// @throws as steady_forced_stick_slip.
std::vector<ForcedStickSlipPhase> steady_forced_stick_slip_phases(const ForcedStickSlipCase& c);

}  // namespace ctvsim::test
