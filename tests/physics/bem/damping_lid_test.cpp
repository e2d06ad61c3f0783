// The damping lid (physics/bem/damping_lid.hpp) in the panel solver: its panels cover the gap
// between a catamaran's inner waterlines; with eps = 0 it changes nothing and its potentials are
// Green's representation of the body solution on the free surface (the free term 4 pi); with
// eps > 0 A and B stay symmetric, B positive semi-definite, the damping splits into far-field
// radiation (Newman's relation) and the lid's dissipation, the diffraction force equals Haskind's
// with the lid term; on the paper CTV the gap bands are continuous.
#include "physics/bem/damping_lid.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "physics/bem/bem_solver.hpp"
#include "physics/bem/body_generators.hpp"
#include "physics/bem/catamaran_mesh.hpp"
#include "physics/bem/mean_drift.hpp"
#include "physics/bem/rankine_panel.hpp"
#include "tests/physics/bem/bem_test_support.hpp"

namespace ctvsim::bem {
namespace {

constexpr double kPi = std::numbers::pi;
// The paper CTV's damping lid (campaigns/hydro/ctv25_*.json): eps and panel size (m).
constexpr double kPaperEpsilon = 0.05;
constexpr double kPaperLidPanel_m = 0.8;

// A small box catamaran (8 m demi-hulls 1 m wide, 0.6 m draft, 3 m apart: a 2 m gap).
BemBody small_catamaran() {
  CatamaranSpec spec = test::box_catamaran(8.0, 1.0, 0.6, 3.0, 1.5);
  spec.stations = 12;
  spec.panels_side = 2;
  spec.panels_bilge = 1;
  spec.panels_bottom = 2;
  BemBody body;
  body.name = "small catamaran";
  body.mesh = make_catamaran_mesh(spec);
  return body;
}

// Headings 0, 5, ..., 355 deg (rad), for Newman's relation.
std::vector<double> all_headings() {
  std::vector<double> h;
  for (int n = 0; n < 72; ++n) h.push_back(2.0 * kPi * n / 72.0);
  return h;
}

// Largest |a - b| over largest |b|.
double relative_difference(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return (a - b).cwiseAbs().maxCoeff() / b.cwiseAbs().maxCoeff();
}

// Largest |a - b| over largest |b| (complex).
double relative_difference(const Eigen::MatrixXcd& a, const Eigen::MatrixXcd& b) {
  return (a - b).cwiseAbs().maxCoeff() / b.cwiseAbs().maxCoeff();
}

// Green's representation 4 pi phi(x) = int_Sb (phi dG/dn - G V_n) dS at a fluid point x, from the
// body potentials phi and normal velocities V_n (body panels): Rankine parts by the exact panel
// integrals, the smooth part by each panel's Gauss rule (infinite depth: image +1 about z = 0).
std::complex<double> represented_potential(const PanelModel& model, const GreenFunction& green, const Eigen::Vector3d& x,
                                           const Eigen::VectorXcd& phi, const Eigen::VectorXd& vn) {
  std::complex<double> sum = 0.0;
  const Eigen::Vector3d image(x.x(), x.y(), -x.z());
  for (std::size_t j = 0; j < model.body_panel_count; ++j) {
    const PanelGeometry& p = model.panels[j];
    const double source = rankine_source_exact(p, x).potential_m + rankine_source_exact(p, image).potential_m;
    const double dipole = rankine_dipole_exact(p, x) + rankine_dipole_exact(p, image);
    std::complex<double> smooth_source = 0.0, smooth_dipole = 0.0;
    for (int q = 0; q < p.gauss_count; ++q) {
      const GreenSmoothPart s = green.smooth_part(p.gauss_point_m[static_cast<std::size_t>(q)], x);
      smooth_source += p.gauss_weight_m2[static_cast<std::size_t>(q)] * s.value_1_m;
      smooth_dipole += p.gauss_weight_m2[static_cast<std::size_t>(q)] * p.normal.cast<std::complex<double>>().dot(s.gradient_x_1_m2);
    }
    const auto i = static_cast<Eigen::Index>(j);
    sum += phi(i) * (dipole + smooth_dipole) - (source + smooth_source) * vn(i);
  }
  return sum / (4.0 * kPi);
}

}  // namespace

TEST_CASE("damping lid of a box catamaran: the gap between the inner waterlines, on z = 0, normals up") {
  // Demi-hulls 2 m wide at y = +-3.5 m, bow taper 5 m to the stem on the demi-hull's centreline:
  // the gap is 5 m wide over 20 m and widens linearly to 7 m at the stems, 100 + 30 m^2.
  CatamaranSpec spec = test::box_catamaran(25.0, 2.0, 1.5, 7.0, 5.0);
  spec.stations = 25;  // 1 m stations: a lid station on the start of the taper
  const PanelMesh hull = make_catamaran_mesh(spec);
  DampingLidSpec lid_spec;
  lid_spec.panel_size_m = 1.0;
  const Eigen::Vector3d offset(-10.0, 2.0, 0.0);
  const PanelMesh lid = make_damping_lid(hull, offset, lid_spec);
  double area = 0.0, x_min = 1e9, x_max = -1e9, y_min = 1e9, y_max = -1e9;
  for (const Panel& p : lid.panels) {
    const PanelGeometry g = panel_geometry(p, Eigen::Vector3d::Zero());
    area += g.area_m2;
    CHECK(g.normal.z() == doctest::Approx(1.0));
    for (int k = 0; k < 4; ++k) {
      const Eigen::Vector3d& v = p.vertex_m[static_cast<std::size_t>(k)];
      CHECK(v.z() == 0.0);
      x_min = std::min(x_min, v.x());
      x_max = std::max(x_max, v.x());
      y_min = std::min(y_min, v.y());
      y_max = std::max(y_max, v.y());
    }
  }
  CHECK(area == doctest::Approx(130.0).epsilon(1e-6));
  CHECK(lid.panels.size() == 25 * 7);  // 1 m strips, ceil(7 m / 1 m) across
  CHECK(x_min == doctest::Approx(-12.5 - 10.0));
  CHECK(x_max == doctest::Approx(12.5 - 10.0));
  CHECK(y_min == doctest::Approx(-3.5 + 2.0));
  CHECK(y_max == doctest::Approx(3.5 + 2.0));
  // A stated x range (mesh frame): the parallel middle body only, 5 m wide.
  lid_spec.x_min_m = -12.5;
  lid_spec.x_max_m = 7.5;
  double middle = 0.0;
  for (const Panel& p : make_damping_lid(hull, offset, lid_spec).panels) middle += panel_geometry(p, Eigen::Vector3d::Zero()).area_m2;
  CHECK(middle == doctest::Approx(100.0).epsilon(1e-9));
  // Outside the overlap, or a body with one waterline loop: clear errors.
  lid_spec.x_max_m = 13.0;
  CHECK_THROWS_WITH_AS(make_damping_lid(hull, offset, lid_spec),
                       doctest::Contains("inside the demi-hulls' waterline overlap -12.5 to 12.5 m"), std::invalid_argument);
  CHECK_THROWS_WITH_AS(make_damping_lid(make_hemisphere_mesh(1.0, 12, 4), offset, DampingLidSpec{}),
                       doctest::Contains("does not cross two demi-hulls' waterlines"), std::invalid_argument);
}

TEST_CASE("eps = 0 lid: A, B, X unchanged, and its potentials are the body solution's on the free surface") {
  BemBody body = small_catamaran();
  BemSettings settings;  // infinite depth
  const BemSolver bare({body}, settings);
  body.damping_lid = DampingLidSpec{};
  body.damping_lid->panel_size_m = 0.4;
  const BemSolver lid({body}, settings);
  const std::vector<double> headings{0.0, 0.5 * kPi, 0.75 * kPi};
  const double omega = 2.2;  // K = 0.49 /m, away from the gap modes (first near K = pi / 2 m)
  const FrequencyResult a = bare.solve(omega, headings), b = lid.solve(omega, headings);
  REQUIRE(b.lid_radiation_potential.rows() > 0);
  CHECK(relative_difference(b.added_mass, a.added_mass) < 1e-10);
  CHECK(relative_difference(b.damping, a.damping) < 1e-10);
  CHECK(relative_difference(b.excitation, a.excitation) < 1e-10);
  CHECK(relative_difference(b.haskind, a.haskind) < 1e-10);
  // The lid potentials against Green's representation from the fluid, 1 mm below each lid centroid
  // (a free term of 2 pi instead of 4 pi would double them): heave and roll, within 1%.
  const auto green = make_infinite_depth_green(omega * omega / 9.81);
  const PanelModel& model = lid.model();
  for (int mode : {2, 3}) {
    const Eigen::VectorXcd phi = b.radiation_potential.col(mode);
    const Eigen::VectorXd vn = model.mode_normal.col(mode);
    double worst = 0.0;
    const double scale = b.lid_radiation_potential.col(mode).cwiseAbs().maxCoeff();
    for (std::size_t l = model.damping_lid_begin; l < model.panels.size(); ++l) {
      const Eigen::Vector3d x = model.panels[l].centroid_m - Eigen::Vector3d(0.0, 0.0, 1e-3);
      const std::complex<double> expected = represented_potential(model, *green, x, phi, vn);
      const auto row = static_cast<Eigen::Index>(l - model.damping_lid_begin);
      worst = std::max(worst, std::abs(b.lid_radiation_potential(row, mode) - expected) / scale);
    }
    MESSAGE("mode " << mode + 1 << ": largest lid potential difference " << worst << " of the largest");
    CHECK(worst < 0.01);
  }
}

TEST_CASE("eps = 0.05 in the gap of a catamaran: A, B symmetric, B positive, energy and Haskind balances") {
  BemBody body = small_catamaran();
  body.damping_lid = DampingLidSpec{};
  body.damping_lid->epsilon = 0.05;
  body.damping_lid->panel_size_m = 0.4;
  BemSettings settings;  // infinite depth
  const BemSolver solver({body}, settings);
  const std::vector<double> headings = all_headings();
  const double rho = settings.water_density_kg_m3, g = settings.gravity_m_s2;
  // The first transverse gap mode (K about pi / 2 m) and a frequency below it.
  for (double omega : {2.2, 3.9}) {
    CAPTURE(omega);
    const FrequencyResult r = solver.solve(omega, headings);
    const double K = omega * omega / g;
    // Reciprocity.
    const double a_scale = r.added_mass.cwiseAbs().maxCoeff(), b_scale = r.damping.cwiseAbs().maxCoeff();
    const double a_asymmetry = (r.added_mass - r.added_mass.transpose()).cwiseAbs().maxCoeff() / a_scale;
    const double b_asymmetry = (r.damping - r.damping.transpose()).cwiseAbs().maxCoeff() / b_scale;
    MESSAGE("omega " << omega << ": asymmetry of A " << a_asymmetry << ", of B " << b_asymmetry << " of the largest");
    CHECK(a_asymmetry < 0.01);
    CHECK(b_asymmetry < 0.01);
    // Dissipation: B positive semi-definite.
    const Eigen::MatrixXd b_sym = 0.5 * (r.damping + r.damping.transpose());
    const double b_min = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(b_sym).eigenvalues().minCoeff();
    MESSAGE("omega " << omega << ": smallest eigenvalue of B " << b_min / b_scale << " of the largest entry");
    CHECK(b_min > -1e-3 * b_scale);
    // Haskind with the lid term equals the diffraction force: within 2% in the longer waves, and in
    // the shorter (4 m, 6 panels per wavelength, where this mesh's Haskind misses by 9.9% without a
    // lid) within 12% and closer than without the lid term.
    Eigen::MatrixXcd lid_term = Eigen::MatrixXcd::Zero(r.haskind.rows(), r.haskind.cols());
    for (Eigen::Index l = 0; l < r.lid_radiation_potential.rows(); ++l) {
      const double area = solver.model().panels[solver.model().damping_lid_begin + static_cast<std::size_t>(l)].area_m2;
      lid_term += std::complex<double>(0.0, omega * rho) * std::complex<double>(0.0, 0.05 * K * area) *
                  r.lid_radiation_potential.row(l).transpose() * r.lid_incident_potential.row(l);
    }
    const double haskind_miss = relative_difference(r.haskind, r.excitation);
    MESSAGE("omega " << omega << ": Haskind miss " << haskind_miss << ", without the lid term "
                     << relative_difference(Eigen::MatrixXcd(r.haskind - lid_term), r.excitation));
    CHECK(haskind_miss < (omega < 3.0 ? 0.02 : 0.12));
    CHECK(haskind_miss < relative_difference(Eigen::MatrixXcd(r.haskind - lid_term), r.excitation));
    // Energy: B_jj = Newman's far-field damping + rho omega eps K int_lid |phi_j|^2 dS.
    const double group_velocity = g / (2.0 * omega);
    for (int j : {1, 2, 3, 4}) {
      CAPTURE(j + 1);
      const double far = r.wavenumber_1_m / (8.0 * kPi * rho * g * group_velocity) *
                         r.excitation.row(j).cwiseAbs2().sum() * 2.0 * kPi / 72.0;
      double lid = 0.0;
      for (Eigen::Index l = 0; l < r.lid_radiation_potential.rows(); ++l) {
        lid += solver.model().panels[solver.model().damping_lid_begin + static_cast<std::size_t>(l)].area_m2 *
               std::norm(r.lid_radiation_potential(l, j));
      }
      lid *= rho * omega * 0.05 * K;
      MESSAGE("omega " << omega << " mode " << j + 1 << ": B " << r.damping(j, j) << ", far field " << far
                       << ", lid " << lid);
      CHECK(far <= r.damping(j, j) * 1.01);
      CHECK(far + lid == doctest::Approx(r.damping(j, j)).epsilon(0.02));
      // The same far field from the radiation potentials alone (the mean drift's far-field
      // amplitude, whose Green identity includes the lid's term): unit velocity in mode j radiates
      // 2 rho g C_g / (pi k) int |A|^2 dtheta = B_far,jj.
      FrequencyResult radiated = r;
      radiated.headings_rad = {0.0};
      radiated.scattered_potential = Eigen::MatrixXcd::Zero(r.radiation_potential.rows(), 1);
      radiated.incident_normal_velocity = Eigen::MatrixXcd::Zero(r.radiation_potential.rows(), 1);
      radiated.lid_total_potential = Eigen::MatrixXcd::Zero(r.lid_radiation_potential.rows(), 1);
      Eigen::MatrixXcd unit_velocity = Eigen::MatrixXcd::Zero(r.radiation_potential.cols(), 1);
      unit_velocity(j, 0) = 1.0 / std::complex<double>(0.0, omega);
      Eigen::VectorXd angles(180);
      for (int a = 0; a < 180; ++a) angles(a) = 2.0 * kPi * a / 180.0;
      const Eigen::MatrixXcd amplitude = far_field_amplitude(solver, radiated, unit_velocity, angles);
      const double kochin_far = 2.0 * rho * g * group_velocity / (kPi * r.wavenumber_1_m) *
                                amplitude.col(0).cwiseAbs2().sum() * 2.0 * kPi / 180.0;
      radiated.lid_radiation_potential.setZero();  // the same without the lid's term
      const double kochin_no_lid = 2.0 * rho * g * group_velocity / (kPi * r.wavenumber_1_m) *
                                   far_field_amplitude(solver, radiated, unit_velocity, angles).col(0).cwiseAbs2().sum() *
                                   2.0 * kPi / 180.0;
      MESSAGE("omega " << omega << " mode " << j + 1 << ": far field from the radiation potentials " << kochin_far
                       << ", without the lid's term " << kochin_no_lid);
      // Centroid rule of the far-field integral: 2.4% on roll at 2.2 rad/s, where the lid takes 1%.
      CHECK(kochin_far + lid == doctest::Approx(r.damping(j, j)).epsilon(0.04));
      // Where the lid's term moves the far field by more than 10% (heave at 2.2, roll at 3.9 rad/s),
      // it brings the balance at least 3 times closer.
      if (std::abs(kochin_no_lid - kochin_far) > 0.1 * kochin_far) {
        CHECK(std::abs(kochin_no_lid + lid - r.damping(j, j)) > 3.0 * std::abs(kochin_far + lid - r.damping(j, j)));
      }
    }
  }
}

// The paper CTV (campaigns/hydro/ctv25_alone.json: 25 m demi-hulls 2.44 m wide, 7.07 m apart,
// 14 m depth, the run file's mesh) with the run file's damping lid. Without it B44 spikes to
// 4.4 times its neighbours at 2.65 rad/s and A44 turns negative at 2.85-2.9 rad/s
// (docs/paper-case/hydro.md); with it, across 2.5-3.0 and 3.2-3.9 rad/s at 0.05 rad/s steps,
// A44 stays positive and no value of A44, B44 or |X4| (beam sea) exceeds 1.5 times the larger
// of its two neighbours.
TEST_CASE("paper CTV with its damping lid: A44, B44, X4 continuous across the gap-mode bands") {
  CatamaranSpec spec;
  spec.length_m = 25.0;
  spec.demihull_beam_m = 2.44;
  spec.draft_m = 1.5;
  spec.hull_separation_m = 7.07;
  spec.bilge_radius_m = 0.2;
  spec.deadrise_deg = 38.0;
  spec.bow_length_m = 7.25;
  spec.bow_exponent = 1.0;
  spec.forefoot_rise = 0.65;
  spec.stern_length_m = 9.6;
  spec.stern_beam_fraction = 0.5;
  spec.stations = 22;
  spec.panels_side = 2;
  spec.panels_bilge = 2;
  spec.panels_bottom = 2;
  BemBody body;
  body.name = "ctv";
  body.mesh = make_catamaran_mesh(spec);
  body.damping_lid = DampingLidSpec{};
  body.damping_lid->epsilon = kPaperEpsilon;
  body.damping_lid->panel_size_m = kPaperLidPanel_m;
  BemSettings settings;
  settings.water_depth_m = 14.0;
  const BemSolver solver({body}, settings);
  for (const auto& [lo, hi] : {std::pair{2.5, 3.0}, std::pair{3.2, 3.9}}) {
    std::vector<double> a44, b44, x4;
    for (double omega = lo; omega < hi + 1e-9; omega += 0.05) {
      const FrequencyResult r = solver.solve(omega, {0.5 * kPi});
      a44.push_back(r.added_mass(3, 3));
      b44.push_back(r.damping(3, 3));
      x4.push_back(std::abs(r.excitation(3, 0)));
      MESSAGE("omega " << omega << ": A44 " << a44.back() << " kg m^2, B44 " << b44.back() << " kg m^2/s, |X4| "
                       << x4.back() << " N");
    }
    for (std::size_t i = 0; i < a44.size(); ++i) {
      CAPTURE(lo + 0.05 * static_cast<double>(i));
      CHECK(a44[i] > 0.0);
      if (i == 0 || i + 1 == a44.size()) continue;
      for (const std::vector<double>* v : {&a44, &b44, &x4}) {
        CHECK((*v)[i] <= 1.5 * std::max((*v)[i - 1], (*v)[i + 1]));
      }
    }
  }
}

}  // namespace ctvsim::bem
