// RAII wrappers of a SQLite connection and prepared statement; every failure becomes a StoreError
// naming the database file.
#pragma once

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "store/store_error.hpp"

struct sqlite3;
struct sqlite3_stmt;

namespace ctvsim::store {

class Connection;

// Returns the SQLite URI that opens the database PATH read-only without creating or changing any
// file: "mode=ro", plus "immutable=1" when PATH has no -wal or -journal file. A database without
// them has every commit in the main file and no writer (a writer keeps its -wal file while it is
// open); opening it as immutable needs no -shm file, so it works in a read-only directory and
// leaves no -wal/-shm behind. With a -wal file (a writer is running, or one was killed) or a
// -journal (a rollback to apply), SQLite's ordinary read-only access reads the latest commit.
std::string read_only_uri(const std::filesystem::path& path);

// A prepared statement of one Connection; bind indices count from 1, column indices from 0.
class Statement {
 public:
  Statement(Connection& conn, std::string_view sql);
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;
  Statement(Statement&& other) noexcept;
  Statement& operator=(Statement&& other) noexcept;
  ~Statement();

  // Binds a REAL (NaN binds as NULL, as SQLite does).
  void bind(int index, double value);
  // Binds an INTEGER.
  void bind(int index, std::int64_t value);
  // Binds an INTEGER from an int.
  void bind(int index, int value) { bind(index, static_cast<std::int64_t>(value)); }
  // Binds TEXT (copied by SQLite).
  void bind(int index, std::string_view text);
  // Binds a BLOB (copied by SQLite).
  void bind_blob(int index, std::span<const unsigned char> bytes);
  // Binds NULL.
  void bind_null(int index);

  // Advances the statement; returns true when a row is available, false when done.
  bool step();
  // Runs a statement that returns no rows to completion and resets it for reuse.
  void run();
  // Resets the statement and clears its bindings.
  void reset();

  // Returns column I as a double (NULL reads as NaN).
  double column_real(int i) const;
  // Returns column I as an integer (NULL reads as 0).
  std::int64_t column_int(int i) const;
  // Returns column I as text (NULL reads as empty).
  std::string column_text(int i) const;
  // Returns column I as bytes (NULL reads as empty).
  std::vector<unsigned char> column_blob(int i) const;
  // Returns whether column I is NULL.
  bool column_is_null(int i) const;
  // The storage class of a column value (a damaged row may hold TEXT or a BLOB where a number belongs).
  enum class ColumnType { integer, real, text, blob, null };
  // Returns the storage class of column I.
  ColumnType column_type(int i) const;

 private:
  [[noreturn]] void fail(int rc, std::string_view what) const;

  Connection* conn_ = nullptr;
  sqlite3_stmt* stmt_ = nullptr;
};

// One open SQLite database file.
class Connection {
 public:
  // How to open the file.
  enum class Mode { read_only, read_write, create };

  // Opens PATH in MODE (read_only through read_only_uri); throws StoreError (bad_input) naming PATH
  // when it cannot be opened.
  Connection(const std::filesystem::path& path, Mode mode);
  Connection(const Connection&) = delete;
  Connection& operator=(const Connection&) = delete;
  Connection(Connection&& other) noexcept;
  Connection& operator=(Connection&& other) noexcept;
  ~Connection();

  // Runs SQL (one or more statements without results); throws StoreError of KIND on failure.
  void exec(std::string_view sql, StoreErrorKind kind = StoreErrorKind::write_failure);
  // Runs a query returning one integer (e.g. a count); throws when it returns no row.
  std::int64_t query_int(std::string_view sql);

  // Returns the file this connection opened.
  const std::filesystem::path& path() const noexcept { return path_; }
  // Returns SQLite's handle (for Statement).
  sqlite3* handle() const noexcept { return db_; }
  // Returns SQLite's current error message.
  std::string last_error() const;

 private:
  std::filesystem::path path_;
  sqlite3* db_ = nullptr;
};

// A transaction that rolls back unless committed.
class Transaction {
 public:
  // Begins an immediate (write-locking) transaction on CONN.
  explicit Transaction(Connection& conn);
  Transaction(const Transaction&) = delete;
  Transaction& operator=(const Transaction&) = delete;
  ~Transaction();

  // Commits the transaction.
  void commit();

 private:
  Connection& conn_;
  bool open_ = true;
};

}  // namespace ctvsim::store
