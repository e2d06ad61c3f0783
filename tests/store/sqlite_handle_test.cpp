// Tests of store/sqlite_handle.cpp's read-only opening: reading a database creates and changes no
// file, so it works in a read-only directory; a refused input leaves no -wal/-shm file behind; with
// a writer running (its -wal there), a reader sees every committed row.
#include "store/sqlite_handle.hpp"

#include <algorithm>
#include <cstdlib>
#include <fstream>

#include <doctest/doctest.h>
#include <sys/wait.h>
#include <unistd.h>

#include "store/reader.hpp"
#include "store/results_database.hpp"
#include "tests/support/store_fixture.hpp"

namespace ctvsim::store {

using namespace testing;

namespace {

// Returns the names of the files in DIR, sorted.
std::vector<std::string> listing(const std::filesystem::path& dir) {
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    names.push_back(entry.path().filename().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

// The uid and gid of "nobody" on Debian.
constexpr uid_t kNobody = 65534;

}  // namespace

TEST_CASE("a database in a read-only directory is read without creating or changing any file") {
  // Under the system temporary directory (world-traversable), not the build tree, whose parents
  // "nobody" below may not be allowed to enter.
  std::string pattern = (std::filesystem::temp_directory_path() / "ctvsim-read-only-XXXXXX").string();
  REQUIRE(::mkdtemp(pattern.data()) != nullptr);
  const std::filesystem::path dir = pattern;
  const auto db = dir / "r.sqlite";
  const auto campaign = make_campaign("fp-a", 1, 2, 3, SeriesPolicy::all);
  write_every_run(db, campaign, true);
  const auto before = file_bytes(db);
  std::filesystem::permissions(dir, std::filesystem::perms::owner_read | std::filesystem::perms::owner_exec |
                                        std::filesystem::perms::group_read | std::filesystem::perms::group_exec |
                                        std::filesystem::perms::others_read | std::filesystem::perms::others_exec);
  // What this proves: the reads need no -wal/-shm file (none is created, even by root, whom the
  // directory's mode 0555 does not stop), so a directory nobody can write to is no obstacle.
  CHECK(read_campaign(db).fingerprint == "fp-a");
  CHECK(read_runs(db).size() == 6);
  CHECK(read_series(db, 0, 1).has_value());
  CHECK(read_series_keys(db).size() == 6);
  CHECK(listing(dir) == std::vector<std::string>{"r.sqlite"});
  CHECK(file_bytes(db) == before);
  // As root, the real thing too: a child that is "nobody" cannot write to the directory and reads.
  if (::geteuid() == 0) {
    const pid_t child = ::fork();
    REQUIRE(child >= 0);
    if (child == 0) {
      if (::setgid(kNobody) != 0 || ::setuid(kNobody) != 0) ::_exit(3);
      if (::access(dir.c_str(), R_OK | X_OK) != 0) ::_exit(5);  // the directory must be readable to it
      if (::access(dir.c_str(), W_OK) == 0) ::_exit(4);  // the directory must really be read-only to it
      try {
        ::_exit(read_runs(db).size() == 6 && read_series(db, 0, 1).has_value() ? 0 : 1);
      } catch (...) {
        ::_exit(2);
      }
    }
    int status = 0;
    REQUIRE(::waitpid(child, &status, 0) == child);
    CHECK(WIFEXITED(status));
    CHECK(WEXITSTATUS(status) == 0);
    CHECK(listing(dir) == std::vector<std::string>{"r.sqlite"});
  }
  std::filesystem::permissions(dir, std::filesystem::perms::owner_all);
  std::filesystem::remove_all(dir);
}

TEST_CASE("a refused input leaves no -wal or -shm file behind") {
  const auto dir = fresh_directory("sqlite-refused");
  // Hostile: random bytes, a text file, another application's SQLite file (WAL mode), a ctvsim
  // database of an older schema, one of a newer schema (both WAL mode).
  {
    std::ofstream junk(dir / "junk.sqlite", std::ios::binary);
    for (int i = 0; i < 4096; ++i) junk.put(static_cast<char>((i * 37) % 251));
  }
  std::ofstream(dir / "notes.sqlite") << "notes\n";
  {
    Connection other(dir / "photos.sqlite", Connection::Mode::create);
    other.exec("PRAGMA journal_mode = WAL; CREATE TABLE photos (id INTEGER PRIMARY KEY, jpeg BLOB)");
  }
  const auto campaign = make_campaign("fp-a", 1, 1, 2);
  write_every_run(dir / "older.sqlite", campaign);
  write_every_run(dir / "newer.sqlite", campaign);
  {
    Connection older(dir / "older.sqlite", Connection::Mode::read_write);
    older.exec("DELETE FROM schema_migrations WHERE version = 2");
    Connection newer(dir / "newer.sqlite", Connection::Mode::read_write);
    newer.exec("INSERT INTO schema_migrations VALUES (99, 'future', 'x')");
  }
  const auto files = listing(dir);
  for (const char* name : {"junk.sqlite", "notes.sqlite", "photos.sqlite", "older.sqlite", "newer.sqlite"}) {
    CAPTURE(name);
    const auto before = file_bytes(dir / name);
    CHECK_THROWS_AS(read_runs(dir / name), StoreError);
    CHECK(listing(dir) == files);
    CHECK(file_bytes(dir / name) == before);
  }
}

TEST_CASE("with a writer running, a reader sees every committed row") {
  const auto dir = fresh_directory("sqlite-live");
  const auto campaign = make_campaign("fp-a", 1, 2, 3);
  ResultsDatabase writer(dir / "r.sqlite", campaign, OpenPolicy::resume, "v");
  const std::vector<engine::RunResult> first{make_result(make_key(campaign, 0, 0, 0))};
  writer.write_batch(first);
  CHECK(std::filesystem::exists(dir / "r.sqlite-wal"));
  CHECK(read_runs(dir / "r.sqlite").size() == 1);
  const std::vector<engine::RunResult> second{make_result(make_key(campaign, 0, 1, 0))};
  writer.write_batch(second);
  CHECK(read_runs(dir / "r.sqlite").size() == 2);
}

}  // namespace ctvsim::store
