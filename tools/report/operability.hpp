// Operability over several sea states: per heading and wave period, the largest wave height at
// which every criterion passes.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "tools/report/case_summary.hpp"
#include "tools/report/plot_files.hpp"

namespace ctvsim::report {

// One wave-period group (sea states that differ only in height) and its limits per heading.
struct OperabilityRow {
  std::string label;                             // e.g. "Tp 11.3 s, gamma 3.3"
  std::vector<double> heights_m;                 // heights tested (Hs, or H for regular waves), ascending
  std::vector<std::optional<double>> limit_m;    // per heading: largest passing height; empty = none passes
  std::vector<std::string> limited_by;           // per heading: the criteria failing at the first failing
                                                 // height ("lateral", "friction + roll"); empty when every
                                                 // height tested passes (or the heading is missing)
};

// The operability table: headings as columns, period groups as rows.
struct OperabilityTable {
  std::vector<double> headings_deg;              // ascending
  std::vector<OperabilityRow> rows;
};

// True when more than one sea state has runs (an operability table says something).
bool has_operability(const ReportSummary& summary);

// The table. For a heading and period group, heights are taken in ascending order and the limit
// is the largest height such that it and every smaller height tested pass every criterion (mean
// against limit); if the smallest fails, there is no limit. The criteria that fail at the first
// failing height are named. Cases not run are left out (a height not run is not tested); a heading
// missing from a group is empty.
OperabilityTable operability_table(const ReportSummary& summary);

// The table in Markdown: one row per period group, one column per heading, each cell the limiting
// height and the criterion that limits it ("1.25 m, lateral"; "< 1 m, lateral" when the smallest
// fails; "-" for a heading the group lacks or has not run).
std::string operability_markdown(const OperabilityTable& table);

// Writes DIR/operability.png and .svg: the limiting height against heading, one line per period group.
PlotFile write_operability_plot(const OperabilityTable& table, const std::filesystem::path& dir);

}  // namespace ctvsim::report
