// Merging shard databases: validate every input first, build the result beside OUT, rename at the end.
#include "store/merge.hpp"

#include <string>
#include <string_view>

#include "store/criteria_columns.hpp"
#include "store/database_file.hpp"
#include "store/database_lock.hpp"
#include "store/output_file.hpp"
#include "store/schema.hpp"
#include "store/sqlite_handle.hpp"

namespace ctvsim::store {

namespace {

// Removes the partly built merge TEMP and its side files, keeping the error that is on its way.
void remove_merge_leftovers(const std::filesystem::path& temp) {
  try {
    remove_database_files(temp);
  } catch (const StoreError&) {
    // The merge's own error is the one to report; the leftover is named "<OUT>.merging".
  }
}

// Returns the SQL condition "source row differs from main row" over every result column.
std::string differs_condition() {
  std::string condition = "s.status IS NOT m.status OR s.failure_reason IS NOT m.failure_reason OR "
                          "s.failure_time_s IS NOT m.failure_time_s";
  for (const auto& column : kCriteriaColumns) {
    condition += std::string(" OR s.") + column.name + " IS NOT m." + column.name;
  }
  return condition;
}

// Returns the campaign of the existing database PATH after checking it.
CampaignRecord checked_campaign(const std::filesystem::path& path) {
  Connection conn = open_results_database(path, Connection::Mode::read_only);
  return load_campaign_record(conn);
}

// Folds the WAL of the existing database PATH into the file and closes it, so no -wal file of the
// old database is left beside the merged one that replaces it.
void checkpoint(const std::filesystem::path& path) {
  Connection conn = open_results_database(path, Connection::Mode::read_write);
  conn.exec("PRAGMA wal_checkpoint(TRUNCATE); PRAGMA journal_mode = DELETE;", StoreErrorKind::bad_input);
}

// Copies the runs and series of SOURCE (attached as "src") into the main database of CONN, counting
// its runs as added or duplicate in SUMMARY unless it is the old output (COUNTED false).
void copy_source(Connection& conn, const std::filesystem::path& source, bool first, bool counted,
                 MergeSummary& summary) {
  // Read-only and, without a -wal file, immutable: reading a source never changes it (not even the
  // checkpoint SQLite runs when the last connection of a WAL database closes).
  Statement attach(conn, "ATTACH DATABASE ?1 AS src");
  attach.bind(1, std::string_view(read_only_uri(source)));
  attach.run();
  {
    Transaction tx(conn);
    if (first) {
      conn.exec("INSERT INTO main.campaign SELECT * FROM src.campaign;");
    }
    // Each shard holds the cases of its slice; a case two shards share is the same row (same campaign).
    conn.exec("INSERT OR IGNORE INTO main.cases SELECT * FROM src.cases;");
    const auto conflicts = conn.query_int(
        "SELECT count(*) FROM src.runs AS s JOIN main.runs AS m USING (case_id, seed) WHERE " +
        differs_condition());
    if (conflicts > 0) {
      throw StoreError(StoreErrorKind::bad_input,
                       "cannot merge '" + source.string() + "': " + std::to_string(conflicts) +
                           " of its runs are also in an earlier input with different results (the same "
                           "campaign should give identical runs; check the ctvsim versions)");
    }
    const auto before = conn.query_int("SELECT count(*) FROM main.runs");
    const auto offered = conn.query_int("SELECT count(*) FROM src.runs");
    conn.exec("INSERT INTO main.runs SELECT * FROM src.runs AS s WHERE NOT EXISTS "
              "(SELECT 1 FROM main.runs AS m WHERE m.case_id = s.case_id AND m.seed = s.seed)");
    conn.exec("INSERT OR IGNORE INTO main.series SELECT * FROM src.series");
    const auto added = conn.query_int("SELECT count(*) FROM main.runs") - before;
    if (counted) {
      summary.runs_added += static_cast<std::size_t>(added);
      summary.runs_duplicate += static_cast<std::size_t>(offered - added);
    }
    tx.commit();
  }
  conn.exec("DETACH DATABASE src");
}

}  // namespace

MergeSummary merge_databases(const std::filesystem::path& out,
                             const std::vector<std::filesystem::path>& inputs) {
  if (inputs.empty()) {
    throw StoreError(StoreErrorKind::bad_input, "merge needs at least one input database");
  }
  check_database_location(out);
  std::vector<CommandInput> named_inputs;
  for (const auto& input : inputs) {
    named_inputs.push_back(CommandInput{"the input database", input});
  }
  refuse_output_that_is_input(out, "the merge output", named_inputs);
  check_directory_writable(out);
  const DatabaseLock lock(out, "ctvsim merge");
  const bool out_exists = !is_blank_database(out);
  std::vector<std::filesystem::path> sources;
  if (out_exists) {
    sources.push_back(out);
  }
  sources.insert(sources.end(), inputs.begin(), inputs.end());
  // Check every database before writing anything; until the rename at the end, OUT is only read.
  const CampaignRecord reference = checked_campaign(sources.front());
  for (std::size_t i = 1; i < sources.size(); ++i) {
    const CampaignRecord other = checked_campaign(sources[i]);
    if (other.fingerprint != reference.fingerprint) {
      throw StoreError(StoreErrorKind::bad_input,
                       "refusing to merge different campaigns: '" + sources.front().string() +
                           "' holds '" + reference.name + "' (fingerprint " + reference.fingerprint +
                           ") but '" + sources[i].string() + "' holds '" + other.name +
                           "' (fingerprint " + other.fingerprint + ")");
    }
  }

  const std::filesystem::path temp = out.string() + ".merging";
  check_replaceable(temp);  // what a killed merge left, or nothing; never a file of the user's
  remove_database_files(temp);
  MergeSummary summary;
  summary.inputs = inputs.size();
  try {
    {
      Connection conn(temp, Connection::Mode::create);
      {
        Transaction tx(conn);
        create_schema(conn);
        tx.commit();
      }
      for (std::size_t i = 0; i < sources.size(); ++i) {
        copy_source(conn, sources[i], i == 0, !(out_exists && i == 0), summary);
      }
      if (reference.series_policy == SeriesPolicy::worst) {
        // Each shard kept its own worst run per case; the campaign's worst is the worst of those.
        conn.exec("DELETE FROM series WHERE (case_id, seed) NOT IN (SELECT case_id, seed FROM ("
                  "SELECT s.case_id, s.seed, row_number() OVER (PARTITION BY s.case_id "
                  "ORDER BY r.friction DESC, s.seed ASC) AS rank FROM series AS s JOIN runs AS r "
                  "USING (case_id, seed) WHERE r.status = 'ok') WHERE rank = 1)");
      }
      summary.runs_total = static_cast<std::size_t>(conn.query_int("SELECT count(*) FROM runs"));
      summary.series_total = static_cast<std::size_t>(conn.query_int("SELECT count(*) FROM series"));
    }
    if (out_exists) {
      checkpoint(out);
    }
    for (const std::string_view suffix : kDatabaseFileSuffixes) {
      if (!suffix.empty()) {  // OUT's side files; OUT itself is replaced by the rename
        std::filesystem::remove(out.string() + std::string(suffix));
      }
    }
    std::filesystem::rename(temp, out);
  } catch (const std::filesystem::filesystem_error& e) {
    remove_merge_leftovers(temp);
    throw StoreError(StoreErrorKind::bad_input,
                     "cannot write the merged database '" + out.string() + "': " + e.what());
  } catch (...) {
    remove_merge_leftovers(temp);
    throw;
  }
  return summary;
}

}  // namespace ctvsim::store
