// `ctvsim report --format json`: the statistics as docs/design/INTERFACE.md shows them (fractions,
// not percent).
#pragma once

#include <string>

#include "tools/report/case_summary.hpp"

namespace ctvsim::report {

// The JSON document {"campaign": {...}, "inputs": {...}, "missing_runs", "warnings": [...], "cases": [{"sea_state",
// "heading_deg", "runs", "failed_runs", "ok_runs", "all_failed", "not_run", "failure_reasons",
// "criteria": {"friction": {"n","mean","std","p10","p90","min","max","ci95","limit","pass"}, ...},
// "figures": {...}}]}; keys in that order, undefined statistics (n < 2 for std and CI) and the pass of
// a case not run as null. "inputs" holds vessel {name, file}, landing {name, file, mu_static,
// mu_dynamic} (null when free-floating), thrust_fraction, bollard_pull_N, duration_s, ramp_s, dt_s,
// energy_cut, spreading_s [...], runs_per_case, early_stop, ctvsim_version, created_utc,
// campaign_fingerprint and results_fingerprint; values not recorded as null.
std::string report_json(const ReportSummary& summary);

}  // namespace ctvsim::report
