// The friction bound of one time step made consistent with that step's normal force.
#include "physics/contact/coulomb_limit.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace ctvsim::contact {

namespace {

// Forces below this are zero for the Coulomb checks, N.
constexpr double kZeroForce_N = 1e-9;
// The secant is used while 1 - mu dN/dL is above this (below, the root is at a huge bound or none).
constexpr double kMinSecantDenominator = 1e-6;

}  // namespace

bool at_bound(const FrictionSolve& solve) {
  return solve.friction_N >= (1.0 - kFrictionBoundTolerance) * solve.limit_N;
}

bool consistent(const FrictionSolve& solve, double mu) {
  const double target_N = mu * solve.normal_N;
  const double slack_N = kFrictionLimitTolerance * target_N + kZeroForce_N;
  if (at_bound(solve)) {
    return std::abs(solve.limit_N - target_N) <= slack_N;
  }
  return solve.friction_N <= target_N + slack_N;
}

FrictionLimitSearch::FrictionLimitSearch(double mu, double normal_estimate_N)
    : mu_(mu), limit_N_(mu * std::max(0.0, normal_estimate_N)) {
  if (!(mu >= 0.0) || !std::isfinite(mu)) {
    throw std::invalid_argument("friction limit search: mu = " + std::to_string(mu) + "; allowed: finite, >= 0");
  }
}

bool FrictionLimitSearch::record(const FrictionSolve& solve) {
  if (consistent(solve, mu_)) {
    return true;
  }
  double next_N = mu_ * solve.normal_N;
  if (at_bound(solve)) {
    if (last_at_bound_ && last_at_bound_->limit_N != solve.limit_N) {
      const double slope = (solve.normal_N - last_at_bound_->normal_N) / (solve.limit_N - last_at_bound_->limit_N);
      const double denominator = 1.0 - mu_ * slope;
      if (denominator > kMinSecantDenominator) {
        next_N = mu_ * (solve.normal_N - slope * solve.limit_N) / denominator;
      }
    }
    last_at_bound_ = solve;
  }
  limit_N_ = std::max(0.0, next_N);
  return false;
}

}  // namespace ctvsim::contact
