// Reading a results database (for `ctvsim report` and for tests): campaign, cases, runs, series.
// Every function opens the file read-only, never writes, and throws StoreError with the file name
// when it is missing, not a ctvsim results database, or of a newer schema.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <vector>

#include "engine/run_result.hpp"
#include "store/records.hpp"

namespace ctvsim::store {

// Reads the campaign record of DB, with its cases in case_id order.
CampaignRecord read_campaign(const std::filesystem::path& db);

// Reads every run of DB, ordered by (case_id, seed); a row whose criterion cell is not a number (TEXT
// or a BLOB) or, in an ok run, infinite or NULL where the column needs a value (a damaged or
// hand-edited database) comes back with its corrupt_reason set.
std::vector<StoredRun> read_runs(const std::filesystem::path& db);

// Reads the time series of run (CASE_ID, SEED), or nothing when none is stored. Values were stored
// as float32, so they come back rounded to float precision.
std::optional<engine::TimeSeries> read_series(const std::filesystem::path& db, int case_id,
                                              std::uint64_t seed);

// Reads the (case_id, seed) of every run that has a stored time series, ordered by (case_id, seed).
std::vector<std::pair<int, std::uint64_t>> read_series_keys(const std::filesystem::path& db);

}  // namespace ctvsim::store
