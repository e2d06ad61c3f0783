// `ctvsim report --format json`: the statistics as docs/design/INTERFACE.md shows them (fractions,
// not percent).
#pragma once

#include <string>

#include "tools/report/case_summary.hpp"

namespace ctvsim::report {

// The JSON document {"campaign": {...}, "cases": [{"sea_state", "heading_deg", "runs", "failed_runs",
// "criteria": {"friction": {"n","mean","std","p10","p90","min","max","ci95","limit","pass"}, ...},
// "figures": {...}}]}; keys in that order, undefined statistics (n < 2 for std and CI) as null.
std::string report_json(const ReportSummary& summary);

}  // namespace ctvsim::report
