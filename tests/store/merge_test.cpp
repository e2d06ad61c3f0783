// Tests of store/merge.cpp: shards merge into the single-node database; refusals leave files intact.
#include "store/merge.hpp"

#include <algorithm>
#include <fstream>

#include <doctest/doctest.h>

#include "store/reader.hpp"
#include "store/results_database.hpp"
#include "tests/support/store_fixture.hpp"

namespace ctvsim::store {

using namespace testing;

namespace {

// Writes the runs of CAMPAIGN whose canonical index i has i % PARTS == PART (PARTS = 1: all) to PATH.
void write_part(const std::filesystem::path& path, const CampaignRecord& campaign, int part, int parts) {
  ResultsDatabase db(path, campaign, OpenPolicy::resume, "v");
  std::vector<engine::RunResult> results;
  int index = 0;
  for (const auto& c : campaign.cases) {
    for (int seed = 0; seed < campaign.runs_per_case; ++seed, ++index) {
      if (index % parts == part) {
        results.push_back(make_result(make_key(campaign, c.sea_state_index, c.heading_index,
                                               static_cast<std::uint64_t>(seed)),
                                      campaign.series_policy != SeriesPolicy::none));
      }
    }
  }
  db.write_batch(results);
}

// Returns every table of DB that must agree between a merged and a single-node database.
std::vector<std::string> dump_all(const std::filesystem::path& db) {
  std::vector<std::string> rows;
  for (const auto* table : {"cases", "runs", "series"}) {
    const auto part = dump_table(db, table, {"wall_time_s"});
    rows.insert(rows.end(), part.begin(), part.end());
  }
  const auto campaign = dump_table(db, "campaign", {"created_utc"});
  rows.insert(rows.end(), campaign.begin(), campaign.end());
  return rows;
}

}  // namespace

TEST_CASE("three shards merged equal the single-node database, and merging again changes nothing") {
  for (const auto policy : {SeriesPolicy::none, SeriesPolicy::worst, SeriesPolicy::all}) {
    CAPTURE(series_policy_name(policy));
    const auto dir = fresh_directory(std::string("merge-") + series_policy_name(policy));
    const auto campaign = make_campaign("fp-a", 2, 3, 10, policy);
    write_part(dir / "single.sqlite", campaign, 0, 1);
    for (int part = 0; part < 3; ++part) {
      write_part(dir / ("shard" + std::to_string(part) + ".sqlite"), campaign, part, 3);
    }
    const std::vector<std::filesystem::path> shards{dir / "shard0.sqlite", dir / "shard1.sqlite",
                                                    dir / "shard2.sqlite"};
    const auto summary = merge_databases(dir / "merged.sqlite", shards);
    CHECK(summary.inputs == 3);
    CHECK(summary.runs_added == 60);
    CHECK(summary.runs_total == 60);
    CHECK(dump_all(dir / "merged.sqlite") == dump_all(dir / "single.sqlite"));

    const auto again = merge_databases(dir / "merged.sqlite", shards);
    CHECK(again.runs_added == 0);
    CHECK(again.runs_duplicate == 60);
    CHECK(dump_all(dir / "merged.sqlite") == dump_all(dir / "single.sqlite"));
    CHECK(!std::filesystem::exists(dir / "merged.sqlite.merging"));
  }
}

TEST_CASE("a merge into an existing partial output adds the missing runs") {
  const auto dir = fresh_directory("merge-incremental");
  const auto campaign = make_campaign("fp-a", 1, 2, 9);
  write_part(dir / "single.sqlite", campaign, 0, 1);
  write_part(dir / "a.sqlite", campaign, 0, 2);
  write_part(dir / "b.sqlite", campaign, 1, 2);
  merge_databases(dir / "out.sqlite", {dir / "a.sqlite"});
  CHECK(read_runs(dir / "out.sqlite").size() == 9);
  merge_databases(dir / "out.sqlite", {dir / "b.sqlite"});
  CHECK(dump_all(dir / "out.sqlite") == dump_all(dir / "single.sqlite"));
}

TEST_CASE("mixed campaigns, conflicting runs, corrupt inputs and output-as-input are refused, nothing damaged") {
  const auto dir = fresh_directory("merge-refusals");
  write_part(dir / "a.sqlite", make_campaign("fp-a", 1, 2, 4), 0, 2);
  write_part(dir / "b.sqlite", make_campaign("fp-b", 1, 2, 4), 1, 2);
  merge_databases(dir / "out.sqlite", {dir / "a.sqlite"});
  const auto out_before = file_bytes(dir / "out.sqlite");
  const auto b_before = file_bytes(dir / "b.sqlite");

  CHECK_THROWS_WITH_AS(merge_databases(dir / "out.sqlite", {dir / "b.sqlite"}),
                       doctest::Contains("refusing to merge different campaigns"), StoreError);
  CHECK_THROWS_WITH_AS(merge_databases(dir / "fresh.sqlite", {dir / "a.sqlite", dir / "b.sqlite"}),
                       doctest::Contains("fingerprint fp-b"), StoreError);
  CHECK(!std::filesystem::exists(dir / "fresh.sqlite"));
  CHECK(file_bytes(dir / "out.sqlite") == out_before);
  CHECK(file_bytes(dir / "b.sqlite") == b_before);

  CHECK_THROWS_WITH_AS(merge_databases(dir / "out.sqlite", {dir / "out.sqlite"}),
                       doctest::Contains("is the input database"), StoreError);
  CHECK_THROWS_AS(merge_databases(dir / "out.sqlite", {}), StoreError);

  {
    std::ofstream junk(dir / "junk.sqlite", std::ios::binary);
    junk << std::string(2048, 'x');
  }
  CHECK_THROWS_WITH_AS(merge_databases(dir / "out.sqlite", {dir / "a.sqlite", dir / "junk.sqlite"}),
                       doctest::Contains("junk.sqlite"), StoreError);
  CHECK(file_bytes(dir / "out.sqlite") == out_before);

  // The same (case, seed) with a different result: refused, and the output keeps its old content.
  const auto campaign = make_campaign("fp-a", 1, 2, 4);
  {
    ResultsDatabase db(dir / "conflict.sqlite", campaign, OpenPolicy::resume, "v");
    auto changed = make_result(make_key(campaign, 0, 0, 0));
    changed.criteria.friction += 0.01;
    const std::vector<engine::RunResult> rows{changed};
    db.write_batch(rows);
  }
  CHECK_THROWS_WITH_AS(merge_databases(dir / "out.sqlite", {dir / "conflict.sqlite"}),
                       doctest::Contains("different results"), StoreError);
  CHECK(dump_all(dir / "out.sqlite") == dump_all(dir / "a.sqlite"));
  CHECK(!std::filesystem::exists(dir / "out.sqlite.merging"));
}

TEST_CASE("a failed merge leaves an existing output (WAL mode, as a run leaves it) byte for byte as it was") {
  const auto dir = fresh_directory("merge-byte-identical");
  const auto campaign = make_campaign("fp-a", 1, 2, 4);
  write_part(dir / "out.sqlite", campaign, 0, 2);  // written by the run's writer: WAL mode
  write_part(dir / "other.sqlite", make_campaign("fp-b", 1, 2, 4), 1, 2);
  {
    std::ofstream junk(dir / "junk.sqlite", std::ios::binary);
    junk << std::string(2048, 'x');
  }
  {
    ResultsDatabase db(dir / "conflict.sqlite", campaign, OpenPolicy::resume, "v");
    auto changed = make_result(make_key(campaign, 0, 0, 0));
    changed.criteria.friction += 0.01;
    const std::vector<engine::RunResult> rows{changed};
    db.write_batch(rows);
  }
  const auto out_before = file_bytes(dir / "out.sqlite");
  std::vector<std::string> files;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) files.push_back(entry.path().filename());
  std::sort(files.begin(), files.end());
  // Hostile: another campaign, a corrupt input, conflicting rows, a missing input.
  for (const char* input : {"other.sqlite", "junk.sqlite", "conflict.sqlite", "missing.sqlite"}) {
    CAPTURE(input);
    CHECK_THROWS_AS(merge_databases(dir / "out.sqlite", {dir / input}), StoreError);
    CHECK(file_bytes(dir / "out.sqlite") == out_before);
    std::vector<std::string> now;
    for (const auto& entry : std::filesystem::directory_iterator(dir)) now.push_back(entry.path().filename());
    std::sort(now.begin(), now.end());
    CHECK(now == files);  // no -wal, -shm, .merging or lock file left
  }
}

}  // namespace ctvsim::store
