// What the report reads from a results database: the campaign, its cases and its runs.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "engine/case_spec.hpp"
#include "engine/run_result.hpp"
#include "tools/report/campaign_inputs.hpp"

namespace ctvsim::report {

// One case of the campaign: a (sea state, heading) pair.
struct ReportCase {
  int case_id = 0;                       // the store's case id
  int sea_state_index = 0;               // 0-based index into the campaign's sea states
  int heading_index = 0;                 // 0-based index into the campaign's headings
  double heading_deg = 0.0;              // coming-from, relative to the bow (0 = head seas)
  engine::SeaStateSpec sea_state;        // hs_m, tp_s, gamma, spreading_s, or regular height_m, period_s
};

// One stored run.
struct ReportRun {
  int case_id = 0;
  std::uint64_t seed = 0;                // run seed inside its case
  engine::RunStatus status = engine::RunStatus::ok;
  std::string failure_reason;            // empty when ok
  engine::RunCriteria criteria;          // meaningless when failed
  bool has_series = false;               // a time series is stored for this run
};

// A stored run that cannot be used (a criterion that is not a number): left out of the statistics,
// named and counted in the report.
struct CorruptRun {
  int case_id = 0;
  std::uint64_t seed = 0;
  std::string reason;
};

// Everything the statistics, tables and plots are computed from.
struct ReportInput {
  std::string campaign_name;
  std::string fingerprint;               // the campaign's fingerprint in the database
  engine::CriteriaSpec limits;           // slip threshold and the criteria limits of the campaign
  CampaignInputs inputs;                 // what the campaign simulated, and the database's identity
  std::vector<ReportCase> cases;         // in case_id order
  std::vector<ReportRun> runs;           // ordered by (case_id, seed)
  std::vector<CorruptRun> corrupt_runs;  // stored rows left out of runs, ordered by (case_id, seed)
};

}  // namespace ctvsim::report
