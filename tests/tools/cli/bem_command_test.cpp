// Tests of tools/cli/command_bem.cpp through the built ctvsim executable: a floating hemisphere
// beside a bottom-mounted pile, its WAMIT files read back through physics/hydro's reader
// (A, B, the limits, excitation and its parts, restoring, volume) against the panel solver run in
// this process on the same meshes; the bottom-mounted cylinder takes the water depth as its draft.
#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <numbers>
#include <string>

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

#include "physics/bem/bem_solver.hpp"
#include "physics/bem/body_generators.hpp"
#include "physics/bem/gdf_format.hpp"
#include "physics/hydro/wamit_reader.hpp"

namespace {

namespace fs = std::filesystem;

constexpr double kDepth_m = 8.0;
constexpr double kRho_kg_m3 = 1025.0;

// The ctvsim executable of this build.
fs::path ctvsim_binary() { return fs::path(CTVSIM_BINARY_DIR) / "bin" / "ctvsim"; }

// A fresh empty directory under the system temporary directory.
fs::path make_temp_dir(const char* tag) {
  std::string pattern = (fs::temp_directory_path() / (std::string("ctvsim-") + tag + "-XXXXXX")).string();
  REQUIRE(mkdtemp(pattern.data()) != nullptr);
  return pattern;
}

// The whole content of FILE.
std::string read_text(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// Exit code and stderr of `ctvsim bem RUN` run in WORK_DIR (stdout and stderr kept there).
std::pair<int, std::string> run_bem(const fs::path& work_dir, const std::string& run_file) {
  REQUIRE_MESSAGE(fs::exists(ctvsim_binary()), "ctvsim is not built: " << ctvsim_binary());
  const std::string command = "cd '" + work_dir.string() + "' && '" + ctvsim_binary().string() + "' bem " + run_file +
                              " > stdout.txt 2> stderr.txt";
  const int status = std::system(command.c_str());
  REQUIRE(WIFEXITED(status));
  return {WEXITSTATUS(status), read_text(work_dir / "stderr.txt")};
}

// The run file: a hemisphere (moving) and a bottom-mounted pile (fixed) in 8 m of water.
nlohmann::json run_file_json() {
  return {{"water_depth_m", kDepth_m},
          {"water_density_kg_m3", kRho_kg_m3},
          {"gravity_m_s2", 9.81},
          {"bodies",
           {{{"name", "buoy"},
             {"mesh", {{"generator", "hemisphere"}, {"radius_m", 1.0}, {"panels_around", 12}, {"panels_down", 4}}},
             {"position_m", {0.0, 0.0, 0.0}}},
            {{"name", "pile"},
             {"mesh",
              {{"generator", "vertical_cylinder"},
               {"radius_m", 0.5},
               {"bottom_mounted", true},
               {"panels_around", 12},
               {"panels_down", 4}}},
             {"position_m", {3.0, 0.0, 0.0}},
             {"fixed", true}}}},
          {"periods_s", {5.0, 3.0}},
          {"headings_deg", {0.0, 90.0}},
          {"output_prefix", "out/db"}};
}

// Writes TEXT to FILE.
void write_text(const fs::path& file, const std::string& text) {
  std::ofstream out(file, std::ios::binary);
  out << text;
}

// Largest |a - b| over largest |b| (1 when b is zero and a is not).
template <typename M>
double relative_difference(const M& a, const M& b) {
  const double scale = b.cwiseAbs().maxCoeff();
  const double d = (a - b).cwiseAbs().maxCoeff();
  return scale > 0.0 ? d / scale : (d > 0.0 ? 1.0 : 0.0);
}

}  // namespace

TEST_CASE("ctvsim bem: WAMIT files read back through physics/hydro equal the solver's A, B, X and hydrostatics") {
  const fs::path work = make_temp_dir("bem");
  write_text(work / "run.json", run_file_json().dump(2));
  const auto [exit_code, err] = run_bem(work, "run.json");
  INFO(err);
  REQUIRE(exit_code == 0);

  // The same bodies solved here, with the pile's draft equal to the water depth.
  using namespace ctvsim::bem;
  BemBody buoy;
  buoy.name = "buoy";
  buoy.mesh = without_waterplane_panels(make_hemisphere_mesh(1.0, 12, 4), buoy.position_m);
  BemBody pile;
  pile.name = "pile";
  VerticalCylinderSpec spec;
  spec.radius_m = 0.5;
  spec.draft_m = kDepth_m;
  spec.bottom_mounted = true;
  spec.panels_around = 12;
  spec.panels_down = 4;
  pile.position_m = Eigen::Vector3d(3.0, 0.0, 0.0);
  pile.mesh = without_waterplane_panels(make_vertical_cylinder_mesh(spec), pile.position_m);
  pile.fixed = true;
  BemSettings settings;
  settings.water_depth_m = kDepth_m;
  settings.water_density_kg_m3 = kRho_kg_m3;
  const BemSolver solver({buoy, pile}, settings);

  // The generated pile mesh reaches the sea bed.
  std::ifstream gdf_in(work / "out" / "db_pile.gdf");
  const GdfMesh pile_gdf = read_gdf(gdf_in, "db_pile.gdf");
  double z_min = 0.0;
  for (const Panel& p : pile_gdf.mesh.panels) {
    for (int k = 0; k < p.vertex_count; ++k) z_min = std::min(z_min, p.vertex_m[static_cast<std::size_t>(k)].z());
  }
  CHECK(z_min == doctest::Approx(-kDepth_m).epsilon(1e-9));
  CHECK(pile_gdf.mesh.panels.size() == pile.mesh.panels.size());

  ctvsim::hydro::WamitReadOptions options;
  options.rho_kg_m3 = kRho_kg_m3;
  const ctvsim::hydro::HydroDatabase db = ctvsim::hydro::read_wamit((work / "out" / "db").string(), options);
  REQUIRE(db.n_bodies == 1);
  CHECK(db.depth_m == doctest::Approx(kDepth_m));
  CHECK(db.g_m_s2 == doctest::Approx(9.81));
  REQUIRE(db.omega_rad_s.size() == 2);
  REQUIRE(db.beta_rad.size() == 2);
  CHECK(db.beta_rad[1] == doctest::Approx(0.5 * std::numbers::pi));
  REQUIRE(db.excitation.has_value());
  REQUIRE(db.froude_krylov.has_value());
  REQUIRE(db.scattering.has_value());
  REQUIRE(db.added_mass_zero.has_value());
  REQUIRE(db.added_mass_inf.has_value());
  REQUIRE(db.restoring.has_value());

  // Six significant digits in the files.
  const double tol = 2e-6;
  CHECK(relative_difference(*db.added_mass_zero, solver.limit_added_mass(false)) < tol);
  CHECK(relative_difference(*db.added_mass_inf, solver.limit_added_mass(true)) < tol);
  for (std::size_t k = 0; k < db.omega_rad_s.size(); ++k) {
    const double omega = db.omega_rad_s[k];
    CAPTURE(omega);
    const FrequencyResult r = solver.solve(omega, db.beta_rad);
    CHECK(2.0 * std::numbers::pi / omega == doctest::Approx(k == 0 ? 5.0 : 3.0).epsilon(1e-6));
    CHECK(relative_difference(db.added_mass[k], r.added_mass) < tol);
    CHECK(relative_difference(db.damping[k], r.damping) < tol);
    CHECK(relative_difference(db.excitation->value[k], r.excitation) < tol);
    CHECK(relative_difference(db.froude_krylov->value[k], r.froude_krylov) < tol);
    CHECK(relative_difference(db.scattering->value[k], r.scattering) < tol);
  }
  const Hydrostatics h = solver.hydrostatics()[0];
  CHECK(relative_difference(*db.restoring, Eigen::MatrixXd(h.restoring)) < tol);
  REQUIRE(db.bodies.size() == 1);
  CHECK(db.bodies[0].volume_m3 == doctest::Approx(h.volume_m3.z()).epsilon(tol));
  // The 48-panel polyhedron inside the unit hemisphere displaces a little less than 2 pi / 3.
  CHECK(db.bodies[0].volume_m3 == doctest::Approx(2.0 / 3.0 * std::numbers::pi).epsilon(0.1));
  fs::remove_all(work);
}

TEST_CASE("ctvsim bem: a bottom-mounted cylinder needs a finite depth and takes it as its draft") {
  const fs::path work = make_temp_dir("bem-bad");
  nlohmann::json run = run_file_json();
  run["bodies"][1]["mesh"]["draft_m"] = 5.0;
  write_text(work / "draft.json", run.dump(2));
  const auto [draft_code, draft_err] = run_bem(work, "draft.json");
  CHECK(draft_code == 2);
  CHECK(draft_err.find("draft.json: /bodies/1/mesh/draft_m: 5.0; allowed: the water depth 8 m") != std::string::npos);
  run = run_file_json();
  run["water_depth_m"] = "infinite";
  write_text(work / "deep.json", run.dump(2));
  const auto [deep_code, deep_err] = run_bem(work, "deep.json");
  CHECK(deep_code == 2);
  CHECK(deep_err.find("deep.json: /bodies/1/mesh/bottom_mounted: true; allowed: false in infinite depth") !=
        std::string::npos);
  // A number beyond a double's range is reported as invalid JSON (nlohmann throws out_of_range).
  write_text(work / "huge.json", "{\"water_depth_m\": 1E+4444}");
  const auto [huge_code, huge_err] = run_bem(work, "huge.json");
  CHECK(huge_code == 2);
  CHECK(huge_err.find("huge.json: not valid JSON") != std::string::npos);
  CHECK_FALSE(fs::exists(work / "out"));
  fs::remove_all(work);
}

TEST_CASE("ctvsim bem: a damping lid is checked: its keys, epsilon's range and a body with a gap") {
  const fs::path work = make_temp_dir("bem-lid");
  nlohmann::json run = run_file_json();
  run["bodies"][0]["damping_lid"] = {{"epsilon", 1.5}};
  write_text(work / "eps.json", run.dump(2));
  const auto [eps_code, eps_err] = run_bem(work, "eps.json");
  CHECK(eps_code == 2);
  CHECK(eps_err.find("eps.json: /bodies/0/damping_lid/epsilon: 1.5; allowed: a number from 0 to 1") != std::string::npos);
  run["bodies"][0]["damping_lid"] = {{"epsilon", 0.05}, {"width_m", 2.0}};
  write_text(work / "key.json", run.dump(2));
  const auto [key_code, key_err] = run_bem(work, "key.json");
  CHECK(key_code == 2);
  CHECK(key_err.find("key.json: /bodies/0/damping_lid/width_m: 2.0; allowed: one of the keys epsilon") != std::string::npos);
  run["bodies"][0]["damping_lid"] = {{"epsilon", 0.05}, {"x_min_m", 1.0}, {"x_max_m", -1.0}};
  write_text(work / "range.json", run.dump(2));
  const auto [range_code, range_err] = run_bem(work, "range.json");
  CHECK(range_code == 2);
  CHECK(range_err.find("range.json: /bodies/0/damping_lid/x_max_m: -1.0; allowed: a number above x_min_m = 1") !=
        std::string::npos);
  // The hemisphere has one waterline loop: no gap for a lid.
  run["bodies"][0]["damping_lid"] = {{"epsilon", 0.05}};
  write_text(work / "gap.json", run.dump(2));
  const auto [gap_code, gap_err] = run_bem(work, "gap.json");
  CHECK(gap_code == 2);
  CHECK(gap_err.find("gap.json: ") != std::string::npos);
  CHECK(gap_err.find("damping lid: the station") != std::string::npos);
  CHECK_FALSE(fs::exists(work / "out"));
  fs::remove_all(work);
}
