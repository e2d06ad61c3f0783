// A small synthetic campaign for the report tests: 2 sea states x 3 headings, 6 runs per case,
// criteria built from simple formulas of (sea state, heading, seed) so every statistic is known.
#pragma once

#include <cmath>

#include "tools/report/report_input.hpp"

namespace ctvsim::report::testing {

// friction of run (k, h, seed) = 0.01 (k + 1) + 0.002 seed + 0.01 h;  Carbon Trust form = 0.005 + 0.01 k
// + 0.001 seed;  roll = 0.5 + 0.1 seed + 0.2 h;  lateral = 0.05 + 0.04 k + 0.01 seed. Case (1, 2) has its
// seed 5 failed.
inline ReportInput sample_input() {
  ReportInput input;
  input.campaign_name = "synthetic";
  input.fingerprint = "f00d";
  const double headings[3] = {0.0, 45.0, 90.0};
  const double hs[2] = {1.0, 1.75};
  for (int k = 0; k < 2; ++k) {
    for (int h = 0; h < 3; ++h) {
      ReportCase c;
      c.case_id = k * 3 + h;
      c.sea_state_index = k;
      c.heading_index = h;
      c.heading_deg = headings[h];
      c.sea_state.hs_m = hs[k];
      c.sea_state.tp_s = 11.3;
      input.cases.push_back(c);
      for (int seed = 0; seed < 6; ++seed) {
        ReportRun run;
        run.case_id = c.case_id;
        run.seed = static_cast<std::uint64_t>(seed);
        run.criteria.friction = 0.01 * (k + 1) + 0.002 * seed + 0.01 * h;
        run.criteria.friction_carbon_trust = 0.005 + 0.01 * k + 0.001 * seed;
        run.criteria.roll_rms_deg = 0.5 + 0.1 * seed + 0.2 * h;
        run.criteria.lateral = 0.05 + 0.04 * k + 0.01 * seed;
        run.criteria.waves = 50 + seed;
        if (k == 1 && h == 2 && seed == 5) {
          run.status = engine::RunStatus::failed;
          run.failure_reason = "diverged";
          run.criteria.friction = std::nan("");
        }
        input.runs.push_back(run);
      }
    }
  }
  return input;
}

}  // namespace ctvsim::report::testing
