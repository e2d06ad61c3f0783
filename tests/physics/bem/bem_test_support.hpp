// Helpers of the panel-solver tests: validation-file access and WAMIT .gdf loading.
#pragma once

#include <filesystem>
#include <fstream>
#include <string>

#include <Eigen/Dense>

#include "physics/bem/catamaran_mesh.hpp"
#include "physics/bem/gdf_format.hpp"

namespace ctvsim::bem::test {

// The WAMIT reference runs (tests/data/wamit).
inline std::filesystem::path wamit_dir() { return std::filesystem::path(CTVSIM_VALIDATION_DIR) / "wamit"; }

// True when the WAMIT validation runs are present.
inline bool have_wamit() { return std::filesystem::exists(wamit_dir() / "Sphere" / "sphere.gdf"); }

// Reads a validation .gdf (case folder / file name).
inline GdfMesh load_gdf(const std::string& folder, const std::string& file) {
  const auto path = wamit_dir() / folder / file;
  std::ifstream in(path);
  return read_gdf(in, path.filename().string());
}

// A catamaran with box sections (no bilge radius, deadrise, forefoot rise or stern taper) and a
// straight bow taper of bow_length_m; lengths in m, the generator's default panel counts.
inline CatamaranSpec box_catamaran(double length_m, double beam_m, double draft_m, double separation_m,
                                   double bow_length_m) {
  CatamaranSpec spec;
  spec.length_m = length_m;
  spec.demihull_beam_m = beam_m;
  spec.draft_m = draft_m;
  spec.hull_separation_m = separation_m;
  spec.bilge_radius_m = 0.0;
  spec.deadrise_deg = 0.0;
  spec.bow_length_m = bow_length_m;
  spec.bow_exponent = 1.0;
  spec.forefoot_rise = 0.0;
  spec.stern_length_m = 0.0;
  spec.stern_beam_fraction = 1.0;
  return spec;
}

}  // namespace ctvsim::bem::test

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <tuple>

namespace ctvsim::bem::test {

// One WAMIT .1 file: nondimensional A and B keyed by (period, i, j), i and j 1-based.
struct WamitRadiation {
  std::map<std::tuple<double, int, int>, std::pair<double, double>> value;  // (A bar, B bar)
  std::vector<double> periods_s;                                             // in file order
};

// One WAMIT .3 file: nondimensional excitation keyed by (period, heading deg, i).
struct WamitExcitation {
  std::map<std::tuple<double, double, int>, std::complex<double>> value;  // Re + i Im
};

// Reads a WAMIT .1 file.
inline WamitRadiation read_wamit_1(const std::filesystem::path& path) {
  WamitRadiation out;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream s(line);
    double period, a, b = 0.0;
    int i, j;
    if (!(s >> period >> i >> j >> a)) continue;
    s >> b;
    if (out.periods_s.empty() || out.periods_s.back() != period) out.periods_s.push_back(period);
    out.value[{period, i, j}] = {a, b};
  }
  return out;
}

// Reads a WAMIT .3 (or .3fk, .3sc) file.
inline WamitExcitation read_wamit_3(const std::filesystem::path& path) {
  WamitExcitation out;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream s(line);
    double period, beta, mod, phase, re, im;
    int i;
    if (!(s >> period >> beta >> i >> mod >> phase >> re >> im)) continue;
    out.value[{period, beta, i}] = {re, im};
  }
  return out;
}

// Largest magnitudes of a WAMIT .1 over its wave periods (PER > 0), the scales of the comparisons,
// and WAMIT's own departure from reciprocity (A_ij = A_ji, B_ij = B_ji in linear potential flow).
struct WamitRadiationScales {
  Eigen::MatrixXd a_max;  // (modes x modes) max over periods of |A bar_ij|
  Eigen::MatrixXd b_max;  // (modes x modes) max over periods of |B bar_ij|
  Eigen::MatrixXd a_gap;  // (modes x modes) max over periods of |A bar_ij - A bar_ji|
  Eigen::MatrixXd b_gap;  // (modes x modes) max over periods of |B bar_ij - B bar_ji|

  // Tolerance scale of A_ij (B_ij with damping true): its largest magnitude, at least 1e-3 of the
  // largest coefficient (coefficients zero by symmetry).
  double scale(int i, int j, bool damping) const {
    const Eigen::MatrixXd& m = damping ? b_max : a_max;
    return std::max(m(i, j), 1e-3 * m.maxCoeff());
  }

  // False when WAMIT's A_ij and A_ji (B with damping true) differ by more than the two tolerances
  // together (relative tolerance each): then no reciprocal solution can meet both, and the pair
  // tells nothing about the solver (RM3's float and spar share the wall r = 3 m, see bem_wamit_test).
  bool reciprocal(int i, int j, bool damping, double tolerance) const {
    const Eigen::MatrixXd& gap = damping ? b_gap : a_gap;
    return gap(i, j) <= tolerance * (scale(i, j, damping) + scale(j, i, damping));
  }
};

// The scales of the .1 file w for `modes` modes (0-based indices in the matrices).
inline WamitRadiationScales wamit_radiation_scales(const WamitRadiation& w, int modes) {
  WamitRadiationScales s;
  s.a_max = Eigen::MatrixXd::Zero(modes, modes);
  s.b_max = s.a_max;
  s.a_gap = s.a_max;
  s.b_gap = s.a_max;
  for (const auto& [key, ab] : w.value) {
    const auto [period, i, j] = key;
    if (period <= 0.0) continue;
    s.a_max(i - 1, j - 1) = std::max(s.a_max(i - 1, j - 1), std::abs(ab.first));
    s.b_max(i - 1, j - 1) = std::max(s.b_max(i - 1, j - 1), std::abs(ab.second));
    const auto transposed = w.value.find({period, j, i});
    const std::pair<double, double> t = transposed == w.value.end() ? std::pair{0.0, 0.0} : transposed->second;
    s.a_gap(i - 1, j - 1) = std::max(s.a_gap(i - 1, j - 1), std::abs(ab.first - t.first));
    s.b_gap(i - 1, j - 1) = std::max(s.b_gap(i - 1, j - 1), std::abs(ab.second - t.second));
  }
  s.a_gap = s.a_gap.cwiseMax(s.a_gap.transpose().eval());
  s.b_gap = s.b_gap.cwiseMax(s.b_gap.transpose().eval());
  return s;
}

}  // namespace ctvsim::bem::test
