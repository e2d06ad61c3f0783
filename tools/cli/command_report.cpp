// `ctvsim report`: statistics per sea state, heading and criterion; with --plots, the plots and index.html.
#include <cstdint>
#include <cstdio>
#include <exception>
#include <memory>
#include <optional>
#include <string>

#include <fmt/format.h>

#include "store/output_file.hpp"
#include "store/store_error.hpp"
#include "tools/cli/commands.hpp"
#include "tools/report/case_summary.hpp"
#include "tools/report/plot_canvas.hpp"
#include "tools/report/report_json.hpp"
#include "tools/report/report_site.hpp"
#include "tools/report/report_text.hpp"
#include "tools/report/series_choice.hpp"
#include "tools/report/store_source.hpp"

namespace ctvsim::cli {

namespace {

// The options of one `ctvsim report` invocation.
struct ReportOptions {
  std::string db;
  std::string format = "table";
  std::string plots;
  int series_sea_state = 0;
  std::optional<double> series_heading_deg;
  std::optional<std::uint64_t> series_seed;
};

// The run whose time series the plots show: the chosen one, else the worst with a stored series.
std::optional<report::SeriesToPlot> series_to_plot(const ReportOptions& o, const report::ReportInput& input) {
  std::optional<report::ReportRun> run;
  if (o.series_heading_deg || o.series_seed) {
    if (!o.series_heading_deg || !o.series_seed) {
      throw std::invalid_argument("--series-heading and --series-seed go together");
    }
    run = report::chosen_run(input, o.series_sea_state, *o.series_heading_deg, *o.series_seed);
  } else {
    run = report::worst_run_with_series(input);
  }
  if (!run) {
    return std::nullopt;
  }
  std::optional<engine::TimeSeries> series = report::load_run_series(o.db, run->case_id, run->seed);
  if (!series) {
    return std::nullopt;
  }
  return report::SeriesToPlot{report::run_label(input, *run), std::move(*series)};
}

// Runs the report; returns the exit code.
int run_report(const ReportOptions& o) {
  report::ReportInput input;
  try {
    store::refuse_output_that_is_input(o.plots, "--plots", {{"the results database", o.db}});
    input = report::load_report_input(o.db);
  } catch (const store::StoreError& e) {
    std::fprintf(stderr, "ctvsim report: %s\n", e.what());
    return kExitBadInput;
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "ctvsim report: %s: %s\n", o.db.c_str(), e.what());
    return kExitBadInput;
  }
  const report::ReportSummary summary = report::summarise_report(input);
  std::optional<report::SeriesToPlot> series;
  if (!o.plots.empty()) {
    try {
      series = series_to_plot(o, input);
    } catch (const std::invalid_argument& e) {
      std::fprintf(stderr, "ctvsim report: %s\n", e.what());
      return kExitBadInput;
    } catch (const store::StoreError& e) {
      std::fprintf(stderr, "ctvsim report: %s\n", e.what());
      return kExitBadInput;
    }
  }
  // Plots first: a folder that cannot be written is bad input, reported before any output.
  if (!o.plots.empty()) {
    std::size_t written = 0;
    try {
      written = report::write_report_site(input, summary, series, o.plots).size();
    } catch (const std::exception& e) {
      report::release_font_caches();
      std::fprintf(stderr, "ctvsim report: %s\n", e.what());
      return kExitBadInput;
    }
    report::release_font_caches();
    std::fprintf(stderr, "ctvsim report: wrote %zu plots (PNG and SVG) and %s/index.html\n", written, o.plots.c_str());
  }
  std::string text;
  if (o.format == "json") {
    text = report::report_json(summary);
  } else if (o.format == "csv") {
    text = report::report_csv(summary);
  } else if (o.format == "markdown") {
    text = report::report_markdown(summary);
  } else {
    text = report::report_table(summary);
  }
  std::fputs(text.c_str(), stdout);
  // A damaged row is named and skipped, not fatal; exit 1 says that the report is not of every run.
  for (const report::CorruptRun& run : summary.corrupt_runs) {
    std::fprintf(stderr, "ctvsim report: %s: skipped the corrupt run of case %d, seed %llu: %s\n", o.db.c_str(),
                 run.case_id, static_cast<unsigned long long>(run.seed), run.reason.c_str());
  }
  if (!summary.corrupt_runs.empty()) {
    std::fprintf(stderr, "ctvsim report: %zu corrupt run(s) left out of the statistics\n", summary.corrupt_runs.size());
    return kExitRunsFailed;
  }
  return kExitDone;
}

}  // namespace

void add_report_command(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand("report", "statistics per sea state, heading and criterion");
  auto options = std::make_shared<ReportOptions>();
  cmd->add_option("DB", options->db, "Results database")->required()->check(CLI::ExistingFile);
  cmd->add_option("--format", options->format,
                  "table, csv or markdown (friction and lateral in %), or json (fractions)")
      ->check(CLI::IsMember({"table", "csv", "json", "markdown"}))
      ->capture_default_str();
  cmd->add_option("--plots", options->plots,
                  "Folder for P-plots, convergence plots, the time series plot, operability and index.html");
  cmd->add_option("--series-sea-state", options->series_sea_state,
                  "With --plots: sea state (0-based) of the run whose time series is plotted")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_option("--series-heading", options->series_heading_deg,
                  "With --plots: heading [deg] of the run whose time series is plotted (default: the worst run "
                  "with a stored series)");
  cmd->add_option("--series-seed", options->series_seed, "With --plots: seed of the run whose time series is plotted");
  cmd->callback([options, &exit_code] { exit_code = run_report(*options); });
}

}  // namespace ctvsim::cli
