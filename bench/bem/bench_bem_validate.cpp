// The WAMIT validation sweep of the panel solver: for one case (Sphere, Cylinder, Ellipsoid, RM3),
// N periods spread over WAMIT's range (default 12), solved in parallel; prints the largest error of
// A and B relative to each coefficient's largest magnitude over frequency, and of |X| (relative)
// and phase where |X| exceeds 5% of its maximum, and the Haskind difference. Pairs (i, j) where
// WAMIT's own A or B is not reciprocal beyond the two tolerances are listed and not compared.
// Usage: bench_bem_validate CASE [N | T1.0 T2.0 ...] (periods written with a decimal point: the WAMIT
// periods nearest to them, in s).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include <tbb/parallel_for.h>

#include "physics/bem/bem_solver.hpp"
#include "tests/physics/bem/bem_test_support.hpp"

using namespace ctvsim::bem;

// Runs the sweep and prints the figures.
int main(int argc, char** argv) {
  if (argc < 2 || !test::have_wamit()) {
    std::printf("usage: bench_bem_validate Sphere|Cylinder|Ellipsoid|RM3 [N | T1.0 T2.0 ...] (reads tests/data/wamit)\n");
    return argc < 2 ? 2 : 0;
  }
  const std::string name = argv[1];
  std::vector<double> wanted_s;
  for (int k = 2; k < argc; ++k) {
    if (std::string(argv[k]).find('.') != std::string::npos) wanted_s.push_back(std::stod(argv[k]));
  }
  const int count = argc > 2 && wanted_s.empty() ? std::stoi(argv[2]) : 12;
  struct Case {
    std::string folder, stem;
    std::vector<std::pair<std::string, double>> files;
    double depth;
  };
  const double inf = std::numeric_limits<double>::infinity();
  const std::vector<Case> cases{{"Sphere", "sphere", {{"sphere.gdf", -2.0}}, 50.0},
                                {"Cylinder", "cyl", {{"cyl.gdf", 0.0}}, 3.0},
                                {"Ellipsoid", "ellipsoid", {{"ellipsoid.gdf", 0.0}}, inf},
                                {"RM3", "rm3", {{"float.gdf", -0.72}, {"spar.gdf", -21.29}}, inf}};
  const Case* c = nullptr;
  for (const Case& k : cases) c = k.folder == name ? &k : c;
  if (c == nullptr) {
    std::printf("unknown case %s\n", name.c_str());
    return 2;
  }
  std::vector<BemBody> bodies;
  for (const auto& [file, z] : c->files) {
    BemBody body;
    body.name = file;
    body.position_m = Eigen::Vector3d(0, 0, z);
    body.mesh = without_waterplane_panels(test::load_gdf(c->folder, file).mesh, body.position_m);
    bodies.push_back(body);
  }
  BemSettings settings;
  settings.water_density_kg_m3 = 1.0;
  settings.water_depth_m = c->depth;
  const BemSolver solver(bodies, settings);
  const int modes = solver.mode_count();
  const auto w1 = test::read_wamit_1(test::wamit_dir() / c->folder / (c->stem + ".1"));
  const auto w3 = test::read_wamit_3(test::wamit_dir() / c->folder / (c->stem + ".3"));
  std::vector<double> periods;
  for (double p : w1.periods_s) {
    if (p > 0.0) periods.push_back(p);
  }
  // Spread over frequency: every (size / count)-th WAMIT period, skipping the longest ones.
  std::vector<double> chosen;
  if (wanted_s.empty()) {
    for (int k = 0; k < count; ++k) chosen.push_back(periods[periods.size() * (2 * k + 1) / (2 * count)]);
  }
  for (double wanted : wanted_s) {
    double nearest = periods.front();
    for (double p : periods) nearest = std::abs(p - wanted) < std::abs(nearest - wanted) ? p : nearest;
    chosen.push_back(nearest);
  }
  const test::WamitRadiationScales scales = test::wamit_radiation_scales(w1, modes);
  const Eigen::MatrixXd& a_max = scales.a_max;
  const Eigen::MatrixXd& b_max = scales.b_max;
  Eigen::VectorXd x_max = Eigen::VectorXd::Zero(modes);
  for (const auto& [key, x] : w3.value) x_max(std::get<2>(key) - 1) = std::max(x_max(std::get<2>(key) - 1), std::abs(x));
  std::vector<FrequencyResult> results(chosen.size());
  tbb::parallel_for(std::size_t{0}, chosen.size(),
                    [&](std::size_t k) { results[k] = solver.solve(2.0 * std::numbers::pi / chosen[k], {0.0}); });
  std::printf("%s: %zu body + %zu lid panels, %zu periods from %.3f to %.3f s\n", name.c_str(),
              solver.model().body_panel_count, solver.model().panels.size() - solver.model().body_panel_count,
              chosen.size(), *std::min_element(chosen.begin(), chosen.end()),
              *std::max_element(chosen.begin(), chosen.end()));
  int not_reciprocal = 0;
  for (int i = 0; i < modes; ++i) {
    for (int j = 0; j < modes; ++j) {
      const bool significant = a_max(i, j) >= 1e-3 * a_max.maxCoeff() || b_max(i, j) >= 1e-3 * b_max.maxCoeff();
      const bool reciprocal = scales.reciprocal(i, j, false, 0.03) && scales.reciprocal(i, j, true, 0.03);
      if (significant && !reciprocal) {
        const char* lead = "  not compared (WAMIT's A_ij, A_ji or B_ij, B_ji differ by more than 2 x 3%):";
        std::printf("%s (%d,%d)", not_reciprocal == 0 ? lead : "", i + 1, j + 1);
        ++not_reciprocal;
      }
    }
  }
  if (not_reciprocal > 0) std::printf("\n");
  double worst_a = 0.0, worst_b = 0.0, worst_x = 0.0, worst_phase = 0.0, worst_haskind = 0.0;
  // Per mode over all periods: A_ii and B_ii relative to their largest magnitude, |X_i| relative.
  Eigen::VectorXd mode_a = Eigen::VectorXd::Zero(modes), mode_b = mode_a, mode_x = mode_a;
  for (std::size_t k = 0; k < chosen.size(); ++k) {
    const double p = chosen[k];
    const FrequencyResult& r = results[k];
    double ea = 0.0, eb = 0.0, ex = 0.0, ep = 0.0, eh = 0.0;
    int ia = 0, ja = 0, ib = 0, jb = 0, ix = 0, iphase = 0;  // where the largest errors are (1-based)
    for (int i = 1; i <= modes; ++i) {
      for (int j = 1; j <= modes; ++j) {
        if (a_max(i - 1, j - 1) < 1e-3 * a_max.maxCoeff()) continue;
        const auto it = w1.value.find({p, i, j});
        if (it == w1.value.end()) continue;
        if (!scales.reciprocal(i - 1, j - 1, false, 0.03)) continue;
        const double da = std::abs(r.added_mass(i - 1, j - 1) - it->second.first) / a_max(i - 1, j - 1);
        if (i == j) mode_a(i - 1) = std::max(mode_a(i - 1), da);
        if (da > ea) {
          ea = da;
          ia = i;
          ja = j;
        }
        if (b_max(i - 1, j - 1) >= 1e-3 * b_max.maxCoeff() && scales.reciprocal(i - 1, j - 1, true, 0.03)) {
          const double db = std::abs(r.damping(i - 1, j - 1) / r.omega_rad_s - it->second.second) / b_max(i - 1, j - 1);
          if (i == j) mode_b(i - 1) = std::max(mode_b(i - 1), db);
          if (db > eb) {
            eb = db;
            ib = i;
            jb = j;
          }
        }
      }
      const auto it = w3.value.find({p, 0.0, i});
      if (it == w3.value.end() || x_max(i - 1) < 1e-3 * x_max.maxCoeff() || std::abs(it->second) < 0.05 * x_max(i - 1)) continue;
      const std::complex<double> x = r.excitation(i - 1, 0) / 9.81;
      const double dx = std::abs(std::abs(x) - std::abs(it->second)) / std::abs(it->second);
      const double dp = std::abs(std::arg(x / it->second)) * 180.0 / std::numbers::pi;
      mode_x(i - 1) = std::max(mode_x(i - 1), dx);
      if (dx > ex) {
        ex = dx;
        ix = i;
      }
      if (dp > ep) {
        ep = dp;
        iphase = i;
      }
      eh = std::max(eh, std::abs(r.haskind(i - 1, 0) - r.excitation(i - 1, 0)) / std::abs(r.excitation(i - 1, 0)));
    }
    std::printf("  T %8.4f s: A %5.2f%% (%d,%d)  B %5.2f%% (%d,%d)  |X| %5.2f%% (%d)  phase %5.2f deg (%d)  Haskind %5.2f%%"
                "   (%.1f + %.1f s)\n",
                p, 100 * ea, ia, ja, 100 * eb, ib, jb, 100 * ex, ix, ep, iphase, 100 * eh, r.assembly_s, r.solve_s);
    worst_a = std::max(worst_a, ea);
    worst_b = std::max(worst_b, eb);
    worst_x = std::max(worst_x, ex);
    worst_phase = std::max(worst_phase, ep);
    worst_haskind = std::max(worst_haskind, eh);
  }
  std::printf("  per mode (A_ii, B_ii, |X_i| in %%):");
  for (int i = 0; i < modes; ++i) {
    std::printf(" %d: %.1f %.1f %.1f;", i + 1, 100 * mode_a(i), 100 * mode_b(i), 100 * mode_x(i));
  }
  std::printf("\n");
  std::printf("%s worst: A %.2f%%  B %.2f%%  |X| %.2f%%  phase %.2f deg  Haskind %.2f%%\n", name.c_str(), 100 * worst_a,
              100 * worst_b, 100 * worst_x, worst_phase, 100 * worst_haskind);
  return 0;
}
