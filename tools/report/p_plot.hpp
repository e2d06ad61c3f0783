// P-plots (the paper's Figure 8): one polar panel per criterion over the wave heading.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <cairo.h>

#include "tools/report/statistics.hpp"

namespace ctvsim::report {

// One criterion's statistics per heading, drawn in one polar panel.
struct PolarPanel {
  std::string title;                          // e.g. "Friction Gamma_f [%]"
  std::vector<double> heading_deg;            // the campaign's coming-from headings, any order (grid spokes)
  std::vector<SampleStatistics> stats;        // per heading, in stored units
  double display_factor = 1.0;                // stored -> displayed (100 for percent)
  std::optional<double> limit;                // in stored units; drawn dashed, always within the radial axis
  std::string unit;                           // displayed unit, e.g. "%" (for the limit's note)
};

// Samples (heading deg, radius) of the curve through (HEADING_DEG[i], RADIUS[i]) (headings ascending)
// whose radius is linear in heading between neighbours, 12 samples per gap, closing over 360 deg when
// WRAP. The bands and the mean line are both drawn along it.
std::vector<std::pair<double, double>> radial_polyline(const std::vector<double>& heading_deg,
                                                       const std::vector<double>& radius, bool wrap);

// The outer radius of PANEL's axis in displayed units: a round number at or above the data
// (max, p90, mean + std) and the limit, so the limit circle is always visible.
double p_plot_radial_max(const PolarPanel& panel);

// The heading at which the radial tick labels are written: the middle of the widest gap between
// neighbouring HEADING_DEG (within [0, 180] for half discs, around the circle otherwise), so the
// labels sit off every data spoke.
double tick_label_heading(std::vector<double> heading_deg, bool half_disc);

// Draws PANELS side by side on CR over WIDTH x HEIGHT px under TITLE. Heading 0 (head seas) is at the
// top and headings turn clockwise (90 deg, waves from starboard, on the right); radius = value.
// Per heading: orange band from p10 to the mean, blue band from the mean to p90, the mean as a line
// along the same interpolation (radial_polyline), black radial bars mean +- std, red radial segments
// min to max; the limit as a dashed circle; grid spokes at the panel's headings. Headings all within
// [0, 180] give half-discs.
void draw_p_plot(cairo_t* cr, const std::string& title, const std::vector<PolarPanel>& panels, double width_px,
                 double height_px);

// Width in px that draw_p_plot is laid out for with PANEL_COUNT panels (half discs or full discs).
double p_plot_width(std::size_t panel_count, bool half_disc);

// Height in px that draw_p_plot is laid out for (half discs or full discs).
double p_plot_height(bool half_disc);

// True when every heading of PANELS lies in [0, 180] (half-disc layout).
bool p_plot_half_disc(const std::vector<PolarPanel>& panels);

// Writes the P-plot to STEM.png and STEM.svg.
void write_p_plot(const std::string& title, const std::vector<PolarPanel>& panels, const std::filesystem::path& stem);

}  // namespace ctvsim::report
