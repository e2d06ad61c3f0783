// `ctvsim report --format table|csv|markdown`: the statistics for people (percentages, degrees).
#pragma once

#include <string>
#include <vector>

#include "tools/report/case_summary.hpp"

namespace ctvsim::report {

// One line per case with failed runs: where, how many of how many (saying when all failed), and the
// count of each failure kind ("sea state 1 (...), heading 90 deg: 5 of 5 runs failed (all): 5 x diverged").
std::vector<std::string> failure_lines(const ReportSummary& summary);

// A fixed-width text table: the warnings, one row per (sea state, heading, criterion), friction and
// lateral in %, pass "yes", "NO" or "not run" (a case with no stored run), then the failure lines.
std::string report_table(const ReportSummary& summary);

// CSV with a header row, one row per (sea state, heading, criterion), in the table's display units
// (named in the `unit` column: "%" or "deg"); undefined statistics, and pass of a case not run, as
// empty fields.
std::string report_csv(const ReportSummary& summary);

// A Markdown document: the campaign, its Inputs (input_rows), the warnings, one table per sea state, the operability table when there are
// several sea states, then the failure lines.
std::string report_markdown(const ReportSummary& summary);

}  // namespace ctvsim::report
