// A reusable line plot: stacked or gridded panels of x-y series with markers, bands and a legend,
// drawn with cairo to PNG and SVG (convergence plots, time series, RAOs, operability).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <cairo.h>

#include "tools/report/plot_canvas.hpp"

namespace ctvsim::report {

// One curve; points with a non-finite x or y break the line.
struct LineSeries {
  std::string label;                       // legend text; empty = not in the legend
  std::vector<double> x;
  std::vector<double> y;
  Rgb colour = colours::kBlue;
  double width_px = 1.5;
  bool dashed = false;
  bool markers = false;                    // a dot at every point
};

// A vertical dashed line at x (e.g. a natural frequency), with an optional label at its top.
struct XMarker {
  double x = 0.0;
  std::string label;
  Rgb colour = colours::kBlack;
};

// A horizontal dashed line at y (e.g. a criterion's limit), with an optional label at its right end.
struct YMarker {
  double y = 0.0;
  std::string label;
  Rgb colour = colours::kBlack;
};

// A shaded interval of x (e.g. the times the fender slips).
struct XBand {
  double from = 0.0;
  double to = 0.0;
};

// One panel: axes, series and decorations; ranges from the data unless fixed.
struct LinePanel {
  std::string title;
  std::string x_label;
  std::string y_label;
  std::vector<LineSeries> series;
  std::vector<XMarker> x_markers;
  std::vector<YMarker> y_markers;
  std::vector<XBand> x_bands;
  Rgb band_colour = colours::kRed;
  std::string band_label;                  // the shared legend's text for the bands; empty = not listed
  std::optional<double> x_min, x_max, y_min, y_max;
  std::optional<double> y_tick_step;       // fixed spacing of the y ticks (e.g. 90 deg for phases)
};

// A figure of panels laid out in COLUMNS columns, row by row, with a title.
struct LineFigure {
  std::string title;
  std::vector<LinePanel> panels;
  int columns = 1;
  bool shared_legend = false;              // one legend below the panels (every panel's labelled series
                                           // and bands, each label once) instead of one per panel
  double width_px = 1000.0;
  double panel_height_px = 300.0;
};

// One entry of a shared legend: a series' line, or a panel's bands as a shaded patch.
struct LegendEntry {
  std::string label;
  const LineSeries* series = nullptr;      // nullptr: a band patch in BAND_COLOUR
  Rgb band_colour = colours::kRed;
};

// The shared legend of FIGURE: per panel in order, its bands (when it has some and a band_label),
// then its labelled series; a label already listed is not repeated.
std::vector<LegendEntry> shared_legend_entries(const LineFigure& figure);

// Height in px of FIGURE (its title plus its rows of panels).
double line_figure_height(const LineFigure& figure);

// Draws FIGURE on CR, WIDTH px wide (and line_figure_height(FIGURE) high).
void draw_line_figure(cairo_t* cr, const LineFigure& figure, double width_px);

// Writes FIGURE to STEM.png and STEM.svg; throws std::runtime_error naming the file when writing fails.
void write_line_figure(const LineFigure& figure, const std::filesystem::path& stem);

}  // namespace ctvsim::report
