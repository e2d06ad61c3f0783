// Fender normal force laws.
#include "physics/contact/fender_law.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace ctvsim::contact {

std::string force_deflection_point_problem(const std::optional<std::pair<double, double>>& previous,
                                           double deflection_m, double force_N) {
  if (!std::isfinite(deflection_m) || !std::isfinite(force_N) || deflection_m < 0.0 || force_N < 0.0) {
    return "allowed: finite deflection >= 0 and force >= 0";
  }
  if (!previous && deflection_m == 0.0) {
    return force_N == 0.0 ? std::string() : "the curve must carry no force at zero deflection";
  }
  const auto [previous_deflection_m, previous_force_N] = previous.value_or(std::pair<double, double>{0.0, 0.0});
  if (!(deflection_m > previous_deflection_m)) return "deflections must increase strictly";
  if (!(force_N > previous_force_N)) return "forces must increase strictly (a flat curve holds no position)";
  return {};
}

CompliantFender::CompliantFender(std::vector<std::pair<double, double>> force_deflection_m_N,
                                 double damping_N_s_m)
    : damping_N_s_m_(damping_N_s_m) {
  if (force_deflection_m_N.empty()) {
    throw std::invalid_argument("compliant fender: force_deflection_m_N is empty; allowed: at least one "
                                "(deflection m, force N) point with deflection > 0");
  }
  if (!(damping_N_s_m >= 0.0) || !std::isfinite(damping_N_s_m)) {
    throw std::invalid_argument("compliant fender: damping_N_s_m = " + std::to_string(damping_N_s_m) +
                                "; allowed: a finite value >= 0");
  }
  for (std::size_t i = 0; i < force_deflection_m_N.size(); ++i) {
    const auto [d, f] = force_deflection_m_N[i];
    const std::optional<std::pair<double, double>> previous =
        i == 0 ? std::nullopt : std::optional<std::pair<double, double>>(force_deflection_m_N[i - 1]);
    const std::string problem = force_deflection_point_problem(previous, d, f);
    if (!problem.empty()) {
      throw std::invalid_argument("compliant fender: force_deflection_m_N[" + std::to_string(i) + "] = (" +
                                  std::to_string(d) + ", " + std::to_string(f) + "); " + problem);
    }
    if (i == 0 && d > 0.0) {
      deflection_m_.push_back(0.0);
      force_N_.push_back(0.0);
    }
    deflection_m_.push_back(d);
    force_N_.push_back(f);
  }
  if (deflection_m_.size() < 2) {
    throw std::invalid_argument("compliant fender: the curve is the single point (0, 0); allowed: at "
                                "least one point with deflection > 0");
  }
}

double CompliantFender::static_force_N(double deflection_m) const {
  if (!(deflection_m > 0.0)) {
    return 0.0;
  }
  const auto upper = std::upper_bound(deflection_m_.begin(), deflection_m_.end(), deflection_m);
  // Beyond the last point: continue with the last segment's slope.
  const std::size_t i1 = upper == deflection_m_.end()
                             ? deflection_m_.size() - 1
                             : static_cast<std::size_t>(upper - deflection_m_.begin());
  const std::size_t i0 = i1 - 1;
  const double slope = (force_N_[i1] - force_N_[i0]) / (deflection_m_[i1] - deflection_m_[i0]);
  return force_N_[i0] + slope * (deflection_m - deflection_m_[i0]);
}

double CompliantFender::normal_force_N(double deflection_m, double deflection_rate_m_s) const {
  if (!(deflection_m > 0.0)) {
    return 0.0;
  }
  return std::max(0.0, static_force_N(deflection_m) + damping_N_s_m_ * deflection_rate_m_s);
}

double CompliantFender::deflection_at_force_m(double force_N) const {
  if (!(force_N >= 0.0) || !std::isfinite(force_N)) {
    throw std::invalid_argument("compliant fender: force " + std::to_string(force_N) +
                                " N; allowed: a finite value >= 0");
  }
  const auto upper = std::lower_bound(force_N_.begin(), force_N_.end(), force_N);
  if (upper == force_N_.begin()) {
    return 0.0;
  }
  const std::size_t i1 = upper == force_N_.end() ? force_N_.size() - 1
                                                 : static_cast<std::size_t>(upper - force_N_.begin());
  const std::size_t i0 = i1 - 1;
  const double slope = (force_N_[i1] - force_N_[i0]) / (deflection_m_[i1] - deflection_m_[i0]);
  return deflection_m_[i0] + (force_N - force_N_[i0]) / slope;
}

double CompliantFender::secant_stiffness_N_m(double deflection_m) const {
  if (!(deflection_m > 0.0)) {
    return (force_N_[1] - force_N_[0]) / (deflection_m_[1] - deflection_m_[0]);
  }
  return static_force_N(deflection_m) / deflection_m;
}

ConstraintSoftness spring_damper_softness(double stiffness_N_m, double damping_N_s_m, double dt_s) {
  if (!(stiffness_N_m > 0.0) || !(damping_N_s_m >= 0.0) || !(dt_s > 0.0)) {
    throw std::invalid_argument("spring_damper_softness: k = " + std::to_string(stiffness_N_m) +
                                " N/m, c = " + std::to_string(damping_N_s_m) + " N s/m, dt = " +
                                std::to_string(dt_s) + " s; allowed: k > 0, c >= 0, dt > 0");
  }
  const double denominator = dt_s * stiffness_N_m + damping_N_s_m;
  return {dt_s * stiffness_N_m / denominator, 1.0 / denominator};
}

}  // namespace ctvsim::contact
