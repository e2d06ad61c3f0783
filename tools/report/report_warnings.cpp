// Warnings about missing runs and cases with few runs.
#include "tools/report/report_warnings.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "scheduler/student_t.hpp"

namespace ctvsim::report {

namespace {

// The runs the campaign expects: runs_per_case for every case.
long long expected_runs(const ReportSummary& summary) {
  return static_cast<long long>(std::max(summary.inputs.runs_per_case, 0)) * static_cast<long long>(summary.cases.size());
}

}  // namespace

long long missing_runs(const ReportSummary& summary) {
  long long stored = 0;
  for (const CaseSummary& c : summary.cases) {
    stored += c.runs;
  }
  return std::max(0LL, expected_runs(summary) - stored);
}

std::vector<std::string> report_warnings(const ReportSummary& summary) {
  std::vector<std::string> warnings;
  const long long missing = missing_runs(summary);
  const auto not_run = std::count_if(summary.cases.begin(), summary.cases.end(), [](const CaseSummary& c) { return c.not_run(); });
  if (missing > 0 || not_run > 0) {
    std::string line;
    if (missing > 0) {
      line = fmt::format("{} of {} runs ({} per case x {} cases) are not in the database (an unfinished campaign, "
                         "or one shard of it).",
                         missing, expected_runs(summary), summary.inputs.runs_per_case, summary.cases.size());
    }
    if (not_run > 0) {
      line += fmt::format("{}{} case{} with no run show{} as \"not run\" and {} left out of operability.",
                          line.empty() ? "" : " ", not_run, not_run == 1 ? "" : "s", not_run == 1 ? "s" : "",
                          not_run == 1 ? "is" : "are");
    }
    if (summary.inputs.early_stop) {
      line += " The campaign stops a case early once its intervals are narrow enough, so a stopped case has "
              "fewer runs by design.";
    }
    warnings.push_back(line);
  }
  int low = 0;
  int smallest = kLowRunCount;
  for (const CaseSummary& c : summary.cases) {
    const int ok = c.runs - c.failed_runs;
    if (ok > 0 && ok < kLowRunCount) {
      ++low;
      smallest = std::min(smallest, ok);
    }
  }
  if (low > 0) {
    warnings.push_back(fmt::format(
        "{} case{} {} fewer than {} successful runs (smallest n = {}): with so few runs p10 and p90 are "
        "interpolated between the two most extreme values and the 95% interval of the mean is wide (Student t "
        "factor above {:.2f}); read {} statistics as indicative.",
        low, low == 1 ? "" : "s", low == 1 ? "has" : "have", kLowRunCount, smallest,
        scheduler::student_t_quantile(0.975, kLowRunCount - 1.0), low == 1 ? "its" : "their"));
  }
  return warnings;
}

}  // namespace ctvsim::report
