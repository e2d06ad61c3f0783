// Statistics per (sea state, heading, criterion) over the ok runs of each case.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "tools/report/report_input.hpp"
#include "tools/report/statistics.hpp"

namespace ctvsim::report {

// Statistics of one quantity in one case; values as stored (fractions for friction and lateral).
struct QuantitySummary {
  std::string key;                       // RunCriteria field name
  SampleStatistics stats;                // over the case's ok runs
  std::optional<double> limit;           // criteria only
  bool pass = false;                     // criteria: mean <= limit (no ok runs: false)
};

// One case's summary.
struct CaseSummary {
  ReportCase case_info;
  int runs = 0;                          // stored runs, ok and failed
  int failed_runs = 0;
  std::map<std::string, int> failure_reasons;  // failed runs by failure_kind() of their reason
  std::vector<QuantitySummary> criteria; // criteria_quantities() order
  std::vector<QuantitySummary> figures;  // figure_quantities() order
  bool passes_all() const;               // every criterion passes
  bool all_failed() const;               // runs stored, none of them ok
  bool not_run() const;                  // no run stored (an unfinished campaign or one shard of it)
};

// The whole report: the campaign's identity and every case, in case_id order.
struct ReportSummary {
  std::string campaign_name;
  std::string fingerprint;
  CampaignInputs inputs;                 // what the campaign simulated (the reports' Inputs section)
  std::vector<CaseSummary> cases;
  std::vector<CorruptRun> corrupt_runs;  // stored runs left out of the statistics
};

// The kind of a run's failure REASON: the text with each number written as '#', so that runs failing
// the same way count together ("blow-up: speed # m/s"); "(no reason recorded)" for an empty one.
std::string failure_kind(const std::string& reason);

// Per-run values of quantity KEY for the ok runs of CASE_ID that measured it, in seed order.
std::vector<double> case_values(const ReportInput& input, int case_id, const std::string& key);

// Statistics of every criterion and figure of every case, each confidence interval clipped to the
// quantity's range (criteria_catalogue.hpp). Acceptance follows the paper: the mean
// against the limit, passing when mean <= limit (the Carbon Trust's "95% of waves" reads "at most 5%").
// Throws std::invalid_argument for a run whose case is not in the campaign.
ReportSummary summarise_report(const ReportInput& input);

}  // namespace ctvsim::report
