// Radiation memory force per time step for 4 free DOFs (surge, heave, roll, pitch):
// state space (exact FOH discretisation) against direct convolution, 30 s memory at dt = 0.01 s.
// Figures are thread CPU time per step, the velocity synthesis subtracted.
// Usage: bench_radiation [WAMIT_PREFIX] (default tests/data/wamit/Sphere/sphere).
#include <chrono>
#include <ctime>
#include <cmath>
#include <cstdio>
#include <string>

#include "physics/hydro/radiation_convolution.hpp"
#include "physics/hydro/radiation_state_space.hpp"
#include "physics/hydro/wamit_reader.hpp"

namespace {

using ctvsim::hydro::Vector6d;

// CPU time of this thread, s (not wall time: the shared machine is loaded by other builds).
double thread_cpu_s() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// Thread CPU seconds per call of STEP(k) averaged over N calls.
template <typename Step>
double time_per_step(int n, Step step) {
  const double t0 = thread_cpu_s();
  for (int k = 0; k < n; ++k) step(k);
  return (thread_cpu_s() - t0) / n;
}

// A deterministic broadband velocity for DOF D at step K (sum of incommensurate sines).
double velocity(int d, int k) {
  const double t = 0.01 * k;
  return std::sin(0.37 * t + d) + 0.5 * std::sin(1.13 * t + 2.0 * d) + 0.25 * std::sin(2.71 * t + 3.0 * d);
}

}  // namespace

int main(int argc, char** argv) {
  using namespace ctvsim::hydro;
  const std::string prefix = argc > 1 ? argv[1] : "tests/data/wamit/Sphere/sphere";
  const BodyHydro body = select_body(read_wamit(prefix), 0);
  const RadiationData data = radiation_data(body);
  RetardationOptions ro;
  ro.dt_s = 0.01;
  ro.memory_s = 30.0;
  const RetardationFunctions k = retardation_functions(data, ro);
  const std::vector<bool> active{true, false, true, true, true, false};
  std::printf("database %s, free DOFs 1,3,4,5, dt %.3f s, memory %.0f s\n", prefix.c_str(), ro.dt_s, ro.memory_s);
  for (const double threshold : {1e-3, 0.0}) {
    StateSpaceFitOptions fo;
    fo.pair_threshold = threshold;
    const auto t_fit0 = std::chrono::steady_clock::now();
    const StateSpaceFit fit = fit_state_space(k, fo, active);
    const double fit_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_fit0).count();
    const RadiationStateSpace ss = discretise(fit, ro.dt_s);
    const RadiationConvolution conv = make_convolution(k, threshold, active);
    auto s_ss = make_state(ss);
    auto s_cv = make_state(conv);
    Vector6d v = Vector6d::Zero(), f = Vector6d::Zero();
    double sink = 0.0;
    const double t_ss = time_per_step(2000000, [&](int s) {
      for (int d : {0, 2, 3, 4}) v(d) = velocity(d, s);
      advance(ss, s_ss, v, f);
      sink += f(0);
    });
    const double t_v = time_per_step(2000000, [&](int s) {
      for (int d : {0, 2, 3, 4}) v(d) = velocity(d, s);
      sink += v(0);
    });
    const double t_cv = time_per_step(20000, [&](int s) {
      for (int d : {0, 2, 3, 4}) v(d) = velocity(d, s);
      advance(conv, s_cv, v, f);
      sink += f(0);
    });
    std::printf("%s: %zu pairs, %d states (fit %.2f s)\n",
                threshold > 0.0 ? "significant pairs (threshold 1e-3)" : "all 16 pairs (threshold 0)", fit.pairs.size(),
                ss.n_states(), fit_s);
    std::printf("  state space        %8.3f us per step\n", (t_ss - t_v) * 1e6);
    std::printf("  direct convolution %8.3f us per step (%d samples per kernel)\n", (t_cv - t_v) * 1e6, conv.n_memory);
    std::printf("  (checksum %.3g)\n", sink);
  }
  return 0;
}
