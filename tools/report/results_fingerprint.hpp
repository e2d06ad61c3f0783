// A fingerprint of a database's results: equal for two databases that hold the same runs.
#pragma once

#include <span>
#include <string>

#include "tools/report/report_input.hpp"

namespace ctvsim::report {

// FNV-1a 64 (tools/campaign/fingerprint.hpp) of one line per run of RUNS, in their order: case id,
// seed, status, failure reason and every criterion and figure of criteria_catalogue.hpp at 17
// significant digits; 16 hex digits. Independent of the file's layout, shards and merge order (the
// store reads runs ordered by case and seed), it changes when any stored result does.
std::string results_fingerprint(std::span<const ReportRun> runs);

}  // namespace ctvsim::report
