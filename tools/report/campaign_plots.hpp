// The campaign's statistical plots: P-plots and convergence plots, one of each per sea state.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "tools/report/case_summary.hpp"
#include "tools/report/p_plot.hpp"
#include "tools/report/plot_files.hpp"
#include "tools/report/report_input.hpp"

namespace ctvsim::report {

// The P-plot panels of sea state SEA_STATE_INDEX: friction, lateral, roll (the paper's order), then
// the Carbon Trust form; each with every heading of the sea state (those not run have no data).
std::vector<PolarPanel> p_plot_panels(const ReportSummary& summary, int sea_state_index);

// The P-plot's title: "Sea state 0: Hs 1.75 m, Tp 11.3 s, gamma 3.3, spreading s = 10; 100 runs per
// heading" (the runs stored; "0 to 100" when the headings differ).
std::string p_plot_title(const ReportSummary& summary, int sea_state_index);

// Writes one P-plot per sea state (a polar panel per criterion over the headings) into DIR.
std::vector<PlotFile> write_p_plots(const ReportSummary& summary, const std::filesystem::path& dir);

// Writes one convergence plot per sea state into DIR: per criterion, the running mean and running
// standard deviation against the number of runs (in seed order), one line per heading.
std::vector<PlotFile> write_convergence_plots(const ReportInput& input, const std::filesystem::path& dir);

}  // namespace ctvsim::report
