// The report's index.html: the statistics tables, the operability table and every plot.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "tools/report/case_summary.hpp"
#include "tools/report/operability.hpp"
#include "tools/report/plot_files.hpp"

namespace ctvsim::report {

// TEXT with &, <, >, " and ' escaped for HTML.
std::string html_escape(const std::string& text);

// The page: the campaign, its Inputs (input_rows), the warnings, one statistics table per sea state (percentages; a case with
// no stored run marked "not run"), the operability table
// when given, then each plot as its PNG linking to its SVG. A script at its end records on <body>
// data-plots-shown="shown/total" once the page has loaded (images complete with a natural width),
// so a headless browser can check that every plot displays.
std::string index_html(const ReportSummary& summary, const std::optional<OperabilityTable>& operability,
                       const std::vector<PlotFile>& plots);

// Writes index_html(...) to DIR/index.html; throws std::runtime_error naming the file on failure.
void write_index_html(const ReportSummary& summary, const std::optional<OperabilityTable>& operability,
                      const std::vector<PlotFile>& plots, const std::filesystem::path& dir);

}  // namespace ctvsim::report
