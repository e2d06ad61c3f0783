// Running a shard of a campaign: a TBB pipeline with a bounded number of jobs in flight.
//   input  (serial, in order): the next canonical job of the shard not yet stored and not early-stopped
//   run    (parallel):         the job function (engine::run on the case's shared Model)
//   output (serial, in order): early stop, progress, then the result sink (the store's writer thread)
// Memory is bounded by the token count, never by the number of runs.
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/run_result.hpp"
#include "scheduler/campaign.hpp"
#include "scheduler/job_space.hpp"
#include "scheduler/progress.hpp"
#include "scheduler/shard.hpp"

namespace ctvsim::scheduler {

// Thrown by a job function when the job's case cannot be run from the campaign's input (bad input
// found late, e.g. a case whose Model cannot be built): the job is neither run nor handed to the
// sink; run_jobs counts it and keeps the message (RunSummary::input_errors).
class CaseInputError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// Computes one job; may throw (the run is then recorded as failed with the exception's message,
// except for a CaseInputError). Called concurrently from the worker threads.
using JobFunction = std::function<engine::RunResult(const engine::JobKey&)>;

// Receives each finished run, in canonical order, from one thread at a time; may block (back-pressure)
// and may throw (the campaign then stops and run_jobs rethrows).
using ResultSink = std::function<void(engine::RunResult&&)>;

// A run already in the database, as the scheduler needs it: to skip it and to replay early stops.
struct StoredJob {
  int sea_state_index = 0;
  int heading_index = 0;
  std::uint64_t seed = 0;
  bool ok = true;
  double friction = 0.0;        // Gamma_f (fraction)
  double roll_rms_deg = 0.0;    // Gamma_r
  double lateral = 0.0;         // Gamma_l (fraction)
};

// How to run.
struct RunOptions {
  int threads = 0;                                   // worker threads; 0 = every core
  std::size_t tokens_per_thread = 2;                 // jobs in flight per thread
  const std::atomic<int>* interrupt = nullptr;       // non-zero: stop taking jobs (InterruptGuard::flag())
  std::optional<EarlyStopSpec> early_stop;           // per-case early stop (single node)
  ProgressStyle progress = ProgressStyle::quiet;
  std::FILE* progress_stream = stderr;
  double progress_line_interval_s = 10.0;            // plain lines: one per interval
};

// Returns the most worker threads a run may ask for: 4 x the hardware threads (beyond the cores
// more threads only contend; tens of thousands exhaust TBB's allocator).
int max_worker_threads();

// Throws std::invalid_argument naming --threads, its value and the allowed range when THREADS is
// negative or above max_worker_threads() (0 means every core).
void check_thread_count(int threads);

// What a campaign run did.
struct RunSummary {
  std::size_t shard_jobs = 0;           // jobs in the shard
  std::size_t already_stored = 0;       // skipped: stored by an earlier session
  std::size_t run = 0;                  // computed and handed to the sink in this session
  std::size_t failed = 0;               // of those, failed
  std::size_t early_stopped = 0;        // not needed after their case stopped early
  std::size_t not_run_bad_input = 0;    // jobs whose function threw CaseInputError: not run, not stored
  std::vector<std::string> input_errors;  // the distinct messages of those, in job order
  bool interrupted = false;             // a signal stopped it before the shard was done
  double wall_time_s = 0.0;             // of this session
};

// Runs the jobs of RANGE in SPACE that are not in STORED with FN and hands each result to SINK.
// Each result carries the job's key and its measured wall time. Throws what SINK throws, and
// std::invalid_argument when RANGE lies outside SPACE or an early stop is asked for a range that
// is not the whole job space (early stop is single-node).
RunSummary run_jobs(const JobSpace& space, JobRange range, const std::vector<StoredJob>& stored,
                    const JobFunction& fn, const ResultSink& sink, const RunOptions& options);

}  // namespace ctvsim::scheduler
