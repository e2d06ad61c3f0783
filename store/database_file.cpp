// Opening and identifying results databases.
#include "store/database_file.hpp"

#include <cstdlib>
#include <string>
#include <string_view>
#include <system_error>

#include <unistd.h>

#include "store/schema.hpp"

namespace ctvsim::store {

Connection open_results_database(const std::filesystem::path& path, Connection::Mode mode) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw StoreError(StoreErrorKind::bad_input,
                     "results database '" + path.string() + "' does not exist or is not a file");
  }
  Connection conn(path, mode);
  const int version = schema_version(conn);
  if (version == 0) {
    throw StoreError(StoreErrorKind::bad_input,
                     "'" + path.string() + "' is an empty SQLite file, not a ctvsim results database");
  }
  if (version > kSchemaVersion) {
    migrate_schema(conn, version);  // throws: written by a newer ctvsim
  }
  if (version < kSchemaVersion) {
    if (mode == Connection::Mode::read_only) {
      throw StoreError(StoreErrorKind::bad_input,
                       "results database '" + path.string() + "' has the older schema version " +
                           std::to_string(version) + "; open it once with `ctvsim run` to migrate it");
    }
    Transaction tx(conn);
    migrate_schema(conn, version);
    tx.commit();
  }
  return conn;
}

CampaignRecord load_campaign_record(Connection& conn) {
  CampaignRecord record;
  Statement campaign(conn, "SELECT name, fingerprint, resolved_json, seed, runs_per_case, series_policy, "
                           "version, created_utc FROM campaign WHERE id = 1");
  if (!campaign.step()) {
    throw StoreError(StoreErrorKind::bad_input,
                     "results database '" + conn.path().string() + "' has no campaign row");
  }
  record.name = campaign.column_text(0);
  record.fingerprint = campaign.column_text(1);
  record.resolved_json = campaign.column_text(2);
  record.seed = static_cast<std::uint64_t>(campaign.column_int(3));
  record.runs_per_case = static_cast<int>(campaign.column_int(4));
  record.series_policy = series_policy_from_name(campaign.column_text(5));
  record.version = campaign.column_text(6);
  record.created_utc = campaign.column_text(7);

  Statement cases(conn, "SELECT case_id, sea_state_index, heading_index, heading_deg, regular, hs_m, tp_s, "
                        "gamma, spreading_s, height_m, period_s FROM cases ORDER BY case_id");
  while (cases.step()) {
    CaseRecord c;
    c.case_id = static_cast<int>(cases.column_int(0));
    c.sea_state_index = static_cast<int>(cases.column_int(1));
    c.heading_index = static_cast<int>(cases.column_int(2));
    c.heading_deg = cases.column_real(3);
    c.regular = cases.column_int(4) != 0;
    c.hs_m = cases.column_real(5);
    c.tp_s = cases.column_real(6);
    c.gamma = cases.column_real(7);
    c.spreading_s = cases.column_real(8);
    c.height_m = cases.column_real(9);
    c.period_s = cases.column_real(10);
    record.cases.push_back(c);
  }
  return record;
}

void check_directory_writable(const std::filesystem::path& path) {
  std::filesystem::path dir = path.parent_path();
  if (dir.empty()) {
    dir = ".";
  }
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) {
    throw StoreError(StoreErrorKind::bad_input, "cannot create the directory '" + dir.string() +
                                                    "' for results database '" + path.string() +
                                                    "': " + ec.message());
  }
  // A probe of a name no other file has (mkstemp), so that no file of the user's is touched.
  std::string probe = (dir / ".ctvsim-write-test-XXXXXX").string();
  const int file = ::mkstemp(probe.data());
  if (file < 0) {
    throw StoreError(StoreErrorKind::bad_input, "cannot write results database '" + path.string() +
                                                    "': the directory '" + dir.string() +
                                                    "' is not writable");
  }
  ::close(file);
  std::filesystem::remove(probe, ec);
}

namespace {

// Returns what the file STATUS is, as the refusal names it.
std::string file_kind(const std::filesystem::file_status& status) {
  switch (status.type()) {
    case std::filesystem::file_type::directory:
      return "a directory";
    case std::filesystem::file_type::symlink:
      return "a symbolic link";
    case std::filesystem::file_type::block:
      return "a block device";
    case std::filesystem::file_type::character:
      return "a character device";
    case std::filesystem::file_type::fifo:
      return "a FIFO";
    case std::filesystem::file_type::socket:
      return "a socket";
    default:
      return "not a regular file";
  }
}

}  // namespace

void check_database_location(const std::filesystem::path& path) {
  for (const char* suffix : kDatabaseFileSuffixes) {
    const std::filesystem::path file = path.string() + suffix;
    std::error_code ec;
    const std::filesystem::file_status status = std::filesystem::symlink_status(file, ec);
    if (status.type() == std::filesystem::file_type::not_found ||
        status.type() == std::filesystem::file_type::regular) {
      continue;
    }
    std::string message;
    if (!std::string_view(suffix).empty()) {
      message.append("'").append(file.string()).append("', a side file of ");
    }
    message.append("results database '").append(path.string()).append("'");
    message.append(std::string_view(suffix).empty() ? " is " : ", is ");
    message.append(ec ? "unreadable (" + ec.message() + ")" : file_kind(status));
    if (status.type() == std::filesystem::file_type::symlink) {
      message += " (to '" + std::filesystem::read_symlink(file, ec).string() +
                 "'); ctvsim writes a database only at its own path: name the target itself";
    } else {
      message += "; a results database and its -wal, -shm and -journal files must be regular files or absent";
    }
    throw StoreError(StoreErrorKind::bad_input, message);
  }
}

void check_replaceable(const std::filesystem::path& path) {
  try {
    // A non-blank file is replaceable when it has ctvsim's schema; schema_version throws otherwise.
    if (!is_blank_database(path)) {
      Connection conn(path, Connection::Mode::read_only);
      schema_version(conn);
    }
  } catch (const StoreError& e) {
    throw StoreError(StoreErrorKind::bad_input, std::string(e.what()) +
                                                    "; ctvsim replaces only a ctvsim results database, so it "
                                                    "is left as it is");
  }
}

void remove_database_files(const std::filesystem::path& path) {
  for (const char* suffix : kDatabaseFileSuffixes) {
    const std::filesystem::path file = path.string() + suffix;
    std::error_code ec;
    std::filesystem::remove(file, ec);
    if (ec) {
      throw StoreError(StoreErrorKind::bad_input,
                       "cannot replace results database: removing '" + file.string() + "' failed: " +
                           ec.message());
    }
  }
}

bool is_blank_database(const std::filesystem::path& path) {
  check_database_location(path);
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) {
    return true;
  }
  if (std::filesystem::is_regular_file(path, ec) && std::filesystem::file_size(path, ec) == 0) {
    return true;
  }
  Connection conn(path, Connection::Mode::read_only);
  return schema_version(conn) == 0;
}

}  // namespace ctvsim::store
