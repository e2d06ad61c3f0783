// Tests of store/results_database.cpp and store/reader.cpp: round trip, resume, refusals.
#include "store/results_database.hpp"

#include <bit>
#include <cmath>
#include <fstream>

#include <doctest/doctest.h>
#include <sqlite3.h>
#include <unistd.h>

#include "store/reader.hpp"
#include "store/schema.hpp"
#include "tests/support/store_fixture.hpp"

namespace ctvsim::store {

using namespace testing;

namespace {

// Writes every run of CAMPAIGN (a double of the engine) to a new database at PATH.
void write_all(const std::filesystem::path& path, const CampaignRecord& campaign, bool with_series = false) {
  ResultsDatabase db(path, campaign, OpenPolicy::resume, "0.1.0-test");
  std::vector<engine::RunResult> results;
  for (const auto& c : campaign.cases) {
    for (int seed = 0; seed < campaign.runs_per_case; ++seed) {
      results.push_back(make_result(make_key(campaign, c.sea_state_index, c.heading_index,
                                             static_cast<std::uint64_t>(seed)), with_series));
    }
  }
  db.write_batch(results);
}

}  // namespace

TEST_CASE("runs read back bit for bit, failed runs with their reason and no criteria") {
  const auto dir = fresh_directory("store-roundtrip");
  const auto campaign = make_campaign("fp-a", 2, 3, 8);
  write_all(dir / "r.sqlite", campaign);

  const auto stored = read_campaign(dir / "r.sqlite");
  CHECK(stored.fingerprint == "fp-a");
  CHECK(stored.resolved_json == campaign.resolved_json);
  CHECK(stored.seed == campaign.seed);
  CHECK(stored.version == "0.1.0-test");
  REQUIRE(stored.cases.size() == 6);
  CHECK(std::isinf(stored.cases[4].spreading_s));
  CHECK(stored.cases[4].heading_deg == 15.0);

  const auto runs = read_runs(dir / "r.sqlite");
  REQUIRE(runs.size() == 48);
  for (const auto& run : runs) {
    const auto expected = make_result(run.key);
    CHECK(run.status == expected.status);
    if (expected.status == engine::RunStatus::ok) {
      CHECK(std::bit_cast<std::uint64_t>(run.criteria.friction) ==
            std::bit_cast<std::uint64_t>(expected.criteria.friction));
      CHECK(run.criteria.roll_rms_deg == expected.criteria.roll_rms_deg);
      CHECK(run.criteria.waves == expected.criteria.waves);
      CHECK(run.criteria.energy_cut_direction == expected.criteria.energy_cut_direction);
      CHECK(run.failure_reason.empty());
    } else {
      CHECK(run.failure_reason == expected.failure_reason);
      CHECK(run.failure_time_s == expected.failure_time_s);
      CHECK(std::isnan(run.criteria.friction));
    }
    CHECK(run.wall_time_s == expected.wall_time_s);
    CHECK(run.ctvsim_version == "0.1.0-test");
    CHECK(run.key.campaign_seed == campaign.seed);
  }
}

TEST_CASE("plain SQL sees the runs: failed runs stay out of aggregates") {
  const auto dir = fresh_directory("store-sql");
  const auto campaign = make_campaign("fp-a", 1, 1, 7);
  write_all(dir / "r.sqlite", campaign);
  Connection conn(dir / "r.sqlite", Connection::Mode::read_only);
  CHECK(conn.query_int("SELECT count(*) FROM runs") == 7);
  CHECK(conn.query_int("SELECT count(friction) FROM runs") == 6);
  CHECK(conn.query_int("SELECT count(*) FROM run_cases WHERE status = 'failed'") == 1);
}

TEST_CASE("reopening the same campaign resumes: stored outcomes are listed, a second write of a run is refused") {
  const auto dir = fresh_directory("store-resume");
  const auto campaign = make_campaign("fp-a", 1, 2, 4);
  {
    ResultsDatabase db(dir / "r.sqlite", campaign, OpenPolicy::resume, "v");
    const std::vector<engine::RunResult> first{make_result(make_key(campaign, 0, 1, 2))};
    db.write_batch(first);
  }
  ResultsDatabase db(dir / "r.sqlite", campaign, OpenPolicy::resume, "v");
  const auto outcomes = db.stored_outcomes();
  REQUIRE(outcomes.size() == 1);
  CHECK(outcomes[0].heading_index == 1);
  CHECK(outcomes[0].seed == 2);
  CHECK(outcomes[0].friction == make_result(make_key(campaign, 0, 1, 2)).criteria.friction);
  const std::vector<engine::RunResult> again{make_result(make_key(campaign, 0, 1, 2))};
  CHECK_THROWS_AS(db.write_batch(again), StoreError);
  CHECK(db.stored_outcomes().size() == 1);
}

TEST_CASE("a database of another campaign is refused, untouched; replace starts a new one") {
  const auto dir = fresh_directory("store-foreign");
  write_all(dir / "r.sqlite", make_campaign("fp-a", 1, 2, 3));
  const auto before = file_bytes(dir / "r.sqlite");
  try {
    ResultsDatabase db(dir / "r.sqlite", make_campaign("fp-b", 1, 2, 3), OpenPolicy::resume, "v");
    FAIL("a foreign campaign was accepted");
  } catch (const StoreError& e) {
    CHECK(e.kind() == StoreErrorKind::bad_input);
    CHECK(std::string(e.what()).find("fingerprint fp-a") != std::string::npos);
    CHECK(std::string(e.what()).find("--new") != std::string::npos);
  }
  CHECK(file_bytes(dir / "r.sqlite") == before);
  {
    ResultsDatabase db(dir / "r.sqlite", make_campaign("fp-b", 1, 2, 3), OpenPolicy::replace, "v");
    CHECK(db.stored_outcomes().empty());
  }
  CHECK(read_campaign(dir / "r.sqlite").fingerprint == "fp-b");
}

TEST_CASE("a corrupt file, a foreign SQLite file and a newer schema are refused, untouched") {
  const auto dir = fresh_directory("store-bad");
  const auto campaign = make_campaign("fp-a", 1, 1, 2);
  {
    std::ofstream junk(dir / "junk.sqlite", std::ios::binary);
    for (int i = 0; i < 4096; ++i) {
      junk.put(static_cast<char>((i * 37) % 251));
    }
  }
  const auto junk_before = file_bytes(dir / "junk.sqlite");
  CHECK_THROWS_WITH_AS(ResultsDatabase(dir / "junk.sqlite", campaign, OpenPolicy::resume, "v"),
                       doctest::Contains("junk.sqlite"), StoreError);
  CHECK_THROWS_AS(read_runs(dir / "junk.sqlite"), StoreError);
  CHECK(file_bytes(dir / "junk.sqlite") == junk_before);

  {
    Connection other(dir / "other.sqlite", Connection::Mode::create);
    other.exec("CREATE TABLE photos (id INTEGER PRIMARY KEY, jpeg BLOB)");
  }
  const auto other_before = file_bytes(dir / "other.sqlite");
  CHECK_THROWS_WITH_AS(ResultsDatabase(dir / "other.sqlite", campaign, OpenPolicy::resume, "v"),
                       doctest::Contains("another application"), StoreError);
  CHECK(file_bytes(dir / "other.sqlite") == other_before);

  write_all(dir / "newer.sqlite", campaign);
  {
    Connection conn(dir / "newer.sqlite", Connection::Mode::read_write);
    conn.exec("PRAGMA journal_mode = DELETE; INSERT INTO schema_migrations VALUES (99, 'future', 'x')");
  }
  const auto newer_before = file_bytes(dir / "newer.sqlite");
  CHECK_THROWS_WITH_AS(ResultsDatabase(dir / "newer.sqlite", campaign, OpenPolicy::resume, "v"),
                       doctest::Contains("newer than this ctvsim"), StoreError);
  CHECK_THROWS_AS(read_campaign(dir / "newer.sqlite"), StoreError);
  CHECK(file_bytes(dir / "newer.sqlite") == newer_before);

  CHECK_THROWS_WITH_AS(read_runs(dir / "missing.sqlite"), doctest::Contains("does not exist"), StoreError);
}

TEST_CASE("an empty file (what a crash while creating can leave) is taken as a new database") {
  const auto dir = fresh_directory("store-blank");
  { std::ofstream touch(dir / "r.sqlite"); }
  const auto campaign = make_campaign("fp-a", 1, 1, 2);
  write_all(dir / "r.sqlite", campaign);
  CHECK(read_runs(dir / "r.sqlite").size() == 2);
}

TEST_CASE("a read-only location is refused with the directory named") {
  // sysfs refuses new files even to root; a chmod-ed directory covers ordinary users.
  if (std::filesystem::is_directory("/sys")) {
    CHECK_THROWS_WITH_AS(ResultsDatabase("/sys/ctvsim-results.sqlite", make_campaign("fp-a", 1, 1, 1),
                                         OpenPolicy::resume, "v"),
                         doctest::Contains("not writable"), StoreError);
  }
  if (geteuid() != 0) {
    const auto dir = fresh_directory("store-readonly");
    std::filesystem::permissions(dir, std::filesystem::perms::owner_read | std::filesystem::perms::owner_exec);
    CHECK_THROWS_WITH_AS(ResultsDatabase(dir / "r.sqlite", make_campaign("fp-a", 1, 1, 1), OpenPolicy::resume, "v"),
                         doctest::Contains("not writable"), StoreError);
    CHECK(!std::filesystem::exists(dir / "r.sqlite"));
    std::filesystem::permissions(dir, std::filesystem::perms::owner_all);
  }
}

TEST_CASE("time series: 'all' keeps every one (float32), 'worst' only each case's largest friction") {
  const auto dir = fresh_directory("store-series");
  const auto all = make_campaign("fp-all", 1, 2, 6, SeriesPolicy::all);
  write_all(dir / "all.sqlite", all, true);
  CHECK(read_series_keys(dir / "all.sqlite").size() == 12);
  const auto key = make_key(all, 0, 1, 3);
  const auto series = read_series(dir / "all.sqlite", 1, 3);
  REQUIRE(series.has_value());
  const auto expected = make_result(key, true).series.value();
  REQUIRE(series->eta_f_m.size() == expected.eta_f_m.size());
  for (std::size_t i = 0; i < expected.eta_f_m.size(); ++i) {
    CHECK(series->eta_f_m[i] == static_cast<double>(static_cast<float>(expected.eta_f_m[i])));
  }
  CHECK(series->contact_state == expected.contact_state);
  CHECK(!read_series(dir / "all.sqlite", 1, 99).has_value());
  const auto runs = read_runs(dir / "all.sqlite");
  CHECK(runs.front().has_series);

  const auto worst = make_campaign("fp-worst", 1, 2, 6, SeriesPolicy::worst);
  write_all(dir / "worst.sqlite", worst, true);
  const auto keys = read_series_keys(dir / "worst.sqlite");
  REQUIRE(keys.size() == 2);
  for (const auto& [case_id, seed] : keys) {
    double max_friction = -1.0;
    std::uint64_t argmax = 0;
    for (std::uint64_t s = 0; s < 6; ++s) {
      const auto r = make_result(make_key(worst, 0, case_id, s));
      if (r.status == engine::RunStatus::ok && r.criteria.friction > max_friction) {
        max_friction = r.criteria.friction;
        argmax = s;
      }
    }
    CHECK(seed == argmax);
  }
}

TEST_CASE("a schema-1 database is migrated to schema 2 when opened for writing, its runs kept") {
  const auto dir = fresh_directory("store-migrate");
  const auto campaign = make_campaign("fp-a", 1, 2, 3);
  write_all(dir / "r.sqlite", campaign);
  {
    // What a schema-1 ctvsim wrote: no Coulomb columns, one migration row.
    Connection conn(dir / "r.sqlite", Connection::Mode::read_write);
    conn.exec("PRAGMA journal_mode = DELETE; ALTER TABLE runs DROP COLUMN coulomb_slide_breach; "
              "ALTER TABLE runs DROP COLUMN coulomb_stick_breach; DELETE FROM schema_migrations WHERE version = 2");
  }
  CHECK_THROWS_WITH_AS(read_runs(dir / "r.sqlite"), doctest::Contains("older schema version 1"), StoreError);
  { ResultsDatabase db(dir / "r.sqlite", campaign, OpenPolicy::resume, "0.1.0-test"); }
  Connection conn(dir / "r.sqlite", Connection::Mode::read_only);
  CHECK(schema_version(conn) == kSchemaVersion);
  CHECK(conn.query_int("SELECT count(*) FROM runs WHERE coulomb_slide_breach IS NULL") == 6);
  CHECK(read_runs(dir / "r.sqlite").size() == 6);
}

}  // namespace ctvsim::store
