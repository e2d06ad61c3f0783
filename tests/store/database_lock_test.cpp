// Tests of store/database_lock.cpp: one writer per database, named when another is refused; the
// lock ends with its holder, also when the holder is killed with SIGKILL.
#include "store/database_lock.hpp"

#include <csignal>
#include <fstream>

#include <doctest/doctest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "store/merge.hpp"
#include "store/reader.hpp"
#include "store/results_database.hpp"
#include "tests/support/store_fixture.hpp"

namespace ctvsim::store {

using namespace testing;

namespace {

// Returns the message of the StoreError that taking the lock of PATH throws, or "" when it is taken.
std::string lock_refusal(const std::filesystem::path& path) {
  try {
    const DatabaseLock lock(path, "test");
  } catch (const StoreError& e) {
    CHECK(e.kind() == StoreErrorKind::bad_input);
    return e.what();
  }
  return {};
}

// Returns this machine's host name.
std::string host() {
  char name[256] = {};
  ::gethostname(name, sizeof name - 1);
  return name;
}

}  // namespace

TEST_CASE("a second writer on a locked database is refused naming the holder; replace and merge change nothing") {
  const auto dir = fresh_directory("lock-second-writer");
  const auto campaign = make_campaign("fp-a", 1, 2, 3);
  const auto path = dir / "r.sqlite";
  write_every_run(dir / "shard.sqlite", campaign);
  {
    ResultsDatabase first(path, campaign, OpenPolicy::resume, "v");
    const std::vector<engine::RunResult> rows{make_result(make_key(campaign, 0, 0, 0))};
    first.write_batch(rows);
    const auto runs_before = dump_table(path, "runs");
    const std::string holder = "ctvsim run, pid " + std::to_string(::getpid()) + " on host " + host();
    // Hostile: a second writer, a replace (run --new), a merge into it, another campaign's replace.
    for (const auto policy : {OpenPolicy::resume, OpenPolicy::replace}) {
      try {
        ResultsDatabase second(path, campaign, policy, "v");
        FAIL("a second writer was let in");
      } catch (const StoreError& e) {
        CHECK(e.kind() == StoreErrorKind::bad_input);
        CHECK(std::string(e.what()).find("is in use by " + holder) != std::string::npos);
      }
    }
    CHECK_THROWS_WITH_AS(merge_databases(path, {dir / "shard.sqlite"}), doctest::Contains(holder.c_str()), StoreError);
    CHECK_THROWS_WITH_AS(ResultsDatabase(path, make_campaign("fp-b", 1, 1, 1), OpenPolicy::replace, "v"),
                         doctest::Contains("is in use by"), StoreError);
    CHECK(dump_table(path, "runs") == runs_before);
    CHECK(std::filesystem::exists(DatabaseLock::lock_file(path)));
  }
  // The holder gone, the lock file is gone too and the next writer gets in.
  CHECK(!std::filesystem::exists(DatabaseLock::lock_file(path)));
  { ResultsDatabase again(path, campaign, OpenPolicy::resume, "v"); }
  CHECK(read_runs(path).size() == 1);
}

TEST_CASE("a lock does not outlive a holder killed with SIGKILL") {
  const auto dir = fresh_directory("lock-killed");
  const auto path = dir / "r.sqlite";
  int ready[2];
  REQUIRE(::pipe(ready) == 0);
  const pid_t child = ::fork();
  REQUIRE(child >= 0);
  if (child == 0) {
    ::close(ready[0]);
    const DatabaseLock lock(path, "child");
    const char byte = 1;
    (void)!::write(ready[1], &byte, 1);
    ::pause();
    ::_exit(0);
  }
  ::close(ready[1]);
  char byte = 0;
  REQUIRE(::read(ready[0], &byte, 1) == 1);
  ::close(ready[0]);
  CHECK(lock_refusal(path).find("child, pid " + std::to_string(child) + " on host ") != std::string::npos);
  ::kill(child, SIGKILL);
  int status = 0;
  REQUIRE(::waitpid(child, &status, 0) == child);
  CHECK(WIFSIGNALED(status));
  // Its lock file is still there, with its PID, but no longer locked.
  CHECK(std::filesystem::exists(DatabaseLock::lock_file(path)));
  CHECK(lock_refusal(path).empty());
}

TEST_CASE("a lock file that is not ctvsim's is refused and left as it is") {
  const auto dir = fresh_directory("lock-foreign");
  const auto path = dir / "r.sqlite";
  // Hostile: a text file, a FIFO, a directory and a link where the lock file goes.
  std::ofstream(DatabaseLock::lock_file(dir / "text.sqlite")) << "my notes\n";
  REQUIRE(::mkfifo(DatabaseLock::lock_file(dir / "fifo.sqlite").c_str(), 0644) == 0);
  std::filesystem::create_directory(DatabaseLock::lock_file(dir / "dir.sqlite"));
  std::ofstream(dir / "target.txt") << "target\n";
  std::filesystem::create_symlink(dir / "target.txt", DatabaseLock::lock_file(dir / "link.sqlite"));
  CHECK(lock_refusal(dir / "text.sqlite").find("is not ctvsim's") != std::string::npos);
  CHECK(lock_refusal(dir / "fifo.sqlite").find("is not a regular file") != std::string::npos);
  CHECK(lock_refusal(dir / "dir.sqlite").find("cannot be created or opened") != std::string::npos);
  CHECK(lock_refusal(dir / "link.sqlite").find("cannot be created or opened") != std::string::npos);
  CHECK(file_bytes(DatabaseLock::lock_file(dir / "text.sqlite")) == std::vector<char>{'m', 'y', ' ', 'n', 'o', 't', 'e', 's', '\n'});
  CHECK(std::filesystem::is_fifo(DatabaseLock::lock_file(dir / "fifo.sqlite")));
  CHECK(std::filesystem::is_directory(DatabaseLock::lock_file(dir / "dir.sqlite")));
  CHECK(std::filesystem::is_symlink(DatabaseLock::lock_file(dir / "link.sqlite")));
  CHECK(file_bytes(dir / "target.txt") == std::vector<char>{'t', 'a', 'r', 'g', 'e', 't', '\n'});
  CHECK(lock_refusal(path).empty());
}

}  // namespace ctvsim::store
