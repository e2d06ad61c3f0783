// Creating, checking and writing a results database.
#include "store/results_database.hpp"

#include <cmath>
#include <set>

#include "store/criteria_columns.hpp"
#include "store/database_file.hpp"
#include "store/schema.hpp"
#include "store/series_channels.hpp"
#include "store/series_codec.hpp"
#include "store/utc_time.hpp"

namespace ctvsim::store {

namespace {

enum StatementIndex { kInsertRun = 0, kInsertSeries = 1, kDeleteSeries = 2 };

// Checks what stands at PATH (database_file.hpp) and creates its directory when missing, so that
// its lock file can be made.
const std::filesystem::path& checked_location(const std::filesystem::path& path) {
  check_database_location(path);
  check_directory_writable(path);
  return path;
}

// Returns the INSERT statement of the runs table.
std::string insert_run_sql() {
  std::string columns = "case_id, seed, status, failure_reason, failure_time_s";
  std::string values = "?1, ?2, ?3, ?4, ?5";
  int index = 6;
  for (const auto& column : kCriteriaColumns) {
    columns += std::string(", ") + column.name;
    values += ", ?" + std::to_string(index++);
  }
  columns += ", wall_time_s, ctvsim_version";
  values += ", ?" + std::to_string(index) + ", ?" + std::to_string(index + 1);
  return "INSERT INTO runs (" + columns + ") VALUES (" + values + ")";
}

// Returns the INSERT statement of the series table.
std::string insert_series_sql() {
  std::string columns = "case_id, seed, samples";
  std::string values = "?1, ?2, ?3";
  int index = 4;
  for (const auto& channel : kSeriesChannels) {
    columns += std::string(", ") + channel.name;
    values += ", ?" + std::to_string(index++);
  }
  return "INSERT INTO series (" + columns + ") VALUES (" + values + ")";
}

// Throws StoreError unless every channel of SERIES has as many samples as its time axis.
std::size_t checked_sample_count(const engine::TimeSeries& series) {
  const std::size_t samples = series.t_s.size();
  for (const auto& channel : kSeriesChannels) {
    const std::size_t n =
        channel.real != nullptr ? (series.*channel.real).size() : (series.*channel.state).size();
    if (n != samples) {
      throw StoreError(StoreErrorKind::write_failure,
                       std::string("time series channel '") + channel.name + "' has " +
                           std::to_string(n) + " samples, the time axis " + std::to_string(samples));
    }
  }
  return samples;
}

}  // namespace

ResultsDatabase::ResultsDatabase(const std::filesystem::path& path, const CampaignRecord& campaign,
                                 OpenPolicy policy, std::string writer_version)
    : lock_(checked_location(path), "ctvsim run"),
      conn_([&] {
        if (policy == OpenPolicy::replace) {
          check_replaceable(path);
          remove_database_files(path);
        }
        if (is_blank_database(path)) {
          remove_database_files(path);
          return Connection(path, Connection::Mode::create);
        }
        return open_results_database(path, Connection::Mode::read_write);
      }()),
      writer_version_(std::move(writer_version)) {
  if (schema_version(conn_) == 0) {
    create_new(campaign);
  }
  campaign_ = load_campaign_record(conn_);
  if (campaign_.fingerprint != campaign.fingerprint) {
    throw StoreError(StoreErrorKind::bad_input,
                     "results database '" + path.string() + "' holds campaign '" + campaign_.name +
                         "' (fingerprint " + campaign_.fingerprint + "), not campaign '" + campaign.name +
                         "' (fingerprint " + campaign.fingerprint +
                         "); choose another database, or ask for a new one (ctvsim run --new)");
  }
  // Reopened for another slice of the same campaign: its cases join the ones stored.
  std::set<int> stored_cases;
  for (const auto& c : campaign_.cases) {
    stored_cases.insert(c.case_id);
  }
  std::vector<CaseRecord> missing;
  for (const auto& c : campaign.cases) {
    if (stored_cases.count(c.case_id) == 0) {
      missing.push_back(c);
    }
  }
  if (!missing.empty()) {
    Transaction tx(conn_);
    insert_cases(missing);
    tx.commit();
    campaign_ = load_campaign_record(conn_);
  }
  // WAL: readers never block the writer, and a killed process never leaves a torn database.
  // synchronous=NORMAL keeps every commit across a process kill (only a power loss may drop the last).
  conn_.exec("PRAGMA journal_mode = WAL; PRAGMA synchronous = NORMAL; PRAGMA foreign_keys = ON;");
  for (const auto& c : campaign_.cases) {
    case_ids_[{c.sea_state_index, c.heading_index}] = c.case_id;
  }
  prepare_statements();
  load_worst_series();
}

void ResultsDatabase::create_new(const CampaignRecord& campaign) {
  Transaction tx(conn_);
  create_schema(conn_);
  Statement insert(conn_, "INSERT INTO campaign (id, name, fingerprint, resolved_json, seed, runs_per_case, "
                          "series_policy, version, created_utc) VALUES (1, ?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8)");
  insert.bind(1, std::string_view(campaign.name));
  insert.bind(2, std::string_view(campaign.fingerprint));
  insert.bind(3, std::string_view(campaign.resolved_json));
  insert.bind(4, static_cast<std::int64_t>(campaign.seed));
  insert.bind(5, campaign.runs_per_case);
  insert.bind(6, std::string_view(series_policy_name(campaign.series_policy)));
  insert.bind(7, std::string_view(writer_version_));
  insert.bind(8, std::string_view(utc_now_iso8601()));
  insert.run();
  insert_cases(campaign.cases);
  tx.commit();
}

void ResultsDatabase::insert_cases(const std::vector<CaseRecord>& cases) {
  Statement insert_case(conn_, "INSERT OR IGNORE INTO cases (case_id, sea_state_index, heading_index, heading_deg, "
                               "regular, hs_m, tp_s, gamma, spreading_s, height_m, period_s) "
                               "VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11)");
  for (const auto& c : cases) {
    insert_case.bind(1, c.case_id);
    insert_case.bind(2, c.sea_state_index);
    insert_case.bind(3, c.heading_index);
    insert_case.bind(4, c.heading_deg);
    insert_case.bind(5, c.regular ? 1 : 0);
    insert_case.bind(6, c.hs_m);
    insert_case.bind(7, c.tp_s);
    insert_case.bind(8, c.gamma);
    insert_case.bind(9, c.spreading_s);
    insert_case.bind(10, c.height_m);
    insert_case.bind(11, c.period_s);
    insert_case.run();
  }
}

void ResultsDatabase::prepare_statements() {
  statements_.emplace_back(conn_, insert_run_sql());
  statements_.emplace_back(conn_, insert_series_sql());
  statements_.emplace_back(conn_, "DELETE FROM series WHERE case_id = ?1 AND seed = ?2");
}

void ResultsDatabase::load_worst_series() {
  Statement query(conn_, "SELECT s.case_id, s.seed, r.friction FROM series AS s JOIN runs AS r "
                         "USING (case_id, seed)");
  while (query.step()) {
    worst_series_[static_cast<int>(query.column_int(0))] =
        WorstSeries{static_cast<std::uint64_t>(query.column_int(1)), query.column_real(2)};
  }
}

std::vector<StoredOutcome> ResultsDatabase::stored_outcomes() {
  std::vector<StoredOutcome> outcomes;
  Statement query(conn_, "SELECT c.sea_state_index, c.heading_index, r.seed, r.status, r.friction, "
                         "r.roll_rms_deg, r.lateral FROM runs AS r JOIN cases AS c USING (case_id) "
                         "ORDER BY r.case_id, r.seed");
  while (query.step()) {
    StoredOutcome o;
    o.sea_state_index = static_cast<int>(query.column_int(0));
    o.heading_index = static_cast<int>(query.column_int(1));
    o.seed = static_cast<std::uint64_t>(query.column_int(2));
    o.ok = query.column_text(3) == "ok";
    o.friction = query.column_real(4);
    o.roll_rms_deg = query.column_real(5);
    o.lateral = query.column_real(6);
    outcomes.push_back(o);
  }
  return outcomes;
}

void ResultsDatabase::write_batch(std::span<const engine::RunResult> results) {
  if (results.empty()) {
    return;
  }
  Transaction tx(conn_);
  for (const auto& result : results) {
    const auto found = case_ids_.find({result.key.sea_state_index, result.key.heading_index});
    if (found == case_ids_.end()) {
      throw StoreError(StoreErrorKind::write_failure,
                       "results database '" + conn_.path().string() + "': run for unknown case (sea state " +
                           std::to_string(result.key.sea_state_index) + ", heading " +
                           std::to_string(result.key.heading_index) + ")");
    }
    write_run(result, found->second);
    maybe_write_series(result, found->second);
  }
  tx.commit();
  rows_written_ += results.size();
}

void ResultsDatabase::write_run(const engine::RunResult& result, int case_id) {
  Statement& insert = statements_[kInsertRun];
  const bool ok = result.status == engine::RunStatus::ok;
  insert.bind(1, case_id);
  insert.bind(2, static_cast<std::int64_t>(result.key.run_seed));
  insert.bind(3, std::string_view(ok ? "ok" : "failed"));
  if (ok) {
    insert.bind_null(4);
    insert.bind_null(5);
  } else {
    insert.bind(4, std::string_view(result.failure_reason));
    insert.bind(5, result.failure_time_s);
  }
  int index = 6;
  for (const auto& column : kCriteriaColumns) {
    // A failed run has no criteria: NULL keeps it out of every SQL aggregate.
    if (!ok) {
      insert.bind_null(index);
    } else if (column.real != nullptr) {
      insert.bind(index, result.criteria.*column.real);
    } else {
      insert.bind(index, result.criteria.*column.count);
    }
    ++index;
  }
  insert.bind(index, result.wall_time_s);
  insert.bind(index + 1, std::string_view(writer_version_));
  insert.run();
}

void ResultsDatabase::maybe_write_series(const engine::RunResult& result, int case_id) {
  if (!result.series.has_value() || campaign_.series_policy == SeriesPolicy::none) {
    return;
  }
  if (campaign_.series_policy == SeriesPolicy::all) {
    write_series(*result.series, case_id, result.key.run_seed);
    return;
  }
  const double friction = result.criteria.friction;
  if (result.status != engine::RunStatus::ok || std::isnan(friction)) {
    return;
  }
  const auto current = worst_series_.find(case_id);
  const bool worse = current == worst_series_.end() || friction > current->second.friction ||
                     (friction == current->second.friction && result.key.run_seed < current->second.seed);
  if (!worse) {
    return;
  }
  if (current != worst_series_.end()) {
    Statement& remove = statements_[kDeleteSeries];
    remove.bind(1, case_id);
    remove.bind(2, static_cast<std::int64_t>(current->second.seed));
    remove.run();
  }
  write_series(*result.series, case_id, result.key.run_seed);
  worst_series_[case_id] = WorstSeries{result.key.run_seed, friction};
}

void ResultsDatabase::write_series(const engine::TimeSeries& series, int case_id, std::uint64_t seed) {
  const std::size_t samples = checked_sample_count(series);
  if (samples == 0) {
    return;
  }
  Statement& insert = statements_[kInsertSeries];
  insert.bind(1, case_id);
  insert.bind(2, static_cast<std::int64_t>(seed));
  insert.bind(3, static_cast<std::int64_t>(samples));
  int index = 4;
  for (const auto& channel : kSeriesChannels) {
    const auto bytes = channel.real != nullptr ? encode_float32_le(series.*channel.real)
                                               : encode_uint8(series.*channel.state);
    insert.bind_blob(index++, bytes);
  }
  insert.run();
}

}  // namespace ctvsim::store
