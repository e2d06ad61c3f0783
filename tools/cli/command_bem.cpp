// `ctvsim bem RUN.json`: computes a hydrodynamic database from panel meshes (issue 5) and writes it
// as WAMIT files PREFIX.1 .3 .3fk .3sc .hst .8 .out (plus PREFIX_<body>.gdf of generated meshes).
// The frequencies are solved in parallel (TBB); physics/bem itself is single-threaded.
#include <atomic>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <unistd.h>

#include <fmt/core.h>
#include <tbb/parallel_for.h>

#include "physics/bem/bem_database.hpp"
#include "physics/bem/bem_solver.hpp"
#include "physics/bem/gdf_format.hpp"
#include "physics/bem/mean_drift.hpp"
#include "physics/bem/rigid_body_motion.hpp"
#include "physics/bem/wamit_output.hpp"
#include "tools/cli/bem_run_file.hpp"
#include "tools/cli/commands.hpp"

namespace ctvsim::cli {
namespace {

// Writes text to PREFIX + extension.
void write_file(const std::filesystem::path& prefix, const std::string& extension, const std::string& text) {
  const std::filesystem::path path = prefix.string() + extension;
  std::ofstream out(path);
  out << text;
  if (!out) throw std::runtime_error(path.string() + ": cannot write");
}

// Runs the solver over all periods in parallel and writes the WAMIT files.
void run_bem(const BemRun& run) {
  const bem::BemSolver solver(run.bodies, run.settings);  // checks every mesh before any work
  const std::vector<bem::Hydrostatics> hydrostatics = solver.hydrostatics();
  const bool terminal = isatty(fileno(stderr)) != 0;
  bem::BemDatabase db;
  db.settings = run.settings;
  db.bodies = run.bodies;
  db.first_mode_of_body = solver.model().first_mode_of_body;
  db.hydrostatics = hydrostatics;
  db.headings_rad = run.headings_rad;
  for (std::size_t b = 0; b < run.bodies.size(); ++b) {
    db.body_panel_count.push_back(run.bodies[b].mesh.panels.size());
    std::size_t lid = 0;
    for (std::size_t i = solver.model().body_panel_count; i < solver.model().panels.size(); ++i) {
      lid += static_cast<std::size_t>(solver.model().body_of_panel[i]) == b ? 1 : 0;
    }
    db.lid_panel_count.push_back(lid);
  }
  std::fprintf(stderr, "ctvsim bem: %zu bodies, %zu body panels + %zu lid panels, %d modes, %zu periods, %zu headings\n",
               run.bodies.size(), solver.model().body_panel_count,
               solver.model().panels.size() - solver.model().body_panel_count, solver.mode_count(), run.periods_s.size(),
               run.headings_rad.size());
  db.frequencies.resize(run.periods_s.size());
  std::mutex print_mutex;
  std::atomic<int> done{0};
  const int total = static_cast<int>(run.periods_s.size()) + 2;
  // Index -1 and -2: the frequency limits; 0..n-1 the periods.
  tbb::parallel_for(-2, static_cast<int>(run.periods_s.size()), [&](int k) {
    std::string line;
    if (k < 0) {
      const bool infinite = k == -1;
      (infinite ? db.added_mass_infinite : db.added_mass_zero) = solver.limit_added_mass(infinite);
      line = infinite ? "omega = infinity" : "omega = 0";
    } else {
      const double period = run.periods_s[static_cast<std::size_t>(k)];
      const bem::FrequencyResult r = solver.solve(2.0 * std::numbers::pi / period, run.headings_rad);
      bem::DatabaseFrequency& f = db.frequencies[static_cast<std::size_t>(k)];
      f.period_s = period;
      f.omega_rad_s = r.omega_rad_s;
      f.wavenumber_1_m = r.wavenumber_1_m;
      f.added_mass = r.added_mass;
      f.damping = r.damping;
      f.excitation = r.excitation;
      f.froude_krylov = r.froude_krylov;
      f.scattering = r.scattering;
      f.haskind = r.haskind;
      if (run.drift) {
        Eigen::MatrixXcd motions = bem::motion_response(solver, hydrostatics, r);
        f.mean_drift = bem::far_field_mean_drift(solver, r, motions);
      }
      line = fmt::format("T = {:.3f} s: assembly {:.1f} s, solve {:.1f} s", period, r.assembly_s, r.solve_s);
    }
    const int finished = ++done;
    if (terminal) {
      const std::lock_guard<std::mutex> lock(print_mutex);
      std::fprintf(stderr, "  [%d/%d] %s\n", finished, total, line.c_str());
    }
  });
  std::ostringstream one, three, fk, sc, hst, eight, out;
  bem::write_wamit_1(one, db);
  bem::write_wamit_3(three, db, bem::ExcitationPart::kTotal);
  bem::write_wamit_3(fk, db, bem::ExcitationPart::kFroudeKrylov);
  bem::write_wamit_3(sc, db, bem::ExcitationPart::kScattering);
  bem::write_wamit_hst(hst, db);
  bem::write_wamit_out(out, db);
  if (!run.output_prefix.parent_path().empty()) std::filesystem::create_directories(run.output_prefix.parent_path());
  write_file(run.output_prefix, ".1", one.str());
  write_file(run.output_prefix, ".3", three.str());
  write_file(run.output_prefix, ".3fk", fk.str());
  write_file(run.output_prefix, ".3sc", sc.str());
  write_file(run.output_prefix, ".hst", hst.str());
  write_file(run.output_prefix, ".out", out.str());
  if (run.drift) {
    bem::write_wamit_8(eight, db);
    write_file(run.output_prefix, ".8", eight.str());
  }
  for (std::size_t b = 0; b < run.bodies.size(); ++b) {
    if (!run.generated[b]) continue;
    bem::GdfMesh gdf;
    gdf.header = "ctvsim bem generated mesh of " + run.bodies[b].name + " (wetted surface, mesh frame)";
    gdf.gravity_m_s2 = run.settings.gravity_m_s2;
    gdf.mesh = run.bodies[b].mesh;
    std::ostringstream text;
    bem::write_gdf(text, gdf);
    write_file(run.output_prefix, "_" + run.bodies[b].name + ".gdf", text.str());
  }
  std::fprintf(stderr, "ctvsim bem: wrote %s.{1,3,3fk,3sc,hst,out%s}\n", run.output_prefix.string().c_str(),
               run.drift ? ",8" : "");
}

}  // namespace

void add_bem_command(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand("bem", "computes a hydrodynamic database from panel meshes (WAMIT output files)");
  static std::string run_file;
  cmd->add_option("RUN", run_file, "Panel-solver run file (JSON)")->required();
  cmd->callback([&exit_code] {
    BemRun run;
    try {
      run = read_bem_run(run_file);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "ctvsim bem: %s\n", e.what());
      exit_code = kExitBadInput;
      return;
    }
    try {
      run_bem(run);
      exit_code = kExitDone;
    } catch (const std::invalid_argument& e) {
      std::fprintf(stderr, "ctvsim bem: %s: %s\n", run_file.c_str(), e.what());
      exit_code = kExitBadInput;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "ctvsim bem: %s\n", e.what());
      exit_code = kExitRunsFailed;
    }
  });
}

}  // namespace ctvsim::cli
