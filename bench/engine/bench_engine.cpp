// One 630 s record (30 s ramp + 600 s) of a vessel on the landing at the default time step, with
// the breakdown of the time step of docs/design/ARCHITECTURE.md (set-up and wave synthesis, hydro
// forces, contact + ODE step, recording, criteria), the bare ODE step loop (the run's own body,
// locks and contacts, held on the landing by thrust and the linear restoring, no waves, radiation
// or damping: the floor) and the peak memory. Vessel: the first sea state of CAMPAIGN.json at
// heading 0 when given (the paper's CTV: bench_engine campaigns/paper-hs175.json), else the WAMIT
// sphere with the paper's restoring and thrust (tests/engine/landing_case.hpp) in Hs 1.0 m,
// Tp 11.3 s, cos-10 spreading on 21 directions from 30 deg.
// Every figure is the best of five: CPU time of this thread (CLOCK_THREAD_CPUTIME_ID, meaningful on
// a loaded machine) and wall time (steady clock, an upper bound when other jobs share the cores).
// bench_engine CAMPAIGN.json --runs N only runs engine::run N times (for perf record);
// bench_engine [CAMPAIGN.json] --fingerprint prints, for three seeds, a hash of every recorded signal
// and the criteria in hexadecimal floating point: a speed change that keeps them keeps the bits.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstdint>
#include <cstring>
#include <functional>
#include <vector>

#include <sys/resource.h>
#include <time.h>

#include "engine/criteria/run_criteria.hpp"
#include "engine/fender_contact.hpp"
#include "engine/model_data.hpp"
#include "engine/ode_runtime.hpp"
#include "engine/run.hpp"
#include "engine/run_signals.hpp"
#include "engine/run_workspace.hpp"
#include "engine/simulation.hpp"
#include "physics/hydro/restoring.hpp"
#include "tools/campaign/campaign_reader.hpp"
#include "tests/engine/landing_case.hpp"
#include "tests/engine/rotated_sphere.hpp"

using namespace ctvsim::engine;

namespace {

// CPU time and wall time of one measurement, s.
struct Timing {
  double cpu_s = 1e300;                                          // this thread's CPU time
  double wall_s = 1e300;                                         // elapsed (steady clock)
};

// CPU time consumed by the calling thread, s.
double thread_cpu_s() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// Best CPU and best wall time of REPEAT calls of F (each minimum taken on its own).
Timing best_of(int repeat, const std::function<void()>& f) {
  Timing best;
  for (int i = 0; i < repeat; ++i) {
    const double c0 = thread_cpu_s();
    const auto t0 = std::chrono::steady_clock::now();
    f();
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    best.cpu_s = std::min(best.cpu_s, thread_cpu_s() - c0);
    best.wall_s = std::min(best.wall_s, wall);
  }
  return best;
}

// A - B for both clocks.
Timing minus(const Timing& a, const Timing& b) { return {a.cpu_s - b.cpu_s, a.wall_s - b.wall_s}; }

// Peak resident memory of the process so far, MB.
double peak_rss_MB() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;
}

// One row of the breakdown: CPU and wall seconds, and the CPU time per step in us.
void print_row(const char* what, const Timing& t, long steps) {
  std::printf("  %-38s %8.3f %8.3f %8.2f\n", what, t.cpu_s, t.wall_s, 1e6 * t.cpu_s / static_cast<double>(steps));
}

// FNV-1a hash of the bytes of VALUES, continued from H.
template <typename T>
std::uint64_t fnv1a(std::uint64_t h, const std::vector<T>& values) {
  const auto* bytes = reinterpret_cast<const unsigned char*>(values.data());
  for (std::size_t i = 0; i < values.size() * sizeof(T); ++i) {
    h = (h ^ bytes[i]) * 1099511628211ULL;
  }
  return h;
}

// Prints the fingerprint of three runs of MODEL (seeds 0, 1, 2): signals hash and criteria.
void print_fingerprint(const Model& model, double heading_deg) {
  const ModelData& m = model.data();
  for (int seed = 0; seed < 3; ++seed) {
    const JobKey key{1, 0, 0, heading_deg, static_cast<std::uint64_t>(seed)};
    Simulation sim(model, key);
    RunSignals signals(m.n_steps - m.n_ramp_steps + 1);
    while (sim.steps_done() < m.n_steps && sim.step()) {
      if (sim.steps_done() >= m.n_ramp_steps) {
        signals.record(sim);
      }
    }
    std::uint64_t h = 14695981039346656037ULL;
    for (const auto* v : {&signals.t_s, &signals.eta_f_m, &signals.z_contact_W_m, &signals.normal_N, &signals.friction_N,
                          &signals.surge_m, &signals.heave_m, &signals.roll_deg, &signals.pitch_deg, &signals.F_y_hydro_N,
                          &signals.sway_reaction_N, &signals.yaw_reaction_N_m}) {
      h = fnv1a(h, *v);
    }
    h = fnv1a(h, signals.contact_state);
    const RunResult r = run(model, key, false, 0.0);
    std::printf("seed %d: signals %016llx, Gamma_f %a, Gamma_r %a, Gamma_l %a, stick %a\n", seed,
                static_cast<unsigned long long>(h), r.criteria.friction, r.criteria.roll_rms_deg, r.criteria.lateral,
                r.criteria.stick_fraction);
  }
}

// The paper's case from CAMPAIGN (first sea state, heading 0).
CaseInputs campaign_case(const char* path) {
  const ctvsim::scheduler::Campaign c = ctvsim::campaign::load_campaign(path);
  CaseInputs in;
  in.site = c.site;
  in.vessel = c.vessel;
  in.landing = c.landing;
  in.sea_state = c.sea_states.at(0);
  in.heading_deg = 0.0;
  in.simulation = c.simulation;
  in.waves = c.waves;
  in.operation = c.operation;
  in.criteria = c.criteria;
  return in;
}

// The sphere on the landing in oblique seas.
CaseInputs sphere_case() {
  CaseInputs in = testing::landing_case();
  in.vessel.hydro.prefix = testing::rotated_sphere_prefix();
  in.sea_state.regular = false;
  in.sea_state.hs_m = 1.0;
  in.sea_state.tp_s = 11.3;
  in.sea_state.spreading_s = 10.0;
  in.waves.directions = 21;
  in.heading_deg = 30.0;
  return in;
}

// The wrench at G (W axes) of the thrust and the linear restoring at the vessel's current pose: what
// holds it on the landing in the bare loop, as in its static equilibrium.
Vector6d holding_wrench_G(const ModelData& m, const OdeWorld& world) {
  const Eigen::Matrix3d R = world.R_WB();
  const Eigen::Vector3d r_OG_W = R * m.p_OG_B_m;
  Vector6d wrench_O = ctvsim::hydro::restoring_force(m.C_O, displacement_O(world.p_WG_W() - r_OG_W, R, m.p_WO_hs_W_m));
  const Eigen::Vector3d thrust_W = m.thrust_per_propeller_N * R.col(0);
  for (const Eigen::Vector3d& r_B : m.propellers_B_m) {
    wrench_O.head<3>() += thrust_W;
    wrench_O.tail<3>() += (R * r_B).cross(thrust_W);
  }
  return shift_wrench_O_to_G(wrench_O, r_OG_W);
}

}  // namespace

int main(int argc, char** argv) {
  const bool fingerprint = argc >= 2 && std::strcmp(argv[argc - 1], "--fingerprint") == 0;
  const bool campaign = argc >= 2 && std::strncmp(argv[1], "--", 2) != 0;
  if (!campaign && !testing::sphere_available()) {
    std::fprintf(stderr, "bench_engine: no validation data at %s\n", testing::sphere_prefix().c_str());
    return 2;
  }
  const OdeProcess ode_process;
  const OdeThread ode_thread;
  const CaseInputs in = campaign ? campaign_case(argv[1]) : sphere_case();
  const double t_model0 = thread_cpu_s();
  const Model model = build_model(in);
  const double t_model = thread_cpu_s() - t_model0;
  const double rss_model_MB = peak_rss_MB();
  const ModelData& m = model.data();
  const JobKey key{1, 0, 0, in.heading_deg, 0};
  if (fingerprint) {
    print_fingerprint(model, in.heading_deg);
    return 0;
  }
  if (argc >= 4 && std::strcmp(argv[2], "--runs") == 0) {
    for (int i = 0, n = std::atoi(argv[3]); i < n; ++i) {
      (void)run(model, key, false, 0.0);
    }
    return 0;
  }
  std::printf("vessel: %s\n", in.vessel.name.c_str());
  const int repeat = 5;

  RunResult result;
  const Timing t_run = best_of(repeat, [&] { result = run(model, key, false, 0.0); });
  const double rss_run_MB = peak_rss_MB();
  // The parts reuse one workspace and signal buffers, as engine::run does on each thread.
  RunWorkspace workspace;
  RunSignals buffers(m.n_steps - m.n_ramp_steps + 1);
  const Timing t_setup = best_of(repeat, [&] { Simulation sim(model, key, &workspace); });
  const Timing t_steps = minus(best_of(repeat,
                                       [&] {
                                         Simulation sim(model, key, &workspace);
                                         while (sim.steps_done() < m.n_steps) {
                                           sim.step();
                                         }
                                       }),
                               t_setup);
  const Timing t_steps_recorded = minus(best_of(repeat,
                                                [&] {
                                                  Simulation sim(model, key, &workspace);
                                                  buffers.reset(m.n_steps - m.n_ramp_steps + 1);
                                                  while (sim.steps_done() < m.n_steps) {
                                                    sim.step();
                                                    if (sim.steps_done() >= m.n_ramp_steps) {
                                                      buffers.record(sim);
                                                    }
                                                  }
                                                }),
                                        t_setup);
  // The bare loop: the run's ODE world at the equilibrium pose, held there by thrust and restoring.
  const auto& xi = m.equilibrium.xi;
  const Eigen::Matrix3d R_eq = rotation_from_euler(xi[3], xi[4], xi[5]);
  int bare_contacts = 0;
  CoulombDiagnostics bare_coulomb;
  const Timing t_bare = best_of(repeat, [&] {
    OdeWorld world(ode_world_spec(m, m.equilibrium.p_WO_W_m, R_eq));
    FenderContact fender(m.friction, m.compliant, m.lateral_friction, m.dt_s, world.tube_count());
    for (long k = 0; k < m.n_steps; ++k) {
      const Vector6d hold_G = holding_wrench_G(m, world);
      world.add_wrench_at_G(hold_G.head<3>(), hold_G.tail<3>());
      fender.step(world);
    }
    bare_coulomb = fender.diagnostics();
    bare_contacts = 0;
    for (const TubeContact& tube : fender.tubes()) {
      bare_contacts += tube.touching ? 1 : 0;
    }
  });

  // Criteria over a recorded window.
  Simulation sim(model, key);
  RunSignals signals(m.n_steps - m.n_ramp_steps + 1);
  while (sim.steps_done() < m.n_steps) {
    sim.step();
    if (sim.steps_done() >= m.n_ramp_steps) {
      signals.record(sim);
    }
  }
  const Timing t_criteria = best_of(repeat, [&] {
    criteria::CriteriaSignals cs;
    cs.t_s = signals.t_s;
    cs.eta_f_m = signals.eta_f_m;
    cs.z_contact_W_m = signals.z_contact_W_m;
    cs.contact_state = signals.contact_state;
    cs.normal_N = signals.normal_N;
    cs.roll_deg = signals.roll_deg;
    cs.heave_m = signals.heave_m;
    cs.pitch_deg = signals.pitch_deg;
    cs.F_y_hydro_N = signals.F_y_hydro_N;
    cs.sway_reaction_N = signals.sway_reaction_N;
    cs.yaw_reaction_N_m = signals.yaw_reaction_N_m;
    criteria::compute_run_criteria(cs, {.slip_threshold_m = in.criteria.slip_threshold_m,
                                        .slip_min_stick_s = in.criteria.slip_min_stick_s,
                                        .bollard_pull_N = in.vessel.propulsion.bollard_pull_N});
  });
  const double record_s = in.simulation.ramp_s + in.simulation.duration_s;
  const long components = m.discretisation.omega_rad_s.size() * m.discretisation.beta_rad.size();
  const int radiation_states = m.state_space ? m.state_space->n_states() : 0;
  std::printf("engine: one run of %.0f s (%.0f s ramp + %.0f s) at dt = %.3f s: %ld steps, %ld wave components, "
              "%d radiation states\n",
              record_s, in.simulation.ramp_s, in.simulation.duration_s, m.dt_s, m.n_steps, components,
              radiation_states);
  std::printf("  the run: %s%s, Gamma_f %.4f, Gamma_r %.3f deg, Gamma_l %.4f, stick fraction %.3f, %d waves\n",
              result.status == RunStatus::ok ? "ok" : "failed: ", result.failure_reason.c_str(), result.criteria.friction,
              result.criteria.roll_rms_deg, result.criteria.lateral, result.criteria.stick_fraction, result.criteria.waves);
  std::printf("  model build (once per case)            %8.3f CPU-s\n", t_model);
  std::printf("  %-38s %8s %8s %8s\n", "best of 5", "CPU-s", "wall-s", "CPU-us/step");
  print_row("run, total (engine::run)", t_run, m.n_steps);
  print_row("  set-up + wave synthesis", t_setup, m.n_steps);
  print_row("  hydro forces (steps - bare ODE loop)", minus(t_steps, t_bare), m.n_steps);
  print_row("  contact + ODE step (bare loop)", t_bare, m.n_steps);
  print_row("  recording", minus(t_steps_recorded, t_steps), m.n_steps);
  print_row("  criteria", t_criteria, m.n_steps);
  std::printf("  real-time factor                       %8.0f %8.0f\n", record_s / t_run.cpu_s, record_s / t_run.wall_s);
  std::printf("  run / bare ODE loop                    %8.2f %8.2f   (bare loop: %d tubes touching at the end)\n",
              t_run.cpu_s / t_bare.cpu_s, t_run.wall_s / t_bare.wall_s, bare_contacts);
  const auto print_coulomb = [&](const char* what, const CoulombDiagnostics& c) {
    std::printf("  Coulomb at the fender, %s: slide breach %.2e, stick breach %.2e; %ld sliding, %ld stuck steps; "
                "%.3f solves per step (at most %d)\n",
                what, c.max_slide_breach, c.max_stick_breach, c.sliding_steps, c.stuck_steps,
                static_cast<double>(c.solves) / static_cast<double>(m.n_steps), c.max_solves);
  };
  print_coulomb("the run", sim.fender().diagnostics());
  print_coulomb("bare loop", bare_coulomb);
  std::printf("  peak memory (process): %.1f MB after the model build, %.1f MB after the runs (a run adds %.1f MB)\n",
              rss_model_MB, rss_run_MB, rss_run_MB - rss_model_MB);
  return 0;
}
