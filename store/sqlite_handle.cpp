// RAII wrappers of SQLite's C API.
#include "store/sqlite_handle.hpp"

#include <cctype>
#include <cmath>
#include <system_error>
#include <utility>

#include <sqlite3.h>

namespace ctvsim::store {

namespace {

// Returns the SQLite open flags of MODE.
int open_flags(Connection::Mode mode) {
  switch (mode) {
    case Connection::Mode::read_only:
      return SQLITE_OPEN_READONLY;
    case Connection::Mode::read_write:
      return SQLITE_OPEN_READWRITE;
    case Connection::Mode::create:
      return SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE;
  }
  return SQLITE_OPEN_READONLY;
}

// Returns PATH with every byte outside [A-Za-z0-9/._~-] percent-encoded, as a URI path needs.
std::string uri_encoded(const std::string& path) {
  static constexpr char kHex[] = "0123456789ABCDEF";
  std::string encoded;
  for (const char ch : path) {
    const auto byte = static_cast<unsigned char>(ch);
    if (std::isalnum(byte) != 0 || ch == '/' || ch == '.' || ch == '_' || ch == '~' || ch == '-') {
      encoded += ch;
    } else {
      encoded += '%';
      encoded += kHex[byte >> 4];
      encoded += kHex[byte & 0xf];
    }
  }
  return encoded;
}

}  // namespace

std::string read_only_uri(const std::filesystem::path& path) {
  std::error_code ec;
  const bool journal = std::filesystem::exists(path.string() + "-wal", ec) ||
                       std::filesystem::exists(path.string() + "-journal", ec);
  return "file:" + uri_encoded(path.string()) + (journal ? "?mode=ro" : "?mode=ro&immutable=1");
}

Connection::Connection(const std::filesystem::path& path, Mode mode) : path_(path) {
  const std::string name = mode == Mode::read_only ? read_only_uri(path) : "file:" + uri_encoded(path.string());
  const int rc =
      sqlite3_open_v2(name.c_str(), &db_, open_flags(mode) | SQLITE_OPEN_URI | SQLITE_OPEN_NOMUTEX, nullptr);
  if (rc != SQLITE_OK) {
    std::string reason = db_ != nullptr ? sqlite3_errmsg(db_) : sqlite3_errstr(rc);
    sqlite3_close_v2(db_);
    db_ = nullptr;
    throw StoreError(StoreErrorKind::bad_input,
                     "cannot open results database '" + path.string() + "': " + reason);
  }
  sqlite3_extended_result_codes(db_, 1);
  sqlite3_busy_timeout(db_, 10000);
}

Connection::Connection(Connection&& other) noexcept
    : path_(std::move(other.path_)), db_(std::exchange(other.db_, nullptr)) {}

Connection& Connection::operator=(Connection&& other) noexcept {
  if (this != &other) {
    sqlite3_close_v2(db_);
    path_ = std::move(other.path_);
    db_ = std::exchange(other.db_, nullptr);
  }
  return *this;
}

Connection::~Connection() { sqlite3_close_v2(db_); }

void Connection::exec(std::string_view sql, StoreErrorKind kind) {
  char* message = nullptr;
  const std::string text(sql);
  const int rc = sqlite3_exec(db_, text.c_str(), nullptr, nullptr, &message);
  if (rc != SQLITE_OK) {
    std::string reason = message != nullptr ? message : sqlite3_errstr(rc);
    sqlite3_free(message);
    throw StoreError(kind, "results database '" + path_.string() + "': " + reason);
  }
}

std::int64_t Connection::query_int(std::string_view sql) {
  Statement stmt(*this, sql);
  if (!stmt.step()) {
    throw StoreError(StoreErrorKind::bad_input,
                     "results database '" + path_.string() + "': no result for " + std::string(sql));
  }
  return stmt.column_int(0);
}

std::string Connection::last_error() const { return db_ != nullptr ? sqlite3_errmsg(db_) : "closed"; }

Statement::Statement(Connection& conn, std::string_view sql) : conn_(&conn) {
  const int rc = sqlite3_prepare_v2(conn.handle(), sql.data(), static_cast<int>(sql.size()), &stmt_,
                                    nullptr);
  if (rc != SQLITE_OK) {
    fail(rc, "cannot prepare '" + std::string(sql) + "'");
  }
}

Statement::Statement(Statement&& other) noexcept
    : conn_(other.conn_), stmt_(std::exchange(other.stmt_, nullptr)) {}

Statement& Statement::operator=(Statement&& other) noexcept {
  if (this != &other) {
    sqlite3_finalize(stmt_);
    conn_ = other.conn_;
    stmt_ = std::exchange(other.stmt_, nullptr);
  }
  return *this;
}

Statement::~Statement() { sqlite3_finalize(stmt_); }

void Statement::fail(int rc, std::string_view what) const {
  const int primary = rc & 0xff;
  // A file that is not a database, or is damaged, is the user's input; anything else is a write failure.
  const StoreErrorKind kind = (primary == SQLITE_NOTADB || primary == SQLITE_CORRUPT ||
                               primary == SQLITE_READONLY || primary == SQLITE_CANTOPEN ||
                               primary == SQLITE_ERROR)
                                  ? StoreErrorKind::bad_input
                                  : StoreErrorKind::write_failure;
  throw StoreError(kind, "results database '" + conn_->path().string() + "': " + std::string(what) +
                             ": " + conn_->last_error());
}

void Statement::bind(int index, double value) {
  const int rc = std::isnan(value) ? sqlite3_bind_null(stmt_, index)
                                   : sqlite3_bind_double(stmt_, index, value);
  if (rc != SQLITE_OK) {
    fail(rc, "cannot bind a value");
  }
}

void Statement::bind(int index, std::int64_t value) {
  const int rc = sqlite3_bind_int64(stmt_, index, value);
  if (rc != SQLITE_OK) {
    fail(rc, "cannot bind a value");
  }
}

void Statement::bind(int index, std::string_view text) {
  const int rc = sqlite3_bind_text64(stmt_, index, text.data(), text.size(), SQLITE_TRANSIENT,
                                     SQLITE_UTF8);
  if (rc != SQLITE_OK) {
    fail(rc, "cannot bind a value");
  }
}

void Statement::bind_blob(int index, std::span<const unsigned char> bytes) {
  const int rc = sqlite3_bind_blob64(stmt_, index, bytes.data(), bytes.size(), SQLITE_TRANSIENT);
  if (rc != SQLITE_OK) {
    fail(rc, "cannot bind a value");
  }
}

void Statement::bind_null(int index) {
  const int rc = sqlite3_bind_null(stmt_, index);
  if (rc != SQLITE_OK) {
    fail(rc, "cannot bind a value");
  }
}

bool Statement::step() {
  const int rc = sqlite3_step(stmt_);
  if (rc == SQLITE_ROW) {
    return true;
  }
  if (rc == SQLITE_DONE) {
    return false;
  }
  fail(rc, "statement failed");
}

void Statement::run() {
  while (step()) {
  }
  reset();
}

void Statement::reset() {
  sqlite3_reset(stmt_);
  sqlite3_clear_bindings(stmt_);
}

double Statement::column_real(int i) const {
  if (sqlite3_column_type(stmt_, i) == SQLITE_NULL) {
    return std::nan("");
  }
  return sqlite3_column_double(stmt_, i);
}

std::int64_t Statement::column_int(int i) const { return sqlite3_column_int64(stmt_, i); }

std::string Statement::column_text(int i) const {
  const auto* text = sqlite3_column_text(stmt_, i);
  if (text == nullptr) {
    return {};
  }
  return std::string(reinterpret_cast<const char*>(text),
                     static_cast<std::size_t>(sqlite3_column_bytes(stmt_, i)));
}

std::vector<unsigned char> Statement::column_blob(int i) const {
  const auto* data = static_cast<const unsigned char*>(sqlite3_column_blob(stmt_, i));
  const auto size = static_cast<std::size_t>(sqlite3_column_bytes(stmt_, i));
  if (data == nullptr) {
    return {};
  }
  return std::vector<unsigned char>(data, data + size);
}

bool Statement::column_is_null(int i) const { return sqlite3_column_type(stmt_, i) == SQLITE_NULL; }

Statement::ColumnType Statement::column_type(int i) const {
  switch (sqlite3_column_type(stmt_, i)) {
    case SQLITE_INTEGER:
      return ColumnType::integer;
    case SQLITE_FLOAT:
      return ColumnType::real;
    case SQLITE_TEXT:
      return ColumnType::text;
    case SQLITE_BLOB:
      return ColumnType::blob;
    default:
      return ColumnType::null;
  }
}

Transaction::Transaction(Connection& conn) : conn_(conn) { conn_.exec("BEGIN IMMEDIATE"); }

Transaction::~Transaction() {
  if (open_) {
    sqlite3_exec(conn_.handle(), "ROLLBACK", nullptr, nullptr, nullptr);
  }
}

void Transaction::commit() {
  conn_.exec("COMMIT");
  open_ = false;
}

}  // namespace ctvsim::store
