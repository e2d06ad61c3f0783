// Tests of scheduler/pipeline.cpp with a deterministic stand-in for engine::run (a pure function of
// the JobKey, tests/support/store_fixture.cpp); the end-to-end tests with the engine are in
// campaign_run_test.cpp.
#include "scheduler/pipeline.hpp"

#include <algorithm>
#include <atomic>
#include <bit>
#include <mutex>
#include <stdexcept>
#include <thread>

#include <doctest/doctest.h>

#include "tests/support/store_fixture.hpp"

namespace ctvsim::scheduler {

namespace {

// A job space of SEA_STATES x HEADINGS cases of RUNS runs.
JobSpace make_space(int sea_states, int headings, int runs) {
  JobSpace space;
  space.campaign_seed = 20240611;
  space.sea_state_count = sea_states;
  for (int h = 0; h < headings; ++h) {
    space.headings_deg.push_back(15.0 * h);
  }
  space.runs_per_case = runs;
  return space;
}

// The stand-in job function: a pure function of the key.
engine::RunResult pure_job(const engine::JobKey& key) { return store::testing::make_result(key); }

// Returns the bit pattern of the friction of R (for exact comparisons).
std::uint64_t bits(const engine::RunResult& r) { return std::bit_cast<std::uint64_t>(r.criteria.friction); }

}  // namespace

TEST_CASE("every job of the range reaches the sink once, in canonical order, identical for 1, 2 and 4 threads") {
  const JobSpace space = make_space(2, 3, 20);
  std::vector<std::vector<engine::RunResult>> outputs;
  for (const int threads : {1, 2, 4}) {
    std::vector<engine::RunResult> results;
    RunOptions options;
    options.threads = threads;
    const auto summary = run_jobs(space, JobRange{0, space.job_count()}, {}, pure_job,
                                  [&](engine::RunResult&& r) { results.push_back(std::move(r)); }, options);
    CHECK(summary.run == 120);
    CHECK(summary.failed == 6 * 2);  // seeds 6 and 13 of each case fail in the stand-in
    CHECK(!summary.interrupted);
    REQUIRE(results.size() == 120);
    for (std::size_t i = 0; i < results.size(); ++i) {
      const auto expected = space.key_at(i);
      CHECK(results[i].key.run_seed == expected.run_seed);
      CHECK(results[i].key.heading_index == expected.heading_index);
      CHECK(results[i].key.sea_state_index == expected.sea_state_index);
      CHECK(results[i].wall_time_s >= 0.0);
    }
    outputs.push_back(std::move(results));
  }
  for (std::size_t i = 0; i < 120; ++i) {
    CHECK(bits(outputs[0][i]) == bits(outputs[1][i]));
    CHECK(bits(outputs[0][i]) == bits(outputs[2][i]));
  }
}

TEST_CASE("stored jobs are skipped; a shard range runs only its slice") {
  const JobSpace space = make_space(1, 2, 10);
  std::vector<StoredJob> stored{{0, 0, 3, true, 0, 0, 0}, {0, 1, 9, true, 0, 0, 0}, {0, 1, 0, false, 0, 0, 0}};
  std::vector<std::size_t> seen;
  const auto summary = run_jobs(space, JobRange{5, 15}, stored, pure_job,
                                [&](engine::RunResult&& r) {
                                  seen.push_back(space.index_of(r.key.sea_state_index, r.key.heading_index,
                                                                r.key.run_seed));
                                },
                                RunOptions{});
  CHECK(summary.shard_jobs == 10);
  CHECK(summary.already_stored == 1);  // (0, 1, 0) is job 10; (0, 0, 3) is outside the slice; 19 too
  const std::vector<std::size_t> expected{5, 6, 7, 8, 9, 11, 12, 13, 14};
  CHECK(seen == expected);
}

TEST_CASE("a job that throws becomes a failed run with the message; the campaign goes on") {
  const JobSpace space = make_space(1, 1, 8);
  std::vector<engine::RunResult> results;
  RunOptions options;
  options.threads = 2;
  const auto summary = run_jobs(
      space, JobRange{0, 8}, {},
      [](const engine::JobKey& key) -> engine::RunResult {
        if (key.run_seed == 2) {
          throw std::runtime_error("hydrodynamic database lacks heave");
        }
        if (key.run_seed == 5) {
          throw 42;
        }
        return pure_job(key);
      },
      [&](engine::RunResult&& r) { results.push_back(std::move(r)); }, options);
  CHECK(summary.run == 8);
  CHECK(summary.failed == 3);  // seeds 2, 5 and the stand-in's own failure at 6
  REQUIRE(results.size() == 8);
  CHECK(results[2].status == engine::RunStatus::failed);
  CHECK(results[2].failure_reason == "exception: hydrodynamic database lacks heave");
  CHECK(results[5].failure_reason == "exception of unknown type");
  CHECK(results[6].failure_reason.find("blow-up") != std::string::npos);
  CHECK(results[7].status == engine::RunStatus::ok);
}

TEST_CASE("jobs in flight never exceed threads x tokens_per_thread") {
  const JobSpace space = make_space(1, 1, 200);
  std::atomic<int> started{0};
  std::atomic<int> finished_in_sink{0};
  std::atomic<int> max_outstanding{0};
  RunOptions options;
  options.threads = 2;
  options.tokens_per_thread = 2;
  run_jobs(
      space, JobRange{0, 200}, {},
      [&](const engine::JobKey& key) {
        const int outstanding = ++started - finished_in_sink.load();
        int seen = max_outstanding.load();
        while (outstanding > seen && !max_outstanding.compare_exchange_weak(seen, outstanding)) {
        }
        std::this_thread::sleep_for(std::chrono::microseconds(200 + 37 * (key.run_seed % 5)));
        return pure_job(key);
      },
      [&](engine::RunResult&&) { ++finished_in_sink; }, options);
  CHECK(max_outstanding.load() <= 4);
  CHECK(finished_in_sink.load() == 200);
}

TEST_CASE("an interrupt stops taking jobs; the ones in flight still reach the sink; a rerun completes it") {
  const JobSpace space = make_space(1, 2, 50);
  std::atomic<int> interrupt{0};
  std::vector<engine::RunResult> first;
  RunOptions options;
  options.threads = 2;
  options.interrupt = &interrupt;
  const auto summary = run_jobs(
      space, JobRange{0, 100}, {}, pure_job,
      [&](engine::RunResult&& r) {
        first.push_back(std::move(r));
        if (first.size() == 30) {
          interrupt.store(15);  // as a SIGTERM would
        }
      },
      options);
  CHECK(summary.interrupted);
  CHECK(first.size() >= 30);
  CHECK(first.size() <= 30 + 4);
  std::vector<StoredJob> stored;
  for (const auto& r : first) {
    stored.push_back(StoredJob{r.key.sea_state_index, r.key.heading_index, r.key.run_seed, true, 0, 0, 0});
  }
  interrupt.store(0);
  std::vector<engine::RunResult> second;
  const auto resumed = run_jobs(space, JobRange{0, 100}, stored, pure_job,
                                [&](engine::RunResult&& r) { second.push_back(std::move(r)); }, options);
  CHECK(!resumed.interrupted);
  CHECK(first.size() + second.size() == 100);
  CHECK(resumed.already_stored == first.size());
}

TEST_CASE("a sink that throws stops the campaign and the error reaches the caller") {
  const JobSpace space = make_space(1, 1, 100);
  int written = 0;
  RunOptions options;
  options.threads = 2;
  CHECK_THROWS_WITH_AS(run_jobs(space, JobRange{0, 100}, {}, pure_job,
                                [&](engine::RunResult&&) {
                                  if (++written == 10) {
                                    throw std::runtime_error("disk full");
                                  }
                                },
                                options),
                       "disk full", std::runtime_error);
  CHECK(written == 10);
}

TEST_CASE("early stop: the kept runs are the same seed-ordered prefix for 1 and 2 threads") {
  const JobSpace space = make_space(1, 3, 300);
  EarlyStopSpec spec;
  spec.min_runs = 30;
  spec.friction_half_width = 0.012;       // the stand-in's friction is uniform on [0, 0.1)
  spec.roll_rms_half_width_deg = 0.35;    // roll uniform on [0, 3)
  spec.lateral_half_width = 0.025;        // lateral uniform on [0, 0.2)
  std::vector<std::vector<std::uint64_t>> kept_seeds;
  for (const int threads : {1, 2}) {
    RunOptions options;
    options.threads = threads;
    options.early_stop = spec;
    std::vector<std::uint64_t> seeds;
    const auto summary = run_jobs(space, JobRange{0, space.job_count()}, {}, pure_job,
                                  [&](engine::RunResult&& r) {
                                    seeds.push_back(static_cast<std::uint64_t>(r.key.heading_index) * 1000 +
                                                    r.key.run_seed);
                                  },
                                  options);
    CHECK(summary.early_stopped > 0);
    CHECK(summary.run + summary.early_stopped == space.job_count());
    kept_seeds.push_back(seeds);
  }
  CHECK(kept_seeds[0] == kept_seeds[1]);
  CHECK(kept_seeds[0].size() < 900);
  CHECK(kept_seeds[0].size() >= 90);
  CHECK_THROWS_AS(run_jobs(space, JobRange{0, 10}, {}, pure_job, [](engine::RunResult&&) {},
                           RunOptions{0, 2, nullptr, spec, ProgressStyle::quiet, stderr, 10.0}),
                  std::invalid_argument);
}

TEST_CASE("a job whose case cannot be run from its input (CaseInputError) is neither run nor stored; its message is kept once") {
  const JobSpace space = make_space(1, 3, 4);
  std::vector<engine::RunResult> results;
  RunOptions options;
  options.threads = 2;
  // Heading 1's case is bad input; the other cases' jobs run as usual.
  const auto job = [](const engine::JobKey& key) -> engine::RunResult {
    if (key.heading_index == 1) {
      throw CaseInputError("case 1 cannot be built");
    }
    return pure_job(key);
  };
  const auto summary = run_jobs(space, JobRange{0, space.job_count()}, {}, job,
                                [&](engine::RunResult&& r) { results.push_back(std::move(r)); }, options);
  CHECK(summary.not_run_bad_input == 4);
  REQUIRE(summary.input_errors.size() == 1);
  CHECK(summary.input_errors[0] == "case 1 cannot be built");
  CHECK(summary.run == 8);
  CHECK(results.size() == 8);
  for (const auto& r : results) {
    CHECK(r.key.heading_index != 1);
  }
  CHECK_FALSE(summary.interrupted);
}

TEST_CASE("--threads is bounded: 0 (every core) to 4 x the hardware threads") {
  CHECK_NOTHROW(check_thread_count(0));
  CHECK_NOTHROW(check_thread_count(max_worker_threads()));
  CHECK_THROWS_WITH_AS(check_thread_count(max_worker_threads() + 1), doctest::Contains("allowed: 0 (every core) to"),
                       std::invalid_argument);
  CHECK_THROWS_AS(check_thread_count(-1), std::invalid_argument);
  CHECK_THROWS_AS(check_thread_count(100000), std::invalid_argument);
}

}  // namespace ctvsim::scheduler
