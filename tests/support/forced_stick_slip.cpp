// The forced stick-slip reference, solved phase by phase in closed form.
//
// Derivation. In a slide of sign s (s = sign xdot), m x'' + k x = F0 cos(omega t) - s mu_d N is
// linear with constant coefficients; with omega_n = sqrt(k / m), A = F0 / (k - m omega^2) and the
// slide anchored at (t0, x0, v0), tau = t - t0:
//   x(tau) = C1 cos(omega_n tau) + C2 sin(omega_n tau) + A cos(omega (t0 + tau)) - s mu_d N / k,
//   C1 = x0 - A cos(omega t0) + s mu_d N / k,  C2 = (v0 + A omega sin(omega t0)) / omega_n.
// The slide ends at the first root of xdot after t0, bracketed on a grid of a 200th of the shorter
// of the two periods and refined by bisection. xdot is evaluated in increment form (half-angle
// identities) so that it keeps its relative accuracy near tau = 0, where it starts from 0.
// At the end (xdot = 0) the mass sticks if |F - k x| <= mu_s N, otherwise it slides back with
// s = sign(F - k x). A stick at x_s ends when F0 cos(omega t) first leaves
// [k x_s - mu_s N, k x_s + mu_s N]: an upward crossing of c+ = (k x_s + mu_s N) / F0 at
// omega t = 2 pi - acos(c+) (mod 2 pi), or a downward crossing of c- = (k x_s - mu_s N) / F0 at
// omega t = acos(c-); a bound with |c| >= 1 is never exceeded.
// Convergence: the state at the start of each forcing period (position, velocity, stuck or the
// slide's sign) determines the rest of the motion; the cycle is steady when that stroboscopic state
// repeats to 1e-10 of the length scale max(F0, mu_s N) / k (and of that times the faster frequency).
// Reference: Den Hartog, J. P. (1931), "Forced vibrations with combined Coulomb and viscous
// friction", Trans. ASME APM-53-9.
#include "tests/support/forced_stick_slip.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>

namespace ctvsim::test {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
constexpr int kMaxPeriods = 500;
constexpr int kMaxPhasesPerPeriod = 100000;
constexpr double kRootTolerance_s = 1e-13;
constexpr double kPeriodicTolerance = 1e-10;

// The case's derived constants.
struct System {
  double m_kg, k_N_m, F0_N, omega_rad_s;
  double stick_bound_N;   // mu_s N
  double slide_force_N;   // mu_d N
  double omega_n_rad_s;   // sqrt(k / m)
  double A_m;             // forced amplitude of the frictionless response F0 / (k - m omega^2)
  double period_s;        // 2 pi / omega
  double grid_s;          // bracketing step of the slide ends
  double max_slide_s;     // longest slide searched before giving up
};

// One phase: stuck at x0 (sign 0), or sliding with sign s from (t0, x0, v0).
struct Phase {
  int sign = 0;
  double t0_s = 0.0;
  double x0_m = 0.0;
  double v0_m_s = 0.0;
};

// Throws std::invalid_argument naming FIELD of ForcedStickSlipCase with its VALUE and the rule.
[[noreturn]] void reject(const char* field, double value, const char* rule) {
  std::ostringstream os;
  os.precision(17);
  os << "ForcedStickSlipCase." << field << " = " << value << ": " << rule;
  throw std::invalid_argument(os.str());
}

// Checks the case and returns its derived constants.
System make_system(const ForcedStickSlipCase& c) {
  const auto finite = [](double v) { return std::isfinite(v); };
  if (!finite(c.mass_kg) || c.mass_kg <= 0.0) reject("mass_kg", c.mass_kg, "must be finite and > 0");
  if (!finite(c.stiffness_N_m) || c.stiffness_N_m <= 0.0) {
    reject("stiffness_N_m", c.stiffness_N_m, "must be finite and > 0");
  }
  if (!finite(c.normal_N) || c.normal_N <= 0.0) reject("normal_N", c.normal_N, "must be finite and > 0");
  if (!finite(c.mu_dynamic) || c.mu_dynamic <= 0.0) {
    reject("mu_dynamic", c.mu_dynamic, "must be finite and > 0 (without friction no steady cycle is reached)");
  }
  if (!finite(c.mu_static) || c.mu_static < c.mu_dynamic) {
    reject("mu_static", c.mu_static, "must be finite and >= mu_dynamic");
  }
  if (!finite(c.force_amplitude_N) || c.force_amplitude_N < 0.0) {
    reject("force_amplitude_N", c.force_amplitude_N, "must be finite and >= 0");
  }
  if (!finite(c.omega_rad_s) || c.omega_rad_s <= 0.0) {
    reject("omega_rad_s", c.omega_rad_s, "must be finite and > 0");
  }
  System s{};
  s.m_kg = c.mass_kg;
  s.k_N_m = c.stiffness_N_m;
  s.F0_N = c.force_amplitude_N;
  s.omega_rad_s = c.omega_rad_s;
  s.stick_bound_N = c.mu_static * c.normal_N;
  s.slide_force_N = c.mu_dynamic * c.normal_N;
  s.omega_n_rad_s = std::sqrt(c.stiffness_N_m / c.mass_kg);
  if (std::abs(c.omega_rad_s - s.omega_n_rad_s) <= 1e-9 * s.omega_n_rad_s) {
    reject("omega_rad_s", c.omega_rad_s, "must differ from the natural frequency sqrt(k / m) (resonance)");
  }
  s.A_m = c.force_amplitude_N / (c.stiffness_N_m - c.mass_kg * c.omega_rad_s * c.omega_rad_s);
  s.period_s = kTwoPi / c.omega_rad_s;
  const double natural_period_s = kTwoPi / s.omega_n_rad_s;
  s.grid_s = std::min(s.period_s, natural_period_s) / 200.0;
  s.max_slide_s = 50.0 * (s.period_s + natural_period_s);
  return s;
}

// Returns the forcing F0 cos(omega t).
double forcing_N(const System& s, double t_s) { return s.F0_N * std::cos(s.omega_rad_s * t_s); }

// Returns the slide's homogeneous coefficients C1 (m) and C2 (m).
std::pair<double, double> slide_coefficients(const System& s, const Phase& p) {
  const double wt0 = s.omega_rad_s * p.t0_s;
  const double C1 = p.x0_m - s.A_m * std::cos(wt0) + p.sign * s.slide_force_N / s.k_N_m;
  const double C2 = (p.v0_m_s + s.A_m * s.omega_rad_s * std::sin(wt0)) / s.omega_n_rad_s;
  return {C1, C2};
}

// Returns position (m) and velocity (m/s) of slide P at TAU_S after its start, in increment form.
std::pair<double, double> slide_state(const System& s, const Phase& p, double tau_s) {
  const auto [C1, C2] = slide_coefficients(s, p);
  const double wn = s.omega_n_rad_s, w = s.omega_rad_s;
  const double half_n = std::sin(0.5 * wn * tau_s);
  const double half_f = std::sin(0.5 * w * tau_s);
  const double mid = w * p.t0_s + 0.5 * w * tau_s;
  const double x = p.x0_m - 2.0 * C1 * half_n * half_n + C2 * std::sin(wn * tau_s) -
                   2.0 * s.A_m * std::sin(mid) * half_f;
  const double v = p.v0_m_s - C1 * wn * std::sin(wn * tau_s) - 2.0 * C2 * wn * half_n * half_n -
                   2.0 * s.A_m * w * std::cos(mid) * half_f;
  return {x, v};
}

// Returns the end time (s) of slide P: the first root of its velocity after its start.
double slide_end_s(const System& s, const Phase& p) {
  const auto ahead = [&](double tau) { return p.sign * slide_state(s, p, tau).second; };
  const auto refine = [&](double lo, double hi) {
    for (int i = 0; i < 200 && hi - lo > kRootTolerance_s; ++i) {
      const double mid = 0.5 * (lo + hi);
      (ahead(mid) > 0.0 ? lo : hi) = mid;
    }
    return p.t0_s + 0.5 * (lo + hi);
  };
  const double h = s.grid_s;
  if (ahead(h) <= 0.0) {
    // A slide shorter than one grid step: find where it still moves, halving towards its start.
    double hi = h, lo = 0.5 * h;
    for (int j = 0; j < 60; ++j, hi = lo, lo *= 0.5) {
      if (ahead(lo) > 0.0) return refine(lo, hi);
    }
    return p.t0_s;
  }
  for (double lo = h, hi = 2.0 * h; lo < s.max_slide_s; lo = hi, hi += h) {
    if (ahead(hi) <= 0.0) return refine(lo, hi);
  }
  throw std::runtime_error("forced stick-slip reference: a slide does not stop within 50 periods");
}

// Returns the first time >= T0_S (within 1e-9 of a cycle) at which omega t = THETA mod 2 pi.
double first_phase_time_s(const System& s, double theta_rad, double t0_s) {
  const double n = std::ceil((s.omega_rad_s * t0_s - theta_rad) / kTwoPi - 1e-9);
  return std::max(t0_s, (theta_rad + kTwoPi * n) / s.omega_rad_s);
}

// Returns the end time (s) of a stick at X_M from T0_S and the sign of the slide that follows
// (infinity and 0 if the stick bound is never exceeded).
std::pair<double, int> stick_end(const System& s, double t0_s, double x_m) {
  std::pair<double, int> end{std::numeric_limits<double>::infinity(), 0};
  if (s.F0_N <= 0.0) return end;
  const double c_up = (s.k_N_m * x_m + s.stick_bound_N) / s.F0_N;
  const double c_down = (s.k_N_m * x_m - s.stick_bound_N) / s.F0_N;
  if (std::abs(c_up) < 1.0) {
    end = {first_phase_time_s(s, kTwoPi - std::acos(c_up), t0_s), 1};
  }
  if (std::abs(c_down) < 1.0) {
    const double t = first_phase_time_s(s, std::acos(c_down), t0_s);
    if (t < end.first) end = {t, -1};
  }
  return end;
}

// Returns the phase that starts at rest at X_M at T_S: a stick if the bound holds, else a slide.
Phase phase_from_rest(const System& s, double t_s, double x_m) {
  const double net_N = forcing_N(s, t_s) - s.k_N_m * x_m;
  const int sign = std::abs(net_N) <= s.stick_bound_N ? 0 : (net_N > 0.0 ? 1 : -1);
  return Phase{sign, t_s, x_m, 0.0};
}

// Returns the end time (s) of P and the phase that follows it.
std::pair<double, Phase> advance(const System& s, const Phase& p) {
  if (p.sign == 0) {
    const auto [t_end, sign] = stick_end(s, p.t0_s, p.x0_m);
    return {t_end, Phase{sign, t_end, p.x0_m, 0.0}};
  }
  const double t_end = slide_end_s(s, p);
  return {t_end, phase_from_rest(s, t_end, slide_state(s, p, t_end - p.t0_s).first)};
}

// Returns P re-anchored at time T_S within it (the state there; a stick is unchanged but for t0).
Phase reanchor(const System& s, const Phase& p, double t_s) {
  if (p.sign == 0) return Phase{0, t_s, p.x0_m, 0.0};
  const auto [x, v] = slide_state(s, p, t_s - p.t0_s);
  return Phase{p.sign, t_s, x, v};
}

// Marches from rest to the steady cycle and returns the phases of one steady period.
std::vector<ForcedStickSlipPhase> march_to_steady_period(const System& s) {
  const double length_m = std::max(s.F0_N, s.stick_bound_N) / s.k_N_m;
  const double tol_x_m = kPeriodicTolerance * length_m;
  const double tol_v_m_s = tol_x_m * std::max(s.omega_rad_s, s.omega_n_rad_s);
  // Times run on a clock reset to 0 at the start of each forcing period (F is periodic).
  Phase current = phase_from_rest(s, 0.0, 0.0);
  bool steady = false;
  for (int period = 0; period < kMaxPeriods && !steady; ++period) {
    const Phase start = current;
    for (int n = 0;; ++n) {
      if (n == kMaxPhasesPerPeriod) {
        throw std::runtime_error("forced stick-slip reference: too many phases in one forcing period");
      }
      const auto [t_end, next] = advance(s, current);
      if (t_end >= s.period_s) {
        current = reanchor(s, current, s.period_s);
        current.t0_s = 0.0;
        break;
      }
      current = next;
    }
    steady = current.sign == start.sign && std::abs(current.x0_m - start.x0_m) <= tol_x_m &&
             std::abs(current.v0_m_s - start.v0_m_s) <= tol_v_m_s;
  }
  if (!steady) {
    throw std::runtime_error("forced stick-slip reference: no periodic cycle within 500 forcing periods");
  }
  auto [t_first, phase] = advance(s, current);
  if (!std::isfinite(t_first)) {
    return {ForcedStickSlipPhase{0.0, s.period_s, current.x0_m, 0}};
  }
  std::vector<ForcedStickSlipPhase> phases;
  const double t_stop = t_first + s.period_s * (1.0 - 1e-9);
  while (phase.t0_s < t_stop) {
    if (static_cast<int>(phases.size()) == kMaxPhasesPerPeriod) {
      throw std::runtime_error("forced stick-slip reference: too many phases in one forcing period");
    }
    const auto [t_end, next] = advance(s, phase);
    phases.push_back(ForcedStickSlipPhase{phase.t0_s, t_end, phase.x0_m, phase.sign});
    phase = next;
  }
  return phases;
}

}  // namespace

ForcedStickSlipCycle steady_forced_stick_slip(const ForcedStickSlipCase& c) {
  const System s = make_system(c);
  const std::vector<ForcedStickSlipPhase> phases = march_to_steady_period(s);
  ForcedStickSlipCycle cycle;
  cycle.period_s = s.period_s;
  // Every phase starts at rest, so the extremes of x over the period are among the phase starts.
  double x_min_m = phases.front().x_start_m, x_max_m = x_min_m;
  for (const ForcedStickSlipPhase& p : phases) {
    x_min_m = std::min(x_min_m, p.x_start_m);
    x_max_m = std::max(x_max_m, p.x_start_m);
    if (p.slide_sign == 0) {
      cycle.stick_time_s += p.end_s - p.start_s;
      cycle.ever_sticks = true;
    } else {
      ++cycle.slides_per_period;
    }
  }
  cycle.slip_amplitude_m = 0.5 * (x_max_m - x_min_m);
  return cycle;
}

std::vector<ForcedStickSlipPhase> steady_forced_stick_slip_phases(const ForcedStickSlipCase& c) {
  return march_to_steady_period(make_system(c));
}

}  // namespace ctvsim::test
