// The write side of a results database: created for one campaign, resumed only by the same one.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "engine/run_result.hpp"
#include "store/database_lock.hpp"
#include "store/records.hpp"
#include "store/sqlite_handle.hpp"

namespace ctvsim::store {

// What to do with a database that already exists.
enum class OpenPolicy {
  resume,   // keep its runs; refuse it when it belongs to another campaign
  replace   // delete it (and its -wal/-shm files) and start a new database; only a ctvsim results
            // database (of any campaign) or a blank file is replaced
};

// A results database opened for writing the runs of one campaign (WAL journal, prepared inserts).
// Not thread-safe: one thread (the writer) owns it.
class ResultsDatabase {
 public:
  // Opens or creates PATH for CAMPAIGN (its name, fingerprint, resolved JSON, seed, runs per case and
  // series policy are written when the database is new; CAMPAIGN.created_utc is ignored). Its cases
  // are those the writer will write runs of (a shard's); cases the database lacks are added.
  // WRITER_VERSION is stamped on every run row. The database's lock (database_lock.hpp) is held for
  // the life of the object. Throws StoreError (bad_input) naming PATH when the location is not
  // writable or not a regular file (check_database_location), another process holds the lock, the
  // file is not a ctvsim results database, or (policy resume) it holds another campaign's
  // fingerprint. Nothing is written or removed in those cases.
  ResultsDatabase(const std::filesystem::path& path, const CampaignRecord& campaign, OpenPolicy policy,
                  std::string writer_version);

  // Returns the campaign as stored in the database.
  const CampaignRecord& campaign() const noexcept { return campaign_; }

  // Returns the identity and main criteria of every stored run (to resume and replay early stops).
  std::vector<StoredOutcome> stored_outcomes();

  // Writes RESULTS (and their series, following the campaign's series policy) in one transaction.
  // Throws StoreError (write_failure) for a run of an unknown case or a run already stored.
  void write_batch(std::span<const engine::RunResult> results);

  // Returns the number of run rows written by this object.
  std::size_t rows_written() const noexcept { return rows_written_; }

 private:
  // The stored series of a case under the "worst" policy.
  struct WorstSeries {
    std::uint64_t seed = 0;
    double friction = 0.0;
  };

  void create_new(const CampaignRecord& campaign);
  // Adds the cases of CASES that the database does not hold yet (inside the caller's transaction).
  void insert_cases(const std::vector<CaseRecord>& cases);
  void prepare_statements();
  void load_worst_series();
  void write_run(const engine::RunResult& result, int case_id);
  void write_series(const engine::TimeSeries& series, int case_id, std::uint64_t seed);
  void maybe_write_series(const engine::RunResult& result, int case_id);

  DatabaseLock lock_;                                    // before conn_: taken first, released last
  Connection conn_;
  CampaignRecord campaign_;
  std::string writer_version_;
  std::map<std::pair<int, int>, int> case_ids_;          // (sea_state_index, heading_index) -> case_id
  std::map<int, WorstSeries> worst_series_;              // case_id -> stored worst run (policy worst)
  std::vector<Statement> statements_;                    // insert run, insert series, delete series
  std::size_t rows_written_ = 0;
};

}  // namespace ctvsim::store
