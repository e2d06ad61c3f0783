// A whole campaign run (shard resolution, store, writer thread, pipeline) over the deterministic
// stand-in job of tests/support/store_fixture.hpp, shared by campaign_run_test.cpp and the
// run helper executable that the kill and shard tests start as a separate process.
#pragma once

#include <atomic>
#include <filesystem>
#include <optional>
#include <string>

#include "scheduler/shard.hpp"
#include "store/records.hpp"

namespace ctvsim::scheduler::testing {

// The test campaign: 2 sea states x 3 headings x 40 runs = 240 jobs.
store::CampaignRecord test_campaign(const std::string& fingerprint);

// One `ctvsim run`-like invocation.
struct TestRun {
  std::filesystem::path db;
  int threads = 2;
  std::optional<std::string> shard_flag;         // --shard I/N
  std::optional<std::uint64_t> shard_count_flag;  // --shard-count N
  std::string fingerprint = "fp-run";
  int job_sleep_us = 0;                          // makes each job take at least this long
  EnvironmentLookup environment = process_environment;
  const std::atomic<int>* interrupt = nullptr;
};

// Runs REQUEST and returns the exit code of docs/design/INTERFACE.md, "Exit codes": 0 done, 1 some
// runs failed, 2 bad input (message on stderr, nothing written), 130 interrupted.
int run_test_campaign(const TestRun& request);

}  // namespace ctvsim::scheduler::testing
