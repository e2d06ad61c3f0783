// Fixtures of the store and scheduler tests: campaigns, deterministic run results, database dumps.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "engine/run_result.hpp"
#include "store/records.hpp"

namespace ctvsim::store::testing {

// Returns a campaign record of SEA_STATES x HEADINGS cases with RUNS_PER_CASE runs and FINGERPRINT.
CampaignRecord make_campaign(const std::string& fingerprint, int sea_states, int headings,
                             int runs_per_case, SeriesPolicy policy = SeriesPolicy::none);

// Returns a result for KEY whose every field is a fixed function of the key (no engine involved);
// seeds divisible by 7 give a failed run; WITH_SERIES adds a short time series.
engine::RunResult make_result(const engine::JobKey& key, bool with_series = false);

// Returns the key of run SEED of case (SEA_STATE, HEADING) of CAMPAIGN.
engine::JobKey make_key(const CampaignRecord& campaign, int sea_state, int heading, std::uint64_t seed);

// Writes every run of CAMPAIGN (make_result, with series when WITH_SERIES) to the database PATH,
// created or resumed, and closes it (its WAL folded in: no -wal file is left).
void write_every_run(const std::filesystem::path& path, const CampaignRecord& campaign, bool with_series = false);

// Returns every row of TABLE in DB ordered by its primary key, one string per row, doubles as exact
// bit patterns, leaving out the columns named in EXCLUDED.
std::vector<std::string> dump_table(const std::filesystem::path& db, const std::string& table,
                                    const std::vector<std::string>& excluded = {});

// Returns every row of DB that must agree between two databases of one campaign: the campaign,
// cases, runs and series tables, leaving out the creation stamp and the wall times.
std::vector<std::string> dump_campaign_rows(const std::filesystem::path& db);

// Returns the committed run count of DB as another process sees it (0 while it cannot be read yet).
long long committed_runs(const std::filesystem::path& db);

// Waits until DB holds at least ROWS committed runs, or TIMEOUT_S seconds have passed.
void wait_for_committed_runs(const std::filesystem::path& db, long long rows, int timeout_s);

// Returns the bytes of the file PATH (to check that nothing touched it).
std::vector<char> file_bytes(const std::filesystem::path& path);

// Returns a fresh empty directory under the build tree named after NAME.
std::filesystem::path fresh_directory(const std::string& name);

}  // namespace ctvsim::store::testing
