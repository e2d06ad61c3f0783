// One run's slip events drawn for reading.
#include "tools/report/slip_events_plot.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include <fmt/format.h>

#include "engine/criteria/slip_events.hpp"
#include "tools/report/line_plot.hpp"

namespace ctvsim::report {

namespace {

// Throws unless the channels the figure uses are as long as t_s, and the window holds samples.
void require_plottable(const engine::TimeSeries& s, const SlipEventPlotSpec& spec) {
  const std::size_t n = s.t_s.size();
  if (n < 2 || s.z_contact_W_m.size() != n || s.eta_f_m.size() != n || s.contact_state.size() != n ||
      s.normal_N.size() != n || s.friction_N.size() != n) {
    throw std::invalid_argument(fmt::format("slip events plot: a series of {} samples with channels of other lengths", n));
  }
  if (!(spec.to_s > spec.from_s) || spec.to_s < s.t_s.front() || spec.from_s > s.t_s.back()) {
    throw std::invalid_argument(fmt::format("slip events plot: window {} to {} s; allowed: inside {} to {} s, from < to",
                                            spec.from_s, spec.to_s, s.t_s.front(), s.t_s.back()));
  }
}

}  // namespace

PlotFile write_slip_events_plot(const engine::TimeSeries& series, const SlipEventPlotSpec& spec,
                                const std::filesystem::path& dir, const std::string& stem) {
  require_plottable(series, spec);
  const std::vector<engine::criteria::SlipEvent> events =
      engine::criteria::find_slip_events(series.t_s, series.z_contact_W_m, series.contact_state, spec.min_stick_s);
  LinePanel counted;
  counted.title = fmt::format("Fender contact height: slip events (red: larger than {:.2f} m, counted for Gamma_f; "
                              "black labels: smaller)", spec.slip_threshold_m);
  counted.x_label = "t [s]";
  counted.y_label = "[m]";
  counted.series.push_back({"fender contact height z_c", series.t_s, series.z_contact_W_m, colours::kBlue, 1.4});
  counted.series.push_back({"wave elevation eta_f", series.t_s, series.eta_f_m, colours::kOrange, 1.0});
  LinePanel ratio;
  ratio.title = "Friction ratio |F_t| / N of the fender (mu_d while sliding, at most mu_s while stuck)";
  ratio.x_label = "t [s]";
  ratio.y_label = "[-]";
  LineSeries mu{"", series.t_s, {}, colours::kGreen, 1.0};
  for (std::size_t k = 0; k < series.t_s.size(); ++k) {
    mu.y.push_back(series.normal_N[k] > 0.0 ? std::abs(series.friction_N[k]) / series.normal_N[k]
                                             : std::numeric_limits<double>::quiet_NaN());
  }
  ratio.series.push_back(mu);
  ratio.y_markers.push_back({spec.mu_static, "mu_s", colours::kBlack});
  ratio.y_markers.push_back({spec.mu_dynamic, "mu_d", colours::kBlack});
  ratio.y_min = 0.0;
  ratio.y_max = 1.1 * spec.mu_static;
  for (const engine::criteria::SlipEvent& e : events) {
    const double from = series.t_s[e.first_index];
    const double to = e.last_index + 1 < series.t_s.size() ? series.t_s[e.last_index + 1] : series.t_s[e.last_index];
    if (to < spec.from_s || from > spec.to_s) {
      continue;
    }
    const bool over = e.size_m > spec.slip_threshold_m;
    counted.x_markers.push_back({from, fmt::format("{:.2f} m", e.size_m), over ? colours::kRed : colours::kText});
    if (over) {
      counted.x_bands.push_back({from, to});
    }
    ratio.x_bands.push_back({from, to});
  }
  counted.x_min = ratio.x_min = spec.from_s;
  counted.x_max = ratio.x_max = spec.to_s;

  LineFigure figure;
  figure.title = fmt::format("Slip events, {}", spec.run_label);
  figure.width_px = 1200.0;
  figure.panels = {counted, ratio};
  figure.shared_legend = true;
  figure.panel_height_px = 320.0;
  write_line_figure(figure, dir / stem);
  return PlotFile{stem, fmt::format("Slip events, {}", spec.run_label),
                  "Each slip event of the run in the window: shaded from where the fender leaves stick to where it "
                  "is held again for the minimum stick time, labelled with its size (largest excursion from where "
                  "it started); below, the fender's friction ratio against mu_s and mu_d."};
}

}  // namespace ctvsim::report
