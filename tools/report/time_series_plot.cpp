// The time series of one run.
#include "tools/report/time_series_plot.hpp"

#include <stdexcept>

#include <fmt/format.h>

#include "tools/report/criteria_catalogue.hpp"
#include "tools/report/line_plot.hpp"

namespace ctvsim::report {

namespace {

constexpr int kStick = 1;  // TimeSeries::contact_state code of a stuck fender

// Throws unless the channels the plot uses are non-empty and as long as t_s.
void require_plottable(const engine::TimeSeries& s) {
  const std::size_t n = s.t_s.size();
  if (n < 2) {
    throw std::invalid_argument("time series plot: the series has fewer than 2 samples");
  }
  if (s.eta_f_m.size() != n || s.z_contact_W_m.size() != n || s.contact_state.size() != n ||
      s.normal_N.size() != n) {
    throw std::invalid_argument(fmt::format("time series plot: channels differ in length from t_s ({} samples)", n));
  }
}

}  // namespace

LineFigure time_series_figure(const engine::TimeSeries& series, const std::string& run_label) {
  require_plottable(series);
  LinePanel motion;
  motion.title = "Fender contact height and wave elevation at the fender";
  motion.x_label = "time t [s]";
  motion.y_label = "z_c, eta_f [m]";
  motion.band_label = "fender not stuck (sliding or off the landing)";
  motion.series.push_back({"fender contact height z_c", series.t_s, series.z_contact_W_m, colours::kBlue, 1.3});
  motion.series.push_back({"wave elevation eta_f", series.t_s, series.eta_f_m, colours::kOrange, 1.0});
  // Shade every maximal interval in which the fender is not stuck (sliding or off the landing).
  for (std::size_t i = 0; i < series.t_s.size(); ++i) {
    if (series.contact_state[i] == kStick) {
      continue;
    }
    const double from = series.t_s[i];
    while (i + 1 < series.t_s.size() && series.contact_state[i + 1] != kStick) {
      ++i;
    }
    motion.x_bands.push_back({from, i + 1 < series.t_s.size() ? series.t_s[i + 1] : series.t_s[i]});
  }
  LinePanel normal;
  normal.title = "Fender normal force";
  normal.x_label = "time t [s]";
  normal.y_label = "normal force N [kN]";
  normal.band_label = motion.band_label;
  LineSeries force{"fender normal force N", series.t_s, {}, colours::kGreen, 1.0};
  for (double f : series.normal_N) {
    force.y.push_back(f * display_factor(DisplayUnit::kilonewtons));
  }
  normal.series.push_back(force);
  normal.x_bands = motion.x_bands;
  normal.x_min = motion.x_min = series.t_s.front();
  normal.x_max = motion.x_max = series.t_s.back();

  LineFigure figure;
  figure.title = fmt::format("Time series, {}", run_label);
  figure.width_px = 1200.0;
  figure.panels = {motion, normal};
  figure.shared_legend = true;
  figure.panel_height_px = 320.0;
  return figure;
}

PlotFile write_time_series_plot(const engine::TimeSeries& series, const std::string& run_label,
                                const std::filesystem::path& dir, const std::string& stem) {
  write_line_figure(time_series_figure(series, run_label), dir / stem);
  return PlotFile{stem, fmt::format("Time series, {}", run_label),
                  "Vertical position of the fender's contact point on the landing (blue) and the incident wave "
                  "elevation at the fender (orange), as the paper's Figure 7, and the fender's normal force (green, "
                  "kN); shaded: the fender is not stuck (sliding or off the landing)."};
}

}  // namespace ctvsim::report
