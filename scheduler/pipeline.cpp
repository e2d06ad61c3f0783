// The TBB pipeline of a campaign run.
#include "scheduler/pipeline.hpp"

#include <algorithm>
#include <chrono>
#include <exception>
#include <memory>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>

#include <tbb/global_control.h>
#include <tbb/info.h>
#include <tbb/parallel_pipeline.h>
#include <tbb/task_arena.h>

#include "scheduler/early_stop.hpp"

namespace ctvsim::scheduler {

namespace {

// A job travelling through the pipeline.
struct Token {
  std::size_t index = 0;            // canonical job index
  engine::RunResult result;         // key set by the input stage, the rest by the run stage
  std::string input_error;          // the CaseInputError that kept the job from running, if any
};

// Runs FN on KEY, turning an exception into a failed result, and stamps key and wall time; a
// CaseInputError's message goes to INPUT_ERROR instead.
engine::RunResult run_one(const JobFunction& fn, const engine::JobKey& key, std::string& input_error) {
  const auto start = std::chrono::steady_clock::now();
  engine::RunResult result;
  try {
    result = fn(key);
  } catch (const CaseInputError& e) {
    input_error = e.what();
  } catch (const std::exception& e) {
    result = engine::RunResult{};
    result.status = engine::RunStatus::failed;
    result.failure_reason = std::string("exception: ") + e.what();
  } catch (...) {
    result = engine::RunResult{};
    result.status = engine::RunStatus::failed;
    result.failure_reason = "exception of unknown type";
  }
  result.key = key;
  result.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

// Returns the early-stop outcome of RESULT.
StopOutcome outcome_of(const engine::RunResult& result) {
  return StopOutcome{result.status == engine::RunStatus::ok, result.criteria.friction,
                     result.criteria.roll_rms_deg, result.criteria.lateral};
}

}  // namespace

int max_worker_threads() {
  constexpr int kThreadsPerHardwareThread = 4;
  return kThreadsPerHardwareThread * std::max(1, tbb::info::default_concurrency());
}

void check_thread_count(int threads) {
  if (threads < 0 || threads > max_worker_threads()) {
    throw std::invalid_argument("--threads is " + std::to_string(threads) + "; allowed: 0 (every core) to " +
                                std::to_string(max_worker_threads()) + " (4 x the " +
                                std::to_string(tbb::info::default_concurrency()) + " hardware threads)");
  }
}

RunSummary run_jobs(const JobSpace& space, JobRange range, const std::vector<StoredJob>& stored,
                    const JobFunction& fn, const ResultSink& sink, const RunOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  if (range.begin > range.end || range.end > space.job_count()) {
    throw std::invalid_argument("job range [" + std::to_string(range.begin) + ", " + std::to_string(range.end) +
                                ") lies outside the campaign's " + std::to_string(space.job_count()) + " jobs");
  }
  if (options.early_stop.has_value() && (range.begin != 0 || range.end != space.job_count())) {
    throw std::invalid_argument("early stop needs the whole campaign on one node; it cannot be used with shards");
  }
  check_thread_count(options.threads);
  RunSummary summary;
  summary.shard_jobs = range.size();

  // The stored jobs of the range as ascending canonical indices, walked alongside the range by the
  // input stage: the resume check costs memory per stored run, not per job of the shard.
  std::vector<std::size_t> stored_in_range;
  std::vector<StoredJob> stored_sorted = stored;
  std::sort(stored_sorted.begin(), stored_sorted.end(), [](const StoredJob& a, const StoredJob& b) {
    return std::tie(a.sea_state_index, a.heading_index, a.seed) < std::tie(b.sea_state_index, b.heading_index, b.seed);
  });
  for (const auto& job : stored_sorted) {
    if (job.sea_state_index < 0 || job.sea_state_index >= space.sea_state_count || job.heading_index < 0 ||
        static_cast<std::size_t>(job.heading_index) >= space.headings_deg.size() ||
        job.seed >= static_cast<std::uint64_t>(space.runs_per_case)) {
      continue;  // not a job of this campaign's space: cannot be, the store checked the fingerprint
    }
    const std::size_t index = space.index_of(job.sea_state_index, job.heading_index, job.seed);
    if (index >= range.begin && index < range.end) {
      stored_in_range.push_back(index);
    }
  }
  // Canonical order is (sea state, heading, seed) order: the indices are ascending already.
  stored_in_range.erase(std::unique(stored_in_range.begin(), stored_in_range.end()), stored_in_range.end());
  summary.already_stored = stored_in_range.size();
  std::size_t next_stored = 0;  // the first of stored_in_range not behind the input stage

  std::unique_ptr<EarlyStop> early_stop;
  if (options.early_stop.has_value()) {
    early_stop = std::make_unique<EarlyStop>(*options.early_stop, space.case_count(), space.runs_per_case);
    for (const auto& job : stored_sorted) {
      const std::size_t case_index = space.case_of(space.index_of(job.sea_state_index, job.heading_index, 0));
      early_stop->accept(case_index, job.seed,
                         StopOutcome{job.ok, job.friction, job.roll_rms_deg, job.lateral});
    }
    for (std::size_t c = 0; c < space.case_count(); ++c) {
      if (const auto stop = early_stop->stop_seed(c)) {
        summary.early_stopped += static_cast<std::size_t>(space.runs_per_case) - static_cast<std::size_t>(*stop);
      }
    }
  }

  ProgressReporter progress(options.progress_stream, options.progress, summary.shard_jobs - summary.early_stopped,
                            summary.already_stored, options.progress_line_interval_s);

  const int threads = options.threads > 0 ? options.threads : tbb::info::default_concurrency();
  const std::size_t tokens = static_cast<std::size_t>(threads) * std::max<std::size_t>(1, options.tokens_per_thread);
  std::size_t next = range.begin;

  auto input = [&](tbb::flow_control& fc) -> std::shared_ptr<Token> {
    for (;;) {
      if (options.interrupt != nullptr && options.interrupt->load() != 0) {
        fc.stop();
        return nullptr;
      }
      if (next >= range.end) {
        fc.stop();
        return nullptr;
      }
      const std::size_t index = next++;
      while (next_stored < stored_in_range.size() && stored_in_range[next_stored] < index) {
        ++next_stored;
      }
      if (next_stored < stored_in_range.size() && stored_in_range[next_stored] == index) {
        continue;
      }
      if (early_stop != nullptr && early_stop->stopped(space.case_of(index))) {
        continue;
      }
      auto token = std::make_shared<Token>();
      token->index = index;
      token->result.key = space.key_at(index);
      return token;
    }
  };
  auto compute = [&fn](std::shared_ptr<Token> token) -> std::shared_ptr<Token> {
    token->result = run_one(fn, token->result.key, token->input_error);
    return token;
  };
  auto output = [&](std::shared_ptr<Token> token) {
    if (!token->input_error.empty()) {
      ++summary.not_run_bad_input;
      if (std::find(summary.input_errors.begin(), summary.input_errors.end(), token->input_error) ==
          summary.input_errors.end()) {
        summary.input_errors.push_back(token->input_error);
      }
      progress.drop_from_total(1);
      return;
    }
    engine::RunResult& result = token->result;
    if (early_stop != nullptr) {
      const std::size_t case_index = space.case_of(token->index);
      const bool was_stopped = early_stop->stopped(case_index);
      const bool kept = early_stop->accept(case_index, result.key.run_seed, outcome_of(result));
      if (!was_stopped && early_stop->stopped(case_index)) {
        const auto dropped = static_cast<std::size_t>(space.runs_per_case) -
                             static_cast<std::size_t>(*early_stop->stop_seed(case_index));
        summary.early_stopped += dropped;
        progress.drop_from_total(dropped);
      }
      if (!kept) {
        return;
      }
    }
    const bool failed = result.status != engine::RunStatus::ok;
    sink(std::move(result));
    ++summary.run;
    summary.failed += failed ? 1 : 0;
    progress.record(failed);
  };

  // Lets an explicit --threads above the core count take effect (TBB caps workers at the cores).
  tbb::global_control parallelism(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(threads));
  tbb::task_arena arena(threads);
  arena.execute([&] {
    tbb::parallel_pipeline(
        tokens,
        tbb::make_filter<void, std::shared_ptr<Token>>(tbb::filter_mode::serial_in_order, input) &
            tbb::make_filter<std::shared_ptr<Token>, std::shared_ptr<Token>>(tbb::filter_mode::parallel, compute) &
            tbb::make_filter<std::shared_ptr<Token>, void>(tbb::filter_mode::serial_in_order, output));
  });
  progress.finish();
  summary.interrupted = options.interrupt != nullptr && options.interrupt->load() != 0 &&
                        summary.already_stored + summary.run + summary.early_stopped + summary.not_run_bad_input <
                            summary.shard_jobs;
  summary.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return summary;
}

}  // namespace ctvsim::scheduler
