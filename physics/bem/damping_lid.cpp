// Damping-lid panels between the inner waterlines of a catamaran's demi-hulls.
#include "physics/bem/damping_lid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "physics/bem/green_function.hpp"

namespace ctvsim::bem {
namespace {

// A waterline segment (world frame, m): an edge of a body panel with both ends on z = 0.
struct Segment {
  Eigen::Vector2d a, b;
};

// A length in m for messages (shortest round-trip form).
std::string metres(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

// Fewest panels across the gap.
constexpr int kMinPanelsAcross = 4;

// Waterline segments of one side of the mesh, and their x extent.
struct WaterlineSide {
  std::vector<Segment> segments;
  double x_min = std::numeric_limits<double>::infinity();
  double x_max = -std::numeric_limits<double>::infinity();
};

// The y values where the line x = const crosses the segments of a side.
std::vector<double> crossings(const WaterlineSide& side, double x) {
  std::vector<double> y;
  for (const Segment& s : side.segments) {
    if ((s.a.x() < x) == (s.b.x() < x)) continue;
    const double t = (x - s.a.x()) / (s.b.x() - s.a.x());
    y.push_back(s.a.y() + t * (s.b.y() - s.a.y()));
  }
  return y;
}

}  // namespace

PanelMesh make_damping_lid(const PanelMesh& body_mesh, const Eigen::Vector3d& offset_m, const DampingLidSpec& spec) {
  const std::string& name = body_mesh.name;
  std::vector<Segment> all;
  double y_sum = 0.0, edge_length_sum = 0.0;
  for (const Panel& p : body_mesh.panels) {
    for (int k = 0; k < p.vertex_count; ++k) {
      const Eigen::Vector3d u = p.vertex_m[static_cast<std::size_t>(k)] + offset_m;
      const Eigen::Vector3d v = p.vertex_m[static_cast<std::size_t>((k + 1) % p.vertex_count)] + offset_m;
      if (std::abs(u.z()) > kWaterlineTolerance_m || std::abs(v.z()) > kWaterlineTolerance_m) continue;
      if ((u - v).norm() == 0.0) continue;
      all.push_back({u.head<2>(), v.head<2>()});
      y_sum += u.y() + v.y();
      edge_length_sum += (u - v).norm();
    }
  }
  if (all.empty()) throw std::invalid_argument(name + ": damping lid: the mesh has no waterline");
  const double y_mid = y_sum / (2.0 * static_cast<double>(all.size()));
  WaterlineSide port, starboard;  // y above and below the waterline's mean y
  for (const Segment& s : all) {
    WaterlineSide& side = s.a.y() + s.b.y() > 2.0 * y_mid ? port : starboard;
    side.segments.push_back(s);
    side.x_min = std::min({side.x_min, s.a.x(), s.b.x()});
    side.x_max = std::max({side.x_max, s.a.x(), s.b.x()});
  }
  if (port.segments.empty() || starboard.segments.empty()) {
    throw std::invalid_argument(name + ": damping lid: the waterline has no part on one side of its mean y");
  }
  const double overlap_min = std::max(port.x_min, starboard.x_min), overlap_max = std::min(port.x_max, starboard.x_max);
  const double x_min = spec.x_min_m ? *spec.x_min_m + offset_m.x() : overlap_min;
  const double x_max = spec.x_max_m ? *spec.x_max_m + offset_m.x() : overlap_max;
  const double slack = 1e-9 * std::max(1.0, overlap_max - overlap_min);
  if (!(x_max > x_min) || x_min < overlap_min - slack || x_max > overlap_max + slack) {
    throw std::invalid_argument(name + ": damping lid: x from " + metres(x_min - offset_m.x()) + " to " +
                                metres(x_max - offset_m.x()) + " m (mesh frame) must be a non-empty range inside the "
                                "demi-hulls' waterline overlap " + metres(overlap_min - offset_m.x()) + " to " +
                                metres(overlap_max - offset_m.x()) + " m");
  }
  const double mean_edge = edge_length_sum / static_cast<double>(all.size());
  const double panel = spec.panel_size_m > 0.0 ? spec.panel_size_m : mean_edge;
  const int n_x = std::max(1, static_cast<int>(std::ceil((x_max - x_min) / panel - 1e-9)));
  // The gap's section (y_lo, y_hi) at station x, evaluated just inside the range (the ends may lie
  // on a transom, an edge along the section).
  const double nudge = 1e-7 * (x_max - x_min);
  std::vector<double> x(static_cast<std::size_t>(n_x) + 1), y_lo(x.size()), y_hi(x.size());
  double widest = 0.0;
  for (int i = 0; i <= n_x; ++i) {
    const auto s = static_cast<std::size_t>(i);
    x[s] = x_min + (x_max - x_min) * i / n_x;
    const double at = std::clamp(x[s], x_min + nudge, x_max - nudge);
    const std::vector<double> up = crossings(port, at), down = crossings(starboard, at);
    // Each demi-hull's waterline is a closed loop: a station crosses it an even number of times
    // (twice in a demi-hull, once in each half of a single round waterline).
    if (up.empty() || down.empty() || up.size() % 2 != 0 || down.size() % 2 != 0) {
      throw std::invalid_argument(name + ": damping lid: the station x = " + metres(x[s] - offset_m.x()) +
                                  " m (mesh frame) does not cross two demi-hulls' waterlines (crossings above "
                                  "and below the mean y: " + std::to_string(up.size()) + ", " +
                                  std::to_string(down.size()) + ")");
    }
    y_lo[s] = *std::max_element(down.begin(), down.end());
    y_hi[s] = *std::min_element(up.begin(), up.end());
    if (!(y_hi[s] > y_lo[s])) {
      throw std::invalid_argument(name + ": damping lid: the demi-hulls' inner waterlines leave no gap at x = " +
                                  metres(x[s] - offset_m.x()) + " m (mesh frame)");
    }
    widest = std::max(widest, y_hi[s] - y_lo[s]);
  }
  const int n_y = std::max(kMinPanelsAcross, static_cast<int>(std::ceil(widest / panel - 1e-9)));
  PanelMesh lid;
  lid.name = name + " damping lid";
  for (std::size_t i = 0; i + 1 < x.size(); ++i) {
    for (int k = 0; k < n_y; ++k) {
      const double f0 = static_cast<double>(k) / n_y, f1 = static_cast<double>(k + 1) / n_y;
      const auto at = [&](std::size_t s, double f) {
        return Eigen::Vector3d(x[s], y_lo[s] + f * (y_hi[s] - y_lo[s]), 0.0);
      };
      Panel p;  // counterclockwise seen from above: normal +z
      p.vertex_m = {at(i, f0), at(i + 1, f0), at(i + 1, f1), at(i, f1)};
      p.vertex_count = 4;
      lid.panels.push_back(p);
    }
  }
  return lid;
}

}  // namespace ctvsim::bem
