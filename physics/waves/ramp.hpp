#pragma once
// Half-cosine start-up ramp that multiplies all wave loads (docs/design/PHYSICS.md section 2).

#include <Eigen/Core>

namespace ctvsim::waves {

// Ramp factor in [0, 1] at time t_s: 0.5 (1 - cos(pi t / ramp_s)) for t < ramp_s, 1 after; 1 if ramp_s = 0.
// @throws std::invalid_argument if ramp_s is negative or not finite.
double ramp_factor(double t_s, double ramp_s);

// Multiplies series(k), sampled at t_k = k dt_s, by ramp_factor(t_k, ramp_s) in place.
// @throws std::invalid_argument if dt_s <= 0 or ramp_s is invalid.
void apply_ramp(Eigen::Ref<Eigen::VectorXd> series, double dt_s, double ramp_s);

}  // namespace ctvsim::waves
