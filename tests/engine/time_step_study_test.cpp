// Time-step study (engine/run.cpp): the criteria of a 20-run set (same seeds) at dt = 0.02, 0.01
// and 0.005 s. The default dt (SimulationSpec::dt_s = 0.01 s) must change each set mean by less
// than the stated amount when halved; the 0.02 s figures are printed to show the convergence.
// Case: the sphere on the landing, Hs 0.5 m, Tp 11.3 s, cos-10 spreading from 30 deg, 300 s runs
// (the sphere's heave excitation is far larger than a CTV's: at Hs 1 m it is knocked off the
// landing several times a wave, a regime of repeated inelastic impacts no time step resolves).
// The record (30 s ramp + 290 s) is chosen so that the FFT period of the wave grid, and so the
// components and each seed's realisation, are the same at the three time steps.
#include <cmath>
#include <string>
#include <vector>

#include <doctest/doctest.h>

#include "engine/model_data.hpp"
#include "engine/ode_runtime.hpp"
#include "engine/run.hpp"
#include "tests/engine/landing_case.hpp"
#include "tests/engine/rotated_sphere.hpp"

using namespace ctvsim::engine;

namespace {

// Means over the run set of the criteria that the study compares.
struct SetMeans {
  double friction = 0.0;               // Gamma_f
  double friction_carbon_trust = 0.0;
  double roll_rms_deg = 0.0;           // Gamma_r
  double lateral = 0.0;                // Gamma_l
  double heave_rms_m = 0.0;
  double pitch_rms_deg = 0.0;
  double mean_normal_N = 0.0;
  double stick_fraction = 0.0;
};

SetMeans run_set(double dt_s, int runs) {
  CaseInputs in = testing::landing_case();
  in.vessel.hydro.prefix = testing::rotated_sphere_prefix();
  in.sea_state.regular = false;
  in.sea_state.hs_m = 0.5;
  in.sea_state.tp_s = 11.3;
  in.sea_state.spreading_s = 10.0;
  in.waves.directions = 11;
  in.heading_deg = 30.0;
  in.simulation.duration_s = 290.0;
  in.simulation.dt_s = dt_s;
  const Model model = build_model(in);
  REQUIRE(model.data().grid.fft_period_s() == doctest::Approx(320.0).scale(0.0).epsilon(1e-12));
  SetMeans s;
  for (int seed = 0; seed < runs; ++seed) {
    const RunResult r = run(model, JobKey{2026, 0, 0, in.heading_deg, static_cast<std::uint64_t>(seed)}, false, 0.0);
    REQUIRE(r.status == RunStatus::ok);
    s.friction += r.criteria.friction / runs;
    s.friction_carbon_trust += r.criteria.friction_carbon_trust / runs;
    s.roll_rms_deg += r.criteria.roll_rms_deg / runs;
    s.lateral += r.criteria.lateral / runs;
    s.heave_rms_m += r.criteria.heave_rms_m / runs;
    s.pitch_rms_deg += r.criteria.pitch_rms_deg / runs;
    s.mean_normal_N += r.criteria.mean_normal_N / runs;
    s.stick_fraction += r.criteria.stick_fraction / runs;
  }
  return s;
}

}  // namespace

TEST_CASE("halving the default time step changes each criterion's 20-run mean by less than the stated amount") {
  REQUIRE_MESSAGE(testing::sphere_available(), "missing: the WAMIT reference runs (tests/data/wamit)");
  const OdeThread ode_thread;
  const int runs = 20;
  const SetMeans coarse = run_set(0.02, runs), chosen = run_set(0.01, runs), fine = run_set(0.005, runs);
  const auto report = [](const std::string& name, double a, double b, double c) {
    MESSAGE(name << ": dt 0.02 -> " << a << ", 0.01 -> " << b << ", 0.005 -> " << c);
  };
  report("Gamma_f", coarse.friction, chosen.friction, fine.friction);
  report("Carbon Trust", coarse.friction_carbon_trust, chosen.friction_carbon_trust, fine.friction_carbon_trust);
  report("Gamma_r deg", coarse.roll_rms_deg, chosen.roll_rms_deg, fine.roll_rms_deg);
  report("Gamma_l", coarse.lateral, chosen.lateral, fine.lateral);
  report("heave RMS m", coarse.heave_rms_m, chosen.heave_rms_m, fine.heave_rms_m);
  report("pitch RMS deg", coarse.pitch_rms_deg, chosen.pitch_rms_deg, fine.pitch_rms_deg);
  report("mean normal N", coarse.mean_normal_N, chosen.mean_normal_N, fine.mean_normal_N);
  report("stick fraction", coarse.stick_fraction, chosen.stick_fraction, fine.stick_fraction);
  // Stated tolerances: friction criteria within 0.005 (half a percentage point of waves), the roll
  // and lateral criteria and the mean contact force within 1%, stick fraction within 0.01, heave and
  // pitch RMS within 2.5%. Those two are set by the stick/slip history (a transition is resolved to
  // one step, where friction is still the previous phase's): with the contact held every step
  // (speculative contacts) they move by 0.2% from 0.02 to 0.01 s and by 1.7-2.1% from 0.01 to
  // 0.005 s, not monotonically, i.e. the 20 runs' slip histories shift, not a discretisation trend.
  CHECK(std::abs(chosen.friction - fine.friction) < 0.005);
  CHECK(std::abs(chosen.friction_carbon_trust - fine.friction_carbon_trust) < 0.005);
  CHECK(chosen.roll_rms_deg == doctest::Approx(fine.roll_rms_deg).scale(0.0).epsilon(0.01));
  CHECK(chosen.lateral == doctest::Approx(fine.lateral).scale(0.0).epsilon(0.01));
  CHECK(chosen.heave_rms_m == doctest::Approx(fine.heave_rms_m).scale(0.0).epsilon(0.025));
  CHECK(chosen.pitch_rms_deg == doctest::Approx(fine.pitch_rms_deg).scale(0.0).epsilon(0.025));
  CHECK(chosen.mean_normal_N == doctest::Approx(fine.mean_normal_N).scale(0.0).epsilon(0.01));
  CHECK(std::abs(chosen.stick_fraction - fine.stick_fraction) < 0.01);
}
