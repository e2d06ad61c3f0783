// The results database schema, version 2 (documented in docs/results.md), and its migrations.
#include "store/schema.hpp"

#include <string>

#include "store/criteria_columns.hpp"
#include "store/series_channels.hpp"
#include "store/utc_time.hpp"

namespace ctvsim::store {

namespace {

// Returns the CREATE statements of the current schema.
std::string schema_sql() {
  std::string criteria;
  for (const auto& column : kCriteriaColumns) {
    criteria += std::string("  ") + column.name + (column.real != nullptr ? " REAL,\n" : " INTEGER,\n");
  }
  std::string channels;
  for (const auto& channel : kSeriesChannels) {
    channels += std::string("  ") + channel.name + " BLOB NOT NULL,\n";
  }
  return R"sql(
CREATE TABLE schema_migrations (
  version INTEGER PRIMARY KEY,
  description TEXT NOT NULL,
  applied_utc TEXT NOT NULL
);
CREATE TABLE campaign (
  id INTEGER PRIMARY KEY CHECK (id = 1),
  name TEXT NOT NULL,
  fingerprint TEXT NOT NULL,
  resolved_json TEXT NOT NULL,
  seed INTEGER NOT NULL,
  runs_per_case INTEGER NOT NULL,
  series_policy TEXT NOT NULL CHECK (series_policy IN ('none', 'worst', 'all')),
  version TEXT NOT NULL,
  created_utc TEXT NOT NULL
);
CREATE TABLE cases (
  case_id INTEGER PRIMARY KEY,
  sea_state_index INTEGER NOT NULL,
  heading_index INTEGER NOT NULL,
  heading_deg REAL NOT NULL,
  regular INTEGER NOT NULL,
  hs_m REAL NOT NULL,
  tp_s REAL NOT NULL,
  gamma REAL NOT NULL,
  spreading_s REAL NOT NULL,
  height_m REAL NOT NULL,
  period_s REAL NOT NULL,
  UNIQUE (sea_state_index, heading_index)
);
CREATE TABLE runs (
  case_id INTEGER NOT NULL REFERENCES cases (case_id),
  seed INTEGER NOT NULL,
  status TEXT NOT NULL CHECK (status IN ('ok', 'failed')),
  failure_reason TEXT,
  failure_time_s REAL,
)sql" + criteria + R"sql(  wall_time_s REAL NOT NULL,
  ctvsim_version TEXT NOT NULL,
  PRIMARY KEY (case_id, seed)
) WITHOUT ROWID;
CREATE TABLE series (
  case_id INTEGER NOT NULL,
  seed INTEGER NOT NULL,
  samples INTEGER NOT NULL,
)sql" + channels + R"sql(  PRIMARY KEY (case_id, seed),
  FOREIGN KEY (case_id, seed) REFERENCES runs (case_id, seed)
);
CREATE VIEW run_cases AS
  SELECT c.sea_state_index, c.heading_index, c.heading_deg, c.regular, c.hs_m, c.tp_s,
         c.height_m, c.period_s, r.*
  FROM runs AS r JOIN cases AS c USING (case_id);
)sql";
}

// What each schema version brought (schema_migrations.description).
constexpr const char* kVersion1 = "campaign, cases, runs, series";
constexpr const char* kVersion2 = "runs: coulomb_slide_breach, coulomb_stick_breach";

// Records in schema_migrations that CONN now has schema VERSION.
void record_migration(Connection& conn, int version, const char* description) {
  Statement record(conn, "INSERT INTO schema_migrations (version, description, applied_utc) VALUES (?1, ?2, ?3)");
  record.bind(1, version);
  record.bind(2, std::string_view(description));
  record.bind(3, std::string_view(utc_now_iso8601()));
  record.run();
}

}  // namespace

void create_schema(Connection& conn) {
  conn.exec(schema_sql());
  record_migration(conn, 1, kVersion1);
  record_migration(conn, 2, kVersion2);
}

int schema_version(Connection& conn) {
  // The first read of a file that is not a SQLite database fails here with "file is not a database".
  std::int64_t tables = 0;
  try {
    tables = conn.query_int("SELECT count(*) FROM sqlite_schema WHERE type = 'table'");
  } catch (const StoreError&) {
    throw StoreError(StoreErrorKind::bad_input, "'" + conn.path().string() +
                                                    "' is not a ctvsim results database (SQLite: " +
                                                    conn.last_error() + ")");
  }
  if (tables == 0) {
    return 0;
  }
  const auto has_migrations = conn.query_int(
      "SELECT count(*) FROM sqlite_schema WHERE type = 'table' AND name = 'schema_migrations'");
  if (has_migrations == 0) {
    throw StoreError(StoreErrorKind::bad_input,
                     "'" + conn.path().string() +
                         "' is a SQLite database of another application, not a ctvsim results "
                         "database (it has no schema_migrations table)");
  }
  return static_cast<int>(conn.query_int("SELECT coalesce(max(version), 0) FROM schema_migrations"));
}

void migrate_schema(Connection& conn, int from) {
  if (from > kSchemaVersion) {
    throw StoreError(StoreErrorKind::bad_input,
                     "results database '" + conn.path().string() + "' has schema version " +
                         std::to_string(from) + ", newer than this ctvsim (schema " +
                         std::to_string(kSchemaVersion) + "); use a newer ctvsim");
  }
  if (from < 1) {
    throw StoreError(StoreErrorKind::bad_input,
                     "results database '" + conn.path().string() + "' has no ctvsim schema");
  }
  // Each step inside the caller's transaction. Runs of version 1 keep NULL diagnostics: not measured.
  if (from < 2) {
    conn.exec("ALTER TABLE runs ADD COLUMN coulomb_slide_breach REAL; "
              "ALTER TABLE runs ADD COLUMN coulomb_stick_breach REAL;");
    record_migration(conn, 2, kVersion2);
  }
}

}  // namespace ctvsim::store
