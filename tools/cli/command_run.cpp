// `ctvsim run`: runs every job of a campaign (or of one shard of it) not yet in its database.
// Wiring: campaign reader -> store (fingerprint check, resume set) -> scheduler pipeline with the
// engine job -> the store's writer thread. Exit codes:
// docs/design/INTERFACE.md, "Exit codes".
#include <cinttypes>
#include <cstdio>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <tbb/global_control.h>
#include <tbb/info.h>

#include "engine/ode_runtime.hpp"
#include "scheduler/engine_job.hpp"
#include "scheduler/interrupt.hpp"
#include "scheduler/job_space.hpp"
#include "scheduler/pipeline.hpp"
#include "scheduler/shard.hpp"
#include "store/async_writer.hpp"
#include "store/results_database.hpp"
#include "tools/campaign/campaign_reader.hpp"
#include "tools/cli/commands.hpp"

namespace ctvsim::cli {

namespace {

// The options of one `ctvsim run` invocation.
struct RunCommandOptions {
  std::string campaign;
  std::optional<std::string> db;
  std::optional<std::string> shard;
  std::optional<std::string> shard_count;
  int threads = 0;
  bool new_database = false;
  bool quiet = false;
};

// Returns the store's record of CAMPAIGN: identity, resolved JSON and the cases with jobs in RANGE
// of SPACE (a shard's database holds its slice's cases), in canonical order.
store::CampaignRecord campaign_record(const scheduler::Campaign& campaign, const scheduler::JobSpace& space,
                                      scheduler::JobRange range) {
  store::CampaignRecord record;
  record.name = campaign.name;
  record.fingerprint = campaign.fingerprint;
  record.resolved_json = campaign.resolved_json;
  record.seed = campaign.seed;
  record.runs_per_case = campaign.runs_per_case;
  record.series_policy = campaign.output.time_series == scheduler::TimeSeriesKeep::all     ? store::SeriesPolicy::all
                         : campaign.output.time_series == scheduler::TimeSeriesKeep::worst ? store::SeriesPolicy::worst
                                                                                           : store::SeriesPolicy::none;
  if (range.size() == 0) {
    return record;
  }
  const std::size_t headings = campaign.headings_deg.size();
  for (std::size_t case_index = space.case_of(range.begin); case_index <= space.case_of(range.end - 1); ++case_index) {
    const int s = static_cast<int>(case_index / headings);
    const int h = static_cast<int>(case_index % headings);
    const auto& sea = campaign.sea_states[static_cast<std::size_t>(s)];
    store::CaseRecord c;
    c.case_id = static_cast<int>(case_index);
    c.sea_state_index = s;
    c.heading_index = h;
    c.heading_deg = campaign.headings_deg[static_cast<std::size_t>(h)];
    c.regular = sea.regular;
    c.hs_m = sea.hs_m;
    c.tp_s = sea.tp_s;
    c.gamma = sea.gamma;
    c.spreading_s = sea.spreading_s;
    c.height_m = sea.height_m;
    c.period_s = sea.period_s;
    record.cases.push_back(c);
  }
  return record;
}

// Returns the stored runs as the scheduler needs them, and counts the failed ones of RANGE.
std::vector<scheduler::StoredJob> stored_jobs(const std::vector<store::StoredOutcome>& outcomes,
                                              const scheduler::JobSpace& space, scheduler::JobRange range,
                                              std::size_t& failed_in_range) {
  std::vector<scheduler::StoredJob> jobs;
  jobs.reserve(outcomes.size());
  for (const auto& o : outcomes) {
    jobs.push_back(scheduler::StoredJob{o.sea_state_index, o.heading_index, o.seed, o.ok, o.friction,
                                        o.roll_rms_deg, o.lateral});
    const std::size_t index = space.index_of(o.sea_state_index, o.heading_index, o.seed);
    if (!o.ok && index >= range.begin && index < range.end) {
      ++failed_in_range;
    }
  }
  return jobs;
}

// Runs the campaign as OPTIONS say and returns the exit code.
int run_campaign(const RunCommandOptions& options) {
  const scheduler::Campaign campaign = campaign::load_campaign(options.campaign);
  const scheduler::JobSpace space = scheduler::job_space(campaign);
  if (options.db.has_value() && options.db->empty()) {
    throw std::invalid_argument("--db is empty; give a database path, or leave --db out for the campaign's "
                                "output.database");
  }
  scheduler::check_thread_count(options.threads);
  const std::optional<std::uint64_t> shard_count =
      options.shard_count.has_value() ? std::optional(scheduler::parse_shard_count(*options.shard_count))
                                      : std::nullopt;
  const scheduler::Shard shard = scheduler::resolve_shard(options.shard, shard_count, scheduler::process_environment);
  if (campaign.early_stop.has_value() && shard.count > 1) {
    throw std::invalid_argument("campaign '" + options.campaign +
                                "' asks for early_stop, which needs the whole campaign on one node; "
                                "remove early_stop to run it in shards");
  }
  const std::filesystem::path db_path =
      options.db.has_value() ? std::filesystem::path(*options.db) : campaign.output.database;
  const scheduler::JobRange range = scheduler::shard_range(space.job_count(), shard);

  const engine::OdeProcess ode;
  std::size_t failed = 0;
  scheduler::RunSummary summary;
  {
    // Joins TBB's worker threads before ODE is closed (ode_runtime.hpp).
    tbb::task_scheduler_handle workers{tbb::attach{}};
    // Models are built as their cases come up; the first case's is built before the database is
    // opened, so input that no Model can be built from is bad input (exit 2) with nothing written.
    scheduler::RunOptions run_options;
    run_options.threads = options.threads;
    const std::size_t threads = options.threads > 0 ? static_cast<std::size_t>(options.threads)
                                                    : static_cast<std::size_t>(tbb::info::default_concurrency());
    const auto models =
        std::make_shared<scheduler::CaseModels>(campaign, threads * run_options.tokens_per_thread + 1);
    if (range.size() > 0) {
      models->model(space.case_of(range.begin));
    }
    store::ResultsDatabase db(db_path, campaign_record(campaign, space, range),
                              options.new_database ? store::OpenPolicy::replace : store::OpenPolicy::resume,
                              CTVSIM_VERSION);
    const auto stored = stored_jobs(db.stored_outcomes(), space, range, failed);

    const scheduler::InterruptGuard interrupt;
    run_options.interrupt = &interrupt.flag();
    run_options.early_stop = campaign.early_stop;
    run_options.progress = scheduler::progress_style_for_stderr(options.quiet);
    store::AsyncWriter writer(db);
    summary = scheduler::run_jobs(space, range, stored, scheduler::engine_job_function(campaign, models),
                                  [&writer](engine::RunResult&& r) { writer.push(std::move(r)); }, run_options);
    writer.finish();
    tbb::finalize(workers, std::nothrow);
  }
  failed += summary.failed;
  std::fprintf(stderr,
               "ctvsim run: shard %" PRIu64 "/%" PRIu64 ": %zu jobs, %zu stored before, %zu run now (%zu failed), %zu not needed "
               "(early stop); %zu failed runs in total; database %s\n",
               shard.index, shard.count, summary.shard_jobs, summary.already_stored, summary.run, summary.failed,
               summary.early_stopped, failed, db_path.c_str());
  if (summary.interrupted) {
    std::fprintf(stderr, "ctvsim run: interrupted; the finished runs are stored, rerun the same command to resume\n");
    return kExitInterrupted;
  }
  if (summary.not_run_bad_input > 0) {
    std::fprintf(stderr, "ctvsim run: campaign '%s': %zu jobs were not run because their input is bad:\n",
                 options.campaign.c_str(), summary.not_run_bad_input);
    for (const std::string& error : summary.input_errors) {
      std::fprintf(stderr, "  %s\n", error.c_str());
    }
    std::fprintf(stderr, "ctvsim run: the runs of the other cases are stored; nothing was stored for these\n");
    return kExitBadInput;
  }
  return failed > 0 ? kExitRunsFailed : kExitDone;
}

}  // namespace

void add_run_command(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand("run", "runs every job of a campaign not yet in its database");
  static RunCommandOptions options;
  cmd->add_option("CAMPAIGN", options.campaign, "Campaign file (JSON)")->required();
  cmd->add_option("--db", options.db, "Results database (default: the campaign's output.database)");
  cmd->add_option("--threads", options.threads, "Worker threads (default 0: every core)");
  cmd->add_option("--shard", options.shard, "Shard I/N of the canonical job list, I counting from 0");
  cmd->add_option("--shard-count", options.shard_count,
                  "Shard count N, with I from JOB_COMPLETION_INDEX (Kubernetes Indexed Job)");
  cmd->add_flag("--new", options.new_database,
                "Start a new database, replacing an existing one (also one of another campaign)");
  cmd->add_flag("--quiet", options.quiet, "No progress output");
  cmd->callback([&exit_code] {
    try {
      exit_code = run_campaign(options);
    } catch (const campaign::ValidationErrors& e) {
      std::fprintf(stderr, "ctvsim run: invalid campaign; nothing was run:\n%s\n", e.what());
      exit_code = kExitBadInput;
    } catch (const scheduler::ModelBuildError& e) {
      std::fprintf(stderr, "ctvsim run: campaign '%s': %s\nnothing was run and no database was written\n",
                   options.campaign.c_str(), e.what());
      exit_code = kExitBadInput;
    } catch (const std::invalid_argument& e) {
      std::fprintf(stderr, "ctvsim run: %s; nothing was run\n", e.what());
      exit_code = kExitBadInput;
    } catch (const store::StoreError& e) {
      std::fprintf(stderr, "ctvsim run: %s\n", e.what());
      exit_code = e.kind() == store::StoreErrorKind::bad_input ? kExitBadInput : kExitRunsFailed;
    }
  });
}

}  // namespace ctvsim::cli
