// Lids on the interior free surface of a body mesh: polar grids and strips inside its waterline loops.
#include "physics/bem/irregular_frequency_lid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

#include "physics/bem/vertex_index.hpp"

namespace ctvsim::bem {
namespace {

using Polygon = std::vector<Eigen::Vector2d>;

// Waterplanes whose radii of gyration about their principal axes differ by more than this factor
// get the strip lid; rounder ones (and rings) the polar lid, whose sectors would otherwise meet a
// slender hull's sides at grazing angles (panels several metres long on a demi-hull's sides).
constexpr double kStripLidSlenderness = 1.5;

// Area centroid of polygon.
Eigen::Vector2d area_centroid(const Polygon& p) {
  Eigen::Vector2d c = Eigen::Vector2d::Zero();
  double a = 0.0;
  for (std::size_t k = 0; k < p.size(); ++k) {
    const auto& u = p[k];
    const auto& v = p[(k + 1) % p.size()];
    const double w = u.x() * v.y() - v.x() * u.y();
    a += w;
    c += w * (u + v);
  }
  return c / (3.0 * a);
}

// True when point q lies inside polygon (even-odd rule).
bool inside(const Polygon& p, const Eigen::Vector2d& q) {
  bool in = false;
  for (std::size_t k = 0, j = p.size() - 1; k < p.size(); j = k++) {
    if ((p[k].y() > q.y()) != (p[j].y() > q.y()) &&
        q.x() < (p[j].x() - p[k].x()) * (q.y() - p[k].y()) / (p[j].y() - p[k].y()) + p[k].x()) {
      in = !in;
    }
  }
  return in;
}

// True when every edge of polygon is seen from centre with the same turning sense.
bool star_shaped_about(const Polygon& p, const Eigen::Vector2d& centre) {
  int positive = 0, negative = 0;
  for (std::size_t k = 0; k < p.size(); ++k) {
    const Eigen::Vector2d a = p[k] - centre, b = p[(k + 1) % p.size()] - centre;
    const double cross = a.x() * b.y() - a.y() * b.x();
    const double scale = a.norm() * b.norm();
    if (cross > 1e-9 * scale) ++positive;
    if (cross < -1e-9 * scale) ++negative;
  }
  return positive == 0 || negative == 0;
}

// Distance from centre along unit direction d to the polygon (largest crossing).
double ray_distance(const Polygon& p, const Eigen::Vector2d& centre, const Eigen::Vector2d& d) {
  double best = 0.0;
  for (std::size_t k = 0; k < p.size(); ++k) {
    const Eigen::Vector2d a = p[k] - centre, e = p[(k + 1) % p.size()] - p[k];
    const double det = d.x() * (-e.y()) + e.x() * d.y();
    if (std::abs(det) < 1e-300) continue;
    const double t = (a.x() * (-e.y()) + e.x() * a.y()) / det;
    const double s = (d.x() * a.y() - d.y() * a.x()) / det;
    if (t > 0.0 && s >= -1e-12 && s <= 1.0 + 1e-12) best = std::max(best, t);
  }
  return best;
}

// Second moments of area (Ixx = int y^2, Iyy = int x^2, Ixy = int x y) of polygon about centre (m^4).
Eigen::Vector3d second_moments(const Polygon& p, const Eigen::Vector2d& centre) {
  double ixx = 0.0, iyy = 0.0, ixy = 0.0;
  for (std::size_t k = 0; k < p.size(); ++k) {
    const Eigen::Vector2d a = p[k] - centre, b = p[(k + 1) % p.size()] - centre;
    const double w = a.x() * b.y() - b.x() * a.y();
    ixx += w * (a.y() * a.y() + a.y() * b.y() + b.y() * b.y()) / 12.0;
    iyy += w * (a.x() * a.x() + a.x() * b.x() + b.x() * b.x()) / 12.0;
    ixy += w * (a.x() * b.y() + 2.0 * a.x() * a.y() + 2.0 * b.x() * b.y() + b.x() * a.y()) / 24.0;
  }
  return {std::abs(ixx), std::abs(iyy), ixy};
}

// The principal axes of polygon about centre: (major, minor) unit vectors and the ratio of the
// radii of gyration about them, sqrt(I_major / I_minor) >= 1 (1 for a circle, a / b for an ellipse).
struct PrincipalAxes {
  Eigen::Vector2d major, minor;
  double slenderness;
};

// The principal axes of polygon's area about centre.
PrincipalAxes principal_axes(const Polygon& p, const Eigen::Vector2d& centre) {
  const Eigen::Vector3d m = second_moments(p, centre);
  Eigen::Matrix2d spread;  // int r r^T dA
  spread << m.y(), m.z(), m.z(), m.x();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(spread);
  const double small = std::max(eig.eigenvalues()(0), 1e-300);
  return {eig.eigenvectors().col(1), eig.eigenvectors().col(0), std::sqrt(eig.eigenvalues()(1) / small)};
}

// The interval (v_lo, v_hi) where the line centre + u * major + v * minor crosses polygon.
// @throws std::invalid_argument if the line crosses it more than twice (the strip lid needs a
// waterplane whose sections across the major axis are single intervals).
std::pair<double, double> section_of(const Polygon& p, const Eigen::Vector2d& centre, const PrincipalAxes& axes,
                                     double u, const std::string& name) {
  std::vector<double> v;
  for (std::size_t k = 0; k < p.size(); ++k) {
    const double ua = (p[k] - centre).dot(axes.major), ub = (p[(k + 1) % p.size()] - centre).dot(axes.major);
    if ((ua < u) == (ub < u)) continue;
    const double t = (u - ua) / (ub - ua);
    const Eigen::Vector2d q = p[k] + t * (p[(k + 1) % p.size()] - p[k]);
    v.push_back((q - centre).dot(axes.minor));
  }
  if (v.size() > 2) {
    throw std::invalid_argument(name + ": a waterplane section across its long axis crosses the waterline " +
                                std::to_string(v.size()) + " times; the strip lid needs single intervals");
  }
  if (v.size() < 2) return {0.0, 0.0};
  return std::minmax(v[0], v[1]);
}

// Strips across the major axis of a slender hole-free waterplane loop, in the plane z = 0: stations
// about panel apart along the major axis, each station's section split into the same number of
// panels (triangles where a section narrows to a point), normals +z.
void add_strip_lid(const Polygon& outer, double panel, const std::string& name, PanelMesh& lid) {
  const Eigen::Vector2d centre = area_centroid(outer);
  const PrincipalAxes axes = principal_axes(outer, centre);
  double u_min = std::numeric_limits<double>::infinity(), u_max = -u_min;
  for (const Eigen::Vector2d& q : outer) {
    u_min = std::min(u_min, (q - centre).dot(axes.major));
    u_max = std::max(u_max, (q - centre).dot(axes.major));
  }
  const int stations = std::max(2, static_cast<int>(std::ceil((u_max - u_min) / panel)));
  const double inset = 1e-7 * (u_max - u_min);  // end stations just inside (a transom is an edge there)
  std::vector<double> u(static_cast<std::size_t>(stations + 1)), lo(u.size()), hi(u.size());
  double widest = 0.0;
  for (std::size_t k = 0; k < u.size(); ++k) {
    u[k] = std::clamp(u_min + (u_max - u_min) * static_cast<double>(k) / stations, u_min + inset, u_max - inset);
    std::tie(lo[k], hi[k]) = section_of(outer, centre, axes, u[k], name);
    widest = std::max(widest, hi[k] - lo[k]);
  }
  const int across = std::max(1, static_cast<int>(std::ceil(widest / panel)));
  // Point j of station k (across: 0 at v_lo, across at v_hi).
  const auto point = [&](std::size_t k, int j) {
    const double v = lo[k] + (hi[k] - lo[k]) * j / across;
    const Eigen::Vector2d q = centre + u[k] * axes.major + v * axes.minor;
    return Eigen::Vector3d(q.x(), q.y(), 0.0);
  };
  const bool flip = axes.major.x() * axes.minor.y() - axes.major.y() * axes.minor.x() < 0.0;
  for (std::size_t k = 0; k + 1 < u.size(); ++k) {
    if (hi[k] <= lo[k] && hi[k + 1] <= lo[k + 1]) continue;  // no area between two point sections
    for (int j = 0; j < across; ++j) {
      // Counter-clockwise about +z when (major, minor) is right-handed.
      std::array<Eigen::Vector3d, 4> v{point(k, j), point(k + 1, j), point(k + 1, j + 1), point(k, j + 1)};
      if (flip) std::swap(v[1], v[3]);
      lid.panels.push_back(make_panel(v));
    }
  }
}

// A polar grid in the plane z = 0 about the area centroid of a round loop, out to the loop (from
// the hole's wall for a ring), normals +z.
void add_polar_lid(const Polygon& outer, const Polygon* hole, double panel, const std::string& name, PanelMesh& lid) {
  const Eigen::Vector2d centre = area_centroid(outer);
  if (!star_shaped_about(outer, centre) ||
      (hole != nullptr && (!inside(*hole, centre) || !star_shaped_about(*hole, centre)))) {
    throw std::invalid_argument(name + ": the waterplane is not star-shaped about its centroid (" +
                                std::to_string(centre.x()) + ", " + std::to_string(centre.y()) +
                                "); the polar lid cannot cover it");
  }
  double perimeter = 0.0, reach = 0.0;
  for (std::size_t k = 0; k < outer.size(); ++k) {
    perimeter += (outer[(k + 1) % outer.size()] - outer[k]).norm();
    reach = std::max(reach, (outer[k] - centre).norm());
  }
  const int around = std::max(8, static_cast<int>(std::ceil(perimeter / panel)));
  const int radial = std::max(1, static_cast<int>(std::ceil(reach / panel)));
  std::vector<std::vector<Eigen::Vector3d>> grid(static_cast<std::size_t>(around));
  for (int m = 0; m < around; ++m) {
    const double theta = 2.0 * std::numbers::pi * m / around;
    const Eigen::Vector2d d(std::cos(theta), std::sin(theta));
    const double r_out = ray_distance(outer, centre, d);
    const double r_in = hole == nullptr ? 0.0 : ray_distance(*hole, centre, d);
    for (int k = 0; k <= radial; ++k) {
      const Eigen::Vector2d q = centre + (r_in + (r_out - r_in) * k / radial) * d;
      grid[static_cast<std::size_t>(m)].push_back(Eigen::Vector3d(q.x(), q.y(), 0.0));
    }
  }
  for (int m = 0; m < around; ++m) {
    const auto& a = grid[static_cast<std::size_t>(m)];
    const auto& b = grid[static_cast<std::size_t>((m + 1) % around)];
    for (int k = 0; k < radial; ++k) {
      const auto k0 = static_cast<std::size_t>(k), k1 = static_cast<std::size_t>(k + 1);
      lid.panels.push_back(make_panel({a[k0], a[k1], b[k1], b[k0]}));
    }
  }
}

// Lids of panel size panel (m) for every waterline loop that is not a hole, appended to lid.
void add_lids(const std::vector<Polygon>& loops, double panel, const std::string& name, PanelMesh& lid) {
  for (std::size_t i = 0; i < loops.size(); ++i) {
    int depth = 0;
    for (std::size_t j = 0; j < loops.size(); ++j) {
      if (j != i && inside(loops[j], loops[i][0])) ++depth;
    }
    if (depth % 2 == 1) continue;  // a hole: handled with the loop around it
    const Polygon& outer = loops[i];
    const Polygon* hole = nullptr;
    for (std::size_t j = 0; j < loops.size(); ++j) {
      if (j == i || !inside(outer, loops[j][0])) continue;
      if (hole != nullptr) {
        throw std::invalid_argument(name + ": a waterplane with more than one hole is not supported by the lid");
      }
      hole = &loops[j];
    }
    if (hole == nullptr && principal_axes(outer, area_centroid(outer)).slenderness > kStripLidSlenderness) {
      add_strip_lid(outer, panel, name, lid);
    } else {
      add_polar_lid(outer, hole, panel, name, lid);
    }
  }
}

}  // namespace

PanelMesh make_irregular_frequency_lid(const PanelMesh& body, const LidSpec& spec) {
  PanelMesh lid;
  lid.name = "lid of " + body.name;
  const double size = typical_panel_size_m(body);
  const double tolerance = 1e-5 * std::max(size, 1e-12);
  VertexIndex vertices(tolerance);
  // Waterline edges used by a single panel, directed as in that panel.
  std::map<std::pair<int, int>, int> uses;
  std::vector<std::pair<int, int>> directed;
  for (const Panel& p : body.panels) {
    for (int k = 0; k < p.vertex_count; ++k) {
      const auto& a = p.vertex_m[static_cast<std::size_t>(k)];
      const auto& b = p.vertex_m[static_cast<std::size_t>((k + 1) % p.vertex_count)];
      if (std::abs(a.z()) > tolerance || std::abs(b.z()) > tolerance) continue;
      const int ia = vertices.id(a), ib = vertices.id(b);
      if (ia == ib) continue;
      ++uses[std::minmax(ia, ib)];
      directed.push_back({ia, ib});
    }
  }
  std::map<int, int> next;
  double edge_sum = 0.0;
  int edge_count = 0;
  for (const auto& [a, b] : directed) {
    if (uses[std::minmax(a, b)] != 1) continue;
    next[a] = b;
    edge_sum += (vertices.point(a) - vertices.point(b)).norm();
    ++edge_count;
  }
  if (edge_count == 0) return lid;
  std::vector<Polygon> loops;
  while (!next.empty()) {
    const int start = next.begin()->first;
    Polygon loop;
    int at = start;
    while (true) {
      auto it = next.find(at);
      if (it == next.end()) {
        throw std::invalid_argument(body.name + ": the waterline is not a closed loop (lid generation)");
      }
      loop.push_back(vertices.point(at).head<2>());
      at = it->second;
      next.erase(it);
      if (at == start) break;
    }
    if (loop.size() >= 3) loops.push_back(loop);
  }
  const double waterline_edge = edge_sum / edge_count;
  const double nominal = spec.panel_size_m > 0.0 ? spec.panel_size_m : 2.0 * waterline_edge;
  double panel = nominal;
  if (spec.wavenumber_K_1_m > 0.0) {
    const double wave_limited = 2.0 * std::numbers::pi / (kLidPanelsPerWavelength * spec.wavenumber_K_1_m);
    panel = std::min(nominal, std::max(wave_limited, 0.5 * waterline_edge));
  }
  // A lid refined in short waves keeps at most max_panels panels: coarsened by the square root of
  // the excess until it fits (or is back at its nominal size), so that the solve's cost stays
  // within about 8 times that of the bodies alone.
  const std::size_t cap = spec.max_panels > 0 ? spec.max_panels : body.panels.size();
  while (true) {
    add_lids(loops, panel, body.name, lid);
    if (panel >= nominal || lid.panels.size() <= cap) break;
    panel = std::min(nominal, 1.01 * panel * std::sqrt(static_cast<double>(lid.panels.size()) / static_cast<double>(cap)));
    lid.panels.clear();
  }
  return lid;
}

}  // namespace ctvsim::bem
