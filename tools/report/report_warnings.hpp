// What a reader of the report must be told before trusting it: missing runs and cases with few runs.
#pragma once

#include <string>
#include <vector>

#include "tools/report/case_summary.hpp"

namespace ctvsim::report {

// Cases with fewer successful runs than this are flagged as low-n. Below 10 runs the type-7 deciles
// p10 and p90 are interpolated between the two smallest (largest) values, so they say little more
// than the extremes, and the Student-t factor of the 95% interval exceeds t(0.975, 9) = 2.26 (2.78 at
// n = 5, against 1.96 for many runs).
inline constexpr int kLowRunCount = 10;

// The runs the campaign expects (runs_per_case x cases) less the runs stored; 0 when runs_per_case
// is unknown or every run is stored.
long long missing_runs(const ReportSummary& summary);

// The warnings, in this order: runs missing (how many of how many, how many cases show as "not run"
// and that they are left out of operability; with early_stop, that a stopped case has fewer runs by
// design); cases with runs but fewer than kLowRunCount successful ones (how many, the smallest n, and
// why). Empty when there is nothing to say.
std::vector<std::string> report_warnings(const ReportSummary& summary);

}  // namespace ctvsim::report
