// Which run's time series the report plots.
#include "tools/report/series_choice.hpp"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "tools/report/labels.hpp"

namespace ctvsim::report {

std::optional<ReportRun> worst_run_with_series(const ReportInput& input) {
  std::optional<ReportRun> worst;
  for (const ReportRun& run : input.runs) {
    if (!run.has_series || run.status != engine::RunStatus::ok || !std::isfinite(run.criteria.friction)) {
      continue;
    }
    const bool better = !worst || run.criteria.friction > worst->criteria.friction ||
                        (run.criteria.friction == worst->criteria.friction &&
                         (run.case_id < worst->case_id || (run.case_id == worst->case_id && run.seed < worst->seed)));
    if (better) {
      worst = run;
    }
  }
  return worst;
}

ReportRun chosen_run(const ReportInput& input, int sea_state_index, double heading_deg, std::uint64_t seed) {
  const ReportCase* chosen_case = nullptr;
  for (const ReportCase& c : input.cases) {
    if (c.sea_state_index == sea_state_index && std::abs(c.heading_deg - heading_deg) < 1e-9) {
      chosen_case = &c;
    }
  }
  if (chosen_case == nullptr) {
    throw std::invalid_argument(fmt::format("the campaign has no case with sea state {} and heading {:g} deg",
                                            sea_state_index, heading_deg));
  }
  for (const ReportRun& run : input.runs) {
    if (run.case_id == chosen_case->case_id && run.seed == seed) {
      if (!run.has_series) {
        throw std::invalid_argument(fmt::format(
            "run seed {} of heading {:g} deg has no stored time series (the campaign's output.time_series keeps "
            "none, the worst run per case, or all)",
            seed, heading_deg));
      }
      return run;
    }
  }
  throw std::invalid_argument(fmt::format("the database has no run with seed {} for sea state {}, heading {:g} deg",
                                          seed, sea_state_index, heading_deg));
}

std::string run_label(const ReportInput& input, const ReportRun& run) {
  for (const ReportCase& c : input.cases) {
    if (c.case_id == run.case_id) {
      return fmt::format("{} ({}), heading {:g} deg, seed {} (friction {:.1f}%)", sea_state_name(c.sea_state_index),
                         sea_state_label(c.sea_state), c.heading_deg, run.seed, 100.0 * run.criteria.friction);
    }
  }
  return fmt::format("case {}, seed {}", run.case_id, run.seed);
}

}  // namespace ctvsim::report
