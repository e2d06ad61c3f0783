// Time-step study on the configuration the users run: the paper's CTV (campaigns/paper-hs175.json)
// in head seas, Hs 1.75 m, 20 runs (the same seeds, so the same waves) at dt = 0.01 s (the
// default) and 0.005 s. The friction criteria are decided by the stick/slip history, so this is
// where the contact's time discretisation shows; halving dt must move Gamma_f and the Carbon Trust
// form by less than one percentage point of waves.
#include <cmath>
#include <string>

#include <doctest/doctest.h>

#include "engine/model.hpp"
#include "engine/model_data.hpp"
#include "engine/ode_runtime.hpp"
#include "engine/run.hpp"
#include "scheduler/engine_job.hpp"
#include "tools/campaign/campaign_reader.hpp"

using namespace ctvsim;

namespace {

// 20-run means of the two friction criteria and the largest Coulomb breaches of the set.
struct FrictionMeans {
  double friction = 0.0;                                         // Gamma_f
  double friction_carbon_trust = 0.0;                            // Carbon Trust form
  double max_slide_breach = 0.0;
  double max_stick_breach = 0.0;
};

// The paper's head-seas case at DT_S, RUNS seeds.
FrictionMeans run_set(const scheduler::Campaign& campaign, double dt_s, int runs, double& fft_period_s) {
  engine::CaseInputs in = scheduler::case_inputs(campaign, 0, 0);
  in.simulation.dt_s = dt_s;
  const engine::Model model = engine::build_model(in);
  fft_period_s = model.data().grid.fft_period_s();
  FrictionMeans s;
  for (int seed = 0; seed < runs; ++seed) {
    const engine::RunResult r =
        engine::run(model, engine::JobKey{campaign.seed, 0, 0, in.heading_deg, static_cast<std::uint64_t>(seed)},
                    false, 0.0);
    REQUIRE(r.status == engine::RunStatus::ok);
    s.friction += r.criteria.friction / runs;
    s.friction_carbon_trust += r.criteria.friction_carbon_trust / runs;
    s.max_slide_breach = std::max(s.max_slide_breach, r.criteria.coulomb_slide_breach);
    s.max_stick_breach = std::max(s.max_stick_breach, r.criteria.coulomb_stick_breach);
  }
  return s;
}

}  // namespace

TEST_CASE("paper CTV, head seas: halving dt moves Gamma_f and the Carbon Trust form by less than 1 point (20 runs)") {
  const engine::OdeThread ode_thread;
  const scheduler::Campaign campaign =
      campaign::load_campaign(std::string(CTVSIM_SOURCE_DIR) + "/campaigns/paper-hs175.json");
  const int runs = 20;
  double period_chosen_s = 0.0, period_fine_s = 0.0;
  const FrictionMeans chosen = run_set(campaign, 0.01, runs, period_chosen_s);
  const FrictionMeans fine = run_set(campaign, 0.005, runs, period_fine_s);
  MESSAGE("Gamma_f: dt 0.01 -> " << chosen.friction << ", 0.005 -> " << fine.friction << "; Carbon Trust: "
                                 << chosen.friction_carbon_trust << " -> " << fine.friction_carbon_trust
                                 << "; Coulomb breaches (slide, stick): " << chosen.max_slide_breach << ", "
                                 << chosen.max_stick_breach << " and " << fine.max_slide_breach << ", "
                                 << fine.max_stick_breach);
  // The same wave components at both time steps: the FFT period of the grid is the same.
  REQUIRE(period_chosen_s == doctest::Approx(period_fine_s).scale(0.0).epsilon(1e-12));
  CHECK(std::abs(chosen.friction - fine.friction) < 0.01);
  CHECK(std::abs(chosen.friction_carbon_trust - fine.friction_carbon_trust) < 0.01);
  CHECK(chosen.max_slide_breach < 0.01);
  CHECK(chosen.max_stick_breach < 0.01);
  CHECK(fine.max_slide_breach < 0.01);
  CHECK(fine.max_stick_breach < 0.01);
}
