// The time series of one run (the paper's Figure 7): fender contact height and wave elevation.
#pragma once

#include <filesystem>
#include <string>

#include "engine/run_result.hpp"
#include "tools/report/line_plot.hpp"
#include "tools/report/plot_files.hpp"

namespace ctvsim::report {

// The figure of write_time_series_plot; throws as it does.
LineFigure time_series_figure(const engine::TimeSeries& series, const std::string& run_label);

// Writes DIR/STEM.png and .svg: z_c (blue) and eta_f (orange) against time with the intervals in
// which the fender is not stuck shaded, and the fender's normal force (kN) below; each axis names its
// quantities and one legend lists every curve and the shading. Throws
// std::invalid_argument when the series is empty or its channels differ in length.
PlotFile write_time_series_plot(const engine::TimeSeries& series, const std::string& run_label,
                                const std::filesystem::path& dir, const std::string& stem);

}  // namespace ctvsim::report
