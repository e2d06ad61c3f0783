// Determinism (engine/run.cpp): the same job gives bit-identical results twice in one process and in
// a second process (fork), whatever ran before it.
#include <cstring>
#include <thread>
#include <vector>

#include <sys/wait.h>
#include <unistd.h>

#include <doctest/doctest.h>

#include "engine/ode_runtime.hpp"
#include "engine/run.hpp"
#include "tests/engine/landing_case.hpp"
#include "tests/engine/rotated_sphere.hpp"

using namespace ctvsim::engine;

namespace {

// Every number a run produces (criteria and kept series), as raw bytes.
std::vector<unsigned char> result_bytes(const RunResult& r) {
  std::vector<unsigned char> bytes;
  const auto append = [&bytes](const void* p, std::size_t n) {
    const auto* c = static_cast<const unsigned char*>(p);
    bytes.insert(bytes.end(), c, c + n);
  };
  const RunCriteria& c = r.criteria;
  for (double v : {c.friction, c.friction_carbon_trust, c.roll_rms_deg, c.lateral, c.total_slid_m, c.max_slip_m,
                   c.max_excursion_m, c.stick_fraction, c.mean_normal_N, c.max_normal_N, c.heave_rms_m,
                   c.pitch_rms_deg, c.sway_reaction_rms_N, c.yaw_reaction_rms_N_m}) {
    append(&v, sizeof v);
  }
  for (int v : {c.waves, c.slip_events, c.slips_over_threshold, c.contact_losses}) {
    append(&v, sizeof v);
  }
  REQUIRE(r.series.has_value());
  for (const auto* s : {&r.series->z_contact_W_m, &r.series->heave_m, &r.series->roll_deg, &r.series->F_y_hydro_N}) {
    append(s->data(), s->size() * sizeof(double));
  }
  return bytes;
}

CaseInputs short_oblique_case() {
  CaseInputs in = testing::landing_case();
  in.vessel.hydro.prefix = testing::rotated_sphere_prefix();
  in.sea_state.regular = false;
  in.sea_state.hs_m = 2.0;
  in.sea_state.tp_s = 11.3;
  in.sea_state.spreading_s = 10.0;
  in.waves.directions = 11;
  in.heading_deg = 30.0;
  in.simulation.duration_s = 120.0;
  return in;
}

}  // namespace

TEST_CASE("determinism: the same job twice in one process and once in another gives identical bits") {
  REQUIRE_MESSAGE(testing::sphere_available(), "missing: the WAMIT reference runs (tests/data/wamit)");
  const OdeThread ode_thread;
  const Model model = build_model(short_oblique_case());
  const JobKey job{42, 0, 0, 30.0, 5};
  const std::vector<unsigned char> first = result_bytes(run(model, job, true, 0.05));
  // Another job in between must not change anything (no state shared between runs).
  const RunResult other = run(model, JobKey{42, 0, 0, 30.0, 6}, true, 0.05);
  const std::vector<unsigned char> second = result_bytes(run(model, job, true, 0.05));
  CHECK(result_bytes(other) != first);
  CHECK(first == second);

  int fds[2];
  REQUIRE(pipe(fds) == 0);
  const pid_t child = fork();
  REQUIRE(child >= 0);
  if (child == 0) {
    // A fresh model and run in the child process, its bytes back through the pipe.
    close(fds[0]);
    const Model child_model = build_model(short_oblique_case());
    const std::vector<unsigned char> bytes = result_bytes(run(child_model, job, true, 0.05));
    std::size_t written = 0;
    while (written < bytes.size()) {
      const ssize_t n = write(fds[1], bytes.data() + written, bytes.size() - written);
      if (n <= 0) {
        _exit(2);
      }
      written += static_cast<std::size_t>(n);
    }
    close(fds[1]);
    _exit(0);
  }
  close(fds[1]);
  std::vector<unsigned char> from_child;
  unsigned char buffer[65536];
  ssize_t n = 0;
  while ((n = read(fds[0], buffer, sizeof buffer)) > 0) {
    from_child.insert(from_child.end(), buffer, buffer + n);
  }
  close(fds[0]);
  int status = 0;
  waitpid(child, &status, 0);
  REQUIRE(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 0);
  CHECK(from_child == first);
}

TEST_CASE("determinism: two runs stepping in parallel threads give the serial bits") {
  REQUIRE_MESSAGE(testing::sphere_available(), "missing: the WAMIT reference runs (tests/data/wamit)");
  const Model model = build_model(short_oblique_case());
  const JobKey a{42, 0, 0, 30.0, 5}, b{42, 0, 0, 30.0, 6};
  std::vector<unsigned char> serial_a, serial_b, parallel_a, parallel_b;
  {
    const OdeThread ode_thread;
    serial_a = result_bytes(run(model, a, true, 0.05));
    serial_b = result_bytes(run(model, b, true, 0.05));
  }
  // Each worker owns its thread's ODE data and its runs' worlds; the model is shared read-only.
  std::thread worker_a([&] {
    const OdeThread ode_thread;
    parallel_a = result_bytes(run(model, a, true, 0.05));
  });
  std::thread worker_b([&] {
    const OdeThread ode_thread;
    parallel_b = result_bytes(run(model, b, true, 0.05));
  });
  worker_a.join();
  worker_b.join();
  CHECK(parallel_a == serial_a);
  CHECK(parallel_b == serial_b);
}
