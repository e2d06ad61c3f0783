// Read-only access to a results database.
#include "store/reader.hpp"

#include <cmath>
#include <limits>
#include <map>

#include "store/criteria_columns.hpp"
#include "store/database_file.hpp"
#include "store/series_channels.hpp"
#include "store/series_codec.hpp"

namespace ctvsim::store {

namespace {

// How many characters of a TEXT cell a message quotes.
constexpr std::size_t kQuotedCharacters = 40;

// Returns the TEXT or BLOB cell I of QUERY as a message shows it: TEXT quoted (at most
// kQuotedCharacters, bytes outside printable ASCII as \xNN), a BLOB by its size.
std::string cell_text(const Statement& query, int i) {
  if (query.column_type(i) == Statement::ColumnType::blob) {
    return "a BLOB of " + std::to_string(query.column_blob(i).size()) + " bytes";
  }
  static constexpr char kHex[] = "0123456789abcdef";
  const std::string text = query.column_text(i);
  std::string shown = "'";
  for (std::size_t k = 0; k < text.size() && k < kQuotedCharacters; ++k) {
    const auto byte = static_cast<unsigned char>(text[k]);
    if (byte >= 0x20 && byte < 0x7f) {
      shown += text[k];
    } else {
      shown += std::string("\\x") + kHex[byte >> 4] + kHex[byte & 0xf];
    }
  }
  return shown + (text.size() > kQuotedCharacters ? "...'" : "'");
}

// Returns why the criterion cell I (of COLUMN) of QUERY's row cannot be used, or "" when it can: TEXT
// or a BLOB; in an ok run (OK), also infinity, and NULL unless the column allows "not measured".
std::string cell_defect(const Statement& query, int i, const CriteriaColumn& column, bool ok) {
  const std::string name(column.name);
  switch (query.column_type(i)) {
    case Statement::ColumnType::text:
    case Statement::ColumnType::blob:
      return name + " is " + cell_text(query, i) + ", not a number";
    case Statement::ColumnType::real:
      return ok && !std::isfinite(query.column_real(i)) ? name + " is " + std::to_string(query.column_real(i)) +
                                                              " in an ok run, not a finite number"
                                                        : std::string();
    case Statement::ColumnType::null:
      return ok && !column.unmeasured_allowed ? name + " is NULL in an ok run" : std::string();
    case Statement::ColumnType::integer:
      return {};
  }
  return {};
}

}  // namespace

CampaignRecord read_campaign(const std::filesystem::path& db) {
  Connection conn = open_results_database(db, Connection::Mode::read_only);
  return load_campaign_record(conn);
}

std::vector<StoredRun> read_runs(const std::filesystem::path& db) {
  Connection conn = open_results_database(db, Connection::Mode::read_only);
  const CampaignRecord campaign = load_campaign_record(conn);
  std::map<int, const CaseRecord*> cases;
  for (const auto& c : campaign.cases) {
    cases[c.case_id] = &c;
  }
  std::string columns = "r.case_id, r.seed, r.status, r.failure_reason, r.failure_time_s";
  for (const auto& column : kCriteriaColumns) {
    columns += std::string(", r.") + column.name;
  }
  columns += ", r.wall_time_s, r.ctvsim_version, s.case_id IS NOT NULL";
  Statement query(conn, "SELECT " + columns +
                            " FROM runs AS r LEFT JOIN series AS s USING (case_id, seed) "
                            "ORDER BY r.case_id, r.seed");
  std::vector<StoredRun> runs;
  while (query.step()) {
    StoredRun run;
    run.case_id = static_cast<int>(query.column_int(0));
    const auto found = cases.find(run.case_id);
    if (found == cases.end()) {
      throw StoreError(StoreErrorKind::bad_input, "results database '" + db.string() +
                                                      "': a run refers to the unknown case " +
                                                      std::to_string(run.case_id));
    }
    run.key.campaign_seed = campaign.seed;
    run.key.sea_state_index = found->second->sea_state_index;
    run.key.heading_index = found->second->heading_index;
    run.key.heading_deg = found->second->heading_deg;
    run.key.run_seed = static_cast<std::uint64_t>(query.column_int(1));
    run.status = query.column_text(2) == "ok" ? engine::RunStatus::ok : engine::RunStatus::failed;
    run.failure_reason = query.column_text(3);
    run.failure_time_s = query.column_is_null(4) ? 0.0 : query.column_real(4);
    int index = 5;
    for (const auto& column : kCriteriaColumns) {
      if (run.corrupt_reason.empty()) {
        run.corrupt_reason = cell_defect(query, index, column, run.status == engine::RunStatus::ok);
      }
      if (column.real != nullptr) {
        run.criteria.*column.real = query.column_real(index);
      } else {
        run.criteria.*column.count = static_cast<int>(query.column_int(index));
      }
      ++index;
    }
    run.wall_time_s = query.column_real(index);
    run.ctvsim_version = query.column_text(index + 1);
    run.has_series = query.column_int(index + 2) != 0;
    runs.push_back(std::move(run));
  }
  return runs;
}

std::optional<engine::TimeSeries> read_series(const std::filesystem::path& db, int case_id,
                                              std::uint64_t seed) {
  Connection conn = open_results_database(db, Connection::Mode::read_only);
  std::string columns = "samples";
  for (const auto& channel : kSeriesChannels) {
    columns += std::string(", ") + channel.name;
  }
  Statement query(conn, "SELECT " + columns + " FROM series WHERE case_id = ?1 AND seed = ?2");
  query.bind(1, case_id);
  query.bind(2, static_cast<std::int64_t>(seed));
  if (!query.step()) {
    return std::nullopt;
  }
  const auto samples = static_cast<std::size_t>(query.column_int(0));
  engine::TimeSeries series;
  int index = 1;
  for (const auto& channel : kSeriesChannels) {
    const auto bytes = query.column_blob(index++);
    std::size_t n = 0;
    if (channel.real != nullptr) {
      series.*channel.real = decode_float32_le(bytes, channel.name);
      n = (series.*channel.real).size();
    } else {
      series.*channel.state = decode_uint8(bytes);
      n = (series.*channel.state).size();
    }
    if (n != samples) {
      throw StoreError(StoreErrorKind::bad_input,
                       "results database '" + db.string() + "': series channel '" + channel.name +
                           "' of case " + std::to_string(case_id) + " seed " + std::to_string(seed) +
                           " has " + std::to_string(n) + " samples, expected " + std::to_string(samples));
    }
  }
  return series;
}

std::vector<std::pair<int, std::uint64_t>> read_series_keys(const std::filesystem::path& db) {
  Connection conn = open_results_database(db, Connection::Mode::read_only);
  Statement query(conn, "SELECT case_id, seed FROM series ORDER BY case_id, seed");
  std::vector<std::pair<int, std::uint64_t>> keys;
  while (query.step()) {
    keys.emplace_back(static_cast<int>(query.column_int(0)), static_cast<std::uint64_t>(query.column_int(1)));
  }
  return keys;
}

}  // namespace ctvsim::store
