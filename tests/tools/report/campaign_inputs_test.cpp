// Tests of tools/report/campaign_inputs and results_fingerprint: the Inputs a report states, read
// from a resolved campaign, and a fingerprint that follows the stored results.
#include "tools/report/campaign_inputs.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <map>
#include <stdexcept>

#include "tests/tools/report/sample_input.hpp"
#include "tools/report/results_fingerprint.hpp"

using namespace ctvsim::report;

namespace {

// The rows of INPUTS by label.
std::map<std::string, std::string> rows_of(const CampaignInputs& inputs) {
  std::map<std::string, std::string> rows;
  for (const auto& [label, value] : input_rows(inputs)) {
    rows[label] = value;
  }
  return rows;
}

}  // namespace

TEST_CASE("inputs read from a resolved campaign, and their rows for people") {
  const CampaignInputs in = campaign_inputs_from_json(R"({"runs_per_case": 20,
      "vessel": {"source_file": "vessels/ctv25.json", "name": "ctv25", "propulsion": {"bollard_pull_N": 171675.0}},
      "landing": {"name": "monopile6", "contact": {"mu_static": 0.8, "mu_dynamic": 0.6}},
      "sea_states": [{"hs_m": 1, "spreading_s": 10}, {"hs_m": 2, "spreading_s": 10}, {"hs_m": 1, "spreading_s": "long_crested"}],
      "simulation": {"duration_s": 600, "ramp_s": 30, "dt_s": 0.01}, "waves": {"energy_cut": 0.001},
      "operation": {"thrust_fraction": 0.8}, "early_stop": {"min_runs": 10}})");
  CHECK(in.vessel == "ctv25");
  CHECK(in.vessel_file == "vessels/ctv25.json");
  CHECK_FALSE(in.free_floating);
  CHECK(in.landing == "monopile6");
  CHECK(in.landing_file.empty());
  CHECK(in.thrust_fraction == 0.8);
  CHECK(in.mu_static == 0.8);
  CHECK(in.mu_dynamic == 0.6);
  CHECK(in.duration_s == 600.0);
  CHECK(in.ramp_s == 30.0);
  CHECK(in.dt_s == 0.01);
  CHECK(in.energy_cut == 0.001);
  REQUIRE(in.spreading_s.size() == 2);  // distinct values, in campaign order
  CHECK(in.spreading_s[0] == 10.0);
  CHECK(std::isinf(in.spreading_s[1]));
  CHECK(in.runs_per_case == 20);
  CHECK(in.early_stop);

  const auto rows = rows_of(in);
  CHECK(rows.at("Vessel") == "ctv25 (vessels/ctv25.json)");
  CHECK(rows.at("Landing") == "monopile6");
  CHECK(rows.at("Thrust") == "0.8 of the bollard pull, 171.675 kN");
  CHECK(rows.at("Friction coefficient mu (static / dynamic)") == "0.8 / 0.6");
  CHECK(rows.at("Duration per run") == "600 s (ramp 30 s excluded from the criteria)");
  CHECK(rows.at("Time step dt") == "0.01 s");
  CHECK(rows.at("Spreading") == "s = 10, long-crested");
  CHECK(rows.at("Runs per case") == "20");
  CHECK(rows.at("ctvsim version (database)") == "(not recorded)");  // the database's fields are not in the JSON
}

TEST_CASE("a free-floating campaign and a campaign without the keys") {
  const CampaignInputs free = campaign_inputs_from_json(R"({"landing": null, "operation": {"thrust_fraction": 0.5}})");
  CHECK(free.free_floating);
  const auto rows = rows_of(free);
  CHECK(rows.at("Landing") == "none (the vessel floats free)");
  CHECK(rows.at("Friction coefficient mu (static / dynamic)") == "-");
  CHECK(rows.at("Thrust") == "0.5 of the bollard pull, (not recorded)");
  const CampaignInputs bare = campaign_inputs_from_json(R"({"criteria": {}})");
  CHECK(std::isnan(bare.dt_s));
  CHECK(rows_of(bare).at("Time step dt") == "(not recorded)");
  CHECK(rows_of(bare).at("Vessel") == "(not recorded)");
  CHECK_THROWS_AS(campaign_inputs_from_json("{not json"), std::invalid_argument);
}

TEST_CASE("the results fingerprint follows every stored result and nothing else") {
  const ReportInput input = testing::sample_input();
  const std::string base = results_fingerprint(input.runs);
  CHECK(base.size() == 16);
  CHECK(results_fingerprint(input.runs) == base);
  std::vector<ReportRun> changed = input.runs;
  changed[3].criteria.roll_rms_deg += 1e-12;
  CHECK(results_fingerprint(changed) != base);
  changed = input.runs;
  changed[3].has_series = !changed[3].has_series;  // where a series is kept is no result
  CHECK(results_fingerprint(changed) == base);
  changed = input.runs;
  changed.pop_back();
  CHECK(results_fingerprint(changed) != base);
}
