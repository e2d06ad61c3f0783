// Polar-grid lids inside the waterline loops of a body mesh.
#include "physics/bem/irregular_frequency_lid.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "physics/bem/vertex_index.hpp"

namespace ctvsim::bem {
namespace {

using Polygon = std::vector<Eigen::Vector2d>;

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

// Distances (sorted) from origin along the horizontal unit direction d to the body panels
// (Moller-Trumbore on each panel's triangle fan).
std::vector<double> body_crossings(const PanelMesh& body, const Eigen::Vector3d& origin, const Eigen::Vector3d& d) {
  std::vector<double> hits;
  for (const Panel& p : body.panels) {
    for (int k = 1; k + 1 < p.vertex_count; ++k) {
      const Eigen::Vector3d& a = p.vertex_m[0];
      const Eigen::Vector3d e1 = p.vertex_m[static_cast<std::size_t>(k)] - a;
      const Eigen::Vector3d e2 = p.vertex_m[static_cast<std::size_t>(k + 1)] - a;
      const Eigen::Vector3d q = d.cross(e2);
      const double det = e1.dot(q);
      if (std::abs(det) < 1e-14 * e1.norm() * e2.norm()) continue;
      const Eigen::Vector3d s = origin - a;
      const double u = s.dot(q) / det;
      const Eigen::Vector3d rq = s.cross(e1);
      const double v = d.dot(rq) / det;
      if (u < -1e-9 || v < -1e-9 || u + v > 1.0 + 1e-9) continue;
      const double t = e2.dot(rq) / det;
      if (t > 0.0) hits.push_back(t);
    }
  }
  std::sort(hits.begin(), hits.end());
  return hits;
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
  const double panel = spec.panel_size_m > 0.0 ? spec.panel_size_m : 2.0 * edge_sum / edge_count;
  double z_bottom = 0.0;
  for (const Panel& p : body.panels) {
    for (int k = 0; k < p.vertex_count; ++k) z_bottom = std::min(z_bottom, p.vertex_m[static_cast<std::size_t>(k)].z());
  }
  const double z_lid = -std::min({spec.depth_fraction * panel, 0.4 * -z_bottom, spec.max_depth_m});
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
        throw std::invalid_argument(body.name + ": a waterplane with more than one hole is not supported by the lid");
      }
      hole = &loops[j];
    }
    const Eigen::Vector2d centre = area_centroid(outer);
    if (!star_shaped_about(outer, centre) ||
        (hole != nullptr && (!inside(*hole, centre) || !star_shaped_about(*hole, centre)))) {
      throw std::invalid_argument(body.name + ": the waterplane is not star-shaped about its centroid (" +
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
      // The body's own section at the lid depth bounds the lid (it may lie inside the waterline).
      const std::vector<double> hits =
          body_crossings(body, Eigen::Vector3d(centre.x(), centre.y(), z_lid), Eigen::Vector3d(d.x(), d.y(), 0.0));
      const std::size_t outer_hit = hole != nullptr ? 1 : 0;
      const double r_out = hits.size() > outer_hit ? std::min(hits[outer_hit], ray_distance(outer, centre, d))
                                                   : ray_distance(outer, centre, d);
      const double r_in = hole == nullptr ? 0.0 : (!hits.empty() ? hits[0] : ray_distance(*hole, centre, d));
      for (int k = 0; k <= radial; ++k) {
        const double r = r_in + (r_out - r_in) * k / radial;
        const Eigen::Vector2d q = centre + r * d;
        grid[static_cast<std::size_t>(m)].push_back(Eigen::Vector3d(q.x(), q.y(), z_lid));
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
  return lid;
}

}  // namespace ctvsim::bem
