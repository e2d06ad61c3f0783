// Tests of engine/criteria/run_criteria: a synthetic 600 s run whose every criterion is known by hand.
#include "engine/criteria/run_criteria.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

using namespace ctvsim::engine::criteria;
using ctvsim::engine::RunCriteria;

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDt_s = 0.1;
constexpr int kSamples = 6001;                                   // t = 0 .. 600 s
constexpr double kBollardPull_N = 17.5e3 * 9.81;

// A contact-point move from z_from at sample i_from to z_to at sample i_to (not stuck in between).
struct Move {
  int i_from;
  int i_to;
  double z_from_m;
  double z_to_m;
  int state;                                                     // 2 slip or 0 separated between the ends
};

// Owns the signals of a synthetic run and hands them out as CriteriaSignals.
struct SyntheticRun {
  std::vector<double> t, eta, z, normal, roll, heave, pitch, fy, sway, yaw;
  std::vector<int> state;

  // Sines of known RMS and a contact point stuck except during MOVES.
  explicit SyntheticRun(const std::vector<Move>& moves) {
    for (int i = 0; i < kSamples; ++i) {
      const double ti = i * kDt_s;
      t.push_back(ti);
      eta.push_back(0.8 * std::sin(2.0 * kPi * ti / 10.0 - 0.3));
      normal.push_back(1.4e5 + 1.0e4 * std::sin(2.0 * kPi * ti / 10.0));
      roll.push_back(2.0 + 1.5 * std::sin(2.0 * kPi * ti / 8.0));
      heave.push_back(0.3 * std::cos(2.0 * kPi * ti / 10.0));
      pitch.push_back(0.5 + 0.2 * std::sin(2.0 * kPi * ti / 12.0));
      fy.push_back(1.0e4 * std::sin(2.0 * kPi * ti / 12.0));
      sway.push_back(3.0e3 * std::cos(2.0 * kPi * ti / 6.0));
      yaw.push_back(-4.0e4);
      state.push_back(1);
    }
    double z_now = 0.0;
    std::size_t next = 0;
    for (int i = 0; i < kSamples; ++i) {
      if (next < moves.size() && i > moves[next].i_from && i < moves[next].i_to) {
        const Move& m = moves[next];
        z_now = m.z_from_m + (m.z_to_m - m.z_from_m) * (i - m.i_from) / static_cast<double>(m.i_to - m.i_from);
        state[static_cast<std::size_t>(i)] = m.state;
      } else if (next < moves.size() && i == moves[next].i_to) {
        z_now = moves[next].z_to_m;
        ++next;
      }
      z.push_back(z_now);
    }
  }

  CriteriaSignals signals() const {
    CriteriaSignals s;
    s.t_s = t;
    s.eta_f_m = eta;
    s.z_contact_W_m = z;
    s.contact_state = state;
    s.normal_N = normal;
    s.roll_deg = roll;
    s.heave_m = heave;
    s.pitch_deg = pitch;
    s.F_y_hydro_N = fy;
    s.sway_reaction_N = sway;
    s.yaw_reaction_N_m = yaw;
    s.roll_eq_deg = 2.0;
    s.pitch_eq_deg = 0.5;
    return s;
  }
};

const CriteriaParameters kParameters{.slip_threshold_m = 0.3, .slip_min_stick_s = 0.1, .bollard_pull_N = kBollardPull_N};

}  // namespace

TEST_CASE("synthetic run: every criterion against its hand-worked value") {
  // eta_f = 0.8 sin(2 pi t / 10 - 0.3) crosses upward at 0.477 + 10 k s: 60 crossings, 59 waves.
  const std::vector<Move> moves{
      {1000, 1020, 0.0, 0.5, 2},     // 0.5 m slip at 100-102 s: over the threshold, inside wave 10
      {3000, 3010, 0.5, 0.4, 2},     // 0.1 m slip: under the threshold
      {4000, 4050, 0.4, 0.75, 0},    // 0.35 m while off the landing: over, and a contact loss
      {4950, 5050, 0.75, 1.15, 2}};  // 0.4 m over 10 s, across the crossing at 500.48 s: 0.22 + 0.18 m per wave
  const SyntheticRun run(moves);
  const RunCriteria c = compute_run_criteria(run.signals(), kParameters);

  CHECK(c.waves == 59);
  CHECK(c.slip_events == 4);
  CHECK(c.slips_over_threshold == 3);
  CHECK(c.friction == doctest::Approx(3.0 / 59.0).epsilon(1e-14));
  // The Carbon Trust form sees the first and third moves inside one wave each, but splits the last
  // move over two waves, neither of which moves more than 0.3 m.
  CHECK(c.friction_carbon_trust == doctest::Approx(2.0 / 59.0).epsilon(1e-14));
  CHECK(c.total_slid_m == doctest::Approx(0.5 + 0.1 + 0.35 + 0.4).epsilon(1e-12));
  CHECK(c.max_slip_m == doctest::Approx(0.5).epsilon(1e-12));
  CHECK(c.max_excursion_m == c.max_slip_m);
  // Not stuck: 19 + 9 + 49 + 99 samples of 0.1 s.
  CHECK(c.stick_fraction == doctest::Approx(1.0 - 17.6 / 600.0).epsilon(1e-12));
  CHECK(c.contact_losses == 1);
  // Whole periods of every sine: the trapezoidal RMS equals amplitude / sqrt(2) to rounding.
  CHECK(c.roll_rms_deg == doctest::Approx(1.5 / std::sqrt(2.0)).epsilon(1e-12));
  CHECK(c.lateral == doctest::Approx(1.0e4 / std::sqrt(2.0) / kBollardPull_N).epsilon(1e-12));
  CHECK(c.heave_rms_m == doctest::Approx(0.3 / std::sqrt(2.0)).epsilon(1e-12));
  CHECK(c.pitch_rms_deg == doctest::Approx(0.2 / std::sqrt(2.0)).epsilon(1e-12));
  CHECK(c.sway_reaction_rms_N == doctest::Approx(3.0e3 / std::sqrt(2.0)).epsilon(1e-12));
  CHECK(c.yaw_reaction_rms_N_m == doctest::Approx(4.0e4).epsilon(1e-12));
  CHECK(c.mean_normal_N == doctest::Approx(1.4e5).epsilon(1e-12));
  CHECK(c.max_normal_N == doctest::Approx(1.5e5).epsilon(1e-12));
  CHECK(c.energy_cut_frequency == 0.0);
  CHECK(c.energy_cut_direction == 0.0);
}

TEST_CASE("no slips: friction 0, stuck all the time") {
  const RunCriteria c = compute_run_criteria(SyntheticRun({}).signals(), kParameters);
  CHECK(c.slip_events == 0);
  CHECK(c.friction == 0.0);
  CHECK(c.friction_carbon_trust == 0.0);
  CHECK(c.stick_fraction == 1.0);
  CHECK(c.max_slip_m == 0.0);
}

TEST_CASE("no waves: slips are still counted, over one wave") {
  SyntheticRun run({{1000, 1020, 0.0, 0.5, 2}});
  run.eta.assign(run.eta.size(), 0.2);
  const RunCriteria c = compute_run_criteria(run.signals(), kParameters);
  CHECK(c.waves == 0);
  CHECK(c.slips_over_threshold == 1);
  CHECK(c.friction == 1.0);
  CHECK(c.friction_carbon_trust == 0.0);
}

TEST_CASE("always slipping: one event over the whole window, never stuck") {
  SyntheticRun run({});
  for (std::size_t i = 0; i < run.z.size(); ++i) {
    run.z[i] = 1.2 * static_cast<double>(i) / static_cast<double>(run.z.size() - 1);
    run.state[i] = 2;
  }
  const RunCriteria c = compute_run_criteria(run.signals(), kParameters);
  CHECK(c.slip_events == 1);
  CHECK(c.slips_over_threshold == 1);
  CHECK(c.max_slip_m == doctest::Approx(1.2));
  CHECK(c.stick_fraction == 0.0);
  CHECK(c.friction == doctest::Approx(1.0 / 59.0));
  // 1.2 m over 600 s is 0.02 m per 10 s wave: no single wave moves 0.3 m.
  CHECK(c.friction_carbon_trust == 0.0);
}

TEST_CASE("a run that starts mid-slip counts the slide seen in the window") {
  SyntheticRun run({{0, 20, 0.0, 0.4, 2}});
  run.state[0] = 2;
  const RunCriteria c = compute_run_criteria(run.signals(), kParameters);
  CHECK(c.slip_events == 1);
  CHECK(c.max_slip_m == doctest::Approx(0.4));
  CHECK(c.slips_over_threshold == 1);
}

TEST_CASE("the minimum stick time decides whether two slides with a stop between are one slip") {
  // 0.2 m up, held for one sample (0.1 s), 0.2 m further up: two slips under the threshold when a
  // 0.1 s stop ends a slip, one of 0.4 m over it when a stop must last 0.2 s.
  const SyntheticRun run({{1000, 1003, 0.0, 0.2, 2}, {1003, 1006, 0.2, 0.4, 2}});
  const RunCriteria split = compute_run_criteria(run.signals(), kParameters);
  CHECK(split.slip_events == 2);
  CHECK(split.slips_over_threshold == 0);
  CHECK(split.max_slip_m == doctest::Approx(0.2));
  CriteriaParameters longer = kParameters;
  longer.slip_min_stick_s = 0.2;
  const RunCriteria joined = compute_run_criteria(run.signals(), longer);
  CHECK(joined.slip_events == 1);
  CHECK(joined.slips_over_threshold == 1);
  CHECK(joined.max_slip_m == doctest::Approx(0.4));
  CHECK(joined.friction == doctest::Approx(1.0 / 59.0));
}

TEST_CASE("bad input is refused with the signal's or parameter's name") {
  SyntheticRun run({});
  CriteriaParameters no_pull = kParameters;
  no_pull.bollard_pull_N = 0.0;
  CHECK_THROWS_WITH_AS(compute_run_criteria(run.signals(), no_pull), doctest::Contains("bollard_pull_N"),
                       std::invalid_argument);
  CriteriaParameters negative_threshold = kParameters;
  negative_threshold.slip_threshold_m = -1.0;
  CHECK_THROWS_WITH_AS(compute_run_criteria(run.signals(), negative_threshold), doctest::Contains("slip_threshold_m"),
                       std::invalid_argument);
  CriteriaParameters negative_stick = kParameters;
  negative_stick.slip_min_stick_s = -0.1;
  CHECK_THROWS_WITH_AS(compute_run_criteria(run.signals(), negative_stick), doctest::Contains("slip_min_stick_s"),
                       std::invalid_argument);
  run.roll.pop_back();
  CHECK_THROWS_WITH_AS(compute_run_criteria(run.signals(), kParameters), doctest::Contains("roll_deg"),
                       std::invalid_argument);
}
