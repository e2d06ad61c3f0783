// A numerical failure ends only its run (engine/run.cpp, engine/simulation.cpp): an unstable
// configuration (negative heave restoring) in waves blows up; the result says why and when.
#include <string>

#include <doctest/doctest.h>

#include "engine/ode_runtime.hpp"
#include "engine/run.hpp"
#include "tests/engine/sphere_case.hpp"

using namespace ctvsim::engine;

TEST_CASE("a blow-up fails the run with its reason and time, and does not throw") {
  REQUIRE_MESSAGE(testing::sphere_available(), "missing: the WAMIT reference runs (tests/data/wamit)");
  const OdeThread ode_thread;
  CaseInputs in = testing::sphere_case({false, false, true, false, false, false}, RadiationMethod::state_space);
  in.vessel.restoring.K33_N_m = -2e6;  // heave diverges like exp(1.9 t)
  in.sea_state.height_m = 0.1;
  in.sea_state.period_s = 6.0;
  in.simulation.ramp_s = 10.0;
  in.simulation.duration_s = 100.0;
  const Model model = build_model(in);
  const RunResult result = run(model, JobKey{0, 0, 0, in.heading_deg, 0}, true, 0.1);
  CHECK(result.status == RunStatus::failed);
  CHECK(result.failure_reason.find("blow-up") != std::string::npos);
  CHECK(result.failure_time_s > 0.0);
  CHECK(result.failure_time_s < 110.0);
  CHECK_FALSE(result.series.has_value());
  // A healthy job on the same thread afterwards is unaffected.
  in.vessel.restoring.K33_N_m.reset();
  const RunResult healthy = run(build_model(in), JobKey{0, 0, 0, in.heading_deg, 0}, false, 0.0);
  CHECK(healthy.status == RunStatus::ok);
}
