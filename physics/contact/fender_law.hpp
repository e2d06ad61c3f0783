// Normal force laws of the fender on a landing tube (docs/design/PHYSICS.md section 4): "rigid" (no
// restitution, near-zero compliance, the paper's model) and "compliant" (force-deflection curve
// plus damping).
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace ctvsim::contact {

// Why the curve point (DEFLECTION_M, FORCE_N) may not follow PREVIOUS, the point before it (nullopt
// for the first point, which then follows the implied (0, 0) unless it is at zero deflection); empty
// when it may. Points must be finite and >= 0, both coordinates strictly increasing, no force at zero
// deflection. The one definition of a valid curve: CompliantFender and the campaign reader use it.
std::string force_deflection_point_problem(const std::optional<std::pair<double, double>>& previous,
                                           double deflection_m, double force_N);

// A compliant fender: static force-deflection curve and a linear normal damping.
class CompliantFender {
 public:
  // From (deflection m, force N) points with deflection >= 0 and force >= 0, both strictly
  // increasing; (0, 0) is implied when the first point is at a positive deflection. Beyond the last
  // point the curve continues with its last slope. Throws std::invalid_argument on a bad curve.
  CompliantFender(std::vector<std::pair<double, double>> force_deflection_m_N, double damping_N_s_m);

  // Static force at DEFLECTION_M (0 for deflection <= 0), by linear interpolation of the curve.
  [[nodiscard]] double static_force_N(double deflection_m) const;

  // Normal force at a deflection and deflection rate (> 0 compressing): curve + damping, never pulling.
  [[nodiscard]] double normal_force_N(double deflection_m, double deflection_rate_m_s) const;

  // Deflection at which the curve carries FORCE_N (inverse of static_force_N, force >= 0).
  [[nodiscard]] double deflection_at_force_m(double force_N) const;

  // Secant stiffness F(d)/d at DEFLECTION_M (the initial slope at d <= 0), N/m.
  [[nodiscard]] double secant_stiffness_N_m(double deflection_m) const;

  // Normal damping, N s/m.
  [[nodiscard]] double damping_N_s_m() const { return damping_N_s_m_; }

 private:
  std::vector<double> deflection_m_;   // curve abscissae, starting at 0, strictly increasing
  std::vector<double> force_N_;        // curve ordinates, starting at 0, non-decreasing
  double damping_N_s_m_ = 0.0;
};

// Constraint softness equivalent to a spring k and damper c over one implicit step of DT_S
// (the error-reduction and constraint-force-mixing parameters of a velocity-level solver):
// erp = dt k / (dt k + c), cfm = 1 / (dt k + c). Reference: R. Smith, ODE user guide, "Soft constraint".
struct ConstraintSoftness {
  double erp = 0.0;                  // -, share of the position error corrected per step
  double cfm = 0.0;                  // m/(N s) (velocity per impulse), constraint compliance
};

// The softness that makes an implicit step reproduce the spring-damper k, c (k > 0, c >= 0, dt > 0).
ConstraintSoftness spring_damper_softness(double stiffness_N_m, double damping_N_s_m, double dt_s);

}  // namespace ctvsim::contact
