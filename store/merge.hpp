// `ctvsim merge`: shard databases of one campaign into one database.
#pragma once

#include <cstddef>
#include <filesystem>
#include <vector>

namespace ctvsim::store {

// What a merge did.
struct MergeSummary {
  std::size_t inputs = 0;            // input databases read
  std::size_t runs_added = 0;        // run rows new to the output
  std::size_t runs_duplicate = 0;    // run rows already present with identical results (skipped)
  std::size_t runs_total = 0;        // run rows in the output afterwards
  std::size_t series_total = 0;      // time series in the output afterwards
};

// Merges INPUTS (and OUT itself when it exists) into OUT. Every database must hold the same
// campaign fingerprint; a (case, seed) present in several inputs must have identical results
// (wall time and version aside). The merged file is built beside OUT and renamed over it at the
// end, so OUT is either the old file or the complete new one; merging the same inputs again
// changes nothing (idempotent). Under the "worst" series policy, only each case's worst series is
// kept. OUT is locked for the merge (database_lock.hpp) and only read until the final rename: on any
// failure it is left byte for byte as it was. Throws StoreError (bad_input) naming the file for a
// missing, corrupt or foreign input, mixed campaigns, conflicting rows, an OUT that is locked, not a
// regular file or a link (check_database_location), unwritable, or one of the inputs (by identity).
MergeSummary merge_databases(const std::filesystem::path& out,
                             const std::vector<std::filesystem::path>& inputs);

}  // namespace ctvsim::store
