// The results database schema (docs/results.md), its version and its migrations.
#pragma once

#include <string>

#include "store/sqlite_handle.hpp"

namespace ctvsim::store {

// Schema version this build writes; older databases are migrated, newer ones refused.
inline constexpr int kSchemaVersion = 2;

// Creates every table of the current schema in the empty database CONN (inside the caller's
// transaction, so that a new database appears complete or not at all).
void create_schema(Connection& conn);

// Returns the schema version of CONN (0 when it holds no ctvsim tables); throws StoreError when
// the file is not a SQLite database or holds tables of another application.
int schema_version(Connection& conn);

// Brings CONN from version FROM up to kSchemaVersion, recording each step in schema_migrations;
// throws StoreError when FROM is newer than this build.
void migrate_schema(Connection& conn, int from);

}  // namespace ctvsim::store
