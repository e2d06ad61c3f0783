// The stand-in `ctvsim run` as a separate process, for the kill -9, SIGTERM and shard tests:
//   scheduler_run_helper DB THREADS JOB_SLEEP_US SHARD|- SHARD_COUNT|- FINGERPRINT
#include <cstdio>
#include <cstdlib>
#include <string>

#include "scheduler/interrupt.hpp"
#include "scheduler/shard.hpp"
#include "tests/scheduler/campaign_run_support.hpp"

int main(int argc, char** argv) {
  if (argc != 7) {
    std::fprintf(stderr, "usage: %s DB THREADS JOB_SLEEP_US SHARD|- SHARD_COUNT|- FINGERPRINT\n", argv[0]);
    return 2;
  }
  ctvsim::scheduler::testing::TestRun run;
  run.db = argv[1];
  run.threads = std::atoi(argv[2]);
  run.job_sleep_us = std::atoi(argv[3]);
  if (std::string(argv[4]) != "-") {
    run.shard_flag = argv[4];
  }
  if (std::string(argv[5]) != "-") {
    run.shard_count_flag = ctvsim::scheduler::parse_shard_count(argv[5]);
  }
  run.fingerprint = argv[6];
  const ctvsim::scheduler::InterruptGuard guard;
  run.interrupt = &guard.flag();
  return ctvsim::scheduler::testing::run_test_campaign(run);
}
