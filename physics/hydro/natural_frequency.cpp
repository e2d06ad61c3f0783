#include "physics/hydro/natural_frequency.hpp"

#include <cmath>
#include <vector>

#include "physics/hydro/reference_point.hpp"

namespace ctvsim::hydro {
namespace {

// A_ii about P (T^T A T) at W: linear in the database, and on [0, w_1] towards A_ii(0) when known.
double added_mass_at(const BodyHydro& body, const Matrix6d& t, int i, double w) {
  const auto at_p = [&](const Matrix6d& a) { return (t.transpose() * a * t)(i, i); };
  const auto& om = body.omega_rad_s;
  if (w <= om.front()) {
    const double a1 = at_p(body.added_mass.front());
    if (!body.added_mass_zero) return a1;
    const double a0 = at_p(*body.added_mass_zero);
    return a0 + (a1 - a0) * w / om.front();
  }
  for (std::size_t k = 0; k + 1 < om.size(); ++k) {
    if (w <= om[k + 1]) {
      const double s = (w - om[k]) / (om[k + 1] - om[k]);
      return (1.0 - s) * at_p(body.added_mass[k]) + s * at_p(body.added_mass[k + 1]);
    }
  }
  return at_p(body.added_mass.back());
}

}  // namespace

std::array<std::optional<double>, 6> natural_frequencies(const BodyHydro& body, const Matrix6d& mass,
                                                         const Matrix6d& restoring, const DofMask& free,
                                                         const Eigen::Vector3d& lock_point_m) {
  std::array<std::optional<double>, 6> out{};
  if (body.omega_rad_s.empty()) return out;
  const Matrix6d t = motion_transform_to_O(lock_point_m);
  const Matrix6d mass_p = t.transpose() * mass * t;
  const Matrix6d restoring_p = t.transpose() * restoring * t;
  for (int i = 0; i < kDofCount; ++i) {
    if (!free[static_cast<std::size_t>(i)] || !(restoring_p(i, i) > 0.0)) continue;
    const auto f = [&](double w) { return restoring_p(i, i) - w * w * (mass_p(i, i) + added_mass_at(body, t, i, w)); };
    // Brackets: from 0 (f = C > 0) through each database frequency.
    std::vector<double> nodes{0.0};
    nodes.insert(nodes.end(), body.omega_rad_s.begin(), body.omega_rad_s.end());
    for (std::size_t k = 0; k + 1 < nodes.size(); ++k) {
      double lo = nodes[k], hi = nodes[k + 1];
      if (f(lo) > 0.0 && f(hi) <= 0.0) {
        for (int it = 0; it < 200 && hi - lo > 1e-12 * hi; ++it) {
          const double mid = 0.5 * (lo + hi);
          (f(mid) > 0.0 ? lo : hi) = mid;
        }
        out[static_cast<std::size_t>(i)] = 0.5 * (lo + hi);
        break;
      }
    }
  }
  return out;
}

}  // namespace ctvsim::hydro
