// Retardation functions: exact transforms of piecewise-linear damping (analytic reference), the
// inverse transforms rebuilding B(w) and A(w) of the validation runs.
#include "physics/hydro/retardation.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <utility>

#include "physics/hydro/wamit_reader.hpp"
#include "tests/physics/hydro/validation_data.hpp"

namespace ctvsim::hydro {
namespace {

constexpr double kPi = std::numbers::pi;

// One-mode radiation data with B(w) = B0 on [w1, w2] (ramps from 0 to B0 and back over one step).
RadiationData plateau(double b0, double w1, double w2, int n) {
  RadiationData d;
  for (int k = 0; k <= n; ++k) {
    const double w = w1 + (w2 - w1) * k / n;
    d.omega_rad_s.push_back(w);
    d.added_mass.push_back(Eigen::MatrixXd::Constant(1, 1, 1.0));
    d.damping.push_back(Eigen::MatrixXd::Constant(1, 1, (k == n) ? 0.0 : b0));
  }
  d.added_mass_inf = Eigen::MatrixXd::Constant(1, 1, 1.0);
  return d;
}

TEST_CASE("K of a piecewise-linear B equals its closed-form cosine transform") {
  // B = 0 at w = 0, linear to b0 at w1, flat to w2 - h, linear to 0 at w2:
  // K(t) = (2/pi) b0 [ (cos(w1 t) - 1)/(w1 t^2) + (cos((w2 - h) t) - cos(w2 t))/(h t^2) ].
  const double b0 = 3.0, w1 = 0.5, w2 = 4.0;
  const int n = 35;
  const double h = (w2 - w1) / n;
  RetardationOptions opt;
  opt.dt_s = 0.05;
  opt.memory_s = 20.0;
  opt.taper_fraction = 0.0;
  const RetardationFunctions k = retardation_functions(plateau(b0, w1, w2, n), opt);
  CHECK(k.at(0, 0, 0) == doctest::Approx((2.0 / kPi) * b0 * (w2 - h - w1 + 0.5 * w1 + 0.5 * h)).epsilon(1e-12));
  for (int s = 1; s < k.n_samples(); s += 7) {
    const double t = s * opt.dt_s;
    // Ramp up b0 [sin(w1 t)/t + (cos(w1 t) - 1)/(w1 t^2)], plateau b0 [sin((w2 - h) t) - sin(w1 t)]/t,
    // ramp down b0 [-sin((w2 - h) t)/t + (cos((w2 - h) t) - cos(w2 t))/(h t^2)]: the sines cancel.
    const double exact = (2.0 / kPi) * b0 *
                         ((std::cos(w1 * t) - 1.0) / (w1 * t * t) + (std::cos((w2 - h) * t) - std::cos(w2 * t)) / (h * t * t));
    CHECK(k.at(s, 0, 0) == doctest::Approx(exact).epsilon(1e-9).scale(1.0));
  }
}

TEST_CASE("taper window, decay and tail ratios are as documented") {
  RetardationOptions opt;
  opt.dt_s = 0.1;
  opt.memory_s = 10.0;
  opt.taper_fraction = 0.5;
  const RetardationFunctions k = retardation_functions(plateau(1.0, 0.5, 4.0, 35), opt);
  CHECK(k.n_samples() == 101);
  CHECK(k.at(100, 0, 0) == doctest::Approx(0.0).epsilon(1e-15));
  CHECK(k.tail_ratio(0, 0) == 0.0);
  CHECK(k.decay_ratio(0, 0) > 0.0);
  CHECK(k.decay_ratio(0, 0) < 1.0);
  CHECK_THROWS_AS(retardation_functions(plateau(1.0, 0.5, 4.0, 35), {0.0, 10.0, 0.2}), std::invalid_argument);
  CHECK_THROWS_AS(retardation_functions(plateau(1.0, 0.5, 4.0, 35), {0.1, 10.0, 1.5}), std::invalid_argument);
}

// Worst errors of B and A rebuilt from K over the significant pairs of DB: B at every database
// frequency relative to max|B_ij|; A (with the file's A_inf) relative to max|A_ij - A_inf,ij| over
// all frequencies, the error taken at the frequencies whose period fits twice in the memory (w >= 4 pi / T; below, the truncated memory
// cannot hold the low-frequency behaviour, e.g. the log growth of heave added mass in finite depth).
std::pair<double, double> rebuild_errors(const HydroDatabase& db, const RetardationOptions& opt) {
  const RadiationData data = radiation_data(db);
  const RetardationFunctions k = retardation_functions(data, opt);
  const auto pairs = significant_pairs(k, 1e-3);
  const int n = k.n_modes;
  Eigen::MatrixXd b_max = Eigen::MatrixXd::Zero(n, n), a_max = Eigen::MatrixXd::Zero(n, n);
  Eigen::MatrixXd b_err = Eigen::MatrixXd::Zero(n, n), a_err = Eigen::MatrixXd::Zero(n, n);
  for (std::size_t f = 0; f < data.omega_rad_s.size(); ++f) {
    const double w = data.omega_rad_s[f];
    const Eigen::MatrixXd b = damping_from_retardation(k, w);
    b_max = b_max.cwiseMax(data.damping[f].cwiseAbs());
    b_err = b_err.cwiseMax((b - data.damping[f]).cwiseAbs());
    a_max = a_max.cwiseMax((data.added_mass[f] - *data.added_mass_inf).cwiseAbs());
    if (w * k.memory_s < 4.0 * kPi || w > 0.9 * data.omega_rad_s.back()) continue;
    const Eigen::MatrixXd a = added_mass_from_retardation(k, *data.added_mass_inf, w);
    a_err = a_err.cwiseMax((a - data.added_mass[f]).cwiseAbs());
  }
  double worst_b = 0.0, worst_a = 0.0;
  for (const auto& [i, j] : pairs) {
    worst_b = std::max(worst_b, b_err(i, j) / b_max(i, j));
    worst_a = std::max(worst_a, a_err(i, j) / a_max(i, j));
  }
  return {worst_b, worst_a};
}

TEST_CASE("B(w) and A(w) rebuilt from K within 2% (sphere, ellipsoid; B also for RM3)") {
  REQUIRE_MESSAGE(test::have_validation_data(), "missing: the WAMIT reference runs (tests/data/wamit)");
  RetardationOptions opt;
  opt.dt_s = 0.02;
  opt.memory_s = 60.0;
  for (const auto& [folder, stem] : {std::pair<std::string, std::string>{"Sphere", "sphere"},
                                     std::pair<std::string, std::string>{"Ellipsoid", "ellipsoid"}}) {
    const auto [eb, ea] = rebuild_errors(read_wamit(test::validation_prefix(folder, stem)), opt);
    MESSAGE(folder << ": worst B error " << eb << " of max|B|, worst A error " << ea << " of max|A - A_inf|");
    CHECK(eb <= 0.02);
    CHECK(ea <= 0.02);
  }
  // RM3's spar has a nearly constant A(w) that stays 2.5% above its PER = 0 rows inside the band,
  // so A rebuilt with the file's A_inf cannot meet 2% of its variation: B only.
  const auto [eb, ea] = rebuild_errors(read_wamit(test::validation_prefix("RM3", "rm3")), opt);
  MESSAGE("RM3: worst B error " << eb << " of max|B| (A error " << ea << " of max|A - A_inf|, not checked)");
  CHECK(eb <= 0.02);
}

}  // namespace
TEST_CASE("an out-of-range sample request throws invalid_argument instead of overflowing") {
  const RadiationData d = plateau(1.0, 0.5, 2.0, 10);
  // memory / dt beyond int: 30 s / 1e-8 s (3e9 samples) and 1e9 s / 0.01 s (1e11).
  for (const auto& [dt_s, memory_s] : {std::pair{1e-8, 30.0}, std::pair{0.01, 1e9}, std::pair{1e-300, 1e300}}) {
    RetardationOptions o;
    o.dt_s = dt_s;
    o.memory_s = memory_s;
    INFO("dt = " << dt_s << " s, memory = " << memory_s << " s");
    CHECK_THROWS_WITH_AS(retardation_functions(d, o), doctest::Contains("allowed: at most 100000000"),
                         std::invalid_argument);
  }
  RetardationOptions o;
  o.memory_s = std::numeric_limits<double>::infinity();
  CHECK_THROWS_AS(retardation_functions(d, o), std::invalid_argument);
  o.memory_s = 0.015;
  CHECK_THROWS_AS(retardation_functions(d, o), std::invalid_argument);
  o.memory_s = 30.0;
  o.dt_s = 0.0;
  CHECK_THROWS_AS(retardation_functions(d, o), std::invalid_argument);
}

TEST_CASE("retardation_memory_bytes counts the weights and the kernels, finite for any request") {
  RetardationOptions o;
  o.dt_s = 0.01;
  o.memory_s = 30.0;
  CHECK(retardation_samples(o) == 3001.0);
  // 3001 samples x (50 frequencies + w = 0 + 40 tail nodes + 36 pairs) x 8 bytes.
  CHECK(retardation_memory_bytes(o, 6, 50) == 3001.0 * 127.0 * 8.0);
  o.tail_extent = 1.0;  // no tail
  CHECK(retardation_memory_bytes(o, 6, 50) == 3001.0 * 87.0 * 8.0);
  o.dt_s = 1e-8;
  CHECK(std::isfinite(retardation_memory_bytes(o, 6, 50)));
  CHECK(retardation_memory_bytes(o, 6, 50) > 1e12);
  // Within the bound the function's sample count is the same.
  o.dt_s = 0.01;
  o.tail_extent = 4.0;
  CHECK(retardation_functions(plateau(1.0, 0.5, 2.0, 10), o).n_samples() == 3001);
}

}  // namespace ctvsim::hydro
