// Reads the report's input from a results database through the store's reader API.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "engine/case_spec.hpp"
#include "engine/run_result.hpp"
#include "tools/report/report_input.hpp"

namespace ctvsim::report {

// The campaign's criteria limits from its resolved JSON ("criteria": slip_threshold_m, friction_limit,
// carbon_trust_limit, roll_rms_limit_deg, lateral_limit); absent keys keep CriteriaSpec's defaults (a
// database written before carbon_trust_limit existed gets 0.05). Throws
// std::invalid_argument when the text is not JSON or a present key is not a positive number.
engine::CriteriaSpec criteria_limits_from_json(const std::string& resolved_json);

// The campaign, its cases and every run of database DB (opened read-only), a run whose criterion
// is not a number set apart in corrupt_runs, with the Inputs the reports state
// (campaign_inputs_from_json, the database's version, creation time and fingerprints); throws
// store::StoreError when DB is missing, not a ctvsim results database or of a newer schema.
ReportInput load_report_input(const std::filesystem::path& db);

// The stored time series of run (CASE_ID, SEED) of DB, or nothing when none is stored.
std::optional<engine::TimeSeries> load_run_series(const std::filesystem::path& db, int case_id, std::uint64_t seed);

}  // namespace ctvsim::report
