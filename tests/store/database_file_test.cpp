// Tests of store/database_file.cpp: what may stand at a database path. `run --new` (policy replace)
// replaces only a blank file or a ctvsim results database; a FIFO, a device node, a socket, a
// directory or a symbolic link at the path (or at a side file's) is refused, never opened, removed
// or replaced, by the writer and by merge's output alike.
#include "store/database_file.hpp"

#include <fstream>
#include <functional>

#include <doctest/doctest.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <sys/un.h>
#include <unistd.h>

#include "store/merge.hpp"
#include "store/reader.hpp"
#include "store/results_database.hpp"
#include "tests/support/store_fixture.hpp"

namespace ctvsim::store {

using namespace testing;

namespace {

// Returns the type of the file at PATH, links not followed.
std::filesystem::file_type type_of(const std::filesystem::path& path) {
  return std::filesystem::symlink_status(path).type();
}

// Returns the message of the StoreError (bad_input) that ACTION throws; fails the test when it throws
// nothing or another error.
std::string refusal(const std::function<void()>& action) {
  try {
    action();
  } catch (const StoreError& e) {
    CHECK(e.kind() == StoreErrorKind::bad_input);
    return e.what();
  }
  FAIL("accepted");
  return {};
}

// Creates a listening Unix socket file at PATH; returns its descriptor (closed by the caller).
int make_socket(const std::filesystem::path& path) {
  const int fd = ::socket(AF_UNIX, SOCK_STREAM, 0);
  sockaddr_un address{};
  address.sun_family = AF_UNIX;
  const std::string name = path.string();
  REQUIRE(name.size() < sizeof address.sun_path);
  name.copy(address.sun_path, name.size());
  REQUIRE(::bind(fd, reinterpret_cast<const sockaddr*>(&address), sizeof address) == 0);
  return fd;
}

}  // namespace

TEST_CASE("replace (run --new) replaces only a blank file or a ctvsim database; anything else is left as it is") {
  const auto dir = fresh_directory("store-replace");
  const auto campaign = make_campaign("fp-a", 1, 2, 3);
  // Hostile: a campaign file, a vessel file, a text file, random bytes, another application's SQLite file.
  std::ofstream(dir / "c.json") << R"({"schema": "ctvsim.campaign/1", "name": "mine"})";
  std::ofstream(dir / "vessel.json") << R"({"schema": "ctvsim.vessel/1", "name": "ctv"})";
  std::ofstream(dir / "notes.txt") << "three hours of notes\n";
  {
    std::ofstream junk(dir / "junk.bin", std::ios::binary);
    for (int i = 0; i < 4096; ++i) junk.put(static_cast<char>((i * 37) % 251));
  }
  {
    Connection other(dir / "photos.sqlite", Connection::Mode::create);
    other.exec("CREATE TABLE photos (id INTEGER PRIMARY KEY, jpeg BLOB)");
  }
  for (const char* name : {"c.json", "vessel.json", "notes.txt", "junk.bin", "photos.sqlite"}) {
    CAPTURE(name);
    const auto before = file_bytes(dir / name);
    const std::string message =
        refusal([&] { ResultsDatabase db(dir / name, campaign, OpenPolicy::replace, "v"); });
    CHECK(message.find(name) != std::string::npos);
    CHECK(message.find("replaces only a ctvsim results database") != std::string::npos);
    CHECK(file_bytes(dir / name) == before);
    CHECK(!std::filesystem::exists(dir / (std::string(name) + "-wal")));
    CHECK(!std::filesystem::exists(dir / (std::string(name) + "-shm")));
    CHECK(!std::filesystem::exists(DatabaseLock::lock_file(dir / name)));
  }
  // Hostile: an empty directory and one with a file in it.
  std::filesystem::create_directory(dir / "empty.sqlite");
  std::filesystem::create_directories(dir / "full.sqlite");
  std::ofstream(dir / "full.sqlite" / "keep.txt") << "keep";
  for (const char* name : {"empty.sqlite", "full.sqlite"}) {
    CAPTURE(name);
    for (const auto policy : {OpenPolicy::replace, OpenPolicy::resume}) {
      const std::string message = refusal([&] { ResultsDatabase db(dir / name, campaign, policy, "v"); });
      CHECK(message.find("is a directory") != std::string::npos);
      CHECK(type_of(dir / name) == std::filesystem::file_type::directory);
    }
  }
  CHECK(std::filesystem::exists(dir / "full.sqlite" / "keep.txt"));
  // Allowed: absent, an empty file, a SQLite file without tables, a ctvsim database of another campaign.
  { std::ofstream touch(dir / "empty-file.sqlite"); }
  { Connection tables_none(dir / "no-tables.sqlite", Connection::Mode::create); }
  write_every_run(dir / "other.sqlite", make_campaign("fp-b", 1, 1, 2));
  for (const char* name : {"absent.sqlite", "empty-file.sqlite", "no-tables.sqlite", "other.sqlite"}) {
    CAPTURE(name);
    { ResultsDatabase db(dir / name, campaign, OpenPolicy::replace, "v"); }
    CHECK(read_campaign(dir / name).fingerprint == "fp-a");
    CHECK(read_runs(dir / name).empty());
  }
}

TEST_CASE("a FIFO, a device node, a socket or a link at a database path is refused: never opened, removed or replaced") {
  const auto dir = fresh_directory("store-not-regular");
  const auto campaign = make_campaign("fp-a", 1, 1, 2);
  write_every_run(dir / "real.sqlite", campaign);
  write_every_run(dir / "input.sqlite", campaign);
  const auto real_before = file_bytes(dir / "real.sqlite");
  std::ofstream(dir / "text.txt") << "not ours\n";
  // Hostile: a FIFO (opening it for reading would block), a character device (reads as empty, like
  // /dev/null), a socket, links to a ctvsim database, to a text file and to nothing, a FIFO as the -wal.
  REQUIRE(::mkfifo((dir / "fifo.sqlite").c_str(), 0644) == 0);
  const bool root = ::geteuid() == 0;
  if (root) {
    REQUIRE(::mknod((dir / "null.sqlite").c_str(), S_IFCHR | 0666, ::makedev(1, 3)) == 0);
  } else {
    MESSAGE("not root: the device-node case is skipped (mknod needs CAP_MKNOD)");
  }
  const int socket_fd = make_socket(dir / "socket.sqlite");
  std::filesystem::create_symlink(dir / "real.sqlite", dir / "link-db.sqlite");
  std::filesystem::create_symlink(dir / "text.txt", dir / "link-text.sqlite");
  std::filesystem::create_symlink(dir / "nowhere", dir / "link-dangling.sqlite");
  std::ofstream(dir / "side.sqlite");
  REQUIRE(::mkfifo((dir / "side.sqlite-wal").c_str(), 0644) == 0);

  const std::vector<std::pair<std::string, std::string>> cases = {
      {"fifo.sqlite", "is a FIFO"},          {"null.sqlite", "is a character device"},
      {"socket.sqlite", "is a socket"},      {"link-db.sqlite", "is a symbolic link"},
      {"link-text.sqlite", "is a symbolic link"}, {"link-dangling.sqlite", "is a symbolic link"},
      {"side.sqlite", "side.sqlite-wal', a side file of results database"}};
  for (const auto& [name, why] : cases) {
    if (name == "null.sqlite" && !root) continue;
    CAPTURE(name);
    const auto path = dir / name;
    const auto type = type_of(path);
    for (const auto policy : {OpenPolicy::resume, OpenPolicy::replace}) {
      const std::string message = refusal([&] { ResultsDatabase db(path, campaign, policy, "v"); });
      CHECK(message.find(why) != std::string::npos);
    }
    const std::string merge_message = refusal([&] { merge_databases(path, {dir / "input.sqlite"}); });
    CHECK(merge_message.find(why) != std::string::npos);
    CHECK(type_of(path) == type);
    CHECK(!std::filesystem::exists(DatabaseLock::lock_file(path)));
    CHECK(!std::filesystem::exists(path.string() + ".merging"));
  }
  CHECK(file_bytes(dir / "real.sqlite") == real_before);
  CHECK(file_bytes(dir / "text.txt") == std::vector<char>{'n', 'o', 't', ' ', 'o', 'u', 'r', 's', '\n'});
  CHECK(type_of(dir / "side.sqlite-wal") == std::filesystem::file_type::fifo);
  ::close(socket_fd);
}

}  // namespace ctvsim::store
