// Radiation and diffraction solves, forces, and the Haskind cross-check.
#include "physics/bem/bem_solver.hpp"

#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "physics/bem/incident_wave.hpp"
#include "physics/bem/influence_matrices.hpp"

namespace ctvsim::bem {
namespace {

using Clock = std::chrono::steady_clock;

// Seconds since start.
double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// The Green function of the settings at omega.
std::unique_ptr<GreenFunction> wave_green(const BemSettings& s, double omega) {
  if (std::isfinite(s.water_depth_m)) return make_finite_depth_green(omega, s.water_depth_m, s.gravity_m_s2);
  return make_infinite_depth_green(omega * omega / s.gravity_m_s2);
}

// int f n_j dS over the body panels: (modes x columns) from per-panel values (panels x columns).
Eigen::MatrixXcd integrate_on_modes(const PanelModel& model, const Eigen::MatrixXcd& values) {
  const auto n_body = static_cast<Eigen::Index>(model.body_panel_count);
  Eigen::VectorXd area(n_body);
  for (Eigen::Index i = 0; i < n_body; ++i) area(i) = model.panels[static_cast<std::size_t>(i)].area_m2;
  return model.mode_normal.transpose().cast<std::complex<double>>() *
         (area.cast<std::complex<double>>().asDiagonal() * values);
}

// Potentials from the extended Green identity for the right-hand sides rhs (all rows x columns:
// -int G V_n for a given normal velocity V_n, or 4 pi phi_0 for the total diffraction potential).
// Unknowns: phi on the body panels, source strengths mu on the irregular-frequency lid panels and
// phi on the damping-lid panels; rows: the body points, F + (16 pi^2 / K) mu = 0 at the irregular-
// frequency lid points (F: the interior field of the Green identity plus the lid sources,
// K = omega^2 / g), and the Green identity with free term 4 pi at the damping-lid points. Returns
// every unknown (rows x columns).
Eigen::MatrixXcd solve_potential(const InfluenceMatrices& influence, const PanelModel& model, double K_1_m,
                                 const Eigen::MatrixXcd& rhs) {
  const Eigen::Index rows = influence.dipole.rows();
  const auto n_body = static_cast<Eigen::Index>(model.body_panel_count);
  const auto n_irregular = static_cast<Eigen::Index>(model.damping_lid_begin) - n_body;
  const Eigen::Index n_damping = rows - n_body - n_irregular;
  const double pi = std::numbers::pi;
  Eigen::MatrixXcd system(rows, rows);
  system.leftCols(n_body) = -influence.dipole;
  system.topLeftCorner(n_body, n_body).diagonal().array() += 2.0 * pi;
  system.middleCols(n_body, n_irregular) = -4.0 * pi * influence.lid_source.leftCols(n_irregular);
  system.block(n_body, n_body, n_irregular, n_irregular).diagonal().array() -= 16.0 * pi * pi / K_1_m;
  for (Eigen::Index l = 0; l < n_damping; ++l) {
    const double eps = model.damping_epsilon[static_cast<std::size_t>(l)];
    system.col(n_body + n_irregular + l) = std::complex<double>(0.0, eps * K_1_m) * influence.lid_source.col(n_irregular + l);
  }
  system.bottomRightCorner(n_damping, n_damping).diagonal().array() += 4.0 * pi;
  return Eigen::PartialPivLU<Eigen::MatrixXcd>(system).solve(rhs);
}

}  // namespace

BemSolver::BemSolver(std::vector<BemBody> bodies, BemSettings settings)
    : bodies_(std::move(bodies)), settings_(settings) {
  if (!(settings_.water_density_kg_m3 > 0.0) || !(settings_.gravity_m_s2 > 0.0) || !(settings_.water_depth_m > 0.0)) {
    throw std::invalid_argument("panel solver: water density, gravity and depth must be > 0");
  }
  model_ = build_panel_model(bodies_, settings_, settings_.remove_irregular_frequencies, true);
  model_no_lid_ = build_panel_model(bodies_, settings_, false, false);
}

FrequencyResult BemSolver::solve(double omega, const std::vector<double>& headings_rad) const {
  if (!(omega > 0.0) || !std::isfinite(omega)) throw std::invalid_argument("panel solver: omega must be > 0");
  const auto green = wave_green(settings_, omega);
  return solve_with(*green, omega, headings_rad);
}

FrequencyResult BemSolver::solve_with(const GreenFunction& green, double omega,
                                      const std::vector<double>& headings_rad) const {
  // The lids of this frequency: panels refined in short waves (LidSpec::wavenumber_K_1_m).
  const double K_1_m = omega * omega / settings_.gravity_m_s2;
  BemSettings at_frequency = settings_;
  at_frequency.lid.wavenumber_K_1_m = K_1_m;
  const PanelModel model = settings_.remove_irregular_frequencies ? build_panel_model(bodies_, at_frequency, true, true) : model_;
  const double rho = settings_.water_density_kg_m3;
  const auto n_body = static_cast<Eigen::Index>(model.body_panel_count);
  const int modes = model.mode_count;
  const auto n_heading = static_cast<Eigen::Index>(headings_rad.size());
  FrequencyResult r;
  r.omega_rad_s = omega;
  r.headings_rad = headings_rad;
  r.wavenumber_1_m = wavenumber_1_m(omega, settings_.water_depth_m, settings_.gravity_m_s2);

  const auto t0 = Clock::now();
  const InfluenceMatrices influence = assemble_influence(model, green);
  r.assembly_s = seconds_since(t0);

  // Right-hand sides: the radiation problems -int G V_n for unit velocity in each mode; the
  // diffraction problems for the total potential phi_0 + phi_s (WAMIT ISCATT = 0), 4 pi phi_0 at
  // every collocation point, body and lid (the incident wave's own Green identity).
  const auto rows = static_cast<Eigen::Index>(model.panels.size());
  Eigen::MatrixXcd rhs(rows, modes + n_heading);
  rhs.leftCols(modes) = -(influence.source * model.mode_normal.cast<std::complex<double>>());
  // Also, for the Haskind check, phi_0 and dphi_0/dn integrated over each body panel (Gauss rule).
  Eigen::MatrixXcd dn_incident(n_body, n_heading), phi0_integral(n_body, n_heading), dn_integral(n_body, n_heading);
  for (Eigen::Index h = 0; h < n_heading; ++h) {
    const IncidentWave wave(omega, headings_rad[static_cast<std::size_t>(h)], settings_.water_depth_m,
                            settings_.gravity_m_s2);
    for (Eigen::Index i = 0; i < rows; ++i) {
      const PanelGeometry& g = model.panels[static_cast<std::size_t>(i)];
      rhs(i, modes + h) = 4.0 * std::numbers::pi * wave.potential(g.centroid_m);
      if (i >= n_body) continue;
      const Eigen::Vector3cd normal = g.normal.cast<std::complex<double>>();
      dn_incident(i, h) = normal.dot(wave.velocity(g.centroid_m));
      std::complex<double> p0 = 0.0, dn = 0.0;
      for (int q = 0; q < g.gauss_count; ++q) {
        const Eigen::Vector3d& x = g.gauss_point_m[static_cast<std::size_t>(q)];
        const double w = g.gauss_weight_m2[static_cast<std::size_t>(q)];
        p0 += w * wave.potential(x);
        dn += w * normal.dot(wave.velocity(x));
      }
      phi0_integral(i, h) = p0;
      dn_integral(i, h) = dn;
    }
  }
  const Eigen::MatrixXcd phi_incident = rhs.block(0, modes, n_body, n_heading) / (4.0 * std::numbers::pi);
  const auto t1 = Clock::now();
  const Eigen::MatrixXcd solution = solve_potential(influence, model, K_1_m, rhs);
  const Eigen::MatrixXcd phi = solution.topRows(n_body);
  r.solve_s = seconds_since(t1);
  const auto lid_begin = static_cast<Eigen::Index>(model.damping_lid_begin);
  const Eigen::Index n_damping = rows - lid_begin;
  r.lid_radiation_potential = solution.block(lid_begin, 0, n_damping, modes);
  r.lid_total_potential = solution.block(lid_begin, modes, n_damping, n_heading);
  r.lid_incident_potential = rhs.block(lid_begin, modes, n_damping, n_heading) / (4.0 * std::numbers::pi);
  r.radiation_potential = phi.leftCols(modes);
  r.scattered_potential = phi.rightCols(n_heading) - phi_incident;  // total minus incident
  r.incident_normal_velocity = dn_incident;
  const Eigen::MatrixXcd radiation_force = integrate_on_modes(model, r.radiation_potential);  // int phi_k n_j
  r.added_mass = -rho * radiation_force.real();
  r.damping = rho * omega * radiation_force.imag();
  const std::complex<double> i_omega_rho(0.0, omega * rho);
  r.froude_krylov = i_omega_rho * integrate_on_modes(model, phi_incident);
  r.scattering = i_omega_rho * integrate_on_modes(model, r.scattered_potential);
  r.excitation = r.froude_krylov + r.scattering;
  // Haskind: X_j = i omega rho int (phi_0 n_j - phi_j dphi_0/dn) dS over all body panels, the
  // incident wave integrated over each panel, plus i omega rho i eps K int phi_j phi_0 dS over the
  // damping lids (centroid rule).
  Eigen::VectorXcd lid_weight(n_damping);
  for (Eigen::Index l = 0; l < n_damping; ++l) {
    const auto panel = static_cast<std::size_t>(lid_begin + l);
    lid_weight(l) = std::complex<double>(0.0, model.damping_epsilon[panel - model.damping_lid_begin] * K_1_m *
                                                  model.panels[panel].area_m2);
  }
  r.haskind = i_omega_rho * (model.mode_normal.transpose().cast<std::complex<double>>() * phi0_integral -
                             r.radiation_potential.transpose() * dn_integral +
                             r.lid_radiation_potential.transpose() * lid_weight.asDiagonal() * r.lid_incident_potential);
  return r;
}

Eigen::MatrixXd BemSolver::limit_added_mass(bool infinite_frequency) const {
  const auto green = infinite_frequency ? make_infinite_frequency_green(settings_.water_depth_m)
                                        : make_zero_frequency_green(settings_.water_depth_m);
  return limit_added_mass_with(*green);
}

Eigen::MatrixXd BemSolver::limit_added_mass_with(const GreenFunction& green) const {
  const PanelModel& model = model_no_lid_;
  const InfluenceMatrices influence = assemble_influence(model, green);
  const Eigen::MatrixXcd phi = solve_potential(influence, model, std::numeric_limits<double>::infinity(),  // no lid rows
                                               -(influence.source * model.mode_normal.cast<std::complex<double>>()));
  return -settings_.water_density_kg_m3 * integrate_on_modes(model, phi).real();
}

std::vector<Hydrostatics> BemSolver::hydrostatics() const {
  std::vector<Hydrostatics> out;
  for (const BemBody& b : bodies_) {
    out.push_back(compute_hydrostatics(b.mesh, b.position_m, b.position_m, settings_.water_density_kg_m3,
                                       settings_.gravity_m_s2, b.mass));
  }
  return out;
}

}  // namespace ctvsim::bem
