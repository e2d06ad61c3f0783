// Opening an existing results database: checks that the file is a ctvsim database of a known schema.
#pragma once

#include <array>
#include <filesystem>

#include "store/records.hpp"
#include "store/sqlite_handle.hpp"

namespace ctvsim::store {

// Opens the existing ctvsim results database PATH in MODE (read_only or read_write); throws
// StoreError (bad_input) naming PATH when it is missing, not a SQLite file, damaged, of another
// application, or of a newer schema. A writable database of an older schema is migrated.
Connection open_results_database(const std::filesystem::path& path, Connection::Mode mode);

// Reads the campaign row and the cases of the open database CONN.
CampaignRecord load_campaign_record(Connection& conn);

// The name endings of a database's files: the database itself and SQLite's side files.
inline constexpr std::array<const char*, 4> kDatabaseFileSuffixes{"", "-wal", "-shm", "-journal"};

// Throws StoreError (bad_input) naming the file unless PATH and each of its side files is absent or a
// regular file, and PATH is not a symbolic link: what a writing command (run, merge's OUT) may create,
// resume or replace. Nothing is opened, so a FIFO cannot block; a link is refused so that its target
// is never replaced or deleted.
void check_database_location(const std::filesystem::path& path);

// Throws StoreError (bad_input) naming PATH unless it is blank (is_blank_database) or a ctvsim results
// database of any campaign and schema: what `run --new` and a merge may delete and replace.
void check_replaceable(const std::filesystem::path& path);

// Removes PATH and its side files; throws StoreError (bad_input) when one exists but cannot be removed.
void remove_database_files(const std::filesystem::path& path);

// Returns whether PATH holds no ctvsim data yet: missing, empty, or a SQLite file without tables
// (what a crash during creation can leave). Throws StoreError (bad_input) for a location that
// check_database_location refuses, or a file that is not a SQLite database.
bool is_blank_database(const std::filesystem::path& path);

// Creates the directory that will hold the database PATH when missing and checks that files can be
// created in it; throws StoreError (bad_input) naming the directory otherwise.
void check_directory_writable(const std::filesystem::path& path);

}  // namespace ctvsim::store
