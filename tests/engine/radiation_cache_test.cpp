// Tests of engine/radiation_cache.cpp: one radiation model per vessel, shared by the cases of a
// campaign, with the same numbers as a build without the cache.
#include "engine/radiation_cache.hpp"

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <thread>

#include <doctest/doctest.h>

#include "engine/model.hpp"
#include "engine/model_data.hpp"
#include "engine/ode_runtime.hpp"
#include "engine/run.hpp"
#include "tests/engine/landing_case.hpp"
#include "tests/engine/rotated_sphere.hpp"

using namespace ctvsim::engine;

TEST_CASE("radiation cache: one make per key, concurrent requests wait for it, a failed make is not kept") {
  RadiationCache cache;
  std::atomic<int> makes{0};
  const auto slow_make = [&] {
    ++makes;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    RadiationModel r;
    r.K.dt_s = 0.01;
    return r;
  };
  const RadiationKey key{"a", 1, 1025.0, 0.01, 30.0, true};
  std::shared_ptr<const RadiationModel> first, second;
  std::thread t1([&] { first = cache.get(key, slow_make); });
  std::thread t2([&] { second = cache.get(key, slow_make); });
  t1.join();
  t2.join();
  CHECK(makes == 1);
  CHECK(first == second);
  const RadiationKey other{"a", 1, 1025.0, 0.005, 30.0, true};
  CHECK(cache.get(other, slow_make) != first);
  CHECK(makes == 2);
  CHECK(cache.size() == 2);

  const RadiationKey failing{"b", 1, 1025.0, 0.01, 30.0, true};
  CHECK_THROWS_AS(cache.get(failing, []() -> RadiationModel { throw std::runtime_error("no fit"); }),
                  std::runtime_error);
  CHECK(cache.size() == 2);
  CHECK(cache.get(failing, slow_make) != nullptr);
  CHECK(makes == 3);
}

TEST_CASE("radiation cache: two headings of one vessel share one fit and run the bits of uncached builds") {
  REQUIRE_MESSAGE(testing::sphere_available(), "missing: the WAMIT reference runs (tests/data/wamit)");
  const OdeThread ode_thread;
  CaseInputs in = testing::landing_case();
  in.vessel.hydro.prefix = testing::rotated_sphere_prefix();
  in.sea_state.regular = false;
  in.sea_state.hs_m = 0.5;
  in.sea_state.tp_s = 11.3;
  in.simulation.duration_s = 60.0;
  RadiationCache cache;
  for (const double heading_deg : {0.0, 60.0}) {
    in.heading_deg = heading_deg;
    const Model cached = build_model(in, &cache);
    const Model uncached = build_model(in);
    const JobKey key{11, 0, 0, heading_deg, 4};
    const RunResult a = run(cached, key, false, 0.0);
    const RunResult b = run(uncached, key, false, 0.0);
    REQUIRE(a.status == RunStatus::ok);
    CHECK(a.criteria.roll_rms_deg == b.criteria.roll_rms_deg);
    CHECK(a.criteria.heave_rms_m == b.criteria.heave_rms_m);
    CHECK(a.criteria.pitch_rms_deg == b.criteria.pitch_rms_deg);
    CHECK(a.criteria.lateral == b.criteria.lateral);
    CHECK(a.criteria.mean_normal_N == b.criteria.mean_normal_N);
  }
  CHECK(cache.size() == 1);
}
