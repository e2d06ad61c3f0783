// Whole campaign runs, scheduler + store, with the stand-in job: threads give identical rows; a
// kill -9 or SIGTERM part-way then a rerun equals an uninterrupted run; three shards (flag, Slurm,
// Kubernetes variables) merged equal one node; bad inputs exit 2 and change nothing.
#include <csignal>
#include <fstream>
#include <string>
#include <vector>

#include <doctest/doctest.h>
#include <unistd.h>

#include "store/merge.hpp"
#include "store/reader.hpp"
#include "store/sqlite_handle.hpp"
#include "tests/scheduler/campaign_run_support.hpp"
#include "tests/support/child_process.hpp"
#include "tests/support/store_fixture.hpp"

namespace ctvsim::scheduler {

using namespace ctvsim::testing;
using namespace store::testing;
using namespace scheduler::testing;

namespace {

// Starts the run helper on DB with the given arguments and extra environment variables.
pid_t spawn_helper(const std::filesystem::path& db, int threads, int sleep_us, const std::string& shard,
                   const std::string& shard_count, const std::vector<std::string>& extra_env = {},
                   const std::string& fingerprint = "fp-run") {
  return spawn_process(CTVSIM_RUN_HELPER,
                       {db.string(), std::to_string(threads), std::to_string(sleep_us), shard, shard_count, fingerprint},
                       extra_env);
}

// Writes the uninterrupted single-node reference of the test campaign to DIR/reference.sqlite.
std::filesystem::path reference(const std::filesystem::path& dir) {
  TestRun run;
  run.db = dir / "reference.sqlite";
  run.threads = 1;
  REQUIRE(run_test_campaign(run) == 1);  // the stand-in fails every seed 6 mod 7: exit 1
  return run.db;
}

}  // namespace

TEST_CASE("1, 2 and 3 threads give bit-identical run rows") {
  const auto dir = fresh_directory("run-threads");
  const auto ref = reference(dir);
  CHECK(store::read_runs(ref).size() == 240);
  for (const int threads : {2, 3}) {
    TestRun run;
    run.db = dir / ("threads" + std::to_string(threads) + ".sqlite");
    run.threads = threads;
    CHECK(run_test_campaign(run) == 1);
    CHECK(dump_campaign_rows(run.db) == dump_campaign_rows(ref));
  }
}

TEST_CASE("kill -9 part-way, then a rerun: the rows equal an uninterrupted run, no duplicates") {
  const auto dir = fresh_directory("run-kill");
  const auto ref = reference(dir);
  const auto db = dir / "killed.sqlite";
  const pid_t pid = spawn_helper(db, 2, 4000, "-", "-");
  wait_for_committed_runs(db, 40, 20);
  kill(pid, SIGKILL);
  CHECK(wait_exit(pid) == 128 + SIGKILL);
  const auto after_kill = committed_runs(db);
  CAPTURE(after_kill);
  CHECK(after_kill >= 40);
  CHECK(after_kill < 240);
  {
    store::Connection conn(db, store::Connection::Mode::read_write);
    store::Statement check(conn, "PRAGMA integrity_check");
    REQUIRE(check.step());
    CHECK(check.column_text(0) == "ok");
  }
  CHECK(store::read_runs(db).size() == static_cast<std::size_t>(after_kill));
  TestRun rerun;
  rerun.db = db;
  CHECK(run_test_campaign(rerun) == 1);
  CHECK(store::read_runs(db).size() == 240);
  CHECK(dump_campaign_rows(db) == dump_campaign_rows(ref));
}

TEST_CASE("SIGTERM part-way: in-flight runs finish and commit, exit 130, the rerun completes it") {
  const auto dir = fresh_directory("run-term");
  const auto ref = reference(dir);
  const auto db = dir / "terminated.sqlite";
  const pid_t pid = spawn_helper(db, 2, 4000, "-", "-");
  wait_for_committed_runs(db, 30, 20);
  kill(pid, SIGTERM);
  CHECK(wait_exit(pid) == 130);
  const auto after = committed_runs(db);
  CHECK(after >= 30);
  CHECK(after < 240);
  const pid_t resumed = spawn_helper(db, 2, 0, "-", "-");
  CHECK(wait_exit(resumed) == 1);
  CHECK(dump_campaign_rows(db) == dump_campaign_rows(ref));
}

TEST_CASE("three shards by --shard, by Slurm and by Kubernetes variables merge to the single-node rows") {
  const auto dir = fresh_directory("run-shards");
  const auto ref = reference(dir);
  for (const std::string how : {"flag", "slurm", "k8s"}) {
    CAPTURE(how);
    std::vector<std::filesystem::path> shards;
    std::vector<pid_t> pids;
    for (int i = 0; i < 3; ++i) {
      const auto db = dir / (how + std::to_string(i) + ".sqlite");
      shards.push_back(db);
      if (how == "flag") {
        pids.push_back(spawn_helper(db, 1, 0, std::to_string(i) + "/3", "-"));
      } else if (how == "slurm") {
        pids.push_back(spawn_helper(db, 1, 0, "-", "-",
                                    {"SLURM_ARRAY_TASK_ID=" + std::to_string(i + 1), "SLURM_ARRAY_TASK_MIN=1",
                                     "SLURM_ARRAY_TASK_MAX=3", "SLURM_ARRAY_TASK_STEP=1", "SLURM_ARRAY_TASK_COUNT=3"}));
      } else {
        pids.push_back(spawn_helper(db, 1, 0, "-", "3", {"JOB_COMPLETION_INDEX=" + std::to_string(i)}));
      }
    }
    for (const pid_t pid : pids) {
      CHECK(wait_exit(pid) == 1);
    }
    std::size_t total = 0;
    for (const auto& shard : shards) {
      const auto n = store::read_runs(shard).size();
      CHECK(n == 80);
      total += n;
    }
    CHECK(total == 240);
    store::merge_databases(dir / (how + "-merged.sqlite"), shards);
    CHECK(dump_campaign_rows(dir / (how + "-merged.sqlite")) == dump_campaign_rows(ref));
  }
}

TEST_CASE("bad inputs exit 2 and change nothing: shard out of range, foreign or corrupt database, read-only place") {
  const auto dir = fresh_directory("run-bad");
  CHECK(wait_exit(spawn_helper(dir / "a.sqlite", 1, 0, "3/3", "-")) == 2);
  CHECK(wait_exit(spawn_helper(dir / "a.sqlite", 1, 0, "-", "-", {"JOB_COMPLETION_INDEX=5"})) == 2);
  CHECK(wait_exit(spawn_helper(dir / "a.sqlite", 1, 0, "-", "3", {"JOB_COMPLETION_INDEX=3"})) == 2);
  CHECK(!std::filesystem::exists(dir / "a.sqlite"));

  const auto ref = reference(dir);
  const auto before = file_bytes(ref);
  CHECK(wait_exit(spawn_helper(ref, 1, 0, "-", "-", {}, "fp-other")) == 2);
  CHECK(file_bytes(ref) == before);

  const auto corrupt = dir / "corrupt.sqlite";
  {
    std::ofstream out(corrupt, std::ios::binary);
    out << "SQLite format 3" << std::string(5000, '\x7f');
  }
  const auto corrupt_before = file_bytes(corrupt);
  CHECK(wait_exit(spawn_helper(corrupt, 1, 0, "-", "-")) == 2);
  CHECK(file_bytes(corrupt) == corrupt_before);

  if (std::filesystem::is_directory("/sys")) {
    CHECK(wait_exit(spawn_helper("/sys/ctvsim-run.sqlite", 1, 0, "-", "-")) == 2);
  }
}

}  // namespace ctvsim::scheduler
