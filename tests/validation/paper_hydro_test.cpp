// The committed paper-case databases (campaigns/hydro/ctv25_*) against a coarse recomputation of the
// same geometry with the panel solver, against their run files' hydrostatics and against the
// far-field energy relation between damping and excitation, the committed mesh against Table 1's
// hydrostatics, and the run files against the vessel and landing files.
#include <doctest/doctest.h>

#include <cmath>
#include <complex>
#include <fstream>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "physics/bem/bem_solver.hpp"
#include "physics/bem/body_generators.hpp"
#include "physics/bem/catamaran_mesh.hpp"
#include "physics/bem/hydrostatics.hpp"
#include "physics/hydro/database.hpp"
#include "physics/hydro/wamit_reader.hpp"
#include "physics/waves/dispersion.hpp"

namespace {

using nlohmann::json;

const std::string kHydroDir = std::string(CTVSIM_SOURCE_DIR) + "/campaigns/hydro/";

// The JSON file at PATH.
json read_json(const std::string& path) {
  std::ifstream in(path);
  REQUIRE_MESSAGE(in.good(), "cannot open ", path);
  return json::parse(in);
}

// The committed bem run file NAME (campaigns/hydro/NAME.json).
json read_run_file(const std::string& name) { return read_json(kHydroDir + name + ".json"); }

// The catamaran generator parameters of a run file's mesh object.
ctvsim::bem::CatamaranSpec catamaran_spec(const json& mesh) {
  ctvsim::bem::CatamaranSpec s;
  s.length_m = mesh.at("length_m").get<double>();
  s.demihull_beam_m = mesh.at("demihull_beam_m").get<double>();
  s.draft_m = mesh.at("draft_m").get<double>();
  s.hull_separation_m = mesh.at("hull_separation_m").get<double>();
  s.bilge_radius_m = mesh.at("bilge_radius_m").get<double>();
  s.deadrise_deg = mesh.at("deadrise_deg").get<double>();
  s.bow_length_m = mesh.at("bow_length_m").get<double>();
  s.bow_exponent = mesh.at("bow_exponent").get<double>();
  s.forefoot_rise = mesh.at("forefoot_rise").get<double>();
  s.stern_length_m = mesh.at("stern_length_m").get<double>();
  s.stern_beam_fraction = mesh.at("stern_beam_fraction").get<double>();
  s.stations = mesh.at("stations").get<int>();
  s.panels_side = mesh.at("panels_side").get<int>();
  s.panels_bilge = mesh.at("panels_bilge").get<int>();
  s.panels_bottom = mesh.at("panels_bottom").get<int>();
  return s;
}

// A 3-vector of a JSON array (m).
Eigen::Vector3d vector3(const json& a) { return {a.at(0).get<double>(), a.at(1).get<double>(), a.at(2).get<double>()}; }

// Index of the value closest to X in V.
std::size_t nearest(const std::vector<double>& v, double x) {
  std::size_t best = 0;
  for (std::size_t i = 1; i < v.size(); ++i) {
    if (std::abs(v[i] - x) < std::abs(v[best] - x)) best = i;
  }
  return best;
}

}  // namespace

TEST_CASE("paper CTV mesh: hydrostatics within 5% of Table 1 (displacement, K33, K44, K55)") {
  const json run = read_run_file("ctv25_pile");
  const json& ctv = run.at("bodies").at(0);
  const ctvsim::bem::PanelMesh mesh = ctvsim::bem::make_catamaran_mesh(catamaran_spec(ctv.at("mesh")));
  ctvsim::bem::MassProperties mass;
  mass.mass_kg = ctv.at("mass_kg").get<double>();
  mass.cog_m = vector3(ctv.at("cog_m"));
  const ctvsim::bem::Hydrostatics h =
      ctvsim::bem::compute_hydrostatics(mesh, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), 1025.0, 9.81, mass);
  // Table 1: displacement 100 t, K33 940 kN/m, K44 10,500 kN m, K55 32,500 kN m.
  CHECK(h.volume_mean_m3 * 1025.0 == doctest::Approx(100.0e3).epsilon(0.05));
  CHECK(h.restoring(2, 2) == doctest::Approx(940.0e3).epsilon(0.05));
  CHECK(h.restoring(3, 3) == doctest::Approx(10.5e6).epsilon(0.05));
  CHECK(h.restoring(4, 4) == doctest::Approx(32.5e6).epsilon(0.05));
  // G above the centre of buoyancy within 5 cm: the free vessel's trim is below 0.1 deg.
  CHECK(std::abs(h.centre_of_buoyancy_m.x() - mass.cog_m.x()) < 0.05);
}

TEST_CASE("paper databases: computed from the committed run files (volume and restoring of the .out and .hst)") {
  for (const char* name : {"ctv25_pile", "ctv25_alone"}) {
    CAPTURE(name);
    const json run = read_run_file(name);
    const json& ctv = run.at("bodies").at(0);
    const ctvsim::bem::PanelMesh mesh = ctvsim::bem::make_catamaran_mesh(catamaran_spec(ctv.at("mesh")));
    ctvsim::bem::MassProperties mass;
    mass.mass_kg = ctv.at("mass_kg").get<double>();
    mass.cog_m = vector3(ctv.at("cog_m"));
    const ctvsim::bem::Hydrostatics h =
        ctvsim::bem::compute_hydrostatics(mesh, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), 1025.0, 9.81, mass);
    const ctvsim::hydro::HydroDatabase db = ctvsim::hydro::read_wamit(kHydroDir + name);
    REQUIRE(!db.bodies.empty());
    REQUIRE(db.restoring.has_value());
    // The files hold 6-7 significant digits: a database from another mesh differs in the 3rd.
    CHECK(db.bodies[0].volume_m3 == doctest::Approx(h.volume_mean_m3).epsilon(1e-5));
    CHECK((db.bodies[0].position_m - vector3(ctv.at("position_m"))).norm() < 1e-4);
    for (const auto& [i, j] : {std::pair{2, 2}, std::pair{3, 3}, std::pair{4, 4}, std::pair{2, 4}}) {
      CAPTURE(i);
      CAPTURE(j);
      CHECK((*db.restoring)(i, j) == doctest::Approx(h.restoring(i, j)).epsilon(1e-5));
    }
  }
}

TEST_CASE("paper case: run files, vessel and landing place the CTV consistently") {
  const json vessel = read_json(std::string(CTVSIM_SOURCE_DIR) + "/campaigns/vessels/ctv25.json");
  const json landing = read_json(std::string(CTVSIM_SOURCE_DIR) + "/campaigns/landings/monopile6.json");
  const json pile_run = read_run_file("ctv25_pile");
  const json alone_run = read_run_file("ctv25_alone");
  const json& ctv = pile_run.at("bodies").at(0);
  // Both databases describe the same vessel at the same place.
  CHECK(alone_run.at("bodies").at(0) == ctv);
  // Mass, G and radii of gyration of the run files are the vessel file's.
  CHECK(ctv.at("mass_kg").get<double>() == doctest::Approx(1e3 * vessel.at("mass_t").get<double>()));
  CHECK((vector3(ctv.at("cog_m")) - vector3(vessel.at("centre_of_gravity_m"))).norm() < 1e-9);
  CHECK((vector3(ctv.at("radii_of_gyration_m")) - vector3(vessel.at("radii_of_gyration_m"))).norm() < 1e-9);
  // The hull's origin sits where the fender's front touches the landing tubes (x along the centre line).
  const json& fender = vessel.at("fender");
  const json& tubes = landing.at("tubes");
  const double x_touch_W_m = tubes.at("x_m").get<double>() - 0.5 * tubes.at("diameter_m").get<double>();
  const double x_fender_front_B_m = vector3(fender.at("position_m")).x() + fender.at("radius_m").get<double>();
  CHECK(vector3(ctv.at("position_m")).x() + x_fender_front_B_m == doctest::Approx(x_touch_W_m).epsilon(1e-9));
  // The fender stands ahead of the waterline stem, the propellers inside the waterline length.
  const double half_length_m = 0.5 * ctv.at("mesh").at("length_m").get<double>();
  CHECK(vector3(fender.at("position_m")).x() > half_length_m);
  for (const json& propeller : vessel.at("propulsion").at("propellers_m")) {
    CHECK(std::abs(vector3(propeller).x()) < half_length_m);
    CHECK(std::abs(std::abs(vector3(propeller).y()) - 0.5 * ctv.at("mesh").at("hull_separation_m").get<double>()) < 1e-9);
  }
  // The pile's wall stands clear of the stems (the pile's axis from the landing's pile diameter).
  const json& pile = pile_run.at("bodies").at(1);
  CHECK(pile.at("mesh").at("radius_m").get<double>() == doctest::Approx(0.5 * landing.at("pile_diameter_m").get<double>()));
  const double x_pile_wall_W_m = vector3(pile.at("position_m")).x() - pile.at("mesh").at("radius_m").get<double>();
  CHECK(x_pile_wall_W_m > tubes.at("x_m").get<double>() + 0.5 * tubes.at("diameter_m").get<double>());
  CHECK(vector3(ctv.at("position_m")).x() + half_length_m < x_pile_wall_W_m - 1.0);
}

TEST_CASE("paper CTV + pile database: a coarse recomputation agrees with the committed files") {
  const json run = read_run_file("ctv25_pile");
  const ctvsim::hydro::HydroDatabase committed = ctvsim::hydro::read_wamit(kHydroDir + "ctv25_pile");

  // The committed geometry at about 40% of the panels (docs/paper-case/hydro.md, mesh "C").
  json ctv_mesh = run.at("bodies").at(0).at("mesh");
  ctv_mesh["stations"] = 16;
  ctv_mesh["panels_side"] = 1;
  ctv_mesh["panels_bilge"] = 2;
  ctv_mesh["panels_bottom"] = 1;
  const json& pile = run.at("bodies").at(1);
  ctvsim::bem::VerticalCylinderSpec pile_spec;
  pile_spec.radius_m = pile.at("mesh").at("radius_m").get<double>();
  pile_spec.draft_m = pile.at("mesh").at("draft_m").get<double>();
  pile_spec.bottom_mounted = true;
  pile_spec.panels_around = 16;
  pile_spec.panels_down = 5;

  std::vector<ctvsim::bem::BemBody> bodies(2);
  bodies[0].name = "ctv";
  bodies[0].mesh = ctvsim::bem::make_catamaran_mesh(catamaran_spec(ctv_mesh));
  bodies[0].position_m = vector3(run.at("bodies").at(0).at("position_m"));
  const json& lid = run.at("bodies").at(0).at("damping_lid");  // the run file's damping lid
  bodies[0].damping_lid = ctvsim::bem::DampingLidSpec{};
  bodies[0].damping_lid->epsilon = lid.at("epsilon").get<double>();
  bodies[0].damping_lid->panel_size_m = lid.at("panel_size_m").get<double>();
  bodies[1].name = "pile";
  bodies[1].mesh = ctvsim::bem::make_vertical_cylinder_mesh(pile_spec);
  bodies[1].position_m = vector3(pile.at("position_m"));
  bodies[1].fixed = true;
  ctvsim::bem::BemSettings settings;
  settings.water_depth_m = run.at("water_depth_m").get<double>();
  settings.lid.panel_size_m = run.value("lid_panel_size_m", 0.0);
  const ctvsim::bem::BemSolver solver(bodies, settings);

  const double beta_head = std::numbers::pi;  // head seas (heading 0 deg = propagation 180 deg)
  const double beta_beam = 0.5 * std::numbers::pi;
  const std::size_t ib_head = nearest(committed.beta_rad, beta_head);
  const std::size_t ib_beam = nearest(committed.beta_rad, beta_beam);
  REQUIRE(std::abs(committed.beta_rad[ib_head] - beta_head) < 1e-6);
  REQUIRE(std::abs(committed.beta_rad[ib_beam] - beta_beam) < 1e-6);

  // Largest magnitude over the committed frequencies: the scale of each coefficient's tolerance.
  auto max_over = [&](auto&& value) {
    double m = 0.0;
    for (std::size_t iw = 0; iw < committed.omega_rad_s.size(); ++iw) m = std::max(m, std::abs(value(iw)));
    return m;
  };
  // Tolerance: 5% of each coefficient's largest magnitude over frequency. The mesh-C vs committed
  // differences measured at these frequencies (docs/paper-case/hydro.md) are at most 3.7% (beam-sea
  // |X4| at 2.2 rad/s) and 2.1% (A55 at 2.2 rad/s), the others below 1%.
  constexpr double kTolerance = 0.05;
  // A wave period of the lowest pitch-heave response region and one at the heave/pitch resonance.
  for (const double omega : {1.0, 2.2}) {
    CAPTURE(omega);
    const std::size_t iw = nearest(committed.omega_rad_s, omega);
    REQUIRE(std::abs(committed.omega_rad_s[iw] - omega) < 1e-3);
    const ctvsim::bem::FrequencyResult r = solver.solve(committed.omega_rad_s[iw], {beta_head, beta_beam});
    for (const int dof : {0, 2, 4}) {
      CAPTURE(dof);
      const double a_scale = max_over([&](std::size_t k) { return committed.added_mass[k](dof, dof); });
      const double b_scale = max_over([&](std::size_t k) { return committed.damping[k](dof, dof); });
      CHECK(std::abs(r.added_mass(dof, dof) - committed.added_mass[iw](dof, dof)) < kTolerance * a_scale);
      CHECK(std::abs(r.damping(dof, dof) - committed.damping[iw](dof, dof)) < kTolerance * b_scale);
      const double x_scale = max_over([&](std::size_t k) { return committed.excitation->value[k](dof, ib_head); });
      CHECK(std::abs(std::abs(r.excitation(dof, 0)) - std::abs(committed.excitation->value[iw](dof, ib_head))) <
            kTolerance * x_scale);
    }
    const double x4_scale = max_over([&](std::size_t k) { return committed.excitation->value[k](3, ib_beam); });
    CHECK(std::abs(std::abs(r.excitation(3, 1)) - std::abs(committed.excitation->value[iw](3, ib_beam))) <
          kTolerance * x4_scale);
  }
}

// Newman (1962): the power a mode radiates to infinity is
// B_far,jj = k / (8 pi rho g C_g) int_0^2pi |X_j(beta)|^2 dbeta (C_g the group velocity), for the
// vessel alone and with the fixed pile alike (both symmetric about y = 0: twice the integral over
// the committed 0-180 deg, trapezoidal at 5 deg). The damping lid in the gap dissipates the rest
// of the work, so B_jj >= B_far,jj (equality without a lid; the balance with the lid's dissipation
// is tests/physics/bem/damping_lid_test.cpp's). An independent check of the radiation against the
// diffraction solution, up to 2.4 rad/s, within 1% (heave, roll, pitch) and 2.5% (surge, sway,
// yaw) of each B_jj's largest value over frequency.
TEST_CASE("paper databases: damping and far-field excitation satisfy the energy inequality") {
  for (const std::string name : {"ctv25_alone", "ctv25_pile"}) {
    CAPTURE(name);
    const ctvsim::hydro::HydroDatabase db = ctvsim::hydro::read_wamit(kHydroDir + name);
    REQUIRE(db.excitation.has_value());
    REQUIRE(db.beta_rad.size() == 37u);
    REQUIRE(std::abs(db.beta_rad.back() - db.beta_rad.front() - std::numbers::pi) < 1e-9);
    const ctvsim::waves::Water water{db.depth_m, db.g_m_s2};
    for (int dof = 0; dof < 6; ++dof) {
      CAPTURE(dof);
      double scale = 0.0;
      for (const Eigen::MatrixXd& b : db.damping) scale = std::max(scale, b(dof, dof));
      const double tolerance = dof == 2 || dof == 3 || dof == 4 ? 0.01 : 0.025;
      for (std::size_t iw = 0; iw < db.omega_rad_s.size(); ++iw) {
        const double omega = db.omega_rad_s[iw];
        if (omega > 2.4 + 1e-9) continue;
        CAPTURE(omega);
        const double k = ctvsim::waves::wavenumber_rad_m(omega, water), kh = k * db.depth_m;
        const double group_velocity = omega / (2.0 * k) * (1.0 + 2.0 * kh / std::sinh(2.0 * kh));
        double integral = 0.0;
        for (std::size_t ib = 0; ib + 1 < db.beta_rad.size(); ++ib) {
          const double x0 = std::norm(db.excitation->value[iw](dof, static_cast<Eigen::Index>(ib)));
          const double x1 = std::norm(db.excitation->value[iw](dof, static_cast<Eigen::Index>(ib + 1)));
          integral += 0.5 * (x0 + x1) * (db.beta_rad[ib + 1] - db.beta_rad[ib]);
        }
        const double far_field = k / (8.0 * std::numbers::pi * db.rho_kg_m3 * db.g_m_s2 * group_velocity) * 2.0 * integral;
        CHECK(far_field <= db.damping[iw](dof, dof) + tolerance * scale);
      }
    }
  }
}
