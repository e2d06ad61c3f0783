// Reads the report's input from a results database.
#include "tools/report/store_source.hpp"

#include <algorithm>
#include <limits>
#include <set>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "store/reader.hpp"
#include "tools/report/results_fingerprint.hpp"

namespace ctvsim::report {

engine::CriteriaSpec criteria_limits_from_json(const std::string& resolved_json) {
  engine::CriteriaSpec limits;
  nlohmann::json campaign;
  try {
    campaign = nlohmann::json::parse(resolved_json);
  } catch (const nlohmann::json::parse_error& e) {
    throw std::invalid_argument(std::string("the database's resolved campaign is not JSON: ") + e.what());
  }
  if (!campaign.is_object() || !campaign.contains("criteria")) {
    return limits;
  }
  const nlohmann::json& criteria = campaign["criteria"];
  auto read = [&criteria](const char* key, double& value) {
    if (!criteria.is_object() || !criteria.contains(key)) {
      return;
    }
    if (!criteria[key].is_number() || !(criteria[key].get<double>() > 0.0)) {
      throw std::invalid_argument(std::string("the database's campaign has criteria.") + key +
                                  " = " + criteria[key].dump() + "; a positive number is required");
    }
    value = criteria[key].get<double>();
  };
  read("slip_threshold_m", limits.slip_threshold_m);
  read("friction_limit", limits.friction_limit);
  read("carbon_trust_limit", limits.carbon_trust_limit);
  read("roll_rms_limit_deg", limits.roll_rms_limit_deg);
  read("lateral_limit", limits.lateral_limit);
  return limits;
}

namespace {

// Returns the sea state SEA, an entry of the resolved campaign's "sea_states" (SI keys; "long_crested" or an
// absent spreading_s means long-crested).
engine::SeaStateSpec sea_state_from_json(const nlohmann::json& sea) {
  engine::SeaStateSpec s;
  const auto number = [&sea](const char* key, double fallback) {
    return sea.contains(key) && sea[key].is_number() ? sea[key].get<double>() : fallback;
  };
  s.regular = sea.contains("height_m") || sea.contains("period_s");
  s.hs_m = number("hs_m", 0.0);
  s.tp_s = number("tp_s", 0.0);
  s.gamma = number("gamma", s.gamma);
  s.spreading_s = number("spreading_s", std::numeric_limits<double>::infinity());
  s.height_m = number("height_m", 0.0);
  s.period_s = number("period_s", 0.0);
  return s;
}

// Adds to INPUT the cases of its resolved campaign (sea states x headings) that the database does
// not list (a shard's database holds its slice's cases only), so that they show as not run.
void add_cases_not_in_database(const std::string& resolved_json, ReportInput& input) {
  const nlohmann::json campaign = nlohmann::json::parse(resolved_json, nullptr, false);
  if (!campaign.is_object() || !campaign.contains("sea_states") || !campaign["sea_states"].is_array() ||
      !campaign.contains("headings_deg") || !campaign["headings_deg"].is_array()) {
    return;
  }
  const nlohmann::json& seas = campaign["sea_states"];
  const nlohmann::json& headings = campaign["headings_deg"];
  std::set<int> listed;
  for (const ReportCase& c : input.cases) {
    listed.insert(c.case_id);
  }
  for (std::size_t s = 0; s < seas.size(); ++s) {
    for (std::size_t h = 0; h < headings.size(); ++h) {
      const int case_id = static_cast<int>(s * headings.size() + h);
      if (listed.count(case_id) != 0 || !seas[s].is_object() || !headings[h].is_number()) continue;
      ReportCase rc;
      rc.case_id = case_id;
      rc.sea_state_index = static_cast<int>(s);
      rc.heading_index = static_cast<int>(h);
      rc.heading_deg = headings[h].get<double>();
      rc.sea_state = sea_state_from_json(seas[s]);
      input.cases.push_back(rc);
    }
  }
  std::sort(input.cases.begin(), input.cases.end(),
            [](const ReportCase& a, const ReportCase& b) { return a.case_id < b.case_id; });
}

}  // namespace

ReportInput load_report_input(const std::filesystem::path& db) {
  const store::CampaignRecord campaign = store::read_campaign(db);
  ReportInput input;
  input.campaign_name = campaign.name;
  input.fingerprint = campaign.fingerprint;
  input.limits = criteria_limits_from_json(campaign.resolved_json);
  input.inputs = campaign_inputs_from_json(campaign.resolved_json);
  input.inputs.runs_per_case = campaign.runs_per_case;
  input.inputs.ctvsim_version = campaign.version;
  input.inputs.created_utc = campaign.created_utc;
  input.inputs.campaign_fingerprint = campaign.fingerprint;
  for (const store::CaseRecord& c : campaign.cases) {
    ReportCase rc;
    rc.case_id = c.case_id;
    rc.sea_state_index = c.sea_state_index;
    rc.heading_index = c.heading_index;
    rc.heading_deg = c.heading_deg;
    rc.sea_state.regular = c.regular;
    rc.sea_state.hs_m = c.hs_m;
    rc.sea_state.tp_s = c.tp_s;
    rc.sea_state.gamma = c.gamma;
    rc.sea_state.spreading_s = c.spreading_s;
    rc.sea_state.height_m = c.height_m;
    rc.sea_state.period_s = c.period_s;
    input.cases.push_back(rc);
  }
  add_cases_not_in_database(campaign.resolved_json, input);
  for (const store::StoredRun& r : store::read_runs(db)) {
    if (!r.corrupt_reason.empty()) {
      input.corrupt_runs.push_back(CorruptRun{r.case_id, r.key.run_seed, r.corrupt_reason});
      continue;
    }
    input.runs.push_back(ReportRun{r.case_id, r.key.run_seed, r.status, r.failure_reason, r.criteria, r.has_series});
  }
  input.inputs.results_fingerprint = results_fingerprint(input.runs);
  return input;
}

std::optional<engine::TimeSeries> load_run_series(const std::filesystem::path& db, int case_id, std::uint64_t seed) {
  return store::read_series(db, case_id, seed);
}

}  // namespace ctvsim::report
