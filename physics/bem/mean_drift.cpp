// Kochin functions from the body potentials and the far-field drift integral (trapezoidal in
// theta, spectrally accurate for the smooth periodic integrand).
#include "physics/bem/mean_drift.hpp"

#include <cmath>
#include <numbers>

namespace ctvsim::bem {

Eigen::MatrixXcd far_field_amplitude(const BemSolver& solver, const FrequencyResult& r, const Eigen::MatrixXcd& motions,
                                     const Eigen::VectorXd& angles_rad) {
  const PanelModel& model = solver.model();
  const BemSettings& s = solver.settings();
  const auto n_body = static_cast<Eigen::Index>(model.body_panel_count);
  const auto n_heading = static_cast<Eigen::Index>(r.headings_rad.size());
  const double k = r.wavenumber_1_m, w = r.omega_rad_s, h = s.water_depth_m;
  const bool deep = !std::isfinite(h) || k * h > 20.0;
  const std::complex<double> i_omega(0.0, w);
  // Perturbation potential and normal velocity on the body: scattered plus radiated by the motions.
  const Eigen::MatrixXcd phi = r.scattered_potential + i_omega * r.radiation_potential * motions;
  const Eigen::MatrixXcd vn = -r.incident_normal_velocity +
                              i_omega * model.mode_normal.cast<std::complex<double>>() * motions;
  // Far-field factor k / (tanh kh + kh sech^2 kh) of the wave part of G (-> k in deep water).
  const double factor = deep ? k : k / (std::tanh(k * h) + k * h / std::pow(std::cosh(k * h), 2));
  // The damping lids' term - i eps K int_lid G phi of Green's identity, phi the total potential
  // (physics/bem/damping_lid.hpp): a source density i eps K phi beside the body's V_n.
  const auto n_lid = r.lid_total_potential.rows();
  Eigen::MatrixXcd lid_source = r.lid_total_potential + i_omega * r.lid_radiation_potential * motions;
  for (Eigen::Index l = 0; l < n_lid; ++l) {
    lid_source.row(l) *= std::complex<double>(0.0, model.damping_epsilon[static_cast<std::size_t>(l)] * w * w / s.gravity_m_s2);
  }
  const auto lid_begin = static_cast<Eigen::Index>(model.damping_lid_begin);
  Eigen::MatrixXcd amplitude(angles_rad.size(), n_heading);
  for (Eigen::Index a = 0; a < angles_rad.size(); ++a) {
    const double c = std::cos(angles_rad(a)), sn = std::sin(angles_rad(a));
    Eigen::VectorXcd weight_phi(n_body), weight_vn(n_body), weight_lid(n_lid);
    for (Eigen::Index l = 0; l < n_lid; ++l) {
      const PanelGeometry& g = model.panels[static_cast<std::size_t>(lid_begin + l)];
      weight_lid(l) = g.area_m2 * std::polar(1.0, k * (g.centroid_m.x() * c + g.centroid_m.y() * sn));  // Z(0) = 1
    }
    for (Eigen::Index i = 0; i < n_body; ++i) {
      const PanelGeometry& g = model.panels[static_cast<std::size_t>(i)];
      const Eigen::Vector3d& x = g.centroid_m;
      // E = Z(zeta) exp(i k (x cos theta + y sin theta)), Z = cosh k(z+h) / cosh kh, and dE/dn.
      double z_value, z_slope;
      if (deep) {
        z_value = z_slope = std::exp(k * x.z());
      } else {
        const double e = std::exp(k * x.z()), p = std::exp(-2.0 * k * (x.z() + h)), q = std::exp(-2.0 * k * h);
        z_value = e * (1.0 + p) / (1.0 + q);
        z_slope = e * (1.0 - p) / (1.0 + q);
      }
      const std::complex<double> wave = std::polar(1.0, k * (x.x() * c + x.y() * sn));
      const std::complex<double> e_value = z_value * wave;
      const std::complex<double> dn = wave * std::complex<double>(z_slope * k * g.normal.z(),
                                                                  z_value * k * (c * g.normal.x() + sn * g.normal.y()));
      weight_phi(i) = g.area_m2 * dn;
      weight_vn(i) = g.area_m2 * e_value;
    }
    const Eigen::VectorXcd kochin =
        (weight_phi.transpose() * phi - weight_vn.transpose() * vn - weight_lid.transpose() * lid_source).transpose() /
        (4.0 * std::numbers::pi);
    amplitude.row(a) = (-2.0 * std::numbers::pi * w * factor / s.gravity_m_s2) * kochin.transpose();
  }
  return amplitude;
}

Eigen::MatrixXd far_field_mean_drift(const BemSolver& solver, const FrequencyResult& r, const Eigen::MatrixXcd& motions,
                                     int angle_count) {
  const BemSettings& s = solver.settings();
  Eigen::VectorXd angles(angle_count);
  for (int a = 0; a < angle_count; ++a) angles(a) = 2.0 * std::numbers::pi * a / angle_count;
  const Eigen::MatrixXcd amplitude = far_field_amplitude(solver, r, motions, angles);
  const double k = r.wavenumber_1_m, h = s.water_depth_m;
  const double group_ratio = !std::isfinite(h) || k * h > 20.0 ? 0.5 : 0.5 * (1.0 + 2.0 * k * h / std::sinh(2.0 * k * h));
  const double scale = s.water_density_kg_m3 * s.gravity_m_s2 * group_ratio / (std::numbers::pi * k);
  const double d_theta = 2.0 * std::numbers::pi / angle_count;
  Eigen::MatrixXd drift = Eigen::MatrixXd::Zero(2, static_cast<Eigen::Index>(r.headings_rad.size()));
  for (Eigen::Index hd = 0; hd < drift.cols(); ++hd) {
    const double beta = r.headings_rad[static_cast<std::size_t>(hd)];
    for (int a = 0; a < angle_count; ++a) {
      const double power = std::norm(amplitude(a, hd));
      drift(0, hd) += power * (std::cos(beta) - std::cos(angles(a))) * d_theta;
      drift(1, hd) += power * (std::sin(beta) - std::sin(angles(a))) * d_theta;
    }
  }
  return scale * drift;
}

}  // namespace ctvsim::bem
