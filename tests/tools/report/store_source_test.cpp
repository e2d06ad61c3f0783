// Tests of tools/report/store_source: a database written by the store reads back as the report's
// input, and the report's statistics from it equal those of the raw rows.
#include "tools/report/store_source.hpp"

#include <doctest/doctest.h>

#include <fstream>
#include <stdexcept>

#include "store/results_database.hpp"
#include "store/store_error.hpp"
#include "tests/tools/report/sample_input.hpp"
#include "tests/tools/report/sample_series.hpp"
#include "tests/tools/report/test_files.hpp"
#include "tools/report/case_summary.hpp"

using namespace ctvsim::report;
namespace store = ctvsim::store;
namespace engine = ctvsim::engine;

namespace {

// Writes the sample campaign's runs (with a series for seed 2 of every case) to DB.
void write_sample_database(const std::filesystem::path& db, const ReportInput& input) {
  store::CampaignRecord campaign;
  campaign.name = input.campaign_name;
  campaign.fingerprint = input.fingerprint;
  campaign.resolved_json = R"({"name": "synthetic", "criteria": {"friction_limit": 0.04, "roll_rms_limit_deg": 2.5}})";
  campaign.seed = 7;
  campaign.runs_per_case = 6;
  campaign.series_policy = store::SeriesPolicy::all;
  for (const ReportCase& c : input.cases) {
    store::CaseRecord r;
    r.case_id = c.case_id;
    r.sea_state_index = c.sea_state_index;
    r.heading_index = c.heading_index;
    r.heading_deg = c.heading_deg;
    r.hs_m = c.sea_state.hs_m;
    r.tp_s = c.sea_state.tp_s;
    r.gamma = c.sea_state.gamma;
    r.spreading_s = c.sea_state.spreading_s;
    campaign.cases.push_back(r);
  }
  std::vector<engine::RunResult> results;
  for (const ReportRun& run : input.runs) {
    const ReportCase& c = input.cases[static_cast<std::size_t>(run.case_id)];
    engine::RunResult r;
    r.key = engine::JobKey{7, c.sea_state_index, c.heading_index, c.heading_deg, run.seed};
    r.status = run.status;
    r.failure_reason = run.failure_reason;
    r.criteria = run.criteria;
    if (run.seed == 2) {
      engine::TimeSeries s = testing::sample_series();
      const std::vector<double> zeros(s.t_s.size(), 0.0);
      s.friction_N = s.surge_m = s.heave_m = s.roll_deg = s.pitch_deg = s.F_y_hydro_N = s.thrust_N = zeros;
      r.series = s;
    }
    results.push_back(r);
  }
  store::ResultsDatabase database(db, campaign, store::OpenPolicy::replace, "test");
  database.write_batch(results);
}

}  // namespace

TEST_CASE("a stored campaign reads back with its limits, cases and runs") {
  const ReportInput original = testing::sample_input();
  const testing::ScratchDir dir;
  const std::filesystem::path db = dir.path() / "results.sqlite";
  write_sample_database(db, original);

  const ReportInput input = load_report_input(db);
  CHECK(input.campaign_name == "synthetic");
  CHECK(input.fingerprint == "f00d");
  CHECK(input.limits.friction_limit == 0.04);
  CHECK(input.limits.roll_rms_limit_deg == 2.5);
  CHECK(input.limits.lateral_limit == 0.15);
  CHECK(input.limits.carbon_trust_limit == 0.05);  // a campaign stored without the key: the default
  REQUIRE(input.cases.size() == original.cases.size());
  CHECK(input.cases[4].heading_deg == 45.0);
  CHECK(input.cases[4].sea_state.hs_m == 1.75);
  REQUIRE(input.runs.size() == original.runs.size());
  CHECK(input.runs[3].seed == 3);
  CHECK(input.runs[2].has_series);
  CHECK_FALSE(input.runs[3].has_series);
  CHECK(input.runs.back().status == engine::RunStatus::failed);

  // Statistics from the database equal those from the raw rows (limits aside).
  ReportInput raw = original;
  raw.limits = input.limits;
  const ReportSummary from_db = summarise_report(input);
  const ReportSummary from_rows = summarise_report(raw);
  for (std::size_t i = 0; i < from_rows.cases.size(); ++i) {
    for (std::size_t k = 0; k < 3; ++k) {
      CHECK(from_db.cases[i].criteria[k].stats.mean == from_rows.cases[i].criteria[k].stats.mean);
      CHECK(from_db.cases[i].criteria[k].stats.p90 == from_rows.cases[i].criteria[k].stats.p90);
      CHECK(from_db.cases[i].criteria[k].pass == from_rows.cases[i].criteria[k].pass);
    }
    CHECK(from_db.cases[i].failed_runs == from_rows.cases[i].failed_runs);
  }

  const auto series = load_run_series(db, 1, 2);
  REQUIRE(series.has_value());
  CHECK(series->t_s.size() == 601);
  CHECK(series->contact_state[105] == 2);
  CHECK_FALSE(load_run_series(db, 1, 3).has_value());
}

TEST_CASE("a missing or foreign database is a store error naming the file") {
  const testing::ScratchDir dir;
  CHECK_THROWS_AS(load_report_input(dir.path() / "missing.sqlite"), store::StoreError);
  std::ofstream(dir.path() / "notes.txt") << "not a database";
  CHECK_THROWS_WITH_AS(load_report_input(dir.path() / "notes.txt"), doctest::Contains("notes.txt"), store::StoreError);
}

TEST_CASE("criteria limits from the resolved campaign JSON") {
  const auto limits = criteria_limits_from_json(R"({"criteria": {"lateral_limit": 0.2, "slip_threshold_m": 0.25}})");
  CHECK(limits.lateral_limit == 0.2);
  CHECK(limits.slip_threshold_m == 0.25);
  CHECK(limits.friction_limit == 0.05);
  CHECK(criteria_limits_from_json("{}").roll_rms_limit_deg == 3.0);
  CHECK(limits.carbon_trust_limit == 0.05);
  CHECK(criteria_limits_from_json(R"({"criteria": {"carbon_trust_limit": 0.1}})").carbon_trust_limit == 0.1);
  CHECK_THROWS_WITH_AS(criteria_limits_from_json(R"({"criteria": {"carbon_trust_limit": 0}})"),
                       doctest::Contains("criteria.carbon_trust_limit = 0"), std::invalid_argument);
  CHECK_THROWS_WITH_AS(criteria_limits_from_json(R"({"criteria": {"friction_limit": "high"}})"),
                       doctest::Contains("criteria.friction_limit"), std::invalid_argument);
  CHECK_THROWS_AS(criteria_limits_from_json("not json"), std::invalid_argument);
}
