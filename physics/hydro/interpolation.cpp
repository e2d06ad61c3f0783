#include "physics/hydro/interpolation.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace ctvsim::hydro {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
// Headings closer than this are the same heading, rad.
constexpr double kSameHeadingRad = 1e-6;

// ANGLE reduced to [0, 2 pi).
double wrap(double angle) {
  double a = std::fmod(angle, kTwoPi);
  if (a < 0.0) a += kTwoPi;
  if (a >= kTwoPi) a -= kTwoPi;
  return a;
}

// Degrees text of ANGLE for messages.
std::string deg(double angle) { return std::to_string(angle * 180.0 / std::numbers::pi) + " deg"; }

// Stencil for the wrapped heading B on the sorted wrapped headings H (with database indices IDX),
// without mirroring; nullopt when B falls in a wrap gap that may not be interpolated.
std::optional<HeadingStencil> direct(const std::vector<double>& h, const std::vector<int>& idx, double b) {
  const std::size_t n = h.size();
  for (std::size_t k = 0; k < n; ++k) {
    const double d = std::abs(h[k] - b);
    if (d <= kSameHeadingRad || kTwoPi - d <= kSameHeadingRad) return HeadingStencil{idx[k], idx[k], 0.0, false};
  }
  double max_inner_gap = 0.0;
  for (std::size_t k = 0; k + 1 < n; ++k) max_inner_gap = std::max(max_inner_gap, h[k + 1] - h[k]);
  for (std::size_t k = 0; k + 1 < n; ++k) {
    if (b > h[k] && b < h[k + 1]) return HeadingStencil{idx[k], idx[k + 1], (b - h[k]) / (h[k + 1] - h[k]), false};
  }
  const double wrap_gap = kTwoPi - h.back() + h.front();
  if (n >= 2 && wrap_gap <= max_inner_gap * (1.0 + 1e-6)) {
    const double from_last = b >= h.back() ? b - h.back() : b + kTwoPi - h.back();
    return HeadingStencil{idx[n - 1], idx[0], from_last / wrap_gap, false};
  }
  return std::nullopt;
}

// The 4-point Lagrange weights at X of the abscissae A (ascending), written into W.
void lagrange_weights(const std::array<double, 4>& a, double x, std::array<double, 4>& w) {
  for (std::size_t p = 0; p < 4; ++p) {
    double l = 1.0;
    for (std::size_t q = 0; q < 4; ++q) {
      if (q != p) l *= (x - a[q]) / (a[p] - a[q]);
    }
    w[p] = l;
  }
}

// True when the outer steps LEFT and RIGHT and the inner step INNER lie within a factor 2 of each other.
bool similar_steps(double left, double inner, double right) {
  const double lo = std::min({left, inner, right});
  const double hi = std::max({left, inner, right});
  return lo > 0.0 && hi <= 2.0 * lo * (1.0 + 1e-9);
}

// A heading point of the served frame: its angle (rad, unwrapped), database index and mirror flag.
struct HeadingPoint {
  double angle = 0.0;
  int index = 0;
  bool mirrored = false;
};

// The nearest point of CANDIDATES strictly below (DIRECTION -1) or above (+1) ANGLE around the
// circle, its angle unwrapped next to ANGLE.
HeadingPoint neighbour(const std::vector<HeadingPoint>& candidates, double angle, int direction) {
  HeadingPoint best;
  double best_distance = kTwoPi + 1.0;
  for (const HeadingPoint& c : candidates) {
    const double distance = wrap(direction * (c.angle - angle));
    if (distance <= kSameHeadingRad || kTwoPi - distance <= kSameHeadingRad) continue;
    if (distance < best_distance) {
      best_distance = distance;
      best = HeadingPoint{angle + direction * distance, c.index, c.mirrored};
    }
  }
  return best;
}

// The linear stencil as a CubicStencil.
CubicStencil linear_as_cubic(int i0, int i1, double w1) {
  CubicStencil c;
  if (i0 == i1 || w1 == 0.0) {
    c.n = 1;
    c.i[0] = i0;
    c.w[0] = 1.0;
    return c;
  }
  c.n = 2;
  c.i = {i0, i1, 0, 0};
  c.w = {1.0 - w1, w1, 0.0, 0.0};
  return c;
}

}  // namespace

CubicStencil cubic_frequency_stencil(std::span<const double> omega, double omega_rad_s) {
  const FrequencyStencil f = frequency_stencil(omega, omega_rad_s);
  CubicStencil c = linear_as_cubic(f.i0, f.i1, f.w1);
  if (c.n == 1 || f.i0 < 1 || f.i1 + 1 >= static_cast<int>(omega.size())) return c;
  const std::array<double, 4> a{omega[static_cast<std::size_t>(f.i0 - 1)], omega[static_cast<std::size_t>(f.i0)],
                                omega[static_cast<std::size_t>(f.i1)], omega[static_cast<std::size_t>(f.i1 + 1)]};
  if (!similar_steps(a[1] - a[0], a[2] - a[1], a[3] - a[2])) return c;
  c.n = 4;
  c.i = {f.i0 - 1, f.i0, f.i1, f.i1 + 1};
  lagrange_weights(a, a[1] + f.w1 * (a[2] - a[1]), c.w);
  return c;
}

CubicStencil cubic_heading_stencil(std::span<const double> beta, double beta_rad, bool port_starboard_symmetric) {
  const HeadingStencil h = heading_stencil(beta, beta_rad, port_starboard_symmetric);
  CubicStencil c = linear_as_cubic(h.i0, h.i1, h.w1);
  c.mirrored_heading = h.mirrored;
  if (c.n == 1) return c;
  // The served frame: the heading itself, or its mirror; the database headings and, for a symmetric
  // hull, their mirror images around it.
  std::vector<HeadingPoint> candidates;
  for (std::size_t k = 0; k < beta.size(); ++k) {
    candidates.push_back(HeadingPoint{wrap(beta[k]), static_cast<int>(k), false});
    if (port_starboard_symmetric) candidates.push_back(HeadingPoint{wrap(-beta[k]), static_cast<int>(k), true});
  }
  const double a0 = wrap(beta[static_cast<std::size_t>(h.i0)]);
  double a1 = wrap(beta[static_cast<std::size_t>(h.i1)]);
  if (a1 <= a0) a1 += kTwoPi;
  const HeadingPoint left = neighbour(candidates, a0, -1);
  const HeadingPoint right = neighbour(candidates, a1, +1);
  const std::array<double, 4> a{left.angle, a0, a1, right.angle};
  if (!similar_steps(a[1] - a[0], a[2] - a[1], a[3] - a[2])) return c;
  c.n = 4;
  c.i = {left.index, h.i0, h.i1, right.index};
  c.mirrored = {left.mirrored, false, false, right.mirrored};
  lagrange_weights(a, a0 + h.w1 * (a1 - a0), c.w);
  return c;
}

FrequencyStencil frequency_stencil(std::span<const double> omega, double omega_rad_s) {
  if (omega.empty()) throw std::out_of_range("frequency interpolation: empty frequency grid");
  const double tol = 1e-9 * omega.back();
  if (!(omega_rad_s >= omega.front() - tol && omega_rad_s <= omega.back() + tol)) {
    throw std::out_of_range("frequency " + std::to_string(omega_rad_s) + " rad/s outside the database range [" +
                            std::to_string(omega.front()) + ", " + std::to_string(omega.back()) + "] rad/s");
  }
  if (omega.size() == 1 || omega_rad_s <= omega.front()) return {0, 0, 0.0};
  if (omega_rad_s >= omega.back()) {
    const int last = static_cast<int>(omega.size()) - 1;
    return {last, last, 0.0};
  }
  const auto it = std::upper_bound(omega.begin(), omega.end(), omega_rad_s);
  const int i1 = static_cast<int>(it - omega.begin());
  const int i0 = i1 - 1;
  const double w1 = (omega_rad_s - omega[static_cast<std::size_t>(i0)]) /
                    (omega[static_cast<std::size_t>(i1)] - omega[static_cast<std::size_t>(i0)]);
  return {i0, i1, w1};
}

HeadingStencil heading_stencil(std::span<const double> beta, double beta_rad, bool port_starboard_symmetric) {
  if (beta.empty()) throw std::out_of_range("heading interpolation: the database has no headings");
  if (!std::isfinite(beta_rad)) throw std::out_of_range("heading interpolation: heading is not finite");
  std::vector<std::pair<double, int>> sorted;
  for (std::size_t k = 0; k < beta.size(); ++k) {
    const double w = wrap(beta[k]);
    const bool dup = std::any_of(sorted.begin(), sorted.end(), [&](const auto& s) {
      const double d = std::abs(s.first - w);
      return d <= kSameHeadingRad || kTwoPi - d <= kSameHeadingRad;
    });
    if (!dup) sorted.emplace_back(w, static_cast<int>(k));
  }
  std::sort(sorted.begin(), sorted.end());
  std::vector<double> h;
  std::vector<int> idx;
  for (const auto& [w, k] : sorted) {
    h.push_back(w);
    idx.push_back(k);
  }
  const double b = wrap(beta_rad);
  if (const auto s = direct(h, idx, b)) return *s;
  if (port_starboard_symmetric) {
    if (auto s = direct(h, idx, wrap(-b))) {
      s->mirrored = true;
      return *s;
    }
  }
  throw std::out_of_range("propagation heading BETA = " + deg(beta_rad) + " is outside the database headings (" +
                          deg(h.front()) + " .. " +
                          deg(h.back()) + ")" +
                          (port_starboard_symmetric ? std::string(", also mirrored")
                                                    : std::string("; declare the hull port/starboard symmetric to "
                                                                  "use mirrored headings")));
}

}  // namespace ctvsim::hydro
