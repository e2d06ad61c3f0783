// Assembly of the influence matrices (column by column: body panel j over all collocation points).
// Eigen dot() conjugates its left operand: the real normal stands on the left.
#include "physics/bem/influence_matrices.hpp"

#include <vector>

#include "physics/bem/rankine_panel.hpp"
#include "physics/waves/quadrature.hpp"

namespace ctvsim::bem {
namespace {

// Integral of the smooth part of the Green function over a flat panel for the field point x, by
// Duffy's transform of the triangles that x's foot on the panel's plane forms with each edge
// (signed, so that feet outside the panel work too): xi = q + t (a + s (b - a)), dS = t |a x b| ds dt,
// n x n Gauss-Legendre in s and t. The factor t removes the logarithmic singularity of the smooth
// part at x, z = zeta = 0 (lid panels on the free surface).
std::complex<double> smooth_source_duffy(const PanelGeometry& panel, const Eigen::Vector3d& x, const GreenFunction& green) {
  static const waves::QuadratureRule rule = waves::gauss_legendre(6);
  const Eigen::Vector3d offset = x - panel.centroid_m;
  const Eigen::Vector2d q(offset.dot(panel.axis_1), offset.dot(panel.axis_2));
  const Eigen::Vector3d foot = x - offset.dot(panel.normal) * panel.normal;
  std::complex<double> sum = 0.0;
  for (int k = 0; k < panel.vertex_count; ++k) {
    const Eigen::Vector2d a = panel.local_vertex_m[static_cast<std::size_t>(k)] - q;
    const Eigen::Vector2d b = panel.local_vertex_m[static_cast<std::size_t>((k + 1) % panel.vertex_count)] - q;
    const double jacobian = a.x() * b.y() - a.y() * b.x();  // twice the signed triangle area
    if (jacobian == 0.0) continue;
    for (std::size_t it = 0; it < rule.nodes.size(); ++it) {
      const double t = 0.5 * (1.0 + rule.nodes[it]);
      for (std::size_t is = 0; is < rule.nodes.size(); ++is) {
        const double u = 0.5 * (1.0 + rule.nodes[is]);
        const Eigen::Vector2d local = t * (a + u * (b - a));
        const Eigen::Vector3d xi = foot + local.x() * panel.axis_1 + local.y() * panel.axis_2;
        sum += 0.25 * rule.weights[it] * rule.weights[is] * t * jacobian * green.smooth_part(xi, x).value_1_m;
      }
    }
  }
  return sum;
}

}  // namespace

InfluenceMatrices assemble_influence(const PanelModel& model, const GreenFunction& green, double near_ratio) {
  const auto rows = static_cast<Eigen::Index>(model.panels.size());
  const auto n_body = static_cast<Eigen::Index>(model.body_panel_count);
  InfluenceMatrices m;
  m.dipole.resize(rows, n_body);
  m.source.resize(rows, n_body);
  m.lid_source.resize(rows, rows - n_body);
  const std::span<const RankineImage> images = green.rankine_images();
  const std::vector<RankineImage> image_list(images.begin(), images.end());
  for (Eigen::Index j = 0; j < rows; ++j) {
    const bool lid_column = j >= n_body;
    const PanelGeometry& panel = model.panels[static_cast<std::size_t>(j)];
    const Eigen::Vector3cd normal_j = panel.normal.cast<std::complex<double>>();
    const double near2 = near_ratio * near_ratio * panel.radius_m * panel.radius_m;
    for (Eigen::Index i = 0; i < rows; ++i) {
      const Eigen::Vector3d& x = model.panels[static_cast<std::size_t>(i)].centroid_m;
      double source = 0.0, dipole = 0.0;
      if (i == j) {
        source = rankine_source_exact(panel, x).potential_m;  // dipole principal value 0
      } else if (lid_column) {
        source = rankine_source(panel, x).potential_m;
      } else {
        const Eigen::Vector3d d = x - panel.centroid_m;
        source = rankine_source(panel, x).potential_m;
        const double d2 = d.squaredNorm();
        const double limit = 4.0 * panel.radius_m;
        dipole = d2 < limit * limit ? rankine_dipole_exact(panel, x)
                                    : panel.area_m2 * d.dot(panel.normal) / (d2 * std::sqrt(d2));
      }
      for (const RankineImage& image : image_list) {
        const Eigen::Vector3d mirrored(x.x(), x.y(), 2.0 * image.plane_z_m - x.z());
        const Eigen::Vector3d d = mirrored - panel.centroid_m;
        const double d2 = d.squaredNorm();
        const double limit = 4.0 * panel.radius_m;
        source += image.coefficient * rankine_source(panel, mirrored).potential_m;
        if (lid_column) continue;
        dipole += image.coefficient * (d2 < limit * limit ? rankine_dipole_exact(panel, mirrored)
                                                          : panel.area_m2 * d.dot(panel.normal) / (d2 * std::sqrt(d2)));
      }
      std::complex<double> smooth_source = 0.0, smooth_dipole = 0.0;
      const bool near = (x - panel.centroid_m).squaredNorm() < near2;
      if (near && lid_column) {
        smooth_source = smooth_source_duffy(panel, x, green);
      } else if (near) {
        for (int q = 0; q < panel.gauss_count; ++q) {
          const GreenSmoothPart s = green.smooth_part(panel.gauss_point_m[static_cast<std::size_t>(q)], x);
          const double w = panel.gauss_weight_m2[static_cast<std::size_t>(q)];
          smooth_source += w * s.value_1_m;
          smooth_dipole += w * normal_j.dot(s.gradient_x_1_m2);
        }
      } else {
        const GreenSmoothPart s = green.smooth_part(panel.centroid_m, x);
        smooth_source = panel.area_m2 * s.value_1_m;
        smooth_dipole = panel.area_m2 * normal_j.dot(s.gradient_x_1_m2);
      }
      if (lid_column) {
        m.lid_source(i, j - n_body) = source + smooth_source;
      } else {
        m.source(i, j) = source + smooth_source;
        m.dipole(i, j) = dipole + smooth_dipole;
      }
    }
  }
  return m;
}

}  // namespace ctvsim::bem
