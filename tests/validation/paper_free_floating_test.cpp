// The paper CTV (campaigns/paper-hs175.json: vessel, database, sea state) floating free in beam seas,
// without landing, thrust or drift, against a frequency-domain solution of the same database
// written here. Reference: with sway and yaw held at G (the engine's locks), the free DOFs
// q = (surge, heave, roll, pitch) of G and O's motion x_O = T q (physics/hydro/reference_point.hpp),
//   T^T [C - w^2 (M + A(w)) + i w (B(w) + B_eq e4 e4^T)] T q = T^T X(w, beta),
// A, B linear in frequency (real, smooth), X interpolated in frequency at each database heading with
// the incident phase at O taken out and put back, the quadratic roll damping b2 |p| p replaced by
// its stochastic linearisation B_eq = sqrt(8 / pi) sigma_p b2 (Gaussian roll rate p, solved by
// fixed-point iteration). The sway load the engine records (excitation + radiation) is
// F_y = X_2 + w^2 A_2j x_Oj - i w B_2j x_Oj. Variances sum the engine's own components,
// sigma^2 = sum_c a_c^2 / 2 |H(w_c, beta_c)|^2, with |H|^2 linear in heading between the database's.
// The time domain: the mean square over independent runs, each with its own wave phases.
#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>
#include <string>
#include <vector>

#include <doctest/doctest.h>

#include <Eigen/Dense>

#include "engine/model.hpp"
#include "engine/model_data.hpp"
#include "engine/ode_runtime.hpp"
#include "engine/run.hpp"
#include "physics/hydro/database.hpp"
#include "physics/hydro/excitation.hpp"
#include "physics/hydro/interpolation.hpp"
#include "physics/hydro/reference_point.hpp"
#include "physics/hydro/wamit_reader.hpp"
#include "physics/waves/dispersion.hpp"
#include "physics/waves/heading.hpp"
#include "scheduler/engine_job.hpp"
#include "tools/campaign/campaign_reader.hpp"

using namespace ctvsim;

namespace {

using Complex = std::complex<double>;

// Runs of the time domain (their mean square's standard error is printed).
constexpr int kRuns = 40;

// |H|^2 of roll (rad^2/m^2), roll rate ((rad/s)^2/m^2) and the sway load (N^2/m^2) at one frequency
// and every database heading.
struct HeadingResponses {
  std::vector<double> roll2, roll_rate2, sway_load2;
};

// The frequency-domain model of the free-floating, G-locked vessel.
class FrequencyDomain {
 public:
  // The database BODY, the engine's mass and restoring about O, G from O, water for k(w).
  FrequencyDomain(const hydro::BodyHydro& body, const engine::ModelData& m, const waves::Water& water)
      : body_(body), m_(m), water_(water), t_(hydro::motion_transform_to_O(m.p_OG_B_m)) {
    for (int d = 0; d < 6; ++d) {
      if (m.free[static_cast<std::size_t>(d)]) free_.push_back(d);
    }
    x_O_ = body.geometry ? body.geometry->position_m.x() : 0.0;
    y_O_ = body.geometry ? body.geometry->position_m.y() : 0.0;
  }

  // Responses at frequency W for roll damping B_EQ (N m s/rad) added to the database's.
  HeadingResponses at(double w, double b_eq) const {
    const hydro::FrequencyStencil f = hydro::frequency_stencil(body_.omega_rad_s, w);
    const hydro::Matrix6d a = (1.0 - f.w1) * body_.added_mass[static_cast<std::size_t>(f.i0)] +
                              f.w1 * body_.added_mass[static_cast<std::size_t>(f.i1)];
    hydro::Matrix6d b = (1.0 - f.w1) * body_.damping[static_cast<std::size_t>(f.i0)] +
                        f.w1 * body_.damping[static_cast<std::size_t>(f.i1)];
    hydro::Matrix6d b_total = b;
    b_total(3, 3) += b_eq + m_.extra_damping.linear[3];
    const Eigen::Matrix<Complex, 6, 6> z_O = (m_.C_O - w * w * (m_.M_rb_O + a)).cast<Complex>() +
                                             Complex(0.0, w) * b_total.cast<Complex>();
    const auto n = static_cast<Eigen::Index>(free_.size());
    Eigen::MatrixXcd t(6, n);
    for (Eigen::Index c = 0; c < n; ++c) t.col(c) = t_.col(free_[static_cast<std::size_t>(c)]).cast<Complex>();
    const Eigen::MatrixXcd z = t.transpose() * z_O * t;
    const Eigen::PartialPivLU<Eigen::MatrixXcd> lu(z);
    const double k0 = waves::wavenumber_rad_m(body_.omega_rad_s[static_cast<std::size_t>(f.i0)], water_);
    const double k1 = waves::wavenumber_rad_m(body_.omega_rad_s[static_cast<std::size_t>(f.i1)], water_);
    const double k = waves::wavenumber_rad_m(w, water_);
    HeadingResponses out;
    for (std::size_t h = 0; h < body_.beta_rad.size(); ++h) {
      const double beta = body_.beta_rad[h];
      const double path = x_O_ * std::cos(beta) + y_O_ * std::sin(beta);
      // X relative to the incident wave at O, linear in frequency, then back to the database origin.
      const hydro::Vector6cd x_at_O =
          (1.0 - f.w1) * body_.excitation[static_cast<std::size_t>(f.i0)].col(static_cast<Eigen::Index>(h)) *
              std::polar(1.0, k0 * path) +
          f.w1 * body_.excitation[static_cast<std::size_t>(f.i1)].col(static_cast<Eigen::Index>(h)) *
              std::polar(1.0, k1 * path);
      const hydro::Vector6cd x_exc = x_at_O * std::polar(1.0, -k * path);
      const Eigen::VectorXcd q = lu.solve(t.transpose() * x_exc);
      const Eigen::Matrix<Complex, 6, 1> motion_O = t * q;
      const Complex sway_load = x_exc(1) + w * w * (a.row(1).cast<Complex>() * motion_O)(0) -
                                Complex(0.0, w) * (b.row(1).cast<Complex>() * motion_O)(0);
      out.roll2.push_back(std::norm(motion_O(3)));
      out.roll_rate2.push_back(w * w * std::norm(motion_O(3)));
      out.sway_load2.push_back(std::norm(sway_load));
    }
    return out;
  }

  // |H|^2 of VALUES (one per database heading) at propagation heading BETA_RAD, linear in heading.
  double in_heading(const std::vector<double>& values, double beta_rad) const {
    const hydro::HeadingStencil s = hydro::heading_stencil(body_.beta_rad, beta_rad, true);
    return (1.0 - s.w1) * values[static_cast<std::size_t>(s.i0)] + s.w1 * values[static_cast<std::size_t>(s.i1)];
  }

 private:
  const hydro::BodyHydro& body_;
  const engine::ModelData& m_;
  waves::Water water_;
  hydro::Matrix6d t_;
  std::vector<int> free_;
  double x_O_ = 0.0, y_O_ = 0.0;  // O in the database frame, m
};

// Standard deviations of roll (deg) and sway load (N) of the frequency-domain model over the components of M.
std::pair<double, double> frequency_domain_rms(const FrequencyDomain& fd, const engine::ModelData& m) {
  const waves::WaveDiscretisation& d = m.discretisation;
  const double b2 = m.extra_damping.quadratic[3];
  double b_eq = 0.0;
  double roll2 = 0.0, sway2 = 0.0;
  for (int iteration = 0; iteration < 50; ++iteration) {
    double rate2 = 0.0;
    roll2 = sway2 = 0.0;
    for (Eigen::Index i = 0; i < d.omega_rad_s.size(); ++i) {
      const HeadingResponses r = fd.at(d.omega_rad_s[i], b_eq);
      for (Eigen::Index j = 0; j < d.beta_rad.size(); ++j) {
        const double e = 0.5 * d.amplitude_m(i, j) * d.amplitude_m(i, j);
        roll2 += e * fd.in_heading(r.roll2, d.beta_rad[j]);
        rate2 += e * fd.in_heading(r.roll_rate2, d.beta_rad[j]);
        sway2 += e * fd.in_heading(r.sway_load2, d.beta_rad[j]);
      }
    }
    const double next = std::sqrt(8.0 / std::numbers::pi) * std::sqrt(rate2) * b2;
    const bool converged = std::abs(next - b_eq) <= 1e-6 * next;
    b_eq = next;
    if (converged) break;
  }
  MESSAGE("stochastic linearisation: B_eq " << b_eq << " N m s/rad");
  return {std::sqrt(roll2) * 180.0 / std::numbers::pi, std::sqrt(sway2)};
}

TEST_CASE("paper CTV free in beam seas: roll and sway-load RMS within 3% of the frequency-domain solution") {
  const scheduler::Campaign campaign =
      campaign::load_campaign(std::string(CTVSIM_SOURCE_DIR) + "/campaigns/paper-hs175.json");
  const auto beam = std::find(campaign.headings_deg.begin(), campaign.headings_deg.end(), 90.0);
  REQUIRE(beam != campaign.headings_deg.end());
  engine::CaseInputs in =
      scheduler::case_inputs(campaign, 0, static_cast<int>(beam - campaign.headings_deg.begin()));
  in.landing.contact_enabled = false;
  in.operation.thrust_fraction = 0.0;
  in.vessel.hydro.drift_prefix.clear();
  const engine::OdeThread ode_thread;
  const engine::Model model = engine::build_model(in);
  const engine::ModelData& m = model.data();
  // The model's own radiation (the fitted state space and A_inf) against the database, about G.
  const engine::RadiationFidelity& fidelity = model.radiation_fidelity();
  MESSAGE("radiation model vs database over " << fidelity.lo_rad_s << " .. " << fidelity.hi_rad_s << " rad/s: A "
                                              << fidelity.added_mass << " (" << fidelity.added_mass_pair << "), B "
                                              << fidelity.damping << " (" << fidelity.damping_pair << ")");
  CHECK(fidelity.added_mass <= 0.02);
  CHECK(fidelity.damping <= 0.02);

  // Time domain: mean squares over the runs.
  double roll2 = 0.0, sway2 = 0.0, roll4 = 0.0;
  for (int r = 0; r < kRuns; ++r) {
    const engine::RunResult result =
        engine::run(model, engine::JobKey{campaign.seed, 0, 0, in.heading_deg, static_cast<std::uint64_t>(r)}, false, 0.1);
    REQUIRE(result.status == engine::RunStatus::ok);
    const double roll = result.criteria.roll_rms_deg;
    const double sway = result.criteria.lateral * in.vessel.propulsion.bollard_pull_N;
    roll2 += roll * roll / kRuns;
    roll4 += roll * roll * roll * roll / kRuns;
    sway2 += sway * sway / kRuns;
  }
  const double roll_td = std::sqrt(roll2), sway_td = std::sqrt(sway2);
  // Standard error of the mean square, relative (its RMS counterpart is half of it).
  const double roll2_error = std::sqrt((roll4 - roll2 * roll2) / (kRuns - 1)) / roll2;

  const hydro::BodyHydro body =
      hydro::select_body(hydro::read_wamit(in.vessel.hydro.prefix.string()), in.vessel.hydro.body_index - 1);
  const FrequencyDomain fd(body, m, waves::Water{in.site.water_depth_m, in.site.gravity_m_s2});
  const auto [roll_fd, sway_fd] = frequency_domain_rms(fd, m);
  MESSAGE("roll RMS: time domain " << roll_td << " deg (mean square +- " << 100.0 * roll2_error << "%, " << kRuns
                                   << " runs), frequency domain " << roll_fd << " deg");
  MESSAGE("sway load RMS: time domain " << sway_td << " N, frequency domain " << sway_fd << " N; lateral criterion "
                                        << sway_td / in.vessel.propulsion.bollard_pull_N << " vs "
                                        << sway_fd / in.vessel.propulsion.bollard_pull_N);
  CHECK(roll_td == doctest::Approx(roll_fd).epsilon(0.03));
  CHECK(sway_td == doctest::Approx(sway_fd).epsilon(0.03));
}

}  // namespace
